#include "output/robot_report.hpp"

#include <cmath>
#include <stdexcept>

#include "core/format.hpp"
#include "core/text.hpp"
#include "model/static_load.hpp"
#include "output/param_json.hpp"
#include "plant/motor_params.hpp"

namespace wmr {

namespace {

nlohmann::json wheel_json(const RobotDescription& robot, std::size_t joint) {
  const JointDescription& j = robot.joints[joint];
  const LinkDescription& wheel = robot.links[*robot.link_index(j.child)];
  return {{"joint", j.name},
          {"link", wheel.name},
          {"y", json_number(j.origin.translation().y())},
          {"mass", json_number(wheel.mass)},
          {"axle_inertia", json_number(axle_inertia(robot, joint))},
          {"urdf_effort", j.effort > 0.0 ? nlohmann::json(j.effort) : nlohmann::json(nullptr)},
          {"damping", j.damping},
          {"friction", j.friction}};
}

// The load on a drive wheel at rest and the grip limit, or why they cannot be predicted.
nlohmann::json grip_json(const Scenario& scenario) {
  const RobotDescription& robot = *scenario.model;
  nlohmann::json out = nlohmann::json::object();
  try {
    out["drive_wheel_load"] =
        json_number(static_drive_wheel_load(robot, scenario.physics.gravity));  // [N]
    out["weight"] = json_number(robot.total_mass() * scenario.physics.gravity);
    // 0 where the balances fix the wheels' load; else the points that leave it open.
    out["indeterminate_supports"] = indeterminate_drive_supports(robot);
    const double effort =
        scenario.physics.wheel_effort.value_or(robot.joints[robot.drive.left_joint].effort);
    out["grip_limit_friction"] =
        effort > 0.0 ? json_number(grip_limit_friction(robot, scenario.physics.gravity, effort))
                     : nlohmann::json(nullptr);
  } catch (const std::logic_error& e) {
    out["unpredicted"] = e.what();
  }
  return out;
}

// The drive wheels' motor law as both engines apply it (physics.motor).
nlohmann::json motor_json(const Scenario& scenario) {
  const RobotDescription& robot = *scenario.model;
  const MotorParams& motor = scenario.physics.motor;
  const double gain = servo_gain(robot, motor);  // [N m s/rad]
  return {{"servo_gain", json_number(gain)},
          {"servo_time_constant", json_number(gripping_inertia(robot, motor) / gain)},
          {"stall_torque", motor.stall_torque ? nlohmann::json(*motor.stall_torque) : nullptr},
          {"no_load_speed", motor.no_load_speed ? nlohmann::json(*motor.no_load_speed) : nullptr},
          {"reflected_inertia", json_number(motor.reflected_inertia())},
          {"rolling_resistance", json_number(motor.rolling_resistance)}};
}

// A figure of the report with its unit, or "-" where it has none.
std::string figure(const nlohmann::json& value, const char* unit) {
  return value.is_number() ? format_significant(value.get<double>(), 4) + unit : std::string("-");
}

// The text report's line on the wheel servo and the motor's extras (motor_json's block).
std::string motor_line(const nlohmann::json& motor) {
  std::string line = "  wheel servo:  " + figure(motor["servo_gain"], " N m s/rad") +
                     ", a time constant of " + figure(motor["servo_time_constant"], " s") +
                     " on a gripping wheel";
  if (motor["stall_torque"].is_number() && motor["no_load_speed"].is_number()) {
    line += "; DC line " + figure(motor["stall_torque"], " N m") + " at stall, " +
            figure(motor["no_load_speed"], " rad/s") + " at no load";
  }
  if (motor["reflected_inertia"].is_number() && motor["reflected_inertia"].get<double>() > 0.0) {
    line += "; rotor " + figure(motor["reflected_inertia"], " kg m^2") + " at the wheel";
  }
  if (motor["rolling_resistance"].is_number() && motor["rolling_resistance"].get<double>() > 0.0) {
    line += "; rolling resistance " + figure(motor["rolling_resistance"], "");
  }
  return line + "\n";
}

}  // namespace

nlohmann::json robot_report_json(const Scenario& scenario) {
  const RobotDescription& robot = *scenario.model;
  nlohmann::json merged = nlohmann::json::array();
  for (const MergedLink& m : robot.merged) {
    merged.push_back({{"link", m.name}, {"into", m.into}, {"mass", m.mass}});
  }
  nlohmann::json others = nlohmann::json::array();
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    if (j == robot.drive.left_joint || j == robot.drive.right_joint) continue;
    others.push_back({{"joint", robot.joints[j].name},
                      {"link", robot.joints[j].child},
                      {"welded", robot.joints[j].type == JointDescription::Type::kFixed}});
  }
  const std::optional<double>& given = scenario.physics.wheel_effort;
  const double urdf_effort = robot.joints[robot.drive.left_joint].effort;
  nlohmann::json effort = {
      {"value", given
                    ? nlohmann::json(*given)
                    : (urdf_effort > 0.0 ? nlohmann::json(urdf_effort) : nlohmann::json(nullptr))},
      {"from", given ? "physics.wheel_effort" : (urdf_effort > 0.0 ? "urdf" : "nowhere")}};
  return {{"name", robot.name},
          {"model", robot.source.string()},
          {"chassis", robot.links.front().name},
          {"total_mass", json_number(robot.total_mass())},
          {"merged", std::move(merged)},
          {"left_wheel", wheel_json(robot, robot.drive.left_joint)},
          {"right_wheel", wheel_json(robot, robot.drive.right_joint)},
          {"wheel_radius", json_number(robot.drive.wheel_radius)},
          {"track_width", json_number(robot.drive.track_width)},
          {"other_links", std::move(others)},
          {"wheel_effort", std::move(effort)},
          {"motor", motor_json(scenario)},
          {"at_rest", grip_json(scenario)},
          {"notes", robot.notes},
          {"drawing_notes", robot.drawing_notes}};
}

std::string robot_report_text(const Scenario& scenario) {
  const RobotDescription& robot = *scenario.model;
  const nlohmann::json report = robot_report_json(scenario);
  std::string out =
      "robot \"" + shown(robot.name) + "\" from " + shown(robot.source.string(), 200) + "\n";
  out += "  chassis:      " + shown(robot.links.front().name) + " (the robot " +
         figure(report["total_mass"], " kg") + " in all)\n";
  if (!robot.merged.empty()) {
    std::string list;
    for (const MergedLink& m : robot.merged) {
      list += (list.empty() ? "" : ", ") + shown(m.name) + " into " + shown(m.into) + " (" +
              (m.mass > 0.0 ? format_significant(m.mass, 4) + " kg" : std::string("a frame")) + ")";
    }
    out += "  merged:       " + list + "\n";
  }
  for (const char* side : {"left_wheel", "right_wheel"}) {
    const nlohmann::json& w = report[side];
    out += std::string("  ") + (side[0] == 'l' ? "left wheel:   " : "right wheel:  ") +
           shown(w["joint"].get<std::string>()) + " -> " + shown(w["link"].get<std::string>()) +
           " at y = " + figure(w["y"], " m") + ", " + figure(w["mass"], " kg") + ", " +
           figure(w["axle_inertia"], " kg m^2") + " about its axle\n";
  }
  out += "  r, b:         " + figure(report["wheel_radius"], " m") + ", " +
         figure(report["track_width"], " m") + "\n";
  std::string others;
  for (const auto& o : report["other_links"]) {
    others += (others.empty() ? "" : ", ") + shown(o["link"].get<std::string>()) +
              (o["welded"].get<bool>() ? " (welded by " : " (") +
              shown(o["joint"].get<std::string>()) + ")";
  }
  out += "  other links:  " + (others.empty() ? std::string("none") : others) + "\n";
  const nlohmann::json& effort = report["wheel_effort"];
  out += "  wheel effort: " +
         (effort["value"].is_number()
              ? figure(effort["value"], " N m") + " (" + effort["from"].get<std::string>() + ")"
              : std::string("none in the URDF: the physics plants need physics.wheel_effort")) +
         "\n";
  out += motor_line(report["motor"]);
  const nlohmann::json& rest = report["at_rest"];
  if (rest.contains("unpredicted")) {
    out += "  at rest:      no prediction (" + rest["unpredicted"].get<std::string>() + ")\n";
  } else {
    out += "  at rest:      " + figure(rest["drive_wheel_load"], " N") +
           " on the lighter-loaded drive wheel of " + figure(rest["weight"], " N") +
           (rest["grip_limit_friction"].is_number()
                ? "; it slides under full torque below friction " +
                      figure(rest["grip_limit_friction"], "")
                : std::string("; no torque limit, no grip limit")) +
           "\n";
    if (rest["indeterminate_supports"].get<std::size_t>() > 0) {
      out += "                (as on equal springs: on its " +
             std::to_string(rest["indeterminate_supports"].get<std::size_t>()) +
             " points the balances leave the wheels' load open, and each engine decides it)\n";
    }
  }
  nlohmann::json parameters = nlohmann::json::object();
  JsonParams writer(parameters);
  Scenario::fields(scenario, writer);
  std::apply(
      [&](const auto&... own) {
        const auto line = [&](const auto& settings) {
          const std::string name(std::decay_t<decltype(settings)>::kName);
          out += "  " + name + ": " + parameters[name].dump() + "\n";
        };
        (line(own), ...);
      },
      scenario.plants);
  out += "  physics: dt " + figure(parameters["physics"]["dt"], " s") + ", friction " +
         figure(parameters["physics"]["friction"], "") + ", caster_friction " +
         figure(parameters["physics"]["caster_friction"], "") + "\n";
  for (const std::string& note : robot.notes) out += "  note: " + note + "\n";
  for (const std::string& note : robot.drawing_notes) out += "  note: " + note + "\n";
  return out;
}

}  // namespace wmr
