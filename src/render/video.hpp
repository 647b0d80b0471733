#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/process.hpp"
#include "core/stop.hpp"
#include "render/image.hpp"
#include "scenario/render_params.hpp"

namespace wmr {

/// Which frames go into the video and how fast it plays. Frames are shown at `speed` times
/// real time; when that is more frames per second than the format plays well (60 for MP4,
/// 25 for GIF, whose delays are in hundredths of a second), only every stride-th frame goes in.
struct VideoPlan {
  std::size_t stride = 1;  // frames 0, stride, 2 stride, ... go into the video
  std::size_t frames = 0;  // how many
  double rate = 0.0;       // [frames per second of video]
};

/// The plan for a run of `total_frames` frames at `fps` frames per simulated second.
VideoPlan video_plan(std::size_t total_frames, double fps, double speed, VideoFormat format);

/// `video.mp4` or `video.gif`.
std::string video_name(VideoFormat format);

/// ffmpeg's arguments (argv[0] included) to read `width` x `height` RGB frames from its
/// standard input and write `output` in `format`. Only numbers vary; no user text goes in.
std::vector<std::string> ffmpeg_arguments(const VideoPlan& plan, int width, int height,
                                          VideoFormat format, const std::string& output);

/// A video being written by ffmpeg from frames piped to it: to a temporary name in `dir`,
/// renamed to video_name(format) by finish(), with ffmpeg's messages in `dir`/ffmpeg.log
/// (removed when it succeeds). Destroyed unfinished, it stops ffmpeg and removes its output.
class VideoStream {
 public:
  VideoStream(const std::filesystem::path& dir, const VideoPlan& plan, int width, int height,
              VideoFormat format);
  ~VideoStream();
  VideoStream(const VideoStream&) = delete;
  VideoStream& operator=(const VideoStream&) = delete;

  /// Sends the next frame. Throws std::runtime_error with ffmpeg's message when it no longer
  /// reads.
  void write(const Image& frame);
  /// Ends the video and waits for ffmpeg. Throws std::runtime_error with its message when it
  /// failed.
  void finish(const StopToken& stop);

 private:
  std::filesystem::path dir_;
  std::string name_;
  std::unique_ptr<PipedProgram> ffmpeg_;
  bool finished_ = false;
};

}  // namespace wmr
