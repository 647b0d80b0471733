#pragma once

#include <cstddef>
#include <string>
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

}  // namespace wmr
