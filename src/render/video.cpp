#include "render/video.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/format.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

constexpr const char* kLogName = "ffmpeg.log";

// One palette for a GIF's whole clip, from its frames' colours (the scene has few), and a
// light ordered dither: far cleaner than ffmpeg's fixed default palette.
constexpr const char* kGifFilter =
    "split[frames][copy];[copy]palettegen=stats_mode=full[palette];"
    "[frames][palette]paletteuse=dither=bayer:bayer_scale=4";

double fastest_rate(VideoFormat format) { return format == VideoFormat::kGif ? 25.0 : 60.0; }

std::string partial_name(VideoFormat format) { return video_name(format) + ".partial"; }

// What ffmpeg said, shortened to one line: the log goes with the failed run's output folder.
std::string ffmpeg_said(const fs::path& log) {
  try {
    const std::string text = read_text_file(log, std::uintmax_t{1} << 20);
    return text.empty() ? "no message" : shown(text, 300);
  } catch (const std::exception&) {
    return "no message";
  }
}

}  // namespace

VideoPlan video_plan(std::size_t total_frames, double fps, double speed, VideoFormat format) {
  VideoPlan plan;
  const double shown_rate = fps * speed;
  // The 1e-9 keeps an exact multiple (80 / 40) from rounding up to the next stride.
  const double stride = std::max(1.0, std::ceil(shown_rate / fastest_rate(format) - 1e-9));
  plan.stride = static_cast<std::size_t>(std::min(stride, 1e9));
  plan.rate = shown_rate / static_cast<double>(plan.stride);
  plan.frames = total_frames == 0 ? 0 : (total_frames - 1) / plan.stride + 1;
  return plan;
}

std::string video_name(VideoFormat format) {
  return format == VideoFormat::kGif ? "video.gif" : "video.mp4";
}

std::vector<std::string> ffmpeg_arguments(const VideoPlan& plan, int width, int height,
                                          VideoFormat format, const std::string& output) {
  std::vector<std::string> argv{"ffmpeg",
                                "-hide_banner",
                                "-nostats",
                                "-loglevel",
                                "error",
                                "-f",
                                "rawvideo",
                                "-pix_fmt",
                                "rgb24",
                                "-video_size",
                                std::to_string(width) + "x" + std::to_string(height),
                                "-framerate",
                                format_number(plan.rate),
                                "-i",
                                "pipe:0"};
  if (format == VideoFormat::kGif) {
    argv.insert(argv.end(), {"-vf", kGifFilter, "-loop", "0", "-f", "gif"});
  } else {
    // yuv420p, which every player plays, needs even sides: pad an odd one by a pixel.
    argv.insert(argv.end(),
                {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast",
                 "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-fflags",
                 "+bitexact", "-flags:v", "+bitexact", "-f", "mp4"});
  }
  argv.push_back(output);
  return argv;
}

VideoStream::VideoStream(const fs::path& dir, const VideoPlan& plan, int width, int height,
                         VideoFormat format)
    : dir_(dir), name_(video_name(format)) {
  ffmpeg_ = std::make_unique<PipedProgram>(
      ffmpeg_arguments(plan, width, height, format, partial_name(format)), dir, dir / kLogName);
}

VideoStream::~VideoStream() {
  if (finished_) return;
  ffmpeg_.reset();  // stops ffmpeg
  std::error_code ec;
  fs::remove(dir_ / (name_ + ".partial"), ec);
}

void VideoStream::write(const Image& frame) {
  if (!ffmpeg_->write(frame.rgb.data(), frame.rgb.size())) {
    throw std::runtime_error("ffmpeg stopped reading the frames: " + ffmpeg_said(dir_ / kLogName));
  }
}

void VideoStream::finish(const StopToken& stop) {
  const int status = ffmpeg_->finish(stop);
  stop.throw_if_stopped();
  if (status != 0) {
    throw std::runtime_error("ffmpeg failed to write " + name_ + ": " +
                             ffmpeg_said(dir_ / kLogName));
  }
  std::error_code ec;
  fs::rename(dir_ / (name_ + ".partial"), dir_ / name_, ec);
  if (ec) throw std::runtime_error(name_ + ": cannot rename it into place: " + ec.message());
  fs::remove(dir_ / kLogName, ec);
  finished_ = true;
}

}  // namespace wmr
