#pragma once

#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace wmr {

/// The image as PNG bytes: every row with the "sub" filter, deflated by zlib at level 1 with
/// its run-length strategy (3-4x faster than stb_image_write at its fastest, for similar sizes).
std::string encode_png(const Image& image);

/// Writes PNG bytes to `file` through a temporary name and a rename, so that a reader never
/// sees half a PNG. Throws InputError naming the file when it cannot.
void write_png(const std::filesystem::path& file, const std::string& png);

}  // namespace wmr
