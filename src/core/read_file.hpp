#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace wmr {

/// The whole content of a regular file of at most `max_bytes`. Throws InputError naming the
/// file when it is missing, a directory, unreadable or too large.
std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

}  // namespace wmr
