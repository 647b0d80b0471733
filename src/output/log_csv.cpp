#include "output/log_csv.hpp"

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

std::string log_to_csv(const RunLog& log, const std::vector<double>& cross_track,
                       const StopToken& stop) {
  std::string out;
  // About 20 numbers of up to 24 characters per row.
  out.reserve((log.rows.size() + 1) * 24 * (common_log_columns().size() + log.extra_names.size()));
  auto header = [&](const std::vector<std::string>& names) {
    for (const std::string& name : names) {
      if (!out.empty()) out += ',';
      out += name;
    }
  };
  header(common_log_columns());
  header(log.extra_names);
  out += '\n';
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    // A million rows take a second or two to format; Ctrl-C is honoured between blocks.
    if (i % 4096 == 0) stop.throw_if_stopped();
    const LogRow& row = log.rows[i];
    const ControlCommand& c = row.command;
    const double values[] = {row.t,
                             row.pose.x,
                             row.pose.y,
                             row.pose.theta,
                             row.reference.position.x(),
                             row.reference.position.y(),
                             c.errors.e_l,
                             c.errors.e_theta,
                             c.wheels.right,
                             c.wheels.left,
                             c.twist.linear,
                             c.twist.angular,
                             row.reference.velocity.x(),
                             row.reference.velocity.y(),
                             c.errors.distance,
                             cross_track[i],
                             c.limit_scale};
    bool first = true;
    for (const double v : values) {
      if (!first) out += ',';
      first = false;
      append_number(out, v);
    }
    out += c.limited() ? ",1" : ",0";
    out += c.guard_cos ? ",1" : ",0";
    out += c.guard_distance ? ",1" : ",0";
    for (const double v : log.extras_of(i)) {
      out += ',';
      append_number(out, v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace wmr
