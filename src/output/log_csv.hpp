#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/stop.hpp"
#include "sim/run_log.hpp"

namespace wmr {

/// The leading columns every plant's log shares, in order.
const std::vector<std::string>& common_log_columns();

/// Row `row` of the log in the columns' order: the common columns, then the plant's extra
/// channels; flags are 0 or 1. `cross_track` holds one distance [m] per row. The CSV file and
/// the Python module's arrays both read their values from here.
void log_row_values(const RunLog& log, const std::vector<double>& cross_track, std::size_t row,
                    std::vector<double>& values);

/// The log as CSV text: the common columns, then the plant's extra channels. `cross_track`
/// holds one distance [m] per row. Numbers are shortest round-trip doubles; flags are 0 or 1.
std::string log_to_csv(const RunLog& log, const std::vector<double>& cross_track,
                       const StopToken& stop = {});

/// About how much of that text log_csv_blocks hands over at a time [bytes].
inline constexpr std::size_t kCsvBlockBytes = std::size_t{64} << 10;

/// The same text handed to `sink` in blocks of whole rows of about kCsvBlockBytes, so that it
/// need never be held whole (a million-row log's is 321 MB), nor its pages touched more than
/// once; checks `stop` between blocks of rows.
void log_csv_blocks(const RunLog& log, const std::vector<double>& cross_track,
                    const std::function<void(std::string_view)>& sink, const StopToken& stop = {});

}  // namespace wmr
