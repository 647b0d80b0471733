#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// The full path of an executable on PATH, if there is one.
std::optional<std::filesystem::path> find_program(std::string_view name);

/// Runs `argv` (argv[0] looked up on PATH) in `working_dir`, with its output and errors in
/// `log_file`, and waits. Returns its exit status, or -1 if it could not start or was killed
/// by a signal. When Ctrl-C or SIGTERM interrupts the wait (see core/interrupt.hpp), the
/// program is sent SIGTERM and waited for; the caller then sees the interrupt flag raised.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                const std::filesystem::path& log_file);

}  // namespace wmr
