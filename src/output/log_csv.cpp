#include "output/log_csv.hpp"

#include <span>

#include "core/format.hpp"
#include "core/stop.hpp"

namespace wmr {

const std::vector<std::string>& common_log_columns() {
  static const std::vector<std::string> kColumns = {
      "t",        "x",           "y",           "theta",   "x_ref",     "y_ref",         "e_l",
      "e_theta",  "omega_r",     "omega_l",     "v",       "w",         "vx_ref",        "vy_ref",
      "distance", "cross_track", "limit_scale", "limited", "guard_cos", "guard_distance"};
  return kColumns;
}

void log_row_values(const RunLog& log, const std::vector<double>& cross_track, std::size_t row,
                    std::vector<double>& values) {
  const LogRow& r = log.rows[row];
  const ControlCommand& c = r.command;
  const auto flag = [](bool set) { return set ? 1.0 : 0.0; };
  values.assign({r.t,
                 r.pose.x,
                 r.pose.y,
                 r.pose.theta,
                 r.reference.position.x(),
                 r.reference.position.y(),
                 c.errors.e_l,
                 c.errors.e_theta,
                 c.wheels.right,
                 c.wheels.left,
                 c.twist.linear,
                 c.twist.angular,
                 r.reference.velocity.x(),
                 r.reference.velocity.y(),
                 c.errors.distance,
                 cross_track[row],
                 c.limit_scale,
                 flag(c.limited()),
                 flag(c.guard_cos),
                 flag(c.guard_distance)});
  const std::span<const double> extras = log.extras_of(row);
  values.insert(values.end(), extras.begin(), extras.end());
}

void log_csv_blocks(const RunLog& log, const std::vector<double>& cross_track,
                    const std::function<void(std::string_view)>& sink, const StopToken& stop) {
  std::string block;
  // A block ends after the row that reaches kCsvBlockBytes: room for it and one more row of
  // up to 25 characters a number.
  const std::size_t columns = common_log_columns().size() + log.extra_names.size();
  block.reserve(kCsvBlockBytes + 25 * columns + 1);
  const auto header = [&](const std::vector<std::string>& names) {
    for (const std::string& name : names) {
      if (!block.empty()) block += ',';
      block += name;
    }
  };
  header(common_log_columns());
  header(log.extra_names);
  block += '\n';
  std::vector<double> values;
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    // A million rows take a second or two to format; Ctrl-C is honoured between blocks.
    if (i % 4096 == 0) stop.throw_if_stopped();
    log_row_values(log, cross_track, i, values);
    bool first = true;
    // The flags, 0.0 or 1.0, print as 0 and 1.
    for (const double v : values) {
      if (!first) block += ',';
      first = false;
      append_number(block, v);
    }
    block += '\n';
    if (block.size() >= kCsvBlockBytes) {
      sink(block);
      block.clear();
    }
  }
  if (!block.empty()) sink(block);
}

std::string log_to_csv(const RunLog& log, const std::vector<double>& cross_track,
                       const StopToken& stop) {
  std::string out;
  log_csv_blocks(
      log, cross_track, [&](std::string_view block) { out += block; }, stop);
  return out;
}

}  // namespace wmr
