#pragma once

#include <memory>

#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace wmr {

class Font;

/// An overview drawn in a corner of the scene: the whole path from above (`camera`, whose size
/// is the inset's), with the ground that the main view shows marked on it.
struct SceneOverview {
  Camera camera;
  int x = 0;  // [px] from the scene's left edge to the inset's
  int y = 0;  // [px] from the scene's top edge to the inset's
};

/// Draws scenes off-screen with OSMesa (Mesa's software rasteriser: no display, no GPU) and
/// returns them as images. The scene is drawn at `supersample` times the size in each
/// direction and averaged down, so that lines and edges are smooth. One renderer owns one GL
/// context; use it from one thread.
class SceneRenderer {
 public:
  SceneRenderer(int width, int height, int supersample);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// The frame, `width` x `height`, rows from the top. With text, the bottom rows are the
  /// text panel (panel_layout in render/overlay.hpp) and `camera` is for the scene above it:
  /// `width` x the layout's scene_height; without, for the whole frame.
  /// With `overview`, the inset is drawn over the scene's corner (orthographic main cameras
  /// only: the marked ground is the main view's).
  Image render(const SceneBackdrop& backdrop, const FrameContent& frame, const Camera& camera,
               const SceneOverview* overview = nullptr);

 private:
  // Averages each supersample x supersample block of the drawn buffer into the frame.
  Image downsample() const;

  class Context;
  std::unique_ptr<Context> context_;
  std::unique_ptr<Font> font_;  // made at the first frame with text
  int width_;
  int height_;
  int supersample_;
};

}  // namespace wmr
