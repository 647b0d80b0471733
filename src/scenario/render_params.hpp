#pragma once

namespace wmr {

/// Which view the frames show.
enum class CameraKind {
  kTop,    // orthographic, from above, fitted to the reference path with a margin
  kChase,  // perspective, behind and above the robot, following it
};

/// Settings of the frame renderer (scenario key `render`, or --render).
struct RenderParams {
  bool enabled = false;
  double fps = 20.0;    // frames per second of simulated time
  int width = 640;      // [px]
  int height = 480;     // [px]
  int supersample = 2;  // each output pixel averages supersample^2 rendered samples
  CameraKind camera = CameraKind::kTop;
  bool video = false;  // also assemble video.mp4 with ffmpeg, when it is installed
};

}  // namespace wmr
