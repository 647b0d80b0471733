#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

namespace wmr {

/// How a Progress shows itself on its stream.
enum class ProgressStyle {
  quiet,  // nothing (`-q`)
  lines,  // one plain line every few seconds: a pipe or a log file
  bar,    // a bar redrawn in place with `\r`: a terminal
};

/// The style for the stream behind file descriptor `fd` (a bar on a terminal), or quiet.
ProgressStyle progress_style_for(int fd, bool quiet);

/// Seconds on a monotonic clock; tests inject their own.
using ProgressClock = std::function<double()>;

/// The steady clock in seconds.
double steady_seconds();

/// Reports how far long work has come, on a stream (stderr), as a count, a rate and an ETA.
/// Short work shows nothing: the bar appears after half a second, the first line after
/// `line_interval`; finish() writes the final count and time only after either.
/// Like StopToken it is a handle passed to the work: copies share one report, and a default
/// Progress shows nothing. advance() may be called from several threads.
///
///   Progress progress(std::cerr, progress_style_for(STDERR_FILENO, quiet));
///   progress.start(runs, "sweep");  ...  progress.advance();  ...  progress.finish();
class Progress {
 public:
  Progress() = default;
  /// `line_interval` [s]: how often the lines style writes a line; the bar is redrawn at most
  /// ten times a second.
  Progress(std::ostream& stream, ProgressStyle style, ProgressClock clock = steady_seconds,
           double line_interval = 5.0);

  /// Begins a report of `total` units of work named `label` (e.g. "sweep", "run").
  void start(std::size_t total, const std::string& label) const;
  /// `units` more are done.
  void advance(std::size_t units = 1) const;
  /// Ends the report with its final count and time; a second call does nothing.
  void finish() const;

  bool shown() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

/// "1 min 05 s", "12 s", "2 h 03 min": a duration [s] for people.
std::string describe_duration(double seconds);

}  // namespace wmr
