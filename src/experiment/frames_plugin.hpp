#pragma once

#include "render/frames.hpp"
#include "scenario/render_params.hpp"

namespace wmr {

/// The renderer's own settings (render/frame_settings.hpp), from the scenario's render section.
inline FrameSettings frame_settings(const RenderParams& render) {
  return {render.fps,
          render.width,
          render.height,
          render.supersample,
          render.camera == CameraKind::kChase    ? FrameCamera::kChase
          : render.camera == CameraKind::kFollow ? FrameCamera::kFollow
                                                 : FrameCamera::kTop,
          render.view_width,
          render.overview,
          render.png,
          render.video,
          render.video_format == VideoFormat::kGif ? VideoContainer::kGif : VideoContainer::kMp4,
          render.speed};
}

/// Renders the job's frames through the frames plugin (libwmr_frames.so in
/// `<root>/lib/wmr/`, core/paths.hpp), which it loads on first use: a wmr that draws no
/// frames never loads OSMesa. Throws InputError when this wmr was built without frames
/// (WMR_WITH_FRAMES=OFF) or the plugin cannot be loaded, and whatever the render throws.
void render_frames_with_plugin(const FrameJob& job);

/// Loads the plugin now, so that a run asked for frames fails before its work when it cannot
/// have them. Throws as render_frames_with_plugin does.
void require_frames();

}  // namespace wmr
