#pragma once

#include <optional>
#include <vector>

#include "render/font.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace wmr {

/// A rectangle of pixels: columns [x, x + width), rows [y, y + height) from the top left.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(int column, int row) const {
    return column >= x && column < x + width && row >= y && row < y + height;
  }
};

/// Where the text panel and its parts go in a frame. The panel is a band across the bottom
/// of the frame; the scene is drawn above it, so the panel covers nothing of the scene.
struct PanelLayout {
  int scene_height = 0;  // rows [0, scene_height) show the scene, the rest is the panel
  int font_px = 0;       // the text's em size [px], from the frame's height
  int row_height = 0;    // [px]
  int padding = 0;       // [px], around the panel's rows
  PixelRect reference_swatch, carrot_swatch;  // their legend, on the first row
  std::vector<PixelRect> plant_swatches;      // one per plant row, in the plant's colour
  int baseline(std::size_t row) const;        // of the text on row `row` (0: the time)
};

/// The layout for a frame `height` pixels high showing `frame`: no panel (the whole frame is
/// the scene) when it has no text. Text wider than the frame is clipped.
PanelLayout panel_layout(const FrameContent& frame, int height);

/// The length [m] of a scale bar of at most `longest_px` pixels at `pixels_per_metre`: the
/// largest 1, 2 or 5 times a power of ten that fits.
double scale_bar_length(double pixels_per_metre, double longest_px);

/// Fills the panel and draws its text, legend and, when `pixels_per_metre` is known (a view
/// from above), a scale bar.
void draw_panel(Image& image, const FrameContent& frame, const PanelLayout& layout, Font& font,
                std::optional<double> pixels_per_metre);

}  // namespace wmr
