#pragma once

#include <string>

namespace wmr {

/// The address of `symbol` in wmr's plugin `library` ("libwmr_frames.so"), found in
/// plugin_dir() (core/paths.hpp) and loaded on first use; it stays loaded for the life of the
/// process. Throws InputError naming the file when it cannot be loaded or lacks the symbol.
void* plugin_symbol(const std::string& library, const std::string& symbol);

}  // namespace wmr
