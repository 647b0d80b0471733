// What a user's files and the tool's plots must survive, end to end: user text in gnuplot
// scripts, output folders that hold the user's files, concurrent runs into one folder, runs
// killed outright, and names that are not UTF-8.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli.hpp"
#include "apps/in_process_cli.hpp"
#include "apps/wmr_process.hpp"
#include "core/error.hpp"
#include "output/output_dir.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

using test::cli;
using test::CliResult;

std::string shipped(const char* name) {
  return (test::source_dir() / "scenarios" / (std::string(name) + ".yaml")).string();
}

// Every entry below `dir` with its content (files) or "/" (folders), to compare whole trees.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().lexically_relative(dir).string();
    entries[name] = e.is_directory() ? "/" : test::read_file(e.path());
  }
  return entries;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const char* const kSamples = "t,x,y\n0,0,0\n10,2,0\n20,2,2\n";

#define WMR_NEEDS_MOUNT(mount) \
  if (!(mount).mounted())      \
  GTEST_SKIP() << "cannot mount a file system here (" << (mount).error() << "); the test needs root"

// A sweep over trajectory files whose names are a gnuplot command and a quote: the plots are
// drawn, and nothing runs.
TEST(GnuplotInjection, SweepValuesReachThePlotsAsTextOnly) {
  test::TempDir tmp;
  const std::string injection = "b';system('touch PWNED');'.csv";
  for (const std::string& name : {std::string("a.csv"), injection, std::string("O'Brien.csv")}) {
    test::write_text(tmp / name, kSamples);
  }
  test::write_text(tmp / "s.yaml",
                   "duration: 20\ninitial_pose: [0, 0, 0]\n"
                   "trajectory: { type: samples, file: a.csv }\n");
  const CliResult r = cli({"sweep", (tmp / "s.yaml").string(), "--param", "trajectory.file",
                           "--values", "a.csv," + injection + ",O'Brien.csv", "--plant",
                           "kinematic", "--out", (tmp / "out").string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no "gnuplot failed"
  EXPECT_GT(fs::file_size(tmp / "out/sweep_kinematic.png"), 10000u);
  const std::string script = test::read_file(tmp / "out/sweep_plots.gp");
  EXPECT_NE(script.find("'file = b'';system(''touch PWNED'');''.csv'"), std::string::npos);
  EXPECT_NE(script.find("'file = O''Brien.csv'"), std::string::npos);
  for (const auto& e : fs::recursive_directory_iterator(tmp.path())) {
    EXPECT_NE(e.path().filename(), "PWNED") << e.path();
  }
}

// sweep.csv holds each value as one CSV field, whatever it holds.
TEST(SweepTable, QuotesValuesWithCommasAndQuotes) {
  test::TempDir tmp;
  for (const char* name : {"a.csv", "b,c.csv", "d\"e.csv"}) test::write_text(tmp / name, kSamples);
  test::write_text(tmp / "s.yaml",
                   "duration: 20\ninitial_pose: [0, 0, 0]\n"
                   "trajectory: { type: samples, file: a.csv }\n");
  const CliResult r = cli({"sweep", (tmp / "s.yaml").string(), "--param", "trajectory.file",
                           "--values", "a.csv,'b,c.csv',d\"e.csv", "--plant", "kinematic",
                           "--no-plots", "-q", "--out", (tmp / "out").string()});
  ASSERT_EQ(r.code, 2) << "a comma inside a value splits it: 'b and c.csv' are two values";
  const CliResult q = cli({"sweep", (tmp / "s.yaml").string(), "--param", "trajectory.file",
                           "--values", "a.csv,d\"e.csv", "--plant", "kinematic", "--no-plots", "-q",
                           "--out", (tmp / "out").string()});
  ASSERT_EQ(q.code, 0) << q.err;
  const auto lines = test::lines_of(test::read_file(tmp / "out/sweep.csv"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2].rfind("1,\"d\"\"e.csv\",", 0), 0u) << lines[2];
}

// The issue's reproducer: `wmr run proj/s.yaml --out proj` deleted proj/data/ and the
// scenario itself. A folder that is not provably wmr's is refused and left as it was.
TEST(OutputFolder, AProjectFolderIsRefusedAndKeptWhole) {
  test::TempDir tmp;
  const fs::path project = tmp / "proj";
  fs::create_directories(project / "data");
  test::write_text(project / "s.yaml", test::read_file(shipped("line")));
  test::write_text(project / "data/measurements.csv", "t,x\n0,1\n");
  test::write_text(project / "summary.json", "{\"mine\": true}\n");
  const auto before = tree(project);
  const CliResult r = cli({"run", (project / "s.yaml").string(), "--out", project.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("refusing to replace the output folder"), std::string::npos) << r.err;
  EXPECT_EQ(tree(project), before);
  EXPECT_EQ(names_in(tmp.path()), std::vector<std::string>{"proj"});
}

// `cd prev && wmr run s2.yaml --out ../prev`, where prev is a previous output to which the user
// added a scenario: refused, and the scenario stays.
TEST(OutputFolder, AnOutputTheUserAddedAFileToIsRefused) {
  test::TempDir tmp;
  ASSERT_EQ(cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out",
                 (tmp / "prev").string()})
                .code,
            0);
  test::write_text(tmp / "prev/s2.yaml", test::read_file(shipped("circle")));
  const auto before = tree(tmp / "prev");
  const int code = test::run_wmr({"run", "s2.yaml", "--plant", "kinematic", "--out", "../prev"},
                                 tmp / "log.txt", tmp / "prev");
  EXPECT_EQ(code, 2) << test::read_file(tmp / "log.txt");
  EXPECT_NE(test::read_file(tmp / "log.txt").find("the output folder is the working folder"),
            std::string::npos);
  EXPECT_EQ(tree(tmp / "prev"), before);
  // From outside, the same folder is refused for the file the user added.
  EXPECT_EQ(test::run_wmr({"run", "prev/s2.yaml", "--plant", "kinematic", "--out", "prev"},
                          tmp / "log2.txt", tmp.path()),
            2);
  EXPECT_NE(test::read_file(tmp / "log2.txt").find("s2.yaml was not written by wmr"),
            std::string::npos);
  EXPECT_EQ(tree(tmp / "prev"), before);
}

// A previous output of wmr's is replaced whole, as before.
TEST(OutputFolder, APreviousOutputIsReplacedWhole) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  const std::string out = (tmp / "out").string();
  ASSERT_EQ(cli({"run", shipped("line"), "--plant", "both", "--no-plots", "-q", "--out", out}).code,
            0);
  ASSERT_TRUE(fs::exists(tmp / "out/bullet.csv"));
  ASSERT_EQ(
      cli({"run", shipped("circle"), "--plant", "kinematic", "--no-plots", "-q", "--out", out})
          .code,
      0);
  EXPECT_FALSE(fs::exists(tmp / "out/bullet.csv"));
  EXPECT_EQ(names_in(tmp / "out"),
            (std::vector<std::string>{".wmr-manifest.json", "kinematic.csv",
                                      "scenario.resolved.yaml", "summary.json"}));
}

// Four processes into one folder at once used to fail with "internal error" and leave
// `out.old-<pid>-N` behind. Each now succeeds, and one whole output is left.
TEST(OutputFolder, ConcurrentRunsIntoOneFolderAllSucceed) {
  test::TempDir tmp;
  std::vector<std::unique_ptr<test::WmrProcess>> runs;
  runs.reserve(4);
  for (int i = 0; i < 4; ++i) {
    runs.push_back(std::make_unique<test::WmrProcess>(
        std::vector<std::string>{"run", shipped(i % 2 ? "line" : "circle"), "--plant", "kinematic",
                                 "-q", "--out", (tmp / "out").string()},
        tmp / ("log" + std::to_string(i) + ".txt")));
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(runs[i]->wait(), 0) << test::read_file(tmp / ("log" + std::to_string(i) + ".txt"));
  }
  EXPECT_EQ(names_in(tmp.path()),
            (std::vector<std::string>{"log0.txt", "log1.txt", "log2.txt", "log3.txt", "out"}));
  EXPECT_TRUE(fs::exists(tmp / "out/paths.png"));
}

// A run killed by SIGKILL leaves its staging folder; the next run into the same folder
// removes it.
TEST(OutputFolder, TheNextRunRemovesTheStagingFolderOfAKilledOne) {
  WMR_NEEDS_BULLET();
  test::TempDir tmp;
  // Whether a staging folder exists, and with `manifest_written`, whether its manifest has
  // its bytes.
  const auto staging_folder = [&](bool manifest_written) {
    for (const auto& e : fs::directory_iterator(tmp.path())) {
      if (e.path().filename().string().rfind("out.wmr-tmp-", 0) != 0) continue;
      std::error_code ec;
      const auto size = fs::file_size(e.path() / ".wmr-manifest.json", ec);
      if (!manifest_written || (!ec && size > 0)) return true;
    }
    return false;
  };
  const auto staging = [&] { return staging_folder(false); };
  {
    test::WmrProcess run(
        {"run", shipped("mixed"), "--plant", "bullet", "--out", (tmp / "out").string()},
        tmp / "log.txt");
    // Killed once the manifest has its bytes. A kill before that is covered by the next test.
    ASSERT_TRUE(run.wait_until([&] { return staging_folder(true); }));
    run.signal(SIGKILL, true);
    EXPECT_EQ(run.wait(), 128 + SIGKILL);
  }
  ASSERT_TRUE(staging());
  ASSERT_EQ(cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out",
                 (tmp / "out").string()})
                .code,
            0);
  EXPECT_FALSE(staging());
  EXPECT_EQ(names_in(tmp.path()), (std::vector<std::string>{"log.txt", "out"}));
}

// A run killed before its manifest had bytes leaves an empty staging folder, or one with an
// empty manifest: the next run removes both, and leaves a staging-named folder holding
// anything else.
TEST(OutputFolder, TheNextRunRemovesOnlyEmptyStagingFoldersThatHaveNoManifest) {
  test::TempDir tmp;
  fs::create_directory(tmp / "out.wmr-tmp-4000000-0");
  fs::create_directory(tmp / "out.wmr-tmp-4000000-1");
  test::write_text(tmp / "out.wmr-tmp-4000000-1/.wmr-manifest.json", "");
  fs::create_directory(tmp / "out.wmr-tmp-4000000-2");
  test::write_text(tmp / "out.wmr-tmp-4000000-2/.wmr-manifest.json", "");
  test::write_text(tmp / "out.wmr-tmp-4000000-2/notes.txt", "mine");
  fs::create_directory(tmp / "out.wmr-tmp-4000000-3");
  test::write_text(tmp / "out.wmr-tmp-4000000-3/.wmr-manifest.json", "not json");
  ASSERT_EQ(cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out",
                 (tmp / "out").string()})
                .code,
            0);
  EXPECT_EQ(names_in(tmp.path()),
            (std::vector<std::string>{"out", "out.wmr-tmp-4000000-2", "out.wmr-tmp-4000000-3"}));
  EXPECT_EQ(test::read_file(tmp / "out.wmr-tmp-4000000-2/notes.txt"), "mine");
}

// A mount point as --out cannot be renamed, so the run failed only at its commit ("Device or
// resource busy"), after all its work. It is refused up front, with why, and left as it was:
// another file system's, empty or not, and a bind mount of a folder of the same file system.
TEST(OutputFolder, AMountPointIsRefusedBeforeTheRun) {
  test::TempDir tmp;
  const test::ScopedMount tmpfs("tmpfs", tmp / "disk", "tmpfs", 0, "size=1m");
  WMR_NEEDS_MOUNT(tmpfs);
  fs::create_directory(tmp / "folder");
  const test::ScopedMount bind((tmp / "folder").c_str(), tmp / "bound", nullptr, MS_BIND);
  WMR_NEEDS_MOUNT(bind);
  for (const char* name : {"disk", "bound"}) {
    const std::string out = (tmp / name).string();
    const CliResult r =
        cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out", out});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err, "wmr: " + out +
                         ": the output folder is a mount point, and wmr replaces its output "
                         "folder whole, which cannot be done to a mount point; give a folder "
                         "inside it as --out\n");
    EXPECT_TRUE(fs::is_empty(tmp / name));
  }
  // A folder inside it is fine.
  EXPECT_EQ(cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out",
                 (tmp / "disk/out").string()})
                .code,
            0);
  EXPECT_TRUE(fs::exists(tmp / "disk/out/kinematic.csv"));
}

// A mount point inside a previous output (on a folder wmr wrote) cannot be removed with it,
// and what is mounted there is not wmr's: the output is refused, and nothing is touched.
TEST(OutputFolder, AnOutputWithAMountPointInsideIsRefused) {
  test::TempDir tmp;
  const fs::path out = tmp / "out";
  {
    StagedDirectory staged(out, "run");
    write_file(staged.path() / "summary.json", "{}");
    fs::create_directory(staged.path() / "frames");
    staged.commit();
  }
  const test::ScopedMount tmpfs("tmpfs", out / "frames", "tmpfs", 0, "size=1m");
  WMR_NEEDS_MOUNT(tmpfs);
  try {
    StagedDirectory staged(out, "run");
    FAIL() << "took an output with a mount point inside for wmr's";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames is a mount point"), std::string::npos) << e.what();
  }
  EXPECT_EQ(names_in(tmp.path()), std::vector<std::string>{"out"});
}

// On a full disk the error named the staging folder, gone by the time it was read, and not
// the reason. It names the file as the user knows it, inside --out, with the system's reason;
// the run leaves nothing, not even the parent folder it made. A write refused in the middle of
// the run is not bad input: exit 1, not 2.
TEST(OutputFolder, AFullDiskNamesTheOutputFileAndWhyAndLeavesNothing) {
  test::TempDir tmp;
  const test::ScopedMount tmpfs("tmpfs", tmp / "disk", "tmpfs", 0, "size=1m");
  WMR_NEEDS_MOUNT(tmpfs);
  const std::string out = (tmp / "disk/made/out").string();
  const CliResult r = cli({"run", shipped("mixed"), "--plant", "kinematic", "--no-plots", "-q",
                           "--set", "duration=2000", "--out", out});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err,
            "wmr: " + out + "/kinematic.csv: cannot write the file: No space left on device\n");
  EXPECT_TRUE(fs::is_empty(tmp / "disk"));
}

// The same in a sweep named the run's folder by its temporary name (`000_....partial`), which
// is removed on the failure: the user never sees it. It names the folder the run would have.
TEST(OutputFolder, AFullDiskInASweepNamesTheRunsFolderAsTheUserWillFindIt) {
  test::TempDir tmp;
  const test::ScopedMount tmpfs("tmpfs", tmp / "disk", "tmpfs", 0, "size=1m");
  WMR_NEEDS_MOUNT(tmpfs);
  const std::string out = (tmp / "disk/out").string();
  const CliResult r = cli({"sweep", shipped("mixed"), "--param", "controller.k_theta", "--values",
                           "-1,-2", "--plant", "kinematic", "--no-plots", "-q", "-j", "1", "--set",
                           "duration=2000", "--out", out});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err, "wmr: " + out +
                       "/000_k_theta=-1/kinematic.csv: cannot write the file: No space left on "
                       "device\n");
  EXPECT_TRUE(fs::is_empty(tmp / "disk"));
}

// A forged manifest that lists a FIFO as a file had the folder check open the FIFO to hash it,
// and wait there for a writer, for good. It is refused at once, and left as it was.
TEST(OutputFolder, AFifoListedAsAFileIsRefusedWithoutWaitingOnIt) {
  test::TempDir tmp;
  const fs::path out = tmp / "out";
  fs::create_directory(out);
  ASSERT_EQ(::mkfifo((out / "kinematic.csv").c_str(), 0600), 0);
  // The size a FIFO reads as: the error value of std::filesystem::file_size.
  test::write_text(out / ".wmr-manifest.json",
                   R"({"wmr_output": 1, "command": "run", "state": "complete", "entries": [)"
                   R"({"path": "kinematic.csv", "type": "file", "size": 18446744073709551615,)"
                   R"( "hash": "0000000000000000"}]})");
  test::WmrProcess run(
      {"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out", out.string()},
      tmp / "log.txt");
  EXPECT_EQ(run.wait(std::chrono::seconds(30)), 2) << "the check waited on the FIFO";
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_NE(log.find("kinematic.csv is not what wmr wrote there"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(out / "kinematic.csv")));
}

// `--out` names of 245 and 255 bytes are legal, and work; a run into one killed outright
// (SIGKILL) leaves its staging folder, by a shortened name, and the next run removes it.
TEST(OutputFolder, ALongOutputNameWorksAndTheNextRunCleansUpAfterAKilledOne) {
  for (const std::size_t length : {245u, 255u}) {
    SCOPED_TRACE(length);
    test::TempDir tmp;
    const std::string name(length, 'o');
    const std::string out = (tmp / name).string();
    // Whether a staging folder exists whose manifest has its bytes.
    const auto staged = [&] {
      for (const auto& e : fs::directory_iterator(tmp.path())) {
        std::error_code ec;
        if (e.path().filename().string().find(".wmr-tmp-") != std::string::npos &&
            fs::file_size(e.path() / ".wmr-manifest.json", ec) > 0 && !ec) {
          return true;
        }
      }
      return false;
    };
    {
      test::WmrProcess run({"run", shipped("mixed"), "--plant", "kinematic", "--no-plots", "-q",
                            "--set", "duration=50000", "--out", out},
                           tmp / "log.txt");
      ASSERT_TRUE(run.wait_until(staged)) << test::read_file(tmp / "log.txt");
      run.signal(SIGKILL, true);
      EXPECT_EQ(run.wait(), 128 + SIGKILL);
    }
    ASSERT_EQ(names_in(tmp.path()).size(), 2u);  // log.txt and the staging folder
    const CliResult r =
        cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out", out});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(names_in(tmp.path()), (std::vector<std::string>{"log.txt", name}));
    EXPECT_TRUE(fs::exists(tmp / name / "kinematic.csv"));
  }
}

// summary.json is JSON, which is UTF-8, even when the scenario's path is not.
TEST(OutputFolder, SummaryIsValidJsonForAScenarioPathThatIsNotUtf8) {
  test::TempDir tmp;
  const fs::path scenario = tmp / "caf\xe9.yaml";                // Latin-1, not UTF-8
  test::write_text(scenario, test::read_file(shipped("line")));  // it has a name: key
  const CliResult r = cli({"run", scenario.string(), "--plant", "kinematic", "--no-plots", "-q",
                           "--out", (tmp / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(test::read_file(tmp / "out/summary.json"));
  EXPECT_NE(summary["source"].get<std::string>().find("caf\xef\xbf\xbd.yaml"), std::string::npos);
}

// The red team's case: a previous output with a copy of its own CSV bind-mounted over that CSV
// passed the check (a mount point on a file went unseen), was swapped out, and could not be
// removed: exit 0, and `out.wmr-tmp-<pid>-0`, marked as discarded, the mount still inside, left
// for good. It is refused up front, exit 2, and nothing is left.
TEST(OutputFolder, AnOutputWithAFileMountPointInsideIsRefusedUpFront) {
  test::TempDir tmp;
  const std::string out = (tmp / "out").string();
  ASSERT_EQ(
      cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out", out}).code,
      0);
  fs::copy_file(tmp / "out/kinematic.csv", tmp / "copy.csv");
  const test::FileBindMount bind(tmp / "copy.csv", tmp / "out/kinematic.csv", tmp.path());
  WMR_NEEDS_MOUNT(bind);
  const auto before = tree(tmp / "out");
  const CliResult r =
      cli({"run", shipped("line"), "--plant", "kinematic", "--no-plots", "-q", "--out", out});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "wmr: " + out +
                       ": refusing to replace the output folder: kinematic.csv is a mount "
                       "point\n");
  EXPECT_EQ(names_in(tmp.path()), (std::vector<std::string>{"copy.csv", "out"}));
  EXPECT_EQ(tree(tmp / "out"), before);
}

}  // namespace
}  // namespace wmr
