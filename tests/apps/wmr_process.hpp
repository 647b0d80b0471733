#pragma once

// The real wmr binary, started as a user starts it, for tests of what only a process shows:
// signals, exit codes, concurrent runs, the working folder.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace wmr::test {

/// A running `wmr` with its output and errors in `log`. It leads its own process group, as a
/// job in a shell does, so that a signal to the group reaches its children (gnuplot) too, as
/// Ctrl-C in a terminal would.
class WmrProcess {
 public:
  WmrProcess(const std::vector<std::string>& args, const std::filesystem::path& log,
             const std::filesystem::path& cwd = {}) {
    std::vector<const char*> argv{WMR_BINARY};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
      ::execv(WMR_BINARY, const_cast<char* const*>(argv.data()));
      ::_exit(127);
    }
    ::setpgid(pid_, pid_);
  }
  ~WmrProcess() {
    if (!finished_) {
      ::kill(-pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  WmrProcess(const WmrProcess&) = delete;
  WmrProcess& operator=(const WmrProcess&) = delete;

  pid_t pid() const { return pid_; }

  /// Polls `ready()` every 10 ms until it holds or the process ends; at most `limit`.
  template <class Ready>
  bool wait_until(Ready ready, std::chrono::seconds limit = std::chrono::seconds(60)) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (ready()) return true;
      if (exited()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  /// Sends `signal` to the whole process group (a terminal's Ctrl-C) or to wmr alone.
  void signal(int signal, bool group) { ::kill(group ? -pid_ : pid_, signal); }

  /// The exit code (128 + signal when killed), waiting at most `limit`; -1 if it has not
  /// ended by then (it is then killed).
  int wait(std::chrono::seconds limit = std::chrono::seconds(120)) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (!exited()) {
      if (std::chrono::steady_clock::now() > end) {
        ::kill(-pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
        finished_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return code_;
  }

 private:
  bool exited() {
    if (finished_) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    finished_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
  }

  pid_t pid_ = -1;
  bool finished_ = false;
  int code_ = -1;
};

/// Runs wmr to the end and returns its exit code.
inline int run_wmr(const std::vector<std::string>& args, const std::filesystem::path& log,
                   const std::filesystem::path& cwd = {}) {
  WmrProcess process(args, log, cwd);
  return process.wait();
}

}  // namespace wmr::test
