#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"

namespace wmr {

/// The full path of an executable on PATH, if there is one.
std::optional<std::filesystem::path> find_program(std::string_view name);

/// Runs `argv` (argv[0] looked up on PATH) in `working_dir`, with its output and errors in
/// `log_file`, and waits. Returns its exit status, or -1 if it could not start or was killed
/// by a signal. When `stop` asks to stop (checked whenever a signal interrupts the wait), the
/// program is sent SIGTERM and waited for; the caller then finds `stop` raised.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                const std::filesystem::path& log_file, const StopToken& stop = {});

/// A program started as run_program starts one, but reading its standard input from a pipe
/// that this object writes: for streaming data (raw video frames to ffmpeg) without files.
/// Not copyable; use it from one thread at a time.
class PipedProgram {
 public:
  /// Starts `argv`; throws std::runtime_error naming argv[0] when it cannot.
  PipedProgram(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
               const std::filesystem::path& log_file);
  /// A program not finished is sent SIGTERM and waited for.
  ~PipedProgram();
  PipedProgram(const PipedProgram&) = delete;
  PipedProgram& operator=(const PipedProgram&) = delete;

  /// Writes all of `bytes` to its input. False when it no longer reads (it has ended); no
  /// SIGPIPE is raised for that.
  bool write(const void* bytes, std::size_t size);
  /// Closes its input and waits for it to end. Returns its exit status, or -1 if it was killed
  /// by a signal. When `stop` asks to stop during the wait, it is sent SIGTERM.
  int finish(const StopToken& stop = {});

 private:
  int input_ = -1;  // the pipe's write end; -1 once closed
  int pid_ = -1;    // -1 once waited for
};

}  // namespace wmr
