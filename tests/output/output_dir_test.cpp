#include "output/output_dir.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/error.hpp"
#include "core/stop.hpp"
#include "core/text.hpp"
#include "output/folder_ops.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace wmr {
namespace {

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A committed output with a summary, a CSV and a subfolder, as wmr writes them.
void commit_output(const fs::path& out, const std::string& content = "new") {
  StagedDirectory staged(out, "run");
  write_file(staged.path() / "summary.json", content);
  write_file(staged.path() / "kinematic.csv", "t,x\n0,0\n");
  fs::create_directory(staged.path() / "both");
  write_file(staged.path() / "both/frame_00000.png", "png");
  staged.commit();
}

TEST(StagedDirectory, AppearsOnlyOnCommitWithAManifestOfEveryEntry) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  {
    StagedDirectory staged(out, "run");
    write_file(staged.path() / "summary.json", "{}\n");
    fs::create_directory(staged.path() / "both");
    write_file(staged.path() / "both/frame_00000.png", "12345");
    EXPECT_FALSE(fs::exists(out));
    staged.commit();
  }
  EXPECT_EQ(test::read_file(out / "summary.json"), "{}\n");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});  // no staging folder left
  const auto manifest = nlohmann::json::parse(test::read_file(out / ".wmr-manifest.json"));
  EXPECT_EQ(manifest["state"], "complete");
  EXPECT_EQ(manifest["command"], "run");
  std::map<std::string, nlohmann::json> listed;
  for (const auto& e : manifest["entries"]) listed[e["path"]] = e;
  ASSERT_EQ(listed.size(), 3u);
  EXPECT_EQ(listed["both"]["type"], "dir");
  EXPECT_EQ(listed["both/frame_00000.png"]["size"], 5);
  EXPECT_EQ(listed["summary.json"]["size"], 3);
}

TEST(StagedDirectory, UncommittedLeavesNothing) {
  test::TempDir tmp;
  {
    StagedDirectory staged(tmp / "run", "run");
    write_file(staged.path() / "half.csv", "t,x\n");
  }
  EXPECT_TRUE(entries(tmp.path()).empty());
}

TEST(StagedDirectory, ReplacesAPreviousWmrOutputWhole) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out, "old");
  StagedDirectory staged(out, "run");
  write_file(staged.path() / "summary.json", "new");
  staged.commit();
  EXPECT_EQ(test::read_file(out / "summary.json"), "new");
  EXPECT_FALSE(fs::exists(out / "kinematic.csv"));
  EXPECT_FALSE(fs::exists(out / "both"));
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});
}

TEST(StagedDirectory, ReplacesAWmrOutputFromWhichTheUserDeletedFiles) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out, "old");
  fs::remove_all(out / "both");
  commit_output(out, "new");
  EXPECT_EQ(test::read_file(out / "summary.json"), "new");
}

// The issue's reproducer: a project folder that merely holds a file called summary.json.
TEST(StagedDirectory, RefusesAFolderWithoutAManifestAndTouchesNothing) {
  test::TempDir tmp;
  const fs::path project = tmp / "proj";
  fs::create_directories(project / "data");
  test::write_text(project / "s.yaml", "mine");
  test::write_text(project / "data/measurements.csv", "mine");
  test::write_text(project / "summary.json", "mine");
  try {
    StagedDirectory staged(project, "run");
    FAIL() << "replaced a folder that is not provably wmr's";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no wmr manifest"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(project), (std::vector<std::string>{"data", "s.yaml", "summary.json"}));
  EXPECT_EQ(test::read_file(project / "data/measurements.csv"), "mine");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"proj"});
  test::write_text(tmp / "notes.txt", "mine");
  EXPECT_THROW(StagedDirectory(tmp / "notes.txt", "run"), InputError);
  EXPECT_EQ(test::read_file(tmp / "notes.txt"), "mine");
}

TEST(StagedDirectory, RefusesAWmrOutputWithAFileOfTheUsersInside) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out);
  test::write_text(out / "both/notes.txt", "mine");
  try {
    StagedDirectory staged(out, "run");
    FAIL() << "replaced a folder holding a file wmr did not write";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("both/notes.txt was not written by wmr"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(test::read_file(out / "both/notes.txt"), "mine");
}

TEST(StagedDirectory, RefusesAWmrOutputWhoseFileWasEdited) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out);
  test::write_text(out / "kinematic.csv", "t,x\n0,0\n1,1\n");
  try {
    StagedDirectory staged(out, "run");
    FAIL() << "replaced an edited output";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("kinematic.csv was changed after wmr wrote it"),
              std::string::npos)
        << e.what();
  }
}

TEST(StagedDirectory, RefusesALinkedOutputFolder) {
  test::TempDir tmp;
  commit_output(tmp / "real");
  fs::create_directory_symlink(tmp / "real", tmp / "link");
  EXPECT_THROW(StagedDirectory(tmp / "link", "run"), InputError);
  EXPECT_TRUE(fs::exists(tmp / "real/summary.json"));
}

// The folder is checked once more when the work is done: a file the user put there during a
// long run is not lost.
TEST(StagedDirectory, ChecksAgainAtCommit) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out);
  {
    StagedDirectory staged(out, "run");
    write_file(staged.path() / "summary.json", "new");
    test::write_text(out / "added_meanwhile.txt", "mine");
    EXPECT_THROW(staged.commit(), InputError);
  }
  EXPECT_EQ(test::read_file(out / "added_meanwhile.txt"), "mine");
  EXPECT_EQ(test::read_file(out / "summary.json"), "new");  // the old output, untouched
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});
}

TEST(StagedDirectory, NormalisesTrailingSlashesAndDots) {
  test::TempDir tmp;
  commit_output(tmp / "run", "old");
  commit_output(fs::path((tmp / "run").string() + "/"), "slash");
  EXPECT_EQ(test::read_file(tmp / "run/summary.json"), "slash");
  commit_output(tmp / "x/../run/.", "dots");
  EXPECT_EQ(test::read_file(tmp / "run/summary.json"), "dots");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});
}

// A process killed with SIGKILL leaves its staging folder; the next output for the same
// folder removes it. A live one's (locked) stays, and so do look-alikes that are not staging
// folders: one without a manifest, and a user's own wmr output that merely has such a name.
TEST(StagedDirectory, RemovesTheStagingFoldersOfDeadProcessesOnly) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  const pid_t child = ::fork();
  if (child == 0) {
    StagedDirectory staged(out, "run");
    write_file(staged.path() / "kinematic.csv", "half");
    ::_exit(0);  // no destructor: as if killed
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_EQ(entries(tmp.path()).size(), 1u);
  EXPECT_EQ(entries(tmp.path())[0].rfind("run.wmr-tmp-" + std::to_string(child) + "-", 0), 0u);
  fs::create_directory(tmp / "run.wmr-tmp-1-2");  // a name like ours, but no manifest
  test::write_text(tmp / "run.wmr-tmp-1-2/mine.txt", "mine");
  commit_output(tmp / "run.wmr-tmp-3-4");  // a complete output: the user chose this name

  StagedDirectory alive(out, "run");
  const std::string alive_name = alive.path().filename().string();
  std::vector<std::string> expected{"run.wmr-tmp-1-2", "run.wmr-tmp-3-4", alive_name};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(entries(tmp.path()), expected);
  {
    StagedDirectory second(out, "run");
    EXPECT_TRUE(fs::exists(alive.path())) << "removed the staging folder of a live output";
  }
  EXPECT_TRUE(fs::exists(tmp / "run.wmr-tmp-1-2/mine.txt"));
  EXPECT_TRUE(fs::exists(tmp / "run.wmr-tmp-3-4/summary.json"));
}

// The pid of a process that has ended (and was waited for).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

// The staging-named folders beside `out` (`<name>.wmr-tmp-<pid>-<n>`, the name shortened when
// it is long).
std::vector<std::string> staging_folders(const fs::path& out) {
  std::vector<std::string> names;
  for (const std::string& name : entries(out.parent_path())) {
    if (name != out.filename() && name.find(".wmr-tmp-") != std::string::npos) {
      names.push_back(name);
    }
  }
  return names;
}

// Final names at the edge of NAME_MAX (255 bytes), whose staging folders' names would not fit
// whole: 245 and 255 bytes, and 255 bytes of three-byte characters (a cut at 200 bytes would
// split one).
std::vector<std::string> long_names() {
  std::string euros;
  for (int i = 0; i < 85; ++i) euros += "\xe2\x82\xac";
  return {std::string(245, 'a'), std::string(255, 'b'), euros};
}

// Sets `key` of the manifest of `dir` to `value`, as a commit of another process would have
// written it.
void set_in_manifest(const fs::path& dir, const std::string& key, const std::string& value) {
  auto manifest = nlohmann::json::parse(test::read_file(dir / ".wmr-manifest.json"));
  manifest[key] = value;
  test::write_text(dir / ".wmr-manifest.json", manifest.dump(1));
}

// A run killed by SIGKILL while its commit waited for the lock of the parent folder left its
// complete staging folder for good. The next output removes it, and keeps the old output.
// The commit is held at that lock by a shared lock of the test's, so the kill always comes
// there.
// Also for names so long that their staging folders' names are shortened: the manifest names
// them as they are.
void kill_a_commit_at_the_lock_then_clean_up(const std::string& name) {
  test::TempDir tmp;
  const fs::path out = tmp / name;
  commit_output(out, "old");
  // The child makes its output, says so on `ready`, and commits once told to on `go`; the
  // lock is taken in between, since making the output takes the parent's lock as well.
  int ready[2];
  int go[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(go), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    StagedDirectory staged(out, "run");
    write_file(staged.path() / "summary.json", "killed");
    char byte = 'r';
    if (::write(ready[1], &byte, 1) != 1 || ::read(go[0], &byte, 1) != 1) ::_exit(1);
    staged.commit();
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  const int parent = ::open(tmp.path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  ASSERT_GE(parent, 0);
  ASSERT_EQ(::flock(parent, LOCK_SH), 0);
  ASSERT_EQ(::write(go[1], &byte, 1), 1);
  for (const int fd : {ready[0], ready[1], go[0], go[1]}) ::close(fd);
  // Complete, and so waiting for the lock: the manifest is written just before it is taken.
  const auto waiting = [&] {
    for (const std::string& folder : staging_folders(out)) {
      const auto manifest = nlohmann::json::parse(
          test::read_file(tmp / folder / ".wmr-manifest.json"), nullptr, false);
      if (manifest.is_object() && manifest.value("state", "") == "complete") return true;
    }
    return false;
  };
  for (int i = 0; i < 6000 && !waiting(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(waiting());
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  ::close(parent);
  ASSERT_EQ(staging_folders(out).size(), 1u);
  EXPECT_EQ(test::read_file(out / "summary.json"), "old");
  {
    StagedDirectory next(out, "run");
    EXPECT_EQ(staging_folders(out), std::vector<std::string>{next.path().filename().string()});
  }
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{name});
  EXPECT_EQ(test::read_file(out / "summary.json"), "old");
}

TEST(StagedDirectory, RemovesTheStagingFolderOfACommitKilledAtTheLock) {
  kill_a_commit_at_the_lock_then_clean_up("run");
  for (const std::string& name : long_names()) {
    SCOPED_TRACE(std::to_string(name.size()) + " bytes: " + name.substr(0, 3));
    kill_a_commit_at_the_lock_then_clean_up(name);
  }
}

// A run killed while its commit checked the output it had just replaced (moved to the staging
// name, before deleting it) left that old output for good. The next output removes it: the
// folder's process is gone, the manifest now in the final folder names it, and it holds only
// what its own manifest lists. The state is built here as that commit leaves it.
TEST(StagedDirectory, RemovesTheOutputThatAKilledCommitReplaced) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  const std::string aside = "run.wmr-tmp-" + std::to_string(dead_pid()) + "-0";
  commit_output(tmp / "old", "old");
  fs::rename(tmp / "old", tmp / aside);
  commit_output(out, "new");
  set_in_manifest(out, "staging", aside);
  { StagedDirectory next(out, "run"); }
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});
  EXPECT_EQ(test::read_file(out / "summary.json"), "new");
  // The same by the name a file system without an atomic exchange moved it to.
  commit_output(tmp / "old", "old");
  fs::rename(tmp / "old", tmp / aside);
  commit_output(out, "newer");
  set_in_manifest(out, "aside", aside);
  { StagedDirectory next(out, "run"); }
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});
}

// A commit without an atomic exchange, killed between its two renames, leaves no final folder:
// its new output at its staging name (which its manifest names) and the old one at the name it
// was moved aside to (which the new one's manifest names too). Neither is removed, so the user
// keeps both; a run into the same folder then makes it anew beside them.
TEST(StagedDirectory, KeepsBothOutputsOfACommitCutBetweenItsRenames) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  const std::string dead = std::to_string(dead_pid());
  const std::string staging = "run.wmr-tmp-" + dead + "-0";
  const std::string aside = "run.wmr-tmp-" + dead + "-1";
  commit_output(tmp / "old", "old");
  fs::rename(tmp / "old", tmp / aside);
  commit_output(tmp / "new", "new");
  set_in_manifest(tmp / "new", "staging", staging);
  set_in_manifest(tmp / "new", "aside", aside);
  fs::rename(tmp / "new", tmp / staging);
  commit_output(out, "next");
  std::vector<std::string> expected{"run", staging, aside};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(entries(tmp.path()), expected);
  EXPECT_EQ(test::read_file(tmp / staging / "summary.json"), "new");
  EXPECT_EQ(test::read_file(tmp / aside / "summary.json"), "old");
}

// What stays: such a folder with a file of the user's in it, or an edited one; one whose
// process still runs (here, this one: it may be checking the folder right now); one that no
// manifest names (a complete output the user gave a staging name); and a killed run's own
// complete staging folder with a file added.
TEST(StagedDirectory, KeepsCompleteStagingFoldersThatAreNotProvablyLeftByAKilledCommit) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  const std::string dead = std::to_string(dead_pid());
  const auto make = [&](const std::string& name, const std::string& content) {
    commit_output(tmp / "made", content);
    fs::rename(tmp / "made", tmp / name);
  };
  make("run.wmr-tmp-" + dead + "-1", "user's file inside");
  test::write_text(tmp / ("run.wmr-tmp-" + dead + "-1") / "notes.txt", "mine");
  make("run.wmr-tmp-" + dead + "-2", "edited");
  test::write_text(tmp / ("run.wmr-tmp-" + dead + "-2") / "kinematic.csv", "t,x\n0,1\n");
  const std::string alive = "run.wmr-tmp-" + std::to_string(::getpid()) + "-999";
  make(alive, "alive");
  make("run.wmr-tmp-" + dead + "-3", "named by no manifest");
  make("run.wmr-tmp-" + dead + "-4", "its own staging folder, with a file added");
  set_in_manifest(tmp / ("run.wmr-tmp-" + dead + "-4"), "staging", "run.wmr-tmp-" + dead + "-4");
  test::write_text(tmp / ("run.wmr-tmp-" + dead + "-4") / "added.txt", "mine");
  commit_output(out, "new");
  // The final folder's manifest names the first three, as a commit that replaced them would.
  set_in_manifest(out, "staging", "run.wmr-tmp-" + dead + "-1");
  set_in_manifest(out, "aside", "run.wmr-tmp-" + dead + "-2");
  const std::vector<std::string> before = entries(tmp.path());
  ASSERT_EQ(before.size(), 6u);
  { StagedDirectory next(out, "run"); }
  EXPECT_EQ(entries(tmp.path()), before);
  set_in_manifest(out, "staging", alive);
  { StagedDirectory next(out, "run"); }
  EXPECT_EQ(entries(tmp.path()), before);
  EXPECT_EQ(test::read_file(tmp / ("run.wmr-tmp-" + dead + "-1") / "notes.txt"), "mine");
}

// A user's edit that keeps the file's size is seen too: the manifest holds a content hash.
TEST(StagedDirectory, RefusesAnEditThatKeepsTheSize) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out, "status: ok");
  test::write_text(out / "summary.json", "status: OK");
  EXPECT_THROW(StagedDirectory(out, "run"), InputError);
  EXPECT_EQ(test::read_file(out / "summary.json"), "status: OK");
}

// A manifest that is not wmr's shape (a number as a string, a size that is text) proves
// nothing: the folder is refused with an InputError, not an internal error.
TEST(StagedDirectory, RefusesAMalformedManifest) {
  test::TempDir tmp;
  const std::string size_as_text =
      R"({"wmr_output":1,"state":"complete","entries":[{"path":"a","type":"file",)"
      R"("size":"big"}]})";
  for (const char* manifest :
       {"{\"wmr_output\":\"1\"}", "{\"wmr_output\":1,\"state\":5,\"entries\":[]}",
        size_as_text.c_str(), "[1, 2]", "not json"}) {
    const fs::path out = tmp / "run";
    fs::create_directories(out);
    test::write_text(out / ".wmr-manifest.json", manifest);
    test::write_text(out / "a", "mine");
    EXPECT_THROW(StagedDirectory(out, "run"), InputError) << manifest;
    EXPECT_EQ(test::read_file(out / "a"), "mine");
    fs::create_directories(tmp / "other.wmr-tmp-1-1");  // a stale look-alike must not block
    test::write_text(tmp / "other.wmr-tmp-1-1/.wmr-manifest.json", manifest);
    EXPECT_NO_THROW(StagedDirectory(tmp / "other", "run")) << manifest;
    fs::remove_all(out);
  }
}

// Parent folders made for an output that is never committed are removed again; a folder
// that is replaced keeps its mode.
TEST(StagedDirectory, LeavesNoParentFoldersAndKeepsTheMode) {
  test::TempDir tmp;
  { StagedDirectory staged(tmp / "a/b/c/run", "run"); }
  EXPECT_TRUE(entries(tmp.path()).empty());
  fs::create_directory(tmp / "private");
  fs::permissions(tmp / "private", fs::perms::owner_all | fs::perms::set_gid);
  commit_output(tmp / "private");
  EXPECT_EQ(fs::status(tmp / "private").permissions(), fs::perms::owner_all | fs::perms::set_gid);
}

TEST(StagedDirectory, RefusesTheWorkingFolderAndWhatHoldsIt) {
  test::TempDir tmp;
  fs::create_directories(tmp / "here/deeper");
  const fs::path before = fs::current_path();
  fs::current_path(tmp / "here/deeper");
  EXPECT_THROW(StagedDirectory(".", "run"), InputError);
  EXPECT_THROW(StagedDirectory("..", "run"), InputError);
  EXPECT_THROW(StagedDirectory(tmp / "here", "run"), InputError);
  EXPECT_NO_THROW(StagedDirectory(tmp / "elsewhere", "run"));
  fs::current_path(before);
}

// Concurrent commits into one folder take turns: every one succeeds, the folder ends whole
// with one of them, and nothing else is left beside it.
TEST(StagedDirectory, ConcurrentCommitsIntoOneFolderEachSucceed) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  constexpr int kWriters = 8;
  std::vector<std::string> errors(kWriters);
  {
    std::vector<std::jthread> writers;
    writers.reserve(kWriters);
    for (int i = 0; i < kWriters; ++i) {
      writers.emplace_back([&, i] {
        try {
          for (int round = 0; round < 5; ++round) {
            StagedDirectory staged(out, "run");
            write_file(staged.path() / "summary.json", std::to_string(i));
            write_file(staged.path() / "kinematic.csv", std::string(100 + i, 'x'));
            staged.commit();
          }
        } catch (const std::exception& e) {
          errors[i] = e.what();
        }
      });
    }
  }
  for (const std::string& e : errors) EXPECT_EQ(e, "");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});
  const std::string winner = test::read_file(out / "summary.json");
  EXPECT_EQ(test::read_file(out / "kinematic.csv"), std::string(100 + std::stoi(winner), 'x'));
}

// Ctrl-C during a commit leaves either the old output or the new one, whole, never the new
// one with the old one lost: a signal that comes before the folders are swapped stops the
// commit with the old output in place.
TEST(StagedDirectory, AnInterruptedCommitKeepsThePreviousOutput) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  {
    StagedDirectory staged(out, "sweep");
    for (int i = 0; i < 5000; ++i) {
      write_file(staged.path() / ("frame_" + std::to_string(i) + ".png"), "png");
    }
    staged.commit();
  }
  {
    StopSource source;
    StagedDirectory staged(out, "run", source.token());
    write_file(staged.path() / "summary.json", "new");
    source.request(SIGINT);
    EXPECT_THROW(staged.commit(), Interrupted);
  }
  EXPECT_EQ(entries(out).size(), 5001u);  // the frames and their manifest
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});
}

// A run into `final_dir` killed before its commit (no destructor runs); the name of the
// staging folder it left.
std::string leave_a_killed_run(const fs::path& final_dir) {
  const std::vector<std::string> before = staging_folders(final_dir);
  const pid_t child = ::fork();
  if (child == 0) {
    StagedDirectory staged(final_dir, "run");
    write_file(staged.path() / "kinematic.csv", "half");
    ::_exit(0);
  }
  ::waitpid(child, nullptr, 0);
  for (const std::string& name : staging_folders(final_dir)) {
    if (std::find(before.begin(), before.end(), name) == before.end()) return name;
  }
  return "";
}

// A legal final name (up to NAME_MAX bytes) was refused when `<name>.wmr-tmp-<pid>-<n>` would
// be longer than NAME_MAX. The staging name is shortened then, and the cleanup still finds, by
// that name, what a killed run left, and only that: not a look-alike of the user's without a
// manifest, nor the staging folder of another long name with the same first 240 bytes.
TEST(StagedDirectory, TakesAFinalNameOfAnyLegalLength) {
  for (const std::string& name : long_names()) {
    SCOPED_TRACE(std::to_string(name.size()) + " bytes: " + name.substr(0, 3));
    test::TempDir tmp;
    const fs::path out = tmp / name;
    commit_output(out, "old");
    commit_output(out, "new");
    EXPECT_EQ(test::read_file(out / "summary.json"), "new");
    EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{name});

    const std::string killed = leave_a_killed_run(out);
    ASSERT_FALSE(killed.empty());
    EXPECT_LE(killed.size(), 255u);
    const fs::path neighbour = tmp / (name.substr(0, 240) + "other");
    const std::string neighbours = leave_a_killed_run(neighbour);
    ASSERT_FALSE(neighbours.empty());
    EXPECT_TRUE(fs::exists(tmp / killed)) << "the neighbour's run took it for its own";
    const std::string lookalike = killed.substr(0, killed.rfind(".wmr-tmp-")) + ".wmr-tmp-" +
                                  std::to_string(dead_pid()) + "-7";
    fs::create_directory(tmp / lookalike);
    test::write_text(tmp / lookalike / "mine.txt", "mine");
    {
      StagedDirectory next(out, "run");
      EXPECT_FALSE(fs::exists(tmp / killed));
      EXPECT_TRUE(fs::exists(tmp / neighbours));
    }
    EXPECT_EQ(test::read_file(tmp / lookalike / "mine.txt"), "mine");

    // The output that a commit killed after its swap left at the dead run's staging name.
    commit_output(tmp / "old", "old");
    fs::rename(tmp / "old", tmp / killed);
    set_in_manifest(out, "staging", killed);
    { StagedDirectory next(out, "run"); }
    EXPECT_FALSE(fs::exists(tmp / killed));
    { StagedDirectory next(neighbour, "run"); }
    EXPECT_FALSE(fs::exists(tmp / neighbours));
    std::vector<std::string> expected{name, lookalike};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(entries(tmp.path()), expected);
  }
}

// After `cp -al run snap`, the snapshot's manifest is the output's, by hard link. Replacing the
// output marked its manifest as being discarded in place, and so the snapshot's too, which then
// listed nothing. A manifest is now always a new file renamed over the old one; the same goes
// for the staging folder's, rewritten at commit.
TEST(StagedDirectory, RewritesAManifestAsANewFileSoThatHardLinksKeepTheirs) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out, "old");
  fs::create_directory(tmp / "snap");
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const fs::path copy = tmp / "snap" / e.path().lexically_relative(out);
    if (e.is_directory()) {
      fs::create_directory(copy);
    } else {
      fs::create_hard_link(e.path(), copy);
    }
  }
  const std::string snapshot = test::read_file(tmp / "snap/.wmr-manifest.json");
  {
    StagedDirectory staged(out, "run");
    write_file(staged.path() / "summary.json", "new");
    fs::create_hard_link(staged.path() / ".wmr-manifest.json", tmp / "staging-manifest");
    staged.commit();
  }
  EXPECT_EQ(test::read_file(out / "summary.json"), "new");
  EXPECT_EQ(test::read_file(tmp / "snap/.wmr-manifest.json"), snapshot);
  EXPECT_EQ(replacement_refusal(tmp / "snap", "snap"), "");  // still provably wmr's
  EXPECT_EQ(nlohmann::json::parse(test::read_file(tmp / "staging-manifest"))["state"], "staging");
}

// An error in a file being written named the staging folder, gone by the time the user reads
// it, and not the system's reason. It names the file in the output folder, and says why.
TEST(StagedDirectory, AWriteErrorNamesTheFileInTheOutputFolderAndWhy) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  StagedDirectory staged(out, "run");
  try {
    write_file(staged.path() / "no/such.csv", "x");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const ExternalFailure& e) {
    EXPECT_EQ(std::string(e.what()),
              out.string() + "/no/such.csv: cannot write the file: No such file or directory");
  }
}

// A sweep writes each run into `NAME.partial` and renames it when whole; a failure removes it.
// The message named that folder, which the user never sees: it names NAME.
TEST(StagedDirectory, AWriteErrorInAPartialFolderNamesItAsTheUserWillFindIt) {
  test::TempDir tmp;
  const fs::path out = tmp / "out";
  StagedDirectory staged(out, "sweep");
  make_output_folder(staged.path() / "000_k=1.partial");
  try {
    write_file(staged.path() / "000_k=1.partial/no/kinematic.csv", "x");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const ExternalFailure& e) {
    EXPECT_EQ(std::string(e.what()), out.string() +
                                         "/000_k=1/no/kinematic.csv: cannot write the file: No "
                                         "such file or directory");
  }
  EXPECT_EQ(shown_output_path(staged.path() / "000_k=1.partial"), out.string() + "/000_k=1");
  EXPECT_EQ(shown_output_path(staged.path() / "paths.png.partial"), out.string() + "/paths.png");
  EXPECT_EQ(shown_output_path(staged.path() / ".partial"), out.string() + "/.partial");
  EXPECT_EQ(shown_output_path(tmp / "x.partial/y"), (tmp / "x.partial/y").string());
}

// A write the system refuses in the middle of the work (a full disk), the manifest's at
// commit too, is not bad input (exit 2) but an external failure (exit 1), named as the user
// will find it; a commit that fails so leaves nothing.
TEST(StagedDirectory, AFullDiskMidRunIsAnExternalFailure) {
  const test::SmallFileSystem disk("64k");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const fs::path out = disk.path() / "out";
  {
    StagedDirectory staged(out, "run");
    try {
      write_file(staged.path() / "kinematic.csv", std::string(1 << 20, 'x'));
      FAIL() << "wrote 1 MiB into 64 KiB";
    } catch (const ExternalFailure& e) {
      EXPECT_EQ(std::string(e.what()),
                out.string() + "/kinematic.csv: cannot write the file: No space left on device");
    }
  }
  StagedDirectory staged(out, "run");
  write_file(staged.path() / "summary.json", "{}");
  test::write_text(disk.path() / "filler", std::string(1 << 20, 'x'));  // as much as fits
  try {
    staged.commit();
    FAIL() << "committed without room for the manifest";
  } catch (const ExternalFailure& e) {
    EXPECT_EQ(std::string(e.what()),
              out.string() + "/.wmr-manifest.json: cannot write the file: No space left on device");
  }
  EXPECT_FALSE(fs::exists(out));
}

// A FIFO in the staging folder (wmr never makes one) blocked the commit for good, opened to
// hash it. It is refused at once, as what wmr does not write.
TEST(StagedDirectory, ACommitRefusesAFifoInsteadOfBlockingOnIt) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  StagedDirectory staged(out, "run");
  ASSERT_EQ(::mkfifo((staged.path() / "pipe").c_str(), 0600), 0);
  try {
    staged.commit();
    FAIL() << "committed a FIFO";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              out.string() +
                  "/pipe: cannot be listed in the output's manifest: it is not a regular file "
                  "that can be read");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(StagedDirectory, KnowsWhetherItWouldReplaceSomething) {
  test::TempDir tmp;
  StagedDirectory fresh(tmp / "run", "sweep");
  EXPECT_FALSE(fresh.would_replace());
  commit_output(tmp / "other");
  StagedDirectory again(tmp / "other", "sweep");
  EXPECT_TRUE(again.would_replace());
}

// A big file is written a chunk at a time with a check for Ctrl-C before each: here a reader
// at the end of a pipe asks to stop once it has the first chunk, and the writer stops within
// one more, of eight. The pipe holds far less than a chunk, so the writer cannot run ahead.
TEST(WriteFile, StopsBetweenChunks) {
  test::TempDir tmp;
  const fs::path pipe = tmp / "pipe";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  StopSource source;
  std::size_t received = 0;
  std::jthread reader([&] {
    const int fd = ::open(pipe.c_str(), O_RDONLY | O_CLOEXEC);
    std::vector<char> buffer(1 << 16);
    while (true) {
      // Exactly the first chunk, then the stop, then whatever else comes.
      const std::size_t want = received < kWriteChunkBytes
                                   ? std::min(buffer.size(), kWriteChunkBytes - received)
                                   : buffer.size();
      const ssize_t got = ::read(fd, buffer.data(), want);
      if (got <= 0) break;
      received += static_cast<std::size_t>(got);
      if (received == kWriteChunkBytes) source.request(SIGINT);
    }
    ::close(fd);
  });
  EXPECT_THROW(write_file(pipe, std::string(8 * kWriteChunkBytes, 'x'), source.token()),
               Interrupted);
  reader.join();
  EXPECT_GE(received, kWriteChunkBytes);
  EXPECT_LE(received, 2 * kWriteChunkBytes);
}

// Unstopped, a file of several chunks and a part is written whole; a stop asked before the
// first chunk writes nothing.
TEST(WriteFile, WritesEveryChunkAndNothingWhenStoppedBefore) {
  test::TempDir tmp;
  std::string content(3 * kWriteChunkBytes + 5, 'a');
  for (std::size_t i = 0; i < content.size(); i += 4093)
    content[i] = static_cast<char>('b' + i % 7);
  write_file(tmp / "big.csv", content);
  EXPECT_EQ(test::read_file(tmp / "big.csv"), content);
  StopSource source;
  source.request(SIGTERM);
  EXPECT_THROW(write_file(tmp / "stopped.csv", content, source.token()), Interrupted);
  EXPECT_FALSE(fs::exists(tmp / "stopped.csv"));
  EXPECT_THROW(write_file(tmp / "no/such/folder.csv", "x"), ExternalFailure);
}

// A process that holds the flock `operation` on the folder `dir` until release(): another
// commit or check, as the kernel sees it.
class LockHolder {
 public:
  LockHolder(const fs::path& dir, int operation) {
    int ready[2];
    if (::pipe(ready) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      const char byte = fd >= 0 && ::flock(fd, operation) == 0 ? 'y' : 'n';
      if (::write(ready[1], &byte, 1) == 1) {
        for (;;) ::pause();
      }
      ::_exit(1);
    }
    ::close(ready[1]);
    char byte = 0;
    locked_ = pid_ > 0 && ::read(ready[0], &byte, 1) == 1 && byte == 'y';
    ::close(ready[0]);
  }
  ~LockHolder() { release(); }
  LockHolder(const LockHolder&) = delete;
  LockHolder& operator=(const LockHolder&) = delete;
  bool locked() const { return locked_; }
  void release() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  bool locked_ = false;
};

// Whether `work`, which waits for the lock that `holder` holds, throws Interrupted within a
// second of a stop raised on `source` by this thread, not the one that waits. If it does not,
// the lock is let go, so that the test ends.
template <class Work>
bool a_stop_ends_the_wait(StopSource& source, LockHolder& holder, Work work) {
  auto done = std::async(std::launch::async, [&] {
    try {
      work();
    } catch (const Interrupted&) {
      return true;
    }
    return false;
  });
  EXPECT_EQ(done.wait_for(300ms), std::future_status::timeout) << "it did not wait for the lock";
  source.request(SIGTERM);
  if (done.wait_for(1s) == std::future_status::ready) return done.get();
  holder.release();
  done.wait();
  return false;
}

// The waits for the parent folder's lock ended on a stop only where the signal that raised it
// interrupted flock() in the waiting thread; with other threads alive (a render's, a sweep's
// workers) it may land on any. Here another process holds the lock and the stop is raised from
// another thread, with no signal at all: the check before the work and the commit each stop
// within a second. A commit told that the signal was taken already (after_interrupt) waits on.
TEST(StagedDirectory, AStopRaisedElsewhereEndsTheWaitForTheLock) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  commit_output(out, "old");
  {
    StopSource source;
    LockHolder commit(tmp.path(), LOCK_EX);
    ASSERT_TRUE(commit.locked());
    EXPECT_TRUE(a_stop_ends_the_wait(source, commit, [&] {
      StagedDirectory staged(out, "run", source.token());
    })) << "the check before the work went on waiting";
  }
  {
    StopSource source;
    StagedDirectory staged(out, "run", source.token());
    write_file(staged.path() / "summary.json", "new");
    LockHolder check(tmp.path(), LOCK_SH);
    ASSERT_TRUE(check.locked());
    EXPECT_TRUE(a_stop_ends_the_wait(source, check, [&] { staged.commit(); }))
        << "the commit went on waiting";
  }
  EXPECT_EQ(test::read_file(out / "summary.json"), "old");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"run"});

  StopSource source;
  StagedDirectory staged(out, "sweep", source.token());
  write_file(staged.path() / "summary.json", "kept after Ctrl-C");
  LockHolder check(tmp.path(), LOCK_SH);
  ASSERT_TRUE(check.locked());
  source.request(SIGINT);
  auto done = std::async(std::launch::async, [&] { staged.commit(true); });
  EXPECT_EQ(done.wait_for(300ms), std::future_status::timeout) << "it did not wait for the lock";
  check.release();
  ASSERT_EQ(done.wait_for(5s), std::future_status::ready);
  done.get();
  EXPECT_EQ(test::read_file(out / "summary.json"), "kept after Ctrl-C");
}

// The cleanup of a stale staging folder removed it with fs::remove_all, which goes into a
// mount point inside and empties another file system. A folder with a mount point anywhere
// inside is kept whole.
TEST(StagedDirectory, TheCleanupKeepsAStaleStagingFolderWithAMountPointInside) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  const std::string killed = leave_a_killed_run(out);
  ASSERT_FALSE(killed.empty());
  fs::create_directories(tmp / killed / "frames/deeper");
  const test::ScopedMount tmpfs("tmpfs", tmp / killed / "frames/deeper", "tmpfs", 0, "size=1m");
  if (!tmpfs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs: " << tmpfs.error();
  test::write_text(tmp / killed / "frames/deeper/theirs.txt", "not wmr's");
  { StagedDirectory next(out, "run"); }
  EXPECT_EQ(test::read_file(tmp / killed / "frames/deeper/theirs.txt"), "not wmr's");
  EXPECT_EQ(test::read_file(tmp / killed / "kinematic.csv"), "half");
  EXPECT_TRUE(fs::exists(tmp / killed / ".wmr-manifest.json"));
}

// The open of a FIFO waits for a reader, and its writes for one that reads: an earlier stop saw
// neither unless a signal interrupted the very thread that waited. A stop raised by another
// thread ends each within a second.
TEST(WriteFile, AStopRaisedElsewhereEndsTheWaitForAFifosReader) {
  test::TempDir tmp;
  const fs::path pipe = tmp / "pipe";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  for (const bool reader_opens : {false, true}) {
    SCOPED_TRACE(reader_opens ? "a reader that never reads" : "no reader");
    // A reader that has opened the FIFO but reads nothing, so that the writes fill it.
    const int reader = reader_opens ? ::open(pipe.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC) : -1;
    StopSource source;
    auto done = std::async(std::launch::async, [&] {
      try {
        write_file(pipe, std::string(4 * kWriteChunkBytes, 'x'), source.token());
      } catch (const Interrupted&) {
        return true;
      }
      return false;
    });
    EXPECT_EQ(done.wait_for(300ms), std::future_status::timeout);
    source.request(SIGTERM);
    const bool stopped = done.wait_for(1s) == std::future_status::ready;
    if (!stopped) {
      // Read what comes until the writer is done, so that the test ends.
      const int drain = reader >= 0 ? reader : ::open(pipe.c_str(), O_RDONLY | O_CLOEXEC);
      ::fcntl(drain, F_SETFL, 0);
      std::vector<char> buffer(1 << 16);
      while (::read(drain, buffer.data(), buffer.size()) > 0) {
      }
      if (drain != reader) ::close(drain);
    }
    EXPECT_TRUE(stopped && done.get()) << "the wait went on after the stop";
    if (reader >= 0) ::close(reader);
  }
}

// The cleanup looked for mount points on folders only: a file bind-mounted in a stale staging
// folder went unseen, the rest of the folder (its manifest too) was removed around it, and what
// was left could never be cleaned up. A mount point on a file keeps the folder whole, as one on
// a folder does.
TEST(StagedDirectory, TheCleanupKeepsAStaleStagingFolderWithAFileMountPointInside) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  const std::string killed = leave_a_killed_run(out);
  ASSERT_FALSE(killed.empty());
  test::write_text(tmp / "theirs.txt", "not wmr's");
  test::write_text(tmp / killed / "summary.json", "{}");
  const test::FileBindMount bind(tmp / "theirs.txt", tmp / killed / "kinematic.csv", tmp.path());
  if (!bind.mounted()) GTEST_SKIP() << "cannot bind-mount a file: " << bind.error();
  { StagedDirectory next(out, "run"); }
  EXPECT_EQ(test::read_file(tmp / killed / "kinematic.csv"), "not wmr's");
  EXPECT_TRUE(fs::exists(tmp / killed / "summary.json"));
  EXPECT_TRUE(fs::exists(tmp / killed / ".wmr-manifest.json"));
}

// A previous output with a file bind-mounted over one it lists (of the same content) passed the
// check, was swapped out, and could not be removed: the commit left it for good. A mount point
// on a listed file is refused like one on a folder, before any work.
TEST(StagedDirectory, RefusesAnOutputWithAFileMountPointInside) {
  test::TempDir tmp;
  const fs::path out = tmp / "out";
  commit_output(out);
  fs::copy_file(out / "kinematic.csv", tmp / "copy.csv");
  const test::FileBindMount bind(tmp / "copy.csv", out / "kinematic.csv", tmp.path());
  if (!bind.mounted()) GTEST_SKIP() << "cannot bind-mount a file: " << bind.error();
  EXPECT_EQ(replacement_refusal(out, "out"),
            "out: refusing to replace the output folder: kinematic.csv is a mount point");
  EXPECT_THROW(StagedDirectory(out, "run"), InputError);
  EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"copy.csv", "out"}));
}

// The frames plugin links its own copy of this code, whose list of staging folders is empty, so
// its messages named the staging folder (`out.wmr-tmp-<pid>-<n>/.../frame_00003.png.partial`).
// A staging folder made elsewhere (here by a child process) is known by its name and manifest,
// and named as the user gave its output; the shortened names of long outputs too.
TEST(StagedDirectory, NamesAFileInAStagingFolderMadeElsewhereAsTheUserWillFindIt) {
  std::vector<std::string> names = long_names();
  names.emplace_back("run");
  for (const std::string& name : names) {
    SCOPED_TRACE(std::to_string(name.size()) + " bytes: " + name.substr(0, 3));
    test::TempDir tmp;
    const fs::path out = tmp / name;
    const std::string killed = leave_a_killed_run(out);
    ASSERT_FALSE(killed.empty());
    EXPECT_EQ(shown_output_path(tmp / killed / "kinematic/frame_00003.png.partial"),
              shown(out.string() + "/kinematic/frame_00003.png", 200));
    EXPECT_EQ(shown_output_path(tmp / killed), shown((tmp / killed).string(), 200));
  }
  // Without its manifest, a staging-named folder is not taken for one; without the path in the
  // manifest, it is named by the final name its own name holds.
  test::TempDir tmp;
  fs::create_directories(tmp / "out.wmr-tmp-4000000-0");
  EXPECT_EQ(shown_output_path(tmp / "out.wmr-tmp-4000000-0/a.csv"),
            (tmp / "out.wmr-tmp-4000000-0/a.csv").string());
  test::write_text(tmp / "out.wmr-tmp-4000000-0/.wmr-manifest.json",
                   R"({"wmr_output": 1, "command": "run", "state": "staging", "entries": []})");
  EXPECT_EQ(shown_output_path(tmp / "out.wmr-tmp-4000000-0/a.csv"), (tmp / "out/a.csv").string());
}

// A 256-byte final name (past NAME_MAX) was refused only at the commit, after all the work
// ("File name too long"). Every name in the path is checked when the staging folder is made.
TEST(StagedDirectory, RefusesANamePastNameMaxBeforeTheWork) {
  test::TempDir tmp;
  for (const fs::path& out : {tmp / std::string(256, 'n'), tmp / std::string(300, 'n') / "out"}) {
    try {
      StagedDirectory staged(out, "run");
      FAIL() << "took a name of more than 255 bytes";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("the limit is 255"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(fs::is_empty(tmp.path()));
  EXPECT_NO_THROW(StagedDirectory(tmp / std::string(255, 'n'), "run"));
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

TEST(ContentHasher, HashesPiecesOfAnySizeAsTheFileOfTheirBytes) {
  test::TempDir tmp;
  std::string bytes;
  for (int i = 0; i < 41; ++i) bytes += static_cast<char>(i * 37 + 11);
  for (std::size_t length = 0; length <= bytes.size(); ++length) {
    const std::string text = bytes.substr(0, length);
    const fs::path file = tmp / ("bytes_" + std::to_string(length));
    std::ofstream(file, std::ios::binary) << text;
    const std::optional<std::string> whole = folder_ops::content_hash(file, nullptr);
    ASSERT_TRUE(whole);
    for (std::size_t cut = 0; cut <= length; ++cut) {
      for (std::size_t second = cut; second <= length; second += 3) {
        folder_ops::ContentHasher hasher;
        hasher.add(std::string_view(text).substr(0, cut));
        hasher.add(std::string_view(text).substr(cut, second - cut));
        hasher.add(std::string_view(text).substr(second));
        EXPECT_EQ(hasher.finish(), *whole) << length << " cut at " << cut << ", " << second;
      }
    }
  }
}

// The manifest takes the hash FileWriter worked out while writing only for a file that is
// still as it was written; what another writer changed is read again.
TEST(StagedDirectory, TheManifestHashesWhatTheFilesHoldAtTheCommit) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  {
    StagedDirectory staged(out, "run");
    write_file(staged.path() / "kept.csv", std::string(100'000, 'k'));
    write_file(staged.path() / "grown.csv", "t,x\n");
    std::ofstream(staged.path() / "grown.csv", std::ios::app) << "0,0\n";
    fs::create_directory(staged.path() / "sub.partial");
    write_file(staged.path() / "sub.partial/moved.csv", "moved with its folder\n");
    fs::rename(staged.path() / "sub.partial", staged.path() / "sub");
    staged.commit();
  }
  const nlohmann::json manifest = nlohmann::json::parse(test::read_file(out / kManifestName));
  std::size_t files = 0;
  for (const nlohmann::json& entry : manifest.at("entries")) {
    if (entry.at("type") != "file") continue;
    ++files;
    const std::string path = entry.at("path");
    EXPECT_EQ(entry.at("hash"), *folder_ops::content_hash(out / path, nullptr)) << path;
  }
  EXPECT_EQ(files, 3u);
  // And so a run into it replaces it, as a previous output of wmr's.
  EXPECT_EQ(replacement_refusal(out, "run"), "");
}

}  // namespace
}  // namespace wmr
