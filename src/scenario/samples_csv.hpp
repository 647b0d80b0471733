#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "trajectory/trajectory.hpp"

namespace wmr {

/// The largest samples file accepted, in rows, columns and bytes.
inline constexpr std::size_t kMaxSampleRows = 1'000'000;
inline constexpr std::size_t kMaxSampleColumns = 64;
inline constexpr std::uintmax_t kMaxSampleBytes = 64u << 20;

/// How a file of points without a t column is timed (trajectory.speed and trajectory.closed).
struct PathTiming {
  std::optional<double> speed = {};  // [m/s], constant along the polyline; only without t
  bool closed = false;               // the last point joins the first (only without a t column)
};

/// Parses a samples CSV. The first line that is not blank is the header, naming the columns in
/// any order: `t` (or `t_s`, `time`), `x` (or `x_m`) and `y` (or `y_m`); other columns are read
/// past. The header may stand in a comment (`# x_m,y_m,w_tr_right_m`, as track databases write it);
/// other lines that start with `#` are comments. Each row holds as many cells as the header,
/// the t, x and y ones finite numbers, t strictly increasing, at least two rows. A file without
/// a t column needs `timing.speed`: the samples are then timed by arc length. `display_name`
/// prefixes error messages (`file.csv:12: x: expected a number, got "abc"`). Throws InputError.
SamplesParams parse_samples_csv(std::string_view text, const std::string& display_name,
                                const PathTiming& timing = {});

/// Reads and parses a samples CSV file.
SamplesParams read_samples_csv(const std::filesystem::path& file, const PathTiming& timing = {});

}  // namespace wmr
