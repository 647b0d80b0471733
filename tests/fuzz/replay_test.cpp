// Runs every seed of tests/fuzz/corpus/ and every input that once crashed a fuzz target
// (tests/fuzz/regressions/) through the targets' bodies, in the normal suite and under its
// sanitizers: each must end in success or InputError, and keep the parsers' promises.
#include <gtest/gtest.h>

#include <vector>

#include "fuzz/fuzz_targets.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

std::size_t replay(const std::string& target, void (*body)(const std::uint8_t*, std::size_t)) {
  std::size_t inputs = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = test::source_dir() / "tests/fuzz" / kind / target;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && e.path().filename() != ".keep") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      const std::string bytes = test::read_file(file);
      SCOPED_TRACE(file.string());
      EXPECT_NO_THROW(body(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      ++inputs;
    }
  }
  return inputs;
}

TEST(FuzzReplay, Scenario) { EXPECT_GE(replay("scenario", fuzz::scenario), 10u); }
TEST(FuzzReplay, SamplesCsv) { EXPECT_GE(replay("samples_csv", fuzz::samples_csv), 5u); }
TEST(FuzzReplay, Urdf) { EXPECT_GE(replay("urdf", fuzz::urdf), 5u); }

}  // namespace
}  // namespace wmr
