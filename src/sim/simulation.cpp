#include "sim/simulation.hpp"

#include <cmath>
#include <sstream>

namespace wmr {

namespace {

bool finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

bool finite(const ControlCommand& c) {
  return std::isfinite(c.wheels.right) && std::isfinite(c.wheels.left) &&
         std::isfinite(c.errors.e_l) && std::isfinite(c.errors.e_theta);
}

std::string fault_message(const char* what, std::size_t step, double t) {
  std::ostringstream out;
  out << what << " at step " << step << " (t = " << t << " s)";
  return out.str();
}

}  // namespace

std::size_t step_count(const SimulationTiming& timing) {
  return static_cast<std::size_t>(std::llround(timing.duration / timing.dt));
}

RunLog simulate(const Trajectory& trajectory, Controller& controller, Plant& plant,
                const Pose2& initial_pose, const SimulationTiming& timing, bool record_snapshots) {
  const std::size_t steps = step_count(timing);
  RunLog log;
  log.plant = std::string(plant.name());
  log.extra_names = plant.extra_channel_names();
  const std::size_t extra_width = log.extra_names.size();
  log.rows.reserve(steps + 1);
  log.extras.reserve((steps + 1) * extra_width);

  plant.reset(initial_pose);
  controller.reset();
  for (std::size_t k = 0; k <= steps; ++k) {
    // t_k from k, not by accumulation, so late rows carry no summed rounding error.
    const double t = static_cast<double>(k) * timing.dt;
    const Pose2 pose = plant.pose();
    const Pose2 feedback = plant.feedback_pose();
    if (!finite(pose) || !finite(feedback)) {
      log.failure = fault_message("the plant's pose became non-finite", k, t);
      break;
    }
    if (const std::optional<std::string> fault = plant.fault()) {
      log.failure = fault_message(fault->c_str(), k, t);
      break;
    }
    const ReferenceSample reference = trajectory.at(t);
    const ControlCommand command = controller.step(t, feedback, reference);
    if (!finite(command)) {
      log.failure = fault_message("the controller produced a non-finite command", k, t);
      break;
    }
    log.rows.push_back({t, pose, reference, command});
    if (record_snapshots) log.snapshots.push_back(plant.snapshot());
    if (extra_width > 0) {
      log.extras.resize(log.extras.size() + extra_width);
      plant.extra_channels({log.extras.data() + k * extra_width, extra_width});
    }
    if (k == steps) break;
    plant.apply(command.wheels);
    plant.advance(timing.dt);
  }
  return log;
}

}  // namespace wmr
