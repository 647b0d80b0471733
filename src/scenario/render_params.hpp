#pragma once

#include <array>

#include "core/params.hpp"

namespace wmr {

/// Which view the frames show.
enum class CameraKind {
  kTop,     // orthographic, from above, fitted to the reference path with a margin
  kChase,   // perspective, behind and above the robot, following it
  kFollow,  // orthographic, from above, centred on the robot at a fixed scale
};
constexpr auto enum_names(CameraKind) {
  return std::array{EnumName<CameraKind>{CameraKind::kTop, "top"},
                    EnumName<CameraKind>{CameraKind::kChase, "chase"},
                    EnumName<CameraKind>{CameraKind::kFollow, "follow"}};
}

/// The container of the video (render.video).
enum class VideoFormat {
  kMp4,  // H.264 in MP4
  kGif,  // an animated GIF (for READMEs), at most 25 frames per second
};
constexpr auto enum_names(VideoFormat) {
  return std::array{EnumName<VideoFormat>{VideoFormat::kMp4, "mp4"},
                    EnumName<VideoFormat>{VideoFormat::kGif, "gif"}};
}

/// Settings of the frame renderer (scenario key `render`, or --render).
struct RenderParams {
  // [px] an MP4 video's frame size where the scenario gives neither width nor height
  static constexpr int kVideoWidth = 1280;
  static constexpr int kVideoHeight = 720;
  bool enabled = false;  // a `render:` section turns it on unless it says enabled: false
  double fps = 20.0;     // frames per second of simulated time
  int width = 640;       // [px]; kVideoWidth for an MP4 video
  int height = 480;      // [px]; kVideoHeight for an MP4 video
  int supersample = 2;   // each output pixel averages supersample^2 rendered samples
  CameraKind camera = CameraKind::kTop;
  double view_width = 2.5;  // [m] across the scene, for the follow camera
  bool overview = true;     // follow: the whole path in a corner, the view marked on it
  bool png = true;          // write every frame as a PNG
  bool video = false;       // also stream the frames into a video with ffmpeg
  VideoFormat video_format = VideoFormat::kMp4;
  double speed = 4.0;  // simulated seconds shown per second of video

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.enabled, {.name = "enabled",
                        .doc = "render frames; true when the section is given, unless it says "
                               "false"});
    v.field(s.fps, {.name = "fps",
                    .unit = "1/s",
                    .doc = "frames per second of simulated time",
                    .range = positive()});
    v.field(s.width,
            {.name = "width",
             .unit = "px",
             .doc = "frame width",
             .range = whole(16, 4096),
             .default_text = "640; 1280 with an MP4 video, unless width or height is given"});
    v.field(s.height,
            {.name = "height",
             .unit = "px",
             .doc = "frame height",
             .range = whole(16, 4096),
             .default_text = "480; 720 with an MP4 video, unless width or height is given"});
    v.field(s.supersample, {.name = "supersample",
                            .doc = "each pixel averages supersample^2 drawn samples",
                            .range = whole(1, 4)});
    v.field(s.camera, {.name = "camera",
                       .doc = "top: from above, fitted to the path; chase: behind the robot; "
                              "follow: from above, centred on the robot at view_width"});
    v.field(s.view_width, {.name = "view_width",
                           .unit = "m",
                           .doc = "follow: how much ground the scene shows across",
                           .range = left_open_interval(0.0, 1000.0)});
    v.field(s.overview, {.name = "overview",
                         .doc = "follow: the whole path in a corner, the view marked on it"});
    v.field(s.png, {.name = "png", .doc = "write every frame as a PNG (--video alone: false)"});
    v.field(s.video, {.name = "video", .doc = "also a video of the frames, with ffmpeg"});
    v.field(s.video_format, {.name = "video_format", .doc = "mp4 (H.264) or gif (for READMEs)"});
    v.field(s.speed, {.name = "speed",
                      .doc = "simulated seconds per second of video (1: real time)",
                      .range = left_open_interval(0.0, 1000.0)});
  }
};

}  // namespace wmr
