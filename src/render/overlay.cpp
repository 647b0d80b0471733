#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>

#include "core/format.hpp"

namespace wmr {

namespace {

// Text lines are this many ems apart; at 480 px high the em is 14 px.
constexpr double kRowEms = 1.35;
constexpr double kFrameHeightsPerEm = 34.0;
// The panel never takes more than this share of the frame's height.
constexpr double kLargestPanelShare = 0.5;

void fill(Image& image, const PixelRect& rect, const Eigen::Vector3f& colour) {
  const int x0 = std::max(rect.x, 0);
  const int x1 = std::min(rect.x + rect.width, image.width);
  const int y0 = std::max(rect.y, 0);
  const int y1 = std::min(rect.y + rect.height, image.height);
  const auto bytes = (colour * 255.0f).array().round().cast<int>().eval();
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* pixel = &image.rgb[3 * (static_cast<std::size_t>(y) * image.width + x0)];
    for (int x = x0; x < x1; ++x, pixel += 3) {
      pixel[0] = static_cast<std::uint8_t>(bytes[0]);
      pixel[1] = static_cast<std::uint8_t>(bytes[1]);
      pixel[2] = static_cast<std::uint8_t>(bytes[2]);
    }
  }
}

int ems(double count, int font_px) { return static_cast<int>(std::lround(count * font_px)); }

}  // namespace

int PanelLayout::baseline(std::size_t row) const {
  // The text's cap height (0.73 em for DejaVu Sans) centred in its row.
  return scene_height + padding + static_cast<int>(row) * row_height +
         static_cast<int>(std::lround(0.5 * row_height + 0.365 * font_px));
}

PanelLayout panel_layout(const FrameContent& frame, int height) {
  PanelLayout layout;
  layout.scene_height = height;
  if (frame.time_text.empty()) return layout;
  const int rows = 1 + static_cast<int>(frame.labels.size());
  int font_px = std::max(6, static_cast<int>(std::lround(height / kFrameHeightsPerEm)));
  const auto panel = [&](int px) {
    return rows * static_cast<int>(std::lround(kRowEms * px)) + 2 * ems(0.4, px);
  };
  while (font_px > 6 && panel(font_px) > kLargestPanelShare * height) --font_px;
  layout.font_px = font_px;
  layout.row_height = static_cast<int>(std::lround(kRowEms * font_px));
  layout.padding = ems(0.4, font_px);
  layout.scene_height = std::max(1, height - panel(font_px));
  const auto row_middle = [&](int row) {
    return layout.scene_height + layout.padding + row * layout.row_height + layout.row_height / 2;
  };
  // First row: the time, then the reference's legend (a line) and the carrot's (a dot).
  const int line_thickness = std::max(2, ems(0.18, font_px));
  const int legend_x = layout.padding + ems(7.5, font_px);
  layout.reference_swatch = {legend_x, row_middle(0) - line_thickness / 2, ems(1.5, font_px),
                             line_thickness};
  const int dot = std::max(3, ems(0.5, font_px));
  layout.carrot_swatch = {legend_x + ems(7.6, font_px), row_middle(0) - dot / 2, dot, dot};
  const int square = std::max(3, ems(0.75, font_px));
  for (int row = 1; row < rows; ++row) {
    layout.plant_swatches.push_back({layout.padding, row_middle(row) - square / 2, square, square});
  }
  return layout;
}

double scale_bar_length(double pixels_per_metre, double longest_px) {
  double best = 0.0;
  // 1e-3 m to 1e6 m: a bounded search, whatever the scale.
  for (int exponent = -3; exponent <= 6; ++exponent) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      const double length = mantissa * std::pow(10.0, exponent);
      if (length * pixels_per_metre <= longest_px) best = length;
    }
  }
  return best;
}

void draw_panel(Image& image, const FrameContent& frame, const PanelLayout& layout, Font& font,
                std::optional<double> pixels_per_metre) {
  if (frame.time_text.empty()) return;
  const int width = image.width;
  const int px = layout.font_px;
  fill(image, {0, layout.scene_height, width, image.height - layout.scene_height},
       scene_colour::kPanel);
  // A hairline between the scene and the panel.
  fill(image, {0, layout.scene_height, width, 1}, scene_colour::kGrid);
  const int text_gap = ems(0.4, px);
  font.draw(image, layout.padding, layout.baseline(0), px, frame.time_text, scene_colour::kText);
  const PixelRect& reference = layout.reference_swatch;
  fill(image, reference, scene_colour::kReference);
  font.draw(image, reference.x + reference.width + text_gap, layout.baseline(0), px, "reference",
            scene_colour::kText);
  const PixelRect& carrot = layout.carrot_swatch;
  fill(image, carrot, scene_colour::kCarrot);
  font.draw(image, carrot.x + carrot.width + text_gap, layout.baseline(0), px, "carrot",
            scene_colour::kText);
  if (pixels_per_metre && *pixels_per_metre > 0.0) {
    const double metres = scale_bar_length(*pixels_per_metre, 0.18 * width);
    if (metres > 0.0) {
      const std::string label = format_number(metres) + " m";
      const int label_x = width - layout.padding - font.width(label, px);
      const int bar_px = static_cast<int>(std::lround(metres * *pixels_per_metre));
      const int bar_right = label_x - text_gap;
      const int thickness = std::max(2, ems(0.12, px));
      const int tick = ems(0.5, px);
      const int middle = layout.baseline(0) - ems(0.36, px);
      fill(image, {bar_right - bar_px, middle - thickness / 2, bar_px, thickness},
           scene_colour::kText);
      for (const int end : {bar_right - bar_px, bar_right - thickness}) {
        fill(image, {end, middle - tick / 2, thickness, tick}, scene_colour::kText);
      }
      font.draw(image, label_x, layout.baseline(0), px, label, scene_colour::kText);
    }
  }
  for (std::size_t i = 0; i < frame.labels.size() && i < layout.plant_swatches.size(); ++i) {
    const PlantLabel& label = frame.labels[i];
    const PixelRect& swatch = layout.plant_swatches[i];
    fill(image, swatch, label.colour);
    if (label.dashed) {
      // The ghost's swatch is hollow, as its robot is translucent.
      const int rim = std::max(1, swatch.width / 5);
      fill(image, {swatch.x + rim, swatch.y + rim, swatch.width - 2 * rim, swatch.height - 2 * rim},
           scene_colour::kPanel);
    }
    font.draw(image, swatch.x + swatch.width + text_gap, layout.baseline(i + 1), px, label.text,
              scene_colour::kText);
  }
}

}  // namespace wmr
