// What a user's files and the tool's plots must survive, end to end: user text in gnuplot
// scripts, output folders that hold the user's files, concurrent runs into one folder, runs
// killed outright, and names that are not UTF-8.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli.hpp"
#include "apps/wmr_process.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

struct CliResult {
  int code;
  std::string out;
  std::string err;
};

CliResult cli(std::vector<std::string> args) {
  args.insert(args.begin(), "wmr");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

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

// The reproducer: `wmr run proj/s.yaml --out proj` deleted proj/data/ and the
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

}  // namespace
}  // namespace wmr
