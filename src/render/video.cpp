#include "render/video.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "core/bytes.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"
#include "output/output_dir.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

constexpr const char* kLogName = "ffmpeg.log";

// One palette for a GIF's whole clip, from its frames' colours (the scene has few), and a
// light ordered dither: far cleaner than ffmpeg's fixed default palette.
constexpr const char* kGifFilter =
    "split[frames][copy];[copy]palettegen=stats_mode=full[palette];"
    "[frames][palette]paletteuse=dither=bayer:bayer_scale=4";

double fastest_rate(VideoContainer format) { return format == VideoContainer::kGif ? 25.0 : 60.0; }

std::string partial_name(VideoContainer format) { return video_name(format) + ".partial"; }

// What ffmpeg said, shortened to one line, or "": the log goes with the failed run's output
// folder.
std::string ffmpeg_said(const fs::path& log) {
  try {
    const std::string text = read_text_file(log, std::uintmax_t{1} << 20);
    return text.empty() ? "" : shown(text, 300);
  } catch (const std::exception&) {
    return "";
  }
}

// Why ffmpeg failed in `dir`, as far as can be told: what it said, and whether the disk is full
// (which also leaves its log empty). Looked at before the video is removed, freeing its room.
std::string why_ffmpeg_failed(const fs::path& dir) {
  const std::string said = ffmpeg_said(dir / kLogName);
  const std::string full = full_disk_note(dir);
  if (said.empty()) return full.empty() ? "ffmpeg said nothing" : full;
  return "ffmpeg said: " + said + (full.empty() ? "" : "; " + full);
}

// A terminal's Ctrl-C (or a SIGTERM or SIGHUP sent to the whole job) reaches ffmpeg too, which
// ends on it: killed by it, or, having caught it, with status 255 (which does not say which).
// Such an end is wmr's interrupt only if wmr got the signal as well; ffmpeg signalled on its
// own is a failure of ffmpeg's. The two get a job's signal at nearly the same moment, but wmr
// may see ffmpeg gone before its own handler has run, so its stop is waited for a little.
constexpr int kFfmpegCaughtASignal = 255;
constexpr auto kSignalLag = std::chrono::milliseconds(200);
constexpr auto kSignalPoll = std::chrono::milliseconds(10);

std::string how_it_ended(const ProgramExit& exit) {
  if (exit.signal != 0) return "killed by signal " + std::to_string(exit.signal);
  if (exit.status == kFfmpegCaughtASignal) return "exit status 255, after catching a signal";
  return "exit status " + std::to_string(exit.status);
}

// Throws Interrupted when `stop` asks to stop, or does within kSignalLag of an ffmpeg that a
// signal ended; ExternalFailure when a signal ended ffmpeg and never reached wmr.
void throw_if_interrupted(const ProgramExit& exit, const StopToken& stop) {
  stop.throw_if_stopped();
  const bool signalled = exit.status == kFfmpegCaughtASignal || exit.signal == SIGINT ||
                         exit.signal == SIGTERM || exit.signal == SIGHUP;
  if (!signalled) return;
  for (const auto until = std::chrono::steady_clock::now() + kSignalLag;
       std::chrono::steady_clock::now() < until;) {
    std::this_thread::sleep_for(kSignalPoll);
    stop.throw_if_stopped();
  }
  throw ExternalFailure("ffmpeg was stopped by a signal that did not reach wmr (" +
                        how_it_ended(exit) + "); no video was made");
}

// An MP4 file (ISO base media), read a few bytes at a time: its boxes hold no more than box
// headers and a sample count that the check needs, and the mdat may be large.
class Mp4Reader {
 public:
  struct Box {
    std::string type;
    std::uint64_t content = 0;  // where its content starts, past its header
    std::uint64_t end = 0;      // where the next box starts
  };

  explicit Mp4Reader(const fs::path& file) : in_(file, std::ios::binary) {
    std::error_code ec;
    size_ = fs::file_size(file, ec);
    if (ec) in_.setstate(std::ios::failbit);
  }
  bool readable() const { return static_cast<bool>(in_); }
  Box whole_file() const { return {"", 0, size_}; }

  // Up to `count` bytes at `offset`.
  std::string read(std::uint64_t offset, std::size_t count) {
    std::string bytes(count, '\0');
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(bytes.data(), static_cast<std::streamsize>(count));
    bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in_.gcount(), 0)));
    return bytes;
  }

  // The boxes that fill `parent`'s content exactly; nullopt when they do not (a box's size
  // runs past its parent, or is 0, "to the end of the file", which ffmpeg leaves only in a
  // box it did not finish).
  std::optional<std::vector<Box>> children(const Box& parent) {
    std::vector<Box> boxes;
    for (std::uint64_t at = parent.content; at < parent.end;) {
      if (parent.end - at < 8) return std::nullopt;
      const std::string header = read(at, 16);
      if (header.size() < 8) return std::nullopt;
      std::uint64_t size = big_endian(std::string_view(header).substr(0, 4));
      std::uint64_t header_size = 8;
      if (size == 1 && header.size() == 16) {  // a 64-bit size follows the type
        size = big_endian(std::string_view(header).substr(8, 8));
        header_size = 16;
      }
      if (size < header_size || size > parent.end - at) return std::nullopt;
      boxes.push_back({header.substr(4, 4), at + header_size, at + size});
      at += size;
    }
    return boxes;
  }

  // The first box of `type` in `parent`, if its boxes fill it.
  std::optional<Box> child(const Box& parent, std::string_view type) {
    const auto boxes = children(parent);
    return boxes ? first_of(*boxes, type) : std::nullopt;
  }

  static std::optional<Box> first_of(const std::vector<Box>& boxes, std::string_view type) {
    for (const Box& box : boxes) {
      if (box.type == type) return box;
    }
    return std::nullopt;
  }

 private:
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

// The sample count of the first video track in `moov`: its mdia's handler is "vide", and its
// count is in mdia/minf/stbl/stsz (after version and flags, and a sample size).
std::optional<std::uint64_t> video_samples(Mp4Reader& mp4, const Mp4Reader::Box& moov) {
  const auto tracks = mp4.children(moov);
  if (!tracks) return std::nullopt;
  for (const Mp4Reader::Box& trak : *tracks) {
    if (trak.type != "trak") continue;
    const auto mdia = mp4.child(trak, "mdia");
    const auto hdlr = mdia ? mp4.child(*mdia, "hdlr") : std::nullopt;
    if (!hdlr || mp4.read(hdlr->content + 8, 4) != "vide") continue;
    std::optional<Mp4Reader::Box> box = mp4.child(*mdia, "minf");
    for (const char* inner : {"stbl", "stsz"}) box = box ? mp4.child(*box, inner) : std::nullopt;
    if (!box || box->end - box->content < 12) return std::nullopt;
    return big_endian(mp4.read(box->content + 8, 4));
  }
  return std::nullopt;
}

std::string mp4_problem(const fs::path& file, std::size_t frames) {
  Mp4Reader mp4(file);
  if (!mp4.readable()) return "it cannot be read";
  const auto top = mp4.children(mp4.whole_file());
  if (!top) return "its boxes do not fill the file: it was cut short";
  if (top->empty() || top->front().type != "ftyp") return "it does not begin with an ftyp box";
  const auto moov = Mp4Reader::first_of(*top, "moov");
  if (!moov) return "it holds no moov box";
  if (!Mp4Reader::first_of(*top, "mdat")) return "it holds no mdat box";
  const auto samples = video_samples(mp4, *moov);
  if (!samples) return "it holds no video track with its sample sizes";
  if (*samples != frames) {
    return "its video track holds " + std::to_string(*samples) + " frames of the " +
           std::to_string(frames) + " sent";
  }
  return "";
}

std::string gif_problem(const fs::path& file, std::size_t frames) {
  std::ifstream in(file, std::ios::binary);
  std::string header(13, '\0');  // signature, version, then the logical screen descriptor
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  if (!in || (header.substr(0, 6) != "GIF89a" && header.substr(0, 6) != "GIF87a")) {
    return "it does not begin with a GIF header";
  }
  // A colour table follows a descriptor whose flags (`packed`) say so: 3 bytes a colour.
  const auto skip_colour_table = [&](char packed) {
    if (packed & 0x80) in.ignore(3 << ((packed & 7) + 1));
  };
  // Data sub-blocks: a size byte, that many bytes, and so on to a block of size 0.
  const auto skip_sub_blocks = [&] {
    for (int size = in.get(); size > 0; size = in.get()) in.ignore(size);
  };
  skip_colour_table(header[10]);
  std::size_t images = 0;
  for (;;) {
    const int block = in.get();
    if (block == 0x3b) break;  // the trailer
    if (block == 0x21) {       // an extension: its label, then sub-blocks
      in.get();
      skip_sub_blocks();
    } else if (block == 0x2c) {  // an image: its descriptor, colour table, LZW code size, data
      std::string descriptor(9, '\0');
      in.read(descriptor.data(), 9);
      skip_colour_table(descriptor[8]);
      in.get();
      skip_sub_blocks();
      ++images;
    } else {
      return in ? "it holds a block of unknown type " + std::to_string(block)
                : "it ends before its trailer: it was cut short";
    }
    if (!in) return "it ends before its trailer: it was cut short";
  }
  if (in.peek() != std::ifstream::traits_type::eof()) return "it goes on after its trailer";
  if (images != frames) {
    return "it holds " + std::to_string(images) + " frames of the " + std::to_string(frames) +
           " sent";
  }
  return "";
}

}  // namespace

VideoPlan video_plan(std::size_t total_frames, double fps, double speed, VideoContainer format) {
  VideoPlan plan;
  const double shown_rate = fps * speed;
  // The 1e-9 keeps an exact multiple (80 / 40) from rounding up to the next stride.
  const double stride = std::max(1.0, std::ceil(shown_rate / fastest_rate(format) - 1e-9));
  plan.stride = static_cast<std::size_t>(std::min(stride, 1e9));
  plan.rate = shown_rate / static_cast<double>(plan.stride);
  plan.frames = total_frames == 0 ? 0 : (total_frames - 1) / plan.stride + 1;
  return plan;
}

std::string video_name(VideoContainer format) {
  return format == VideoContainer::kGif ? "video.gif" : "video.mp4";
}

std::vector<std::string> ffmpeg_arguments(const VideoPlan& plan, int width, int height,
                                          VideoContainer format, const std::string& output) {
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
  if (format == VideoContainer::kGif) {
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

std::string video_file_problem(const fs::path& file, VideoContainer format, std::size_t frames) {
  return format == VideoContainer::kGif ? gif_problem(file, frames) : mp4_problem(file, frames);
}

VideoStream::VideoStream(const fs::path& dir, const VideoPlan& plan, int width, int height,
                         VideoContainer format)
    : dir_(dir), format_(format), name_(video_name(format)) {
  try {
    ffmpeg_ = std::make_unique<PipedProgram>(
        ffmpeg_arguments(plan, width, height, format, partial_name(format)), dir, dir / kLogName);
  } catch (const ExternalFailure& e) {
    const std::string full = full_disk_note(dir);
    throw ExternalFailure(shown_output_path(dir / name_) + ": " + e.what() +
                          (full.empty() ? "" : "; " + full));
  }
}

VideoStream::~VideoStream() {
  if (finished_) return;
  ffmpeg_.reset();  // stops ffmpeg
  std::error_code ec;
  fs::remove(dir_ / partial_name(format_), ec);
}

void VideoStream::write(const Image& frame, const StopToken& stop) {
  if (ffmpeg_->write(frame.rgb.data(), frame.rgb.size(), stop)) {
    ++frames_sent_;
    return;
  }
  // ffmpeg no longer reads: it has ended, or is ending, and how it ended says why.
  const ProgramExit exit = ffmpeg_->finish(stop);
  throw_if_interrupted(exit, stop);
  throw ExternalFailure(shown_output_path(dir_ / name_) + ": ffmpeg stopped reading the frames (" +
                        how_it_ended(exit) + "): " + why_ffmpeg_failed(dir_));
}

void VideoStream::finish(const StopToken& stop) {
  const ProgramExit exit = ffmpeg_->finish(stop);
  throw_if_interrupted(exit, stop);
  if (exit.status != 0) {
    throw ExternalFailure(shown_output_path(dir_ / name_) + ": ffmpeg failed to write it (" +
                          how_it_ended(exit) + "): " + why_ffmpeg_failed(dir_));
  }
  const fs::path partial = dir_ / partial_name(format_);
  const std::string problem = video_file_problem(partial, format_, frames_sent_);
  if (!problem.empty()) {
    throw ExternalFailure(shown_output_path(dir_ / name_) +
                          ": ffmpeg did not write a whole video (" + problem +
                          "): " + why_ffmpeg_failed(dir_));
  }
  std::error_code ec;
  fs::rename(partial, dir_ / name_, ec);
  if (ec) throw std::runtime_error(name_ + ": cannot rename it into place: " + ec.message());
  fs::remove(dir_ / kLogName, ec);
  finished_ = true;
}

}  // namespace wmr
