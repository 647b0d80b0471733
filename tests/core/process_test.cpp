#include "core/process.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <future>
#include <thread>

#include "core/error.hpp"
#include "core/stop.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace wmr {
namespace {

TEST(RunProgram, ReturnsTheExitStatus) {
  test::TempDir dir;
  EXPECT_EQ(run_program({"true"}, dir.path(), dir / "log"), 0);
  EXPECT_EQ(run_program({"false"}, dir.path(), dir / "log"), 1);
}

// The message of the ExternalFailure that `start` throws, or "" if it throws none.
template <class Start>
std::string start_failure(Start start) {
  try {
    start();
  } catch (const ExternalFailure& e) {
    return e.what();
  }
  return "";
}

// A program that could not be started (no room for its log on a full disk, a failed exec) was
// an internal error without a reason ("ffmpeg: cannot start it"), or for run_program a -1 that
// read as the program's own failure. It is an ExternalFailure with the system's reason.
TEST(RunProgram, AProgramThatCannotStartIsAnExternalFailureWithTheReason) {
  test::TempDir dir;
  for (const bool piped : {false, true}) {
    SCOPED_TRACE(piped ? "PipedProgram" : "run_program");
    const auto start = [&](const std::vector<std::string>& argv, const fs::path& log) {
      return start_failure([&] {
        if (piped) {
          PipedProgram program(argv, dir.path(), log);
        } else {
          run_program(argv, dir.path(), log);
        }
      });
    };
    EXPECT_EQ(start({"wmr-no-such-program"}, dir / "log"),
              "wmr-no-such-program: cannot start it: No such file or directory");
    EXPECT_EQ(start({"true"}, dir / "no/log"),
              "true: cannot start it: cannot make its log file log: No such file or directory");
  }
  const test::ScopedMount full("tmpfs", dir / "disk", "tmpfs", 0, "size=1m,nr_inodes=1");
  if (!full.mounted()) GTEST_SKIP() << "cannot mount a tmpfs: " << full.error();
  EXPECT_EQ(start_failure([&] { run_program({"true"}, dir.path(), dir / "disk/log"); }),
            "true: cannot start it: cannot make its log file log: No space left on device");
}

// With SIGCHLD ignored the child is reaped by the kernel and waitpid fails with ECHILD; the
// wait once retried that for ever.
TEST(RunProgram, GivesUpWhenTheChildCannotBeWaitedFor) {
  test::TempDir dir;
  const auto previous = std::signal(SIGCHLD, SIG_IGN);
  const int status = run_program({"true"}, dir.path(), dir / "log");
  std::signal(SIGCHLD, previous);
  EXPECT_EQ(status, -1);
}

// A FIFO in place of the log made the start block in its open, and posix_spawn with it,
// before any look at the stop token: the start must fail instead.
TEST(RunProgram, AFifoInPlaceOfTheLogFailsTheStart) {
  test::TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "log").c_str(), 0644), 0);
  auto status = std::async(std::launch::async,
                           [&] { return run_program({"true"}, dir.path(), dir / "log"); });
  if (status.wait_for(2s) != std::future_status::ready) {
    // Let the blocked open through, so that the test ends.
    const int reader = ::open((dir / "log").c_str(), O_RDONLY | O_NONBLOCK);
    status.wait();
    ::close(reader);
    FAIL() << "the start blocked on the FIFO";
  }
  EXPECT_THROW(status.get(), ExternalFailure);
}

// What is written into the pipe is what the program reads: tee copies it to a file.
TEST(PipedProgram, FeedsItsInputAndReturnsTheStatus) {
  test::TempDir dir;
  PipedProgram tee({"tee", "copy"}, dir.path(), dir / "log");
  const std::string text(100000, 'x');
  EXPECT_TRUE(tee.write(text.data(), text.size(), {}));
  const ProgramExit exit = tee.finish();
  EXPECT_EQ(exit.status, 0);
  EXPECT_EQ(exit.signal, 0);
  EXPECT_EQ(test::read_file(dir / "copy"), text);
  EXPECT_THROW(PipedProgram({"wmr-no-such-program"}, dir.path(), dir / "log"), ExternalFailure);
}

// A program that ends without reading: the write fails instead of SIGPIPE ending the test.
TEST(PipedProgram, AWriteToAProgramThatEndedFailsQuietly) {
  test::TempDir dir;
  PipedProgram gone({"true"}, dir.path(), dir / "log");
  const std::string block(1 << 20, 'x');  // larger than a pipe's buffer
  bool written = true;
  for (int i = 0; i < 8 && written; ++i) written = gone.write(block.data(), block.size(), {});
  EXPECT_FALSE(written);
  EXPECT_EQ(gone.finish().status, 0);
}

// The signal that ended a program, when one did.
TEST(PipedProgram, FinishNamesTheSignalThatKilledTheProgram) {
  test::TempDir dir;
  PipedProgram killed({"sh", "-c", "kill -TERM $$"}, dir.path(), dir / "log");
  const ProgramExit exit = killed.finish();
  EXPECT_EQ(exit.status, -1);
  EXPECT_EQ(exit.signal, SIGTERM);
}

// A shell line that writes its pid into `dir`/pid, then runs `command` in its place: a child
// that a test can end by its id if the code under test does not.
std::vector<std::string> with_pid_file(const std::string& command) {
  return {"sh", "-c", "echo $$ > pid; exec " + command};
}

// The pid that with_pid_file wrote in `dir`, waited for (at most 5 s); -1 if none came.
pid_t pid_in(const fs::path& dir) {
  for (int i = 0; i < 500; ++i) {
    const std::string text = test::read_file(dir / "pid");
    if (!text.empty() && text.back() == '\n') return static_cast<pid_t>(std::stol(text));
    std::this_thread::sleep_for(10ms);
  }
  return -1;
}

// Sends `signal` to the child `pid`. A pid of -1 would send it to every process this one may
// signal (as root, every process on the machine), and 0 to its whole group: either is a failure
// of the test, never a kill.
void signal_child(pid_t pid, int signal) {
  ASSERT_GT(pid, 0) << "no child's pid to send signal " << signal << " to";
  ::kill(pid, signal);
}

// Whether `work` ends within `limit`. If it does not, the child whose pid is in `dir` is
// killed, which ends any write to it or wait for it, so that a failing test does not hang.
template <class Work>
bool ends_within(std::chrono::milliseconds limit, const fs::path& dir, Work work) {
  auto done = std::async(std::launch::async, work);
  if (done.wait_for(limit) == std::future_status::ready) {
    done.get();
    return true;
  }
  signal_child(pid_in(dir), SIGKILL);
  done.wait();
  return false;
}

// Raises `source`'s stop from another thread after `delay`, as a signal handled by whatever
// thread the kernel picks would: the writing thread's write is not interrupted.
std::jthread stop_later(StopSource& source, std::chrono::milliseconds delay) {
  return std::jthread([&source, delay] {
    std::this_thread::sleep_for(delay);
    source.request(SIGTERM);
  });
}

// A program that never reads its input (here sleep; ffmpeg stopped with SIGSTOP is the same)
// held a write into its full pipe for ever, SIGTERM included: the write must see the stop and
// throw Interrupted within a moment, and the program must then be ended.
TEST(PipedProgram, AStopEndsAWriteToAProgramThatDoesNotRead) {
  test::TempDir dir;
  StopSource source;
  const std::string block(1 << 20, 'x');  // far more than a pipe holds
  int signal = 0;
  const bool ended = ends_within(2000ms, dir.path(), [&] {
    PipedProgram idle(with_pid_file("sleep 30"), dir.path(), dir / "log");
    const std::jthread stopper = stop_later(source, 200ms);
    try {
      idle.write(block.data(), block.size(), source.token());
    } catch (const Interrupted& e) {
      signal = e.signal();
    }
  });
  EXPECT_TRUE(ended) << "the write did not see the stop";
  EXPECT_EQ(signal, SIGTERM);
}

// A program stopped by SIGSTOP that handles SIGTERM (as ffmpeg does) acts on it only once it
// is continued: the end of a PipedProgram must neither wait for it for ever nor leave it.
TEST(PipedProgram, EndsAStoppedProgram) {
  test::TempDir dir;
  pid_t pid = -1;
  const bool ended = ends_within(2000ms, dir.path(), [&] {
    PipedProgram stopped(
        {"sh", "-c", "trap 'exit 1' TERM; echo $$ > pid; while :; do sleep 0.1; done"}, dir.path(),
        dir / "log");
    pid = pid_in(dir.path());
    signal_child(pid, SIGSTOP);
  });
  EXPECT_TRUE(ended) << "the end of the program waited for the stopped program";
  ASSERT_GT(pid, 0);
  EXPECT_NE(::kill(pid, 0), 0) << "the stopped program was left";
}

// A program that ignores SIGTERM is killed after a short grace.
TEST(PipedProgram, KillsAProgramThatIgnoresSigterm) {
  test::TempDir dir;
  const bool ended = ends_within(2000ms, dir.path(), [&] {
    PipedProgram stubborn({"sh", "-c", "trap '' TERM; echo $$ > pid; exec sleep 30"}, dir.path(),
                          dir / "log");
    pid_in(dir.path());
  });
  EXPECT_TRUE(ended) << "the end of the program waited for it to take SIGTERM";
}

// The wait for a program's end saw a stop only when a signal interrupted it in the waiting
// thread; a stop raised elsewhere (another thread handled the signal) must end it too, here
// for a program that stopped itself.
TEST(RunProgram, AStopEndsTheWaitForAStoppedProgram) {
  test::TempDir dir;
  StopSource source;
  int status = 0;
  const bool ended = ends_within(2000ms, dir.path(), [&] {
    const std::jthread stopper = stop_later(source, 200ms);
    status = run_program(with_pid_file("sh -c 'kill -STOP $$'"), dir.path(), dir / "log",
                         source.token());
  });
  EXPECT_TRUE(ended) << "the wait did not see the stop";
  EXPECT_EQ(status, -1);  // ended by a signal
}

}  // namespace
}  // namespace wmr
