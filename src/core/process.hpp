#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"

namespace wmr {

/// How a program ended.
struct ProgramExit {
  int status = -1;  // its exit status; -1 when it could not start or be waited for, or was killed
  int signal = 0;   // the signal that killed it, or 0
};

/// The full path of an executable on PATH, if there is one.
std::optional<std::filesystem::path> find_program(std::string_view name);

/// Runs `argv` (argv[0] looked up on PATH) in `working_dir`, with its output and errors in
/// `log_file`, and waits. Returns its exit status, or -1 if it was killed by a signal or could
/// not be waited for. A program that cannot be started (its log file cannot be made, the
/// system refuses the fork or the exec, it is not there) throws ExternalFailure naming argv[0]
/// and the system's reason: a full disk is not a fault of wmr's. `stop` is looked at every
/// 100 ms of the wait; once it asks to stop, the program is ended as ~PipedProgram ends one,
/// and the caller then finds `stop` raised.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                const std::filesystem::path& log_file, const StopToken& stop = {});

/// A program started as run_program starts one, but reading its standard input from a pipe
/// that this object writes: for streaming data (raw video frames to ffmpeg) without files.
/// Not copyable; use it from one thread at a time.
class PipedProgram {
 public:
  /// Starts `argv`; throws ExternalFailure as run_program does when it cannot.
  PipedProgram(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
               const std::filesystem::path& log_file);
  /// A program not finished is ended: sent SIGTERM, and SIGCONT so that a stopped one acts on
  /// it, then SIGKILL if it has not ended half a second later.
  ~PipedProgram();
  PipedProgram(const PipedProgram&) = delete;
  PipedProgram& operator=(const PipedProgram&) = delete;

  /// Writes all of `bytes` to its input. False when it no longer reads (it has ended); no
  /// SIGPIPE is raised for that. While the pipe is full (the program is slow, stopped, or never
  /// reads), `stop` is looked at every 100 ms: once it asks to stop, throws Interrupted.
  bool write(const void* bytes, std::size_t size, const StopToken& stop);
  /// Closes its input and waits for it to end. Once `stop` asks to stop during the wait, the
  /// program is ended as the destructor ends it.
  ProgramExit finish(const StopToken& stop = {});

 private:
  int input_ = -1;  // the pipe's write end, non-blocking; -1 once closed
  int pid_ = -1;    // -1 once waited for
};

}  // namespace wmr
