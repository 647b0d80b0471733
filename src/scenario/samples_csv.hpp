#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "trajectory/trajectory.hpp"

namespace wmr {

/// The largest samples file accepted, in rows and in bytes.
inline constexpr std::size_t kMaxSampleRows = 1'000'000;
inline constexpr std::uintmax_t kMaxSampleBytes = 64u << 20;

/// Parses a samples CSV: a header `t,x,y`, then one row of three finite numbers per sample,
/// with strictly increasing t and at least two rows. `display_name` prefixes error messages
/// (`file.csv:12: x: expected a number, got "abc"`). Throws InputError.
SamplesParams parse_samples_csv(std::string_view text, const std::string& display_name);

/// Reads and parses a samples CSV file.
SamplesParams read_samples_csv(const std::filesystem::path& file);

}  // namespace wmr
