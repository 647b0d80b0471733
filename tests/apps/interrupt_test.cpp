#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>

#include "apps/cli.hpp"
#include "apps/wmr_process.hpp"
#include "control/controllers/carrot_iol.hpp"
#include "core/stop.hpp"
#include "output/output_dir.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "plot/plots.hpp"
#include "sim/metrics.hpp"
#include "sim/scoped_check_hook.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"
#include "trajectory/analytic.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

TEST(Interrupt, StopsTheLoopAtTheNextStep) {
  const LineTrajectory line({{0.0, 0.0}, {0.2, 0.0}});
  CarrotIolController controller(CarrotIolParams{});
  const CommandSettings command{{0.1, 0.3}, 0.05, std::nullopt, {}};
  KinematicPlant plant({0.1, 0.3});
  StopSource source;
  source.request(SIGINT);
  try {
    simulate(line, controller, command, plant, {}, {10.0, 0.05}, false, source.token());
    FAIL() << "the loop ran through the interrupt";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_STREQ(e.what(), "interrupted by SIGINT (Ctrl-C)");
  }
  source.clear();
  EXPECT_NO_THROW(
      simulate(line, controller, command, plant, {}, {1.0, 0.05}, false, source.token()));
}

// Whether a staging folder of `out` (named `out.wmr-tmp-<pid>-<n>` beside it) holds `file`.
bool staged_file_exists(const fs::path& out, const std::string& file) {
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(out.filename().string() + ".wmr-tmp-", 0) == 0 && fs::exists(e.path() / file)) {
      return true;
    }
  }
  return false;
}

// The real binary, as a user runs it: started, sent `signal` (to it alone, or to its process
// group as a terminal's Ctrl-C) as soon as `ready()` says the work is under way, and waited
// for; -1 if it does not end within a minute of the signal.
template <class Ready>
int interrupted_run(const std::vector<std::string>& args, Ready ready, const fs::path& log,
                    bool group = false, int signal = SIGINT) {
  test::WmrProcess process(args, log);
  process.wait_until(ready);
  process.signal(signal, group);
  return process.wait(std::chrono::seconds(60));
}

// Whether the process `pid` is waiting for a lock that another holds: it tries it without
// blocking and sleeps between tries, in its main thread, where these runs take their locks.
bool waits_for_a_lock(pid_t pid) {
  std::ifstream call("/proc/" + std::to_string(pid) + "/syscall");
  long number = -1;
  call >> number;
  return number == SYS_clock_nanosleep || number == SYS_nanosleep || number == SYS_flock;
}

// The folder `dir` opened, and locked as a commit (LOCK_EX) or a check (LOCK_SH) of another
// wmr locks it, until the object goes.
class HeldLock {
 public:
  HeldLock(const fs::path& dir, int operation)
      : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    locked_ = fd_ >= 0 && ::flock(fd_, operation) == 0;
  }
  ~HeldLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  HeldLock(const HeldLock&) = delete;
  HeldLock& operator=(const HeldLock&) = delete;
  bool locked() const { return locked_; }

 private:
  int fd_;
  bool locked_ = false;
};

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// The stop source that stop_at_the_cross_track raises.
StopSource* cross_track_stop = nullptr;
void stop_at_the_cross_track(std::size_t, std::uint64_t) { cross_track_stop->request(SIGINT); }

// Ctrl-C while the cross-track distances are worked out (up to seconds of a long run) stops
// the run there, with nothing committed: the previous output stays as it was, and no staging
// folder is left. The stop is raised at the phase's first check for it, where a signal from
// outside could only land by chance.
TEST(Interrupt, CtrlCDuringTheCrossTrackDistancesCommitsNothing) {
  test::TempDir tmp;
  const std::string out = (tmp / "out").string();
  const auto run = [&](const StopToken& stop, std::ostream& err) {
    const std::vector<std::string> args{
        "wmr",     "run",       (test::source_dir() / "scenarios/line.yaml").string(),
        "--plant", "kinematic", "--no-plots",
        "-q",      "--out",     out};
    std::vector<const char*> argv;
    argv.reserve(args.size());
    for (const std::string& a : args) argv.push_back(a.c_str());
    std::ostringstream ignored;
    return run_cli(static_cast<int>(argv.size()), argv.data(), ignored, err, stop);
  };
  std::ostringstream first;
  ASSERT_EQ(run({}, first), 0) << first.str();
  const std::string previous = test::read_file(tmp / "out/kinematic.csv");
  StopSource source;
  cross_track_stop = &source;
  std::ostringstream err;
  int code = 0;
  {
    const test::ScopedCheckHook hook(stop_at_the_cross_track);
    code = run(source.token(), err);
  }
  EXPECT_EQ(code, 130);
  EXPECT_EQ(err.str(), "wmr: interrupted by SIGINT (Ctrl-C); the unfinished output was removed\n");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"out"});
  EXPECT_EQ(test::read_file(tmp / "out/kinematic.csv"), previous);
}

// The signal comes once the sixth of 801 frames is written: mid-render. Nothing of the run
// may be left, not even its staging folder.
TEST(Interrupt, CtrlCDuringARenderLeavesNothing) {
  WMR_NEEDS_FRAMES();
  test::TempDir tmp;
  const int code = interrupted_run(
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
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  std::string values;
  for (int i = 0; i < 40; ++i) values += (i ? "," : "") + std::to_string(-1 - i * 0.5);
  const int code = interrupted_run(
      {"sweep", (test::source_dir() / "scenarios/mixed.yaml").string(), "--param",
       "controller.k_theta", "--values", values, "--plant", "bullet", "-j", "1", "--out",
       (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "000_k_theta=-1.000000/summary.json"); },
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
    std::string index = cells[0];
    index.insert(0, 3 - index.size(), '0');
    const fs::path folder = tmp / "out" / (index + "_k_theta=" + cells[1]);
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

// A signal while the outputs were written let the run commit them and exit 0. Here it comes
// once the 1,000,000-row CSV of the longest run has begun to be written.
TEST(Interrupt, CtrlCWhileWritingCommitsNothing) {
  test::TempDir tmp;
  const int code = interrupted_run(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "kinematic",
       "--no-plots", "-q", "--set", "duration=50000", "--out", (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "kinematic.csv"); }, tmp / "log.txt");
  EXPECT_EQ(code, 130) << test::read_file(tmp / "log.txt");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"log.txt"});
}

// A terminal's Ctrl-C reaches gnuplot too. Its death was taken for a plotting failure, and
// the output was committed without plots, exit 0.
TEST(Interrupt, CtrlCWhilePlottingCommitsNothing) {
  test::TempDir tmp;
  const int code = interrupted_run(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "kinematic", "-q",
       "--out", (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "plots.gp"); }, tmp / "log.txt", true);
  EXPECT_EQ(code, 130) << test::read_file(tmp / "log.txt");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"log.txt"});
}

// The Bullet robot's settling ignored the first Ctrl-C: with a 10,000 s settle (2.4 million
// physics steps of 1/240 s, most of a minute of work) the signal must stop it well before.
TEST(Interrupt, CtrlCDuringTheBulletSettleStops) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  const int code = interrupted_run(
      {"run", (test::source_dir() / "scenarios/line.yaml").string(), "--plant", "bullet", "-q",
       "--set", "physics.settle_time=10000", "--out", (tmp / "out").string()},
      [&] {
        for (const auto& e : fs::directory_iterator(tmp.path())) {
          if (e.path().filename().string().rfind("out.wmr-tmp-", 0) == 0) return true;
        }
        return false;
      },
      tmp / "log.txt");
  EXPECT_EQ(code, 130) << test::read_file(tmp / "log.txt");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"log.txt"});
}

// A sweep stopped while a run's files were written once committed that run's folder half
// written (or empty) though sweep.csv marked it interrupted. A folder is either whole or absent.
TEST(Interrupt, CtrlCWhileASweepRunIsWrittenLeavesNoHalfFolder) {
  test::TempDir tmp;
  const int code = interrupted_run(
      {"sweep", (test::source_dir() / "scenarios/mixed.yaml").string(), "--param",
       "controller.k_theta", "--values", "-1,-2", "--plant", "kinematic", "--no-plots", "-j", "1",
       "--set", "duration=50000", "--out", (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "000_k_theta=-1.partial/kinematic.csv"); },
      tmp / "log.txt");
  ASSERT_EQ(code, 130) << test::read_file(tmp / "log.txt");
  for (const auto& e : fs::directory_iterator(tmp / "out")) {
    if (e.is_directory()) {
      EXPECT_TRUE(fs::exists(e.path() / "summary.json")) << e.path();
    }
  }
  EXPECT_FALSE(fs::exists(tmp / "out/000_k_theta=-1.partial"));
}

// An interrupted re-run of a sweep replaced the previous, complete sweep with its fragment.
// Now the previous one stays, byte for byte.
TEST(Interrupt, AnInterruptedReRunKeepsThePreviousCompleteSweep) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  const std::string scenario = (test::source_dir() / "scenarios/mixed.yaml").string();
  const std::string out = (tmp / "out").string();
  ASSERT_EQ(test::run_wmr({"sweep", scenario, "--param", "controller.k_theta", "--values",
                           "-1,-5,-10", "--plant", "kinematic", "-q", "--out", out},
                          tmp / "first.txt"),
            0);
  const std::string previous = test::read_file(tmp / "out/sweep.csv");
  std::string values;
  for (int i = 0; i < 40; ++i) values += (i ? "," : "") + std::to_string(-1 - i * 0.5);
  const int code = interrupted_run(
      {"sweep", scenario, "--param", "controller.k_theta", "--values", values, "--plant", "bullet",
       "-j", "1", "--out", out},
      [&] { return staged_file_exists(tmp / "out", "000_k_theta=-1.000000/summary.json"); },
      tmp / "log.txt");
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_EQ(code, 130) << log;
  EXPECT_NE(log.find("the previous output in " + out + "/ was kept"), std::string::npos) << log;
  EXPECT_EQ(test::read_file(tmp / "out/sweep.csv"), previous);
  EXPECT_EQ(entries(tmp.path()).size(), 3u);  // first.txt, log.txt and out: no staging left
}

// The folder check waits for the lock of the parent folder while another process commits
// there. SIGTERM then let it go on unlocked, to hang at the next lock, or to exit 2 where the
// check failed for the signal. It stops there, with 143, and leaves nothing.
TEST(Interrupt, SigtermWhileTheFolderCheckWaitsForTheLockExitsWith143) {
  test::TempDir tmp;
  fs::create_directory(tmp / "parent");
  const HeldLock commit(tmp / "parent", LOCK_EX);
  ASSERT_TRUE(commit.locked());
  test::WmrProcess run({"run", (test::source_dir() / "scenarios/line.yaml").string(), "--plant",
                        "kinematic", "--no-plots", "-q", "--out", (tmp / "parent/out").string()},
                       tmp / "log.txt");
  ASSERT_TRUE(run.wait_until([&] { return waits_for_a_lock(run.pid()); }));
  run.signal(SIGTERM, false);
  EXPECT_EQ(run.wait(std::chrono::seconds(30)), 143) << test::read_file(tmp / "log.txt");
  EXPECT_TRUE(fs::is_empty(tmp / "parent"));
}

// A commit waits for the lock of the parent folder while another process checks the folder.
// SIGTERM then let it go on unlocked and commit, exit 0. It stops there, before the swap: the
// previous output stays, and no staging folder is left.
TEST(Interrupt, SigtermWhileACommitWaitsForTheLockCommitsNothing) {
  test::TempDir tmp;
  const fs::path out = tmp / "parent/out";
  ASSERT_EQ(test::run_wmr({"run", (test::source_dir() / "scenarios/line.yaml").string(), "--plant",
                           "kinematic", "--no-plots", "-q", "--out", out.string()},
                          tmp / "first.txt"),
            0);
  const std::string previous = test::read_file(out / "kinematic.csv");
  test::WmrProcess run(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "kinematic",
       "--no-plots", "-q", "--set", "duration=10000", "--out", out.string()},
      tmp / "log.txt");
  // Its staging folder has its manifest once the check and the cleanup (which lock) are done.
  ASSERT_TRUE(run.wait_until([&] { return staged_file_exists(out, ".wmr-manifest.json"); }));
  const HeldLock check(tmp / "parent", LOCK_SH);
  ASSERT_TRUE(check.locked());
  ASSERT_TRUE(run.wait_until([&] { return waits_for_a_lock(run.pid()); }));
  run.signal(SIGTERM, false);
  EXPECT_EQ(run.wait(std::chrono::seconds(30)), 143) << test::read_file(tmp / "log.txt");
  EXPECT_EQ(test::read_file(out / "kinematic.csv"), previous);
  EXPECT_EQ(entries(tmp / "parent"), std::vector<std::string>{"out"});
}

// A closed terminal (SIGHUP) killed the run the default way and left its staging folder. It
// stops the work as SIGTERM does: exit 128 + 1, nothing left.
TEST(Interrupt, SighupStopsTheRunAndLeavesNothing) {
  test::TempDir tmp;
  const int code = interrupted_run(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "kinematic",
       "--no-plots", "-q", "--set", "duration=50000", "--out", (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "kinematic.csv"); }, tmp / "log.txt", false,
      SIGHUP);
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_EQ(code, 128 + SIGHUP) << log;
  EXPECT_NE(log.find("interrupted by SIGHUP (the terminal closed)"), std::string::npos) << log;
  EXPECT_NE(log.find("the unfinished output was removed"), std::string::npos) << log;
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"log.txt"});
}

// Started with SIGHUP ignored, as nohup starts it, the run ignores it.
TEST(Interrupt, SighupIgnoredAtTheStartStaysIgnored) {
  test::TempDir tmp;
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  struct sigaction previous {};
  ::sigaction(SIGHUP, &ignore, &previous);
  // The child inherits the ignored signal through fork and exec; this process need not keep it.
  test::WmrProcess run(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "kinematic",
       "--no-plots", "-q", "--set", "duration=5000", "--out", (tmp / "out").string()},
      tmp / "log.txt");
  ::sigaction(SIGHUP, &previous, nullptr);
  ASSERT_TRUE(run.wait_until([&] { return staged_file_exists(tmp / "out", "kinematic.csv"); }));
  run.signal(SIGHUP, false);
  EXPECT_EQ(run.wait(), 0) << test::read_file(tmp / "log.txt");
  EXPECT_TRUE(fs::exists(tmp / "out/kinematic.csv"));
}

// A signal while the commit removed a large previous output (after the swap) waited for the
// whole removal, seconds for a large sweep, and then exited 0. The new output stands; the
// removal stops, leaves the old one beside it for the next run into the folder, and the run
// exits with 143 within the 2 s any command has, saying so.
TEST(Interrupt, SigtermWhileTheReplacedOutputIsRemovedLeavesItToTheNextRun) {
  test::TempDir tmp;
  const fs::path out = tmp / "out";
  {
    StagedDirectory previous(out, "sweep");
    for (int run = 0; run < 200; ++run) {
      const fs::path folder = previous.path() / ("run_" + std::to_string(run));
      fs::create_directory(folder);
      for (int file = 0; file < 100; ++file) {
        write_file(folder / (std::to_string(file) + ".csv"), "t,x\n" + std::to_string(file));
      }
    }
    previous.commit();
  }
  test::WmrProcess run({"run", (test::source_dir() / "scenarios/line.yaml").string(), "--plant",
                        "kinematic", "--no-plots", "-q", "--out", out.string()},
                       tmp / "log.txt");
  ASSERT_TRUE(run.wait_until([&] { return fs::exists(out / "kinematic.csv"); }));
  const auto sent = std::chrono::steady_clock::now();
  run.signal(SIGTERM, false);
  EXPECT_EQ(run.wait(std::chrono::seconds(30)), 143) << test::read_file(tmp / "log.txt");
  EXPECT_LT(std::chrono::steady_clock::now() - sent, std::chrono::seconds(2));
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_NE(log.find("interrupted by SIGTERM once the new output was in place: " + out.string() +
                     " holds it, and the output it replaced, left beside it as out.wmr-tmp-"),
            std::string::npos)
      << log;
  // The new output stands: nothing says it was removed.
  EXPECT_EQ(log.find("the unfinished output was removed"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(out / "kinematic.csv"));
  EXPECT_EQ(entries(tmp.path()).size(), 3u) << "log.txt, out and what it replaced";
  ASSERT_EQ(test::run_wmr({"run", (test::source_dir() / "scenarios/line.yaml").string(), "--plant",
                           "kinematic", "--no-plots", "-q", "--out", out.string()},
                          tmp / "log.txt"),
            0)
      << test::read_file(tmp / "log.txt");
  std::vector<std::string> left = entries(tmp.path());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"log.txt", "out"}));
}

// A sweep stopped after all its runs had finished (here while its plots are drawn, some half a
// second for runs of 200 s) removed them all, though an interrupted sweep keeps the runs that
// finished. It keeps them, without a figure cut short, and says so.
TEST(Interrupt, SigtermAfterASweepsRunsKeepsThemAll) {
  test::TempDir tmp;
  std::string values;
  for (int i = 0; i < 40; ++i) values += (i ? "," : "") + std::to_string(-1 - i * 0.25);
  const int code = interrupted_run(
      {"sweep", (test::source_dir() / "scenarios/mixed.yaml").string(), "--param",
       "controller.k_theta", "--values", values, "--plant", "kinematic", "--set", "duration=200",
       "--out", (tmp / "out").string()},
      [&] { return staged_file_exists(tmp / "out", "sweep_plots.gp"); }, tmp / "log.txt", false,
      SIGTERM);
  const std::string log = test::read_file(tmp / "log.txt");
  ASSERT_EQ(code, 143) << log;
  EXPECT_NE(log.find("40 of 40 sweep runs finished and were kept in " + (tmp / "out").string()),
            std::string::npos)
      << log;
  const auto lines = test::lines_of(test::read_file(tmp / "out/sweep.csv"));
  ASSERT_EQ(lines.size(), 41u);
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(test::cells_of(lines[i]).back(), "ok");
  EXPECT_TRUE(fs::exists(tmp / "out/sweep.md"));
  for (const auto& e : fs::directory_iterator(tmp / "out")) {
    if (e.path().extension() == ".png") {
      EXPECT_EQ(png_file_problem(e.path()), "") << e.path();
    }
  }
  EXPECT_EQ(entries(tmp.path()).size(), 2u);  // log.txt and out
}

}  // namespace
}  // namespace wmr
