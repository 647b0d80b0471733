#pragma once

namespace wmr {

/// Which view the frames show.
enum class FrameCamera {
  kTop,     // orthographic, from above, fitted to the reference path with a margin
  kChase,   // perspective, behind and above the robot, following it
  kFollow,  // orthographic, from above, centred on the robot at view_width
};

/// The container a video is streamed into.
enum class VideoContainer {
  kMp4,  // H.264 in MP4
  kGif,  // an animated GIF, at most 25 frames per second
};

/// How the renderer draws and writes a run's frames: the renderer's own copy of the scenario's
/// `render` section (the command line fills it), so that render/ knows nothing of scenarios.
struct FrameSettings {
  double fps = 20.0;    // frames per second of simulated time
  int width = 640;      // [px]
  int height = 480;     // [px]
  int supersample = 2;  // each output pixel averages supersample^2 rendered samples
  FrameCamera camera = FrameCamera::kTop;
  double view_width = 2.5;  // [m] across the scene, for the follow camera
  bool overview = true;     // follow: the whole path in a corner
  bool png = true;          // write every frame as a PNG
  bool video = false;       // also stream the frames into a video with ffmpeg
  VideoContainer container = VideoContainer::kMp4;
  double speed = 4.0;  // simulated seconds shown per second of video
};

}  // namespace wmr
