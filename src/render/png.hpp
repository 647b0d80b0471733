#pragma once

#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace wmr {

/// The image as PNG bytes (stb_image_write with PNG filter 0 and zlib level 5, its fastest).
std::string encode_png(const Image& image);

/// Writes PNG bytes to `file` through a temporary name and a rename, so that a reader never
/// sees half a PNG. Throws InputError naming the file when it cannot.
void write_png(const std::filesystem::path& file, const std::string& png);

}  // namespace wmr
