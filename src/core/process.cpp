#include "core/process.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <stdexcept>

#include "core/read_file.hpp"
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

// Waits for `pid`, retrying when a signal interrupts the wait; SIGTERM to it once `stop` asks.
int wait_for(pid_t pid, const StopToken& stop) {
  int status = 0;
  bool stopping = stop.stop_requested();
  if (stopping) ::kill(pid, SIGTERM);
  while (::waitpid(pid, &status, 0) != pid) {
    if (errno != EINTR) return -1;
    // A signal asked wmr to stop: ask the program too, once, and wait for it to end.
    if (stop.stop_requested() && !stopping) {
      ::kill(pid, SIGTERM);
      stopping = true;
    }
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts `argv` (found on PATH, no shell) in `working_dir`, its stdout and stderr into
// `log_file`, its stdin from `input` (or /dev/null when -1). Returns its pid, or -1.
pid_t spawn_logged(const std::vector<std::string>& argv, int input,
                   const std::filesystem::path& working_dir,
                   const std::filesystem::path& log_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (input >= 0) {
    posix_spawn_file_actions_adddup2(&actions, input, STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return started == 0 ? pid : -1;
}

}  // namespace

int run_program(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                const std::filesystem::path& log_file, const StopToken& stop) {
  const pid_t pid = spawn_logged(argv, -1, working_dir, log_file);
  return pid > 0 ? wait_for(pid, stop) : -1;
}

PipedProgram::PipedProgram(const std::vector<std::string>& argv,
                           const std::filesystem::path& working_dir,
                           const std::filesystem::path& log_file) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  // Close-on-exec, so that no other child inherits the pipe and keeps it open; the dup2 onto
  // the child's stdin clears the flag there.
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) throw std::runtime_error(argv[0] + ": cannot make a pipe");
  const pid_t pid = spawn_logged(argv, ends[0], working_dir, log_file);
  ::close(ends[0]);
  if (pid <= 0) {
    ::close(ends[1]);
    throw std::runtime_error(argv[0] + ": cannot start it");
  }
  input_ = ends[1];
  pid_ = pid;
}

PipedProgram::~PipedProgram() {
  if (input_ >= 0) ::close(input_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    wait_for(pid_, {});
  }
}

bool PipedProgram::write(const void* bytes, std::size_t size) {
  if (input_ < 0) return false;
  // A write to a pipe nobody reads raises SIGPIPE in the writing thread: block it here, and
  // take the pending one away before unblocking, so that a program that ended is an EPIPE.
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  const bool written = write_all(input_, {static_cast<const char*>(bytes), size});
  if (!written && errno == EPIPE) {
    const timespec no_wait{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return written;
}

int PipedProgram::finish(const StopToken& stop) {
  if (input_ >= 0) {
    ::close(input_);
    input_ = -1;
  }
  if (pid_ <= 0) return -1;
  const int status = wait_for(pid_, stop);
  pid_ = -1;
  return status;
}

}  // namespace wmr
