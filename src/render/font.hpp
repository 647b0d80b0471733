#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "render/image.hpp"

namespace wmr {

/// The TrueType file of the frames' text: DejaVu Sans (Debian's fonts-dejavu-core), found
/// through fontconfig, else at Debian's fixed path. Throws InputError saying what to install
/// when there is none.
std::filesystem::path find_font();

/// A TrueType font rasterised by FreeType, drawn straight into RGB images with its
/// anti-aliasing coverage. Glyphs are rasterised once per size and kept. One font per thread.
class Font {
 public:
  /// Throws InputError naming `file` when FreeType cannot read it.
  explicit Font(const std::filesystem::path& file);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The advance of `text` at `pixel_size` [px per em], in pixels.
  int width(std::string_view text, int pixel_size);

  /// Draws `text` (UTF-8) from `x` [px] with its baseline at row `baseline`, clipped to the
  /// image. A control character, or a byte that is not UTF-8, shows as '?'; a character the
  /// font lacks shows as the font's own missing-glyph box.
  void draw(Image& image, int x, int baseline, int pixel_size, std::string_view text,
            const Eigen::Vector3f& colour);

 private:
  struct Glyph {
    int width = 0, rows = 0;  // of the coverage bitmap [px]
    int left = 0, top = 0;    // from the pen to the bitmap's left column and top row [px]
    int advance = 0;          // [px]
    std::vector<std::uint8_t> coverage;  // rows * width, 0 to 255
  };
  const Glyph& glyph(char32_t c, int pixel_size);

  class Library;
  std::unique_ptr<Library> library_;
  std::map<std::pair<int, char32_t>, Glyph> glyphs_;
};

}  // namespace wmr
