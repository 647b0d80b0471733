#include "core/interrupt.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "control/carrot_iol.hpp"
#include "plant/kinematic_plant.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"
#include "trajectory/analytic.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

TEST(Interrupt, StopsTheLoopAtTheNextStep) {
  const LineTrajectory line({{0.0, 0.0}, {0.2, 0.0}});
  CarrotIolController controller(CarrotIolParams{}, {0.1, 0.3});
  KinematicPlant plant({0.1, 0.3});
  request_interrupt(SIGINT);
  try {
    simulate(line, controller, plant, {}, {10.0, 0.05});
    clear_interrupt();
    FAIL() << "the loop ran through the interrupt";
  } catch (const Interrupted& e) {
    clear_interrupt();
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_STREQ(e.what(), "interrupted by SIGINT (Ctrl-C)");
  }
  EXPECT_NO_THROW(simulate(line, controller, plant, {}, {1.0, 0.05}));
}

// Whether a staging folder of `out` (named `out.tmp-<pid>-<n>` beside it) holds `file`.
bool staged_file_exists(const fs::path& out, const std::string& file) {
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(out.filename().string() + ".tmp", 0) == 0 && fs::exists(e.path() / file)) {
      return true;
    }
  }
  return false;
}

// The real binary, as a user runs it: started, sent SIGINT as soon as `ready()` says the work
// is under way (polled every 10 ms; at the latest after 60 s), and waited for.
template <class Ready>
int run_and_interrupt(const std::vector<std::string>& args, Ready ready, const fs::path& log) {
  std::vector<const char*> argv{WMR_BINARY};
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::execv(WMR_BINARY, const_cast<char* const*>(argv.data()));
    ::_exit(127);
  }
  int status = 0;
  for (int i = 0; i < 6000 && !ready(); ++i) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGINT);
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// The signal comes once the sixth of 801 frames is written: mid-render. Nothing of the run
// may be left, not even its staging folder.
TEST(Interrupt, CtrlCDuringARenderLeavesNothing) {
  test::TempDir tmp;
  const int code = run_and_interrupt(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--render", "--plant",
       "kinematic", "--no-plots", "-q", "--out", (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "kinematic/frame_00005.png"); },
      tmp / "log.txt");
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_EQ(code, 130) << log;
  EXPECT_NE(log.find("wmr: interrupted by SIGINT (Ctrl-C); the unfinished output was removed"),
            std::string::npos)
      << log;
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"log.txt"});
}

// The signal comes once the first of 40 Bullet runs on one worker has finished: the runs
// that finished are kept whole, the rest are marked and absent, and no staging folder is left.
TEST(Interrupt, CtrlCDuringASweepKeepsTheFinishedRunsWhole) {
  test::TempDir tmp;
  std::string values;
  for (int i = 0; i < 40; ++i) values += (i ? "," : "") + std::to_string(-1 - i * 0.5);
  const int code = run_and_interrupt(
      {"sweep", (test::source_dir() / "scenarios/mixed.yaml").string(), "--param",
       "controller.k_theta", "--values", values, "--plant", "bullet", "-j", "1", "--out",
       (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "k_theta=-1.000000/summary.json"); },
      tmp / "log.txt");
  const std::string log = test::read_file(tmp / "log.txt");
  ASSERT_EQ(code, 130) << log;
  EXPECT_NE(log.find("sweep runs finished and were kept in"), std::string::npos) << log;
  EXPECT_EQ(entries(tmp.path()).size(), 2u);  // log.txt and out
  const auto lines = test::lines_of(test::read_file(tmp / "out/sweep.csv"));
  ASSERT_EQ(lines.size(), 41u);
  std::size_t finished = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto cells = test::cells_of(lines[i]);
    const fs::path folder = tmp / "out" / ("k_theta=" + cells[1]);
    if (cells.back() == "interrupted") {
      EXPECT_FALSE(fs::exists(folder)) << folder;
    } else {
      ++finished;
      EXPECT_EQ(cells.back(), "ok");
      EXPECT_TRUE(fs::exists(folder / "summary.json")) << folder;
      EXPECT_EQ(test::lines_of(test::read_file(folder / "bullet.csv")).size(), 802u) << folder;
    }
    EXPECT_EQ(cells.size(), test::cells_of(lines[0]).size()) << lines[i];
  }
  EXPECT_GE(finished, 1u);
  EXPECT_LT(finished, 40u);
}

}  // namespace
}  // namespace wmr
