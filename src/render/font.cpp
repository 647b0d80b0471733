#include "render/font.hpp"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wmr {

namespace {

constexpr const char* kFontName = "DejaVu Sans";
constexpr const char* kDebianFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The file fontconfig matches to `name`, if it names one that exists.
std::filesystem::path fontconfig_match(const char* name) {
  FcConfig* config = FcInitLoadConfigAndFonts();
  if (!config) return {};
  std::filesystem::path found;
  FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(name));
  if (pattern) {
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    if (FcPattern* match = FcFontMatch(config, pattern, &result)) {
      FcChar8* file = nullptr;
      if (FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch && file) {
        found = reinterpret_cast<const char*>(file);
      }
      FcPatternDestroy(match);
    }
    FcPatternDestroy(pattern);
  }
  FcConfigDestroy(config);
  std::error_code ec;
  return std::filesystem::is_regular_file(found, ec) ? found : std::filesystem::path{};
}

}  // namespace

std::filesystem::path find_font() {
  if (std::filesystem::path file = fontconfig_match(kFontName); !file.empty()) return file;
  std::error_code ec;
  if (std::filesystem::is_regular_file(kDebianFontPath, ec)) return kDebianFontPath;
  throw InputError(std::string("frames: no font for the text (looked for ") + kFontName +
                   " through fontconfig and at " + kDebianFontPath +
                   "); install it with: sudo apt-get install fonts-dejavu-core");
}

class Font::Library {
 public:
  explicit Library(const std::filesystem::path& file) {
    if (FT_Init_FreeType(&library_) != 0) throw InputError("frames: cannot start FreeType");
    if (FT_New_Face(library_, file.c_str(), 0, &face_) != 0) {
      FT_Done_FreeType(library_);
      throw InputError(file.string() + ": FreeType cannot read this font");
    }
  }
  ~Library() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  FT_Face face() const { return face_; }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

Font::Font(const std::filesystem::path& file) : library_(std::make_unique<Library>(file)) {}

Font::~Font() = default;

namespace {

// The characters of UTF-8 `text`, a malformed byte or a control character as '?'.
std::vector<char32_t> characters(std::string_view text) {
  std::vector<char32_t> out = code_points(text, U'?');
  for (char32_t& c : out) {
    if (c < 0x20 || (c >= 0x7F && c < 0xA0)) c = U'?';
  }
  return out;
}

}  // namespace

const Font::Glyph& Font::glyph(char32_t shown, int pixel_size) {
  const auto key = std::pair{pixel_size, shown};
  if (const auto found = glyphs_.find(key); found != glyphs_.end()) return found->second;
  Glyph g;
  FT_Face face = library_->face();
  if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixel_size)) == 0 &&
      FT_Load_Char(face, shown, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bitmap = slot->bitmap;
    g.width = static_cast<int>(bitmap.width);
    g.rows = static_cast<int>(bitmap.rows);
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = static_cast<int>(std::lround(static_cast<double>(slot->advance.x) / 64.0));
    g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
    for (int row = 0; row < g.rows; ++row) {
      const unsigned char* source = bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch;
      std::copy(source, source + g.width,
                g.coverage.begin() + static_cast<std::ptrdiff_t>(row) * g.width);
    }
  }
  return glyphs_.emplace(key, std::move(g)).first->second;
}

int Font::width(std::string_view text, int pixel_size) {
  int advance = 0;
  for (const char32_t c : characters(text)) advance += glyph(c, pixel_size).advance;
  return advance;
}

void Font::draw(Image& image, int x, int baseline, int pixel_size, std::string_view text,
                const Eigen::Vector3f& colour) {
  const Eigen::Vector3f ink = colour * 255.0f;
  int pen = x;
  for (const char32_t c : characters(text)) {
    const Glyph& g = glyph(c, pixel_size);
    for (int row = 0; row < g.rows; ++row) {
      const int y = baseline - g.top + row;
      if (y < 0 || y >= image.height) continue;
      for (int column = 0; column < g.width; ++column) {
        const int px = pen + g.left + column;
        if (px < 0 || px >= image.width) continue;
        const float cover = g.coverage[static_cast<std::size_t>(row) * g.width + column] / 255.0f;
        if (cover <= 0.0f) continue;
        std::uint8_t* pixel = &image.rgb[3 * (static_cast<std::size_t>(y) * image.width + px)];
        for (int k = 0; k < 3; ++k) {
          pixel[k] = static_cast<std::uint8_t>(std::lround(pixel[k] + cover * (ink[k] - pixel[k])));
        }
      }
    }
    pen += g.advance;
  }
}

}  // namespace wmr
