#include "core/progress.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "apps/wmr_process.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

// A clock the test moves by hand [s].
struct FakeClock {
  double now = 100.0;
  ProgressClock clock() {
    return [this] { return now; };
  }
};

TEST(Progress, LinesComeEveryIntervalWithCountRateAndEta) {
  std::ostringstream err;
  FakeClock time;
  const Progress progress(err, ProgressStyle::lines, time.clock(), 5.0);
  progress.start(10, "sweep");
  time.now = 101.0;
  progress.advance();  // 1 s in: too soon for a line
  EXPECT_EQ(err.str(), "");
  time.now = 106.0;
  progress.advance();  // 6 s in, 2 done: 1/3 per second, 8 left take 24 s
  EXPECT_EQ(err.str(), "sweep: 2/10 (20 %), 0.33/s, ETA 24 s\n");
  time.now = 108.0;
  progress.advance(3);  // 2 s after the last line: none
  EXPECT_EQ(test::lines_of(err.str()).size(), 1u);
  time.now = 111.0;
  progress.advance();  // 11 s, 6 done: 6/11 per second, 4 left take 7.33 s
  EXPECT_EQ(test::lines_of(err.str()).back(), "sweep: 6/10 (60 %), 0.55/s, ETA 7 s");
  time.now = 230.0;
  progress.finish();
  EXPECT_EQ(test::lines_of(err.str()).back(), "sweep: 6/10 in 2 min 10 s");
  progress.finish();  // a second finish writes nothing
  EXPECT_EQ(test::lines_of(err.str()).size(), 3u);
}

TEST(Progress, ShortWorkAndQuietWriteNothing) {
  std::ostringstream err;
  FakeClock time;
  const Progress lines(err, ProgressStyle::lines, time.clock(), 5.0);
  lines.start(3, "run");
  time.now += 1.0;
  lines.advance(3);
  lines.finish();
  const Progress quiet(err, ProgressStyle::quiet, time.clock(), 5.0);
  quiet.start(3, "run");
  time.now += 100.0;
  quiet.advance(3);
  quiet.finish();
  const Progress none;  // a default Progress, as work gets when no one watches
  none.start(3, "run");
  none.advance();
  none.finish();
  EXPECT_EQ(err.str(), "");
}

TEST(Progress, TheBarIsRedrawnInPlaceAndEndsWithANewline) {
  std::ostringstream err;
  FakeClock time;
  const Progress bar(err, ProgressStyle::bar, time.clock());
  bar.start(4, "compare");
  time.now += 0.2;
  bar.advance();  // before half a second: no bar yet
  EXPECT_EQ(err.str(), "");
  time.now += 0.8;  // 1 s in, 2 of 4 done: 2/s, 1 s left
  bar.advance();
  const std::string half = "\rcompare [" + std::string(15, '#') + std::string(15, '.') +
                           "] 2/4 (50 %), 2/s, ETA 1 s\033[K";
  EXPECT_EQ(err.str(), half);
  time.now += 0.05;  // within a tenth of a second of the last redraw: none
  bar.advance();
  EXPECT_EQ(err.str(), half);
  time.now += 1.0;
  bar.advance();
  bar.finish();
  const std::string text = err.str();
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // one line, redrawn: no scrolling
  EXPECT_NE(text.find("\rcompare [" + std::string(30, '#') + "] 4/4 in 2 s\033[K\n"),
            std::string::npos)
      << text;
}

TEST(Progress, DescribesDurations) {
  EXPECT_EQ(describe_duration(0.4), "0 s");
  EXPECT_EQ(describe_duration(59.4), "59 s");
  EXPECT_EQ(describe_duration(65), "1 min 05 s");
  EXPECT_EQ(describe_duration(2 * 3600 + 3 * 60 + 10), "2 h 03 min");
  EXPECT_EQ(describe_duration(-1), "?");
}

// The style follows what stderr is: a bar on a pseudo-terminal, lines in a pipe.
TEST(Progress, StyleIsABarOnATerminalAndLinesInAPipe) {
  int master = -1, slave = -1;
  ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  EXPECT_EQ(progress_style_for(slave, false), ProgressStyle::bar);
  EXPECT_EQ(progress_style_for(slave, true), ProgressStyle::quiet);
  ::close(master);
  ::close(slave);
  int pipe_ends[2];
  ASSERT_EQ(::pipe(pipe_ends), 0);
  EXPECT_EQ(progress_style_for(pipe_ends[1], false), ProgressStyle::lines);
  EXPECT_EQ(progress_style_for(pipe_ends[1], true), ProgressStyle::quiet);
  ::close(pipe_ends[0]);
  ::close(pipe_ends[1]);
}

// Everything the child wrote to the terminal or pipe at `fd`, until it closed it.
std::string drain(int fd) {
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
  return text;
}

// A run long enough for the bar, under a real pseudo-terminal. The bar shows after half a second of
// work: a Bullet run of 600 s, with the check of its default step at half the step, takes seconds
// on any machine this runs on (300 to 1000 times real time), where a kinematic one of any size
// that keeps its CSV small is over too soon on a fast one. The bar counts the controller steps of
// both runs: 2 x 12000.
TEST(Progress, WmrRunDrawsABarUnderAPseudoTerminal) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  const std::string out = (tmp / "r").string();
  const std::string scenario = (test::source_dir() / "scenarios/line.yaml").string();
  int master = -1;
  const pid_t child = ::forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execl(WMR_BINARY, "wmr", "run", scenario.c_str(), "--plant", "bullet", "--set",
            "duration=600", "--no-plots", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const std::string text = drain(master);  // EIO once the child has gone
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(master);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
  EXPECT_NE(text.find("\rrun ["), std::string::npos) << text;
  EXPECT_NE(text.find("] 24000/24000 in "), std::string::npos) << text;
}

// Into a file the same run writes no bar: no carriage return, no escape sequence.
TEST(Progress, WmrRunWritesNoBarIntoAFile) {
  test::TempDir tmp;
  const int code = test::run_wmr(
      {"run", (test::source_dir() / "scenarios/line.yaml").string(), "--plant", "kinematic",
       "--set", "duration=200", "--no-plots", "--out", (tmp / "r").string()},
      tmp / "log.txt");
  ASSERT_EQ(code, 0);
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_EQ(log.find('\r'), std::string::npos) << log;
  EXPECT_EQ(log.find('\033'), std::string::npos) << log;
}

}  // namespace
}  // namespace wmr
