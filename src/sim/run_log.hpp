#pragma once

#include <algorithm>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.hpp"
#include "core/types.hpp"
#include "plant/plant.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// One controller period: the state measured at t_k and the command held over [t_k, t_k + dt).
struct LogRow {
  double t = 0.0;  // [s]
  Pose2 pose;
  ReferenceSample reference;
  ControlCommand command;
};

/// Everything one run of one plant produced.
struct RunLog {
  std::string plant;  // the plant's name()
  std::vector<LogRow> rows;
  std::vector<std::string> extra_names;  // plant-specific channels, one column each
  std::vector<double> extras;            // rows.size() * extra_names.size(), row-major
  std::vector<RobotSnapshot> snapshots;  // one per row when recorded (for rendering), else empty
  // Set when the run stopped early on a fault (non-finite state, or a plant's fault()); `rows` ends
  // at the last good step.
  std::optional<std::string> failure;

  /// The column of the extra channel `name`, or extra_names.size() when the plant has none.
  std::size_t extra_column(std::string_view name) const {
    return static_cast<std::size_t>(std::find(extra_names.begin(), extra_names.end(), name) -
                                    extra_names.begin());
  }

  std::span<const double> extras_of(std::size_t row) const {
    const std::size_t width = extra_names.size();
    return {extras.data() + row * width, width};
  }
};

}  // namespace wmr
