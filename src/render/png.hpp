#pragma once

#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace wmr {

/// The image as PNG bytes: rows unfiltered, deflated by zlib at level 1.
std::string encode_png(const Image& image);

/// Writes PNG bytes to `file` through a temporary name and a rename, so that a reader never
/// sees half a PNG. Throws InputError naming the file when it cannot.
void write_png(const std::filesystem::path& file, const std::string& png);

}  // namespace wmr
