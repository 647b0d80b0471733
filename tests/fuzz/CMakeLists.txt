# libFuzzer targets (clang only): the `fuzz` preset builds them with ASan and UBSan, and
# scripts/fuzz.sh runs each for a fixed number of inputs from tests/fuzz/corpus/.
foreach(target scenario samples_csv urdf)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE
                             WMR_FUZZ_BASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(fuzz_${target} PRIVATE wmr_core wmr_warnings)
endforeach()
