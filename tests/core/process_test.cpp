#include "core/process.hpp"

#include <gtest/gtest.h>

#include <csignal>

#include "test_support.hpp"

namespace wmr {
namespace {

TEST(RunProgram, ReturnsTheExitStatus) {
  test::TempDir dir;
  EXPECT_EQ(run_program({"true"}, dir.path(), dir / "log"), 0);
  EXPECT_EQ(run_program({"false"}, dir.path(), dir / "log"), 1);
  EXPECT_EQ(run_program({"wmr-no-such-program"}, dir.path(), dir / "log"), -1);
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

}  // namespace
}  // namespace wmr
