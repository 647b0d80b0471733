#include "core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <sstream>

#include "core/format.hpp"

namespace wmr {

namespace {

constexpr int kBarWidth = 30;             // characters of the bar
constexpr double kBarRedrawPeriod = 0.1;  // [s], at most ten redraws a second
constexpr double kBarDelay = 0.5;         // [s] of work before the bar appears

// A rate [units/s] in three significant digits (a rate past 1e15 in scientific notation).
std::string describe_rate(double rate) {
  // llround of a rate past 2^63 would be undefined: format_decimal takes any double.
  return (rate >= 100 ? format_decimal(rate, 0) : format_significant(rate, rate >= 10 ? 3 : 2)) +
         "/s";
}

}  // namespace

ProgressStyle progress_style_for(int fd, bool quiet) {
  if (quiet) return ProgressStyle::quiet;
  return ::isatty(fd) ? ProgressStyle::bar : ProgressStyle::lines;
}

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string describe_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto whole = static_cast<long long>(std::llround(seconds));
  std::ostringstream text;
  text << std::setfill('0');
  if (whole < 60) {
    text << whole << " s";
  } else if (whole < 3600) {
    text << whole / 60 << " min " << std::setw(2) << whole % 60 << " s";
  } else {
    text << whole / 3600 << " h " << std::setw(2) << whole / 60 % 60 << " min";
  }
  return text.str();
}

struct Progress::State {
  std::mutex mutex;
  std::ostream* stream = nullptr;
  ProgressStyle style = ProgressStyle::quiet;
  ProgressClock clock;
  double line_interval = 5.0;  // [s]
  std::string label;
  std::size_t total = 0;
  std::size_t done = 0;
  double started_at = 0.0;   // [s] on `clock`
  double reported_at = 0.0;  // [s], the last line or redraw
  bool running = false;
  bool wrote = false;  // something is on the stream: finish() then writes the final count

  // "12/40 (30 %), 3.1/s, ETA 9 s": the count, and once something is done its rate and ETA.
  std::string status(double now) const {
    std::ostringstream text;
    text << done << "/" << total;
    if (total > 0) text << " (" << 100 * done / total << " %)";
    const double elapsed = now - started_at;
    if (done > 0 && elapsed > 0) {
      const double rate = static_cast<double>(done) / elapsed;
      text << ", " << describe_rate(rate);
      if (done < total) {
        text << ", ETA " << describe_duration(static_cast<double>(total - done) / rate);
      }
    }
    return text.str();
  }

  void draw_bar(double now, const std::string& tail) {
    const std::size_t filled =
        total ? std::min<std::size_t>(kBarWidth, kBarWidth * done / total) : kBarWidth;
    // \033[K erases what a longer previous line left to the right.
    wrote = true;
    *stream << '\r' << label << " [" << std::string(filled, '#')
            << std::string(kBarWidth - filled, '.') << "] " << tail << "\033[K" << std::flush;
    reported_at = now;
  }

  void report(double now) {
    if (style == ProgressStyle::bar) {
      // Work that ends within kBarDelay draws no bar at all.
      if (now - started_at >= kBarDelay && now - reported_at >= kBarRedrawPeriod) {
        draw_bar(now, status(now));
      }
    } else if (style == ProgressStyle::lines && now - reported_at >= line_interval) {
      *stream << label << ": " << status(now) << '\n' << std::flush;
      reported_at = now;
      wrote = true;
    }
  }
};

Progress::Progress(std::ostream& stream, ProgressStyle style, ProgressClock clock,
                   double line_interval)
    : state_(std::make_shared<State>()) {
  state_->stream = &stream;
  state_->style = style;
  state_->clock = std::move(clock);
  state_->line_interval = line_interval;
}

bool Progress::shown() const { return state_ && state_->style != ProgressStyle::quiet; }

void Progress::start(std::size_t total, const std::string& label) const {
  if (!shown()) return;
  State& s = *state_;
  const std::lock_guard lock(s.mutex);
  s.label = label;
  s.total = total;
  s.done = 0;
  s.running = true;
  s.wrote = false;
  s.started_at = s.reported_at = s.clock();
}

void Progress::advance(std::size_t units) const {
  if (!shown()) return;
  State& s = *state_;
  const std::lock_guard lock(s.mutex);
  if (!s.running) return;
  s.done = std::min(s.total, s.done + units);
  s.report(s.clock());
}

void Progress::finish() const {
  if (!shown()) return;
  State& s = *state_;
  const std::lock_guard lock(s.mutex);
  if (!s.running) return;
  s.running = false;
  if (!s.wrote) return;
  const double now = s.clock();
  const std::string tail = std::to_string(s.done) + "/" + std::to_string(s.total) + " in " +
                           describe_duration(now - s.started_at);
  if (s.style == ProgressStyle::bar) {
    s.draw_bar(now, tail);
    *s.stream << '\n' << std::flush;
  } else {
    *s.stream << s.label << ": " << tail << '\n' << std::flush;
  }
}

}  // namespace wmr
