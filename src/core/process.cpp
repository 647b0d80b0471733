#include "core/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "core/error.hpp"
#include "core/stop.hpp"

extern char** environ;

namespace wmr {

std::optional<std::filesystem::path> find_program(std::string_view name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string_view rest = path;
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::filesystem::path candidate =
        std::filesystem::path(std::string(rest.substr(0, colon))) / std::string(name);
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

namespace {

using Clock = std::chrono::steady_clock;

// How often a wait for a program, or for room in its pipe, looks at the stop token: the signal
// that raised the stop may have been handled by another thread, interrupting nothing here.
constexpr int kStopCheckMs = 100;
// How long a program asked to end has to do so before it is killed.
constexpr auto kEndGrace = std::chrono::milliseconds(500);

ProgramExit exit_of(int status) {
  if (WIFEXITED(status)) return {WEXITSTATUS(status), 0};
  if (WIFSIGNALED(status)) return {-1, WTERMSIG(status)};
  return {};
}

// Waits for `pid` to end. Once `stop` asks (or at once, with `end_now`) it is ended: SIGTERM,
// and SIGCONT, as a stopped program runs no signal handler (ffmpeg catches SIGTERM) until it
// is continued; then SIGKILL if it has not ended after kEndGrace. The wait sleeps on a pidfd,
// which wakes it as soon as the program ends.
ProgramExit wait_for(pid_t pid, const StopToken& stop, bool end_now = false) {
  // glibc 2.36 declares pidfd_open without C linkage; -1 (each wait then a plain sleep) where
  // the kernel has no pidfds.
  const int ended = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
  std::optional<Clock::time_point> kill_at;
  bool killed = false;
  ProgramExit exit;
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      exit = exit_of(status);
      break;
    }
    if (done < 0 && errno != EINTR) break;  // not ours to wait for (SIGCHLD ignored)
    int timeout_ms = kStopCheckMs;
    if (!kill_at && (end_now || stop.stop_requested())) {
      ::kill(pid, SIGTERM);
      ::kill(pid, SIGCONT);
      kill_at = Clock::now() + kEndGrace;
    }
    if (kill_at && !killed) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(*kill_at - Clock::now()).count();
      if (left <= 0) {
        ::kill(pid, SIGKILL);
        killed = true;
      } else {
        timeout_ms = static_cast<int>(std::min<long long>(left, timeout_ms));
      }
    }
    pollfd notice{ended, POLLIN, 0};
    ::poll(&notice, ended >= 0 ? 1 : 0, timeout_ms);
  }
  if (ended >= 0) ::close(ended);
  return exit;
}

// Starts `argv` (found on PATH, no shell) in `working_dir`, its stdout and stderr into
// `log_file`, its stdin from `input` (or /dev/null when -1). Returns its pid; throws
// ExternalFailure, with the system's reason, when it cannot start it.
pid_t spawn_logged(const std::vector<std::string>& argv, int input,
                   const std::filesystem::path& working_dir,
                   const std::filesystem::path& log_file) {
  // The log is made here, not by the child, so that a failure to make it (a full disk, no
  // inode left) is told apart from one of the program. O_NONBLOCK: a FIFO put in the log's
  // place fails the start instead of blocking this thread past any look at a stop.
  const int log =
      ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC, 0644);
  if (log < 0) {
    const int error = errno;
    throw ExternalFailure(argv[0] + ": cannot start it: cannot make its log file " +
                          log_file.filename().string() + ": " + std::strerror(error));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (input >= 0) {
    posix_spawn_file_actions_adddup2(&actions, input, STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_adddup2(&actions, log, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(log);
  if (started != 0) {
    throw ExternalFailure(argv[0] + ": cannot start it: " + std::strerror(started));
  }
  return pid;
}

// A write to a pipe nobody reads raises SIGPIPE in the writing thread. This blocks it in the
// thread for its lifetime, and takes away the one that a broken pipe left pending before it
// unblocks, so that a program that ended is just an EPIPE.
class PipeSignalBlocked {
 public:
  PipeSignalBlocked() {
    sigemptyset(&pipe_signal_);
    sigaddset(&pipe_signal_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_signal_, &previous_);
  }
  ~PipeSignalBlocked() {
    if (broken_) {
      const timespec no_wait{0, 0};
      sigtimedwait(&pipe_signal_, nullptr, &no_wait);
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  PipeSignalBlocked(const PipeSignalBlocked&) = delete;
  PipeSignalBlocked& operator=(const PipeSignalBlocked&) = delete;
  void broken() { broken_ = true; }

 private:
  sigset_t pipe_signal_{};
  sigset_t previous_{};
  bool broken_ = false;
};

}  // namespace

int run_program(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                const std::filesystem::path& log_file, const StopToken& stop) {
  return wait_for(spawn_logged(argv, -1, working_dir, log_file), stop).status;
}

PipedProgram::PipedProgram(const std::vector<std::string>& argv,
                           const std::filesystem::path& working_dir,
                           const std::filesystem::path& log_file) {
  if (argv.empty()) throw std::logic_error("no program to start");
  // Close-on-exec, so that no other child inherits the pipe and keeps it open; the dup2 onto
  // the child's stdin clears the flag there. Our end does not block, so that a write can look
  // at its stop token while the pipe is full (the child's end is a file of its own).
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) {
    const int error = errno;
    throw ExternalFailure(argv[0] +
                          ": cannot start it: cannot make a pipe: " + std::strerror(error));
  }
  ::fcntl(ends[1], F_SETFL, ::fcntl(ends[1], F_GETFL) | O_NONBLOCK);
  try {
    pid_ = spawn_logged(argv, ends[0], working_dir, log_file);
  } catch (...) {
    ::close(ends[0]);
    ::close(ends[1]);
    throw;
  }
  ::close(ends[0]);
  input_ = ends[1];
}

PipedProgram::~PipedProgram() {
  if (input_ >= 0) ::close(input_);
  if (pid_ > 0) wait_for(pid_, {}, true);
}

bool PipedProgram::write(const void* bytes, std::size_t size, const StopToken& stop) {
  if (input_ < 0) return false;
  PipeSignalBlocked blocked;
  const char* next = static_cast<const char*>(bytes);
  for (std::size_t left = size; left > 0;) {
    const ssize_t wrote = ::write(input_, next, left);
    if (wrote > 0) {
      next += wrote;
      left -= static_cast<std::size_t>(wrote);
      continue;
    }
    if (wrote < 0 && errno == EPIPE) blocked.broken();
    if (wrote == 0 || (errno != EAGAIN && errno != EINTR)) return false;
    // The pipe is full: wait for room, but never longer than until the next look at `stop`.
    stop.throw_if_stopped();
    pollfd room{input_, POLLOUT, 0};
    ::poll(&room, 1, kStopCheckMs);
  }
  return true;
}

ProgramExit PipedProgram::finish(const StopToken& stop) {
  if (input_ >= 0) {
    ::close(input_);
    input_ = -1;
  }
  if (pid_ <= 0) return {};
  const ProgramExit exit = wait_for(pid_, stop);
  pid_ = -1;
  return exit;
}

}  // namespace wmr
