#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/process.hpp"
#include "core/stop.hpp"
#include "render/frame_settings.hpp"
#include "render/image.hpp"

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
VideoPlan video_plan(std::size_t total_frames, double fps, double speed, VideoContainer format);

/// `video.mp4` or `video.gif`.
std::string video_name(VideoContainer format);

/// ffmpeg's arguments (argv[0] included) to read `width` x `height` RGB frames from its
/// standard input and write `output` in `format`. Only numbers vary; no user text goes in.
std::vector<std::string> ffmpeg_arguments(const VideoPlan& plan, int width, int height,
                                          VideoContainer format, const std::string& output);

/// Why `file` is not a whole video of `frames` frames in `format` as ffmpeg writes one, or ""
/// when it is. ffmpeg 5.1 exits with 0 when its output could not be written whole (a full
/// disk), so its success is read from the file: an MP4's top-level boxes must fill it exactly,
/// the first an ftyp, a moov and an mdat among them, and its video track's sample sizes (stsz)
/// count the frames; a GIF must hold its header, one image per frame, and its trailer as its
/// last byte.
std::string video_file_problem(const std::filesystem::path& file, VideoContainer format,
                               std::size_t frames);

/// A video being written by ffmpeg from frames piped to it: to a temporary name in `dir`,
/// renamed to video_name(format) by finish(), with ffmpeg's messages in `dir`/ffmpeg.log
/// (removed when it succeeds). Destroyed unfinished, it stops ffmpeg and removes its output.
/// ffmpeg gets a terminal's Ctrl-C too: when it broke off because of SIGINT, SIGTERM or SIGHUP
/// and `stop` asks to stop (at once, or within 200 ms, the signal reaching wmr a moment later),
/// write() and finish() throw Interrupted; a signal that reached ffmpeg alone is its failure.
class VideoStream {
 public:
  VideoStream(const std::filesystem::path& dir, const VideoPlan& plan, int width, int height,
              VideoContainer format);
  ~VideoStream();
  VideoStream(const VideoStream&) = delete;
  VideoStream& operator=(const VideoStream&) = delete;

  /// Sends the next frame. Throws Interrupted once `stop` asks to stop while ffmpeg's pipe is
  /// full, or when ffmpeg ended because of wmr's signal as above; ExternalFailure with ffmpeg's
  /// message when it no longer reads for another reason.
  void write(const Image& frame, const StopToken& stop);
  /// Ends the video, waits for ffmpeg and checks its file (video_file_problem). Throws
  /// Interrupted as write() does, else ExternalFailure with ffmpeg's message when it failed.
  void finish(const StopToken& stop);

 private:
  std::filesystem::path dir_;
  VideoContainer format_;
  std::string name_;
  std::unique_ptr<PipedProgram> ffmpeg_;
  std::size_t frames_sent_ = 0;
  bool finished_ = false;
};

}  // namespace wmr
