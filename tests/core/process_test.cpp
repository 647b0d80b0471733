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

// What is written into the pipe is what the program reads: tee copies it to a file.
TEST(PipedProgram, FeedsItsInputAndReturnsTheStatus) {
  test::TempDir dir;
  PipedProgram tee({"tee", "copy"}, dir.path(), dir / "log");
  const std::string text(100000, 'x');
  EXPECT_TRUE(tee.write(text.data(), text.size()));
  EXPECT_EQ(tee.finish(), 0);
  EXPECT_EQ(test::read_file(dir / "copy"), text);
  EXPECT_THROW(PipedProgram({"wmr-no-such-program"}, dir.path(), dir / "log"), std::runtime_error);
}

// A program that ends without reading: the write fails instead of SIGPIPE ending the test.
TEST(PipedProgram, AWriteToAProgramThatEndedFailsQuietly) {
  test::TempDir dir;
  PipedProgram gone({"true"}, dir.path(), dir / "log");
  const std::string block(1 << 20, 'x');  // larger than a pipe's buffer
  bool written = true;
  for (int i = 0; i < 8 && written; ++i) written = gone.write(block.data(), block.size());
  EXPECT_FALSE(written);
  EXPECT_EQ(gone.finish(), 0);
}

}  // namespace
}  // namespace wmr
