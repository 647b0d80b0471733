#include "render/png.hpp"

#include <stb_image_write.h>

#include <mutex>
#include <system_error>

#include "core/error.hpp"
#include "output/output_dir.hpp"

namespace wmr {

std::string encode_png(const Image& image) {
  // stb's settings are process-wide; they are set once, before any encoding. Filter 0 (none)
  // takes a third of the time of stb's search over all filters on every row.
  static std::once_flag configured;
  std::call_once(configured, [] {
    stbi_write_force_png_filter = 0;
    // zlib level 5, stb's lowest (it clamps lower ones to 5): 30 % less time than its default
    // 8, for somewhat larger files.
    stbi_write_png_compression_level = 5;
  });
  std::string png;
  png.reserve(image.rgb.size() / 4);
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 3, image.rgb.data(),
                              image.width * 3)) {
    throw std::runtime_error("stb_image_write could not encode a PNG");
  }
  return png;
}

void write_png(const std::filesystem::path& file, const std::string& png) {
  std::filesystem::path temporary = file;
  temporary += ".partial";
  write_file(temporary, png);
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(file.string() + ": cannot write the file");
  }
}

}  // namespace wmr
