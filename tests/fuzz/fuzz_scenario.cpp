// libFuzzer target: see fuzz_targets.hpp.
#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wmr::fuzz::scenario(data, size);
  return 0;
}
