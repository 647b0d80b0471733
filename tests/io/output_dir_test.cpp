#include "io/output_dir.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(StagedDirectory, AppearsOnlyOnCommit) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  {
    StagedDirectory staged(out);
    write_file(staged.path() / "summary.json", "{}\n");
    EXPECT_FALSE(fs::exists(out));
    staged.commit();
  }
  EXPECT_EQ(test::read_file(out / "summary.json"), "{}\n");
  EXPECT_EQ(entries(tmp.path()), 1u);  // no staging folder left beside it
}

TEST(StagedDirectory, UncommittedLeavesNothing) {
  test::TempDir tmp;
  {
    StagedDirectory staged(tmp / "run");
    write_file(staged.path() / "half.csv", "t,x\n");
  }
  EXPECT_EQ(entries(tmp.path()), 0u);
}

TEST(StagedDirectory, ReplacesAPreviousOutputWhole) {
  test::TempDir tmp;
  const fs::path out = tmp / "run";
  fs::create_directories(out);
  test::write_text(out / "summary.json", "old");
  test::write_text(out / "stale.csv", "old");
  StagedDirectory staged(out);
  write_file(staged.path() / "summary.json", "new");
  staged.commit();
  EXPECT_EQ(test::read_file(out / "summary.json"), "new");
  EXPECT_FALSE(fs::exists(out / "stale.csv"));
  EXPECT_EQ(entries(tmp.path()), 1u);
}

TEST(StagedDirectory, RefusesToReplaceSomethingElse) {
  test::TempDir tmp;
  test::write_text(tmp / "notes.txt", "mine");
  EXPECT_THROW(StagedDirectory{tmp.path()}, InputError);
  EXPECT_THROW(StagedDirectory{tmp / "notes.txt"}, InputError);
  EXPECT_EQ(test::read_file(tmp / "notes.txt"), "mine");
}

}  // namespace
}  // namespace wmr
