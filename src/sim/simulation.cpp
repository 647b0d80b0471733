#include "sim/simulation.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/stop.hpp"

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

std::optional<std::string> run_loop(const Trajectory& trajectory, Controller& controller,
                                    const CommandSettings& command_settings, Plant& plant,
                                    const Pose2& initial_pose, const SimulationTiming& timing,
                                    RowSink& sink, const StopToken& stop,
                                    const Progress& progress) {
  const std::size_t steps = step_count(timing);
  const std::vector<std::string> extra_names = plant.extra_channel_names();
  std::vector<double> extras(extra_names.size());
  const bool observes = controller.observes_plant();
  CommandStage stage(command_settings, timing.dt);
  plant.reset(initial_pose);
  controller.reset();
  for (std::size_t k = 0; k <= steps; ++k) {
    // t_k from k, not by accumulation, so late rows carry no summed rounding error.
    const double t = static_cast<double>(k) * timing.dt;
    stop.throw_if_stopped();
    const Pose2 pose = plant.pose();
    const Pose2 feedback = plant.feedback_pose();
    if (!finite(pose) || !finite(feedback)) {
      return fault_message("the plant's pose became non-finite", k, t);
    }
    if (const std::optional<std::string> fault = plant.fault()) {
      return fault_message(fault->c_str(), k, t);
    }
    // Read before the controller decides, for one that observes them: the plant does not
    // change in between, so the log's values are the same.
    if (!extras.empty()) plant.extra_channels(extras);
    if (observes) {
      controller.observe({plant.name(), extra_names, extras, plant.wheel_angles()});
    }
    const ReferenceSample reference = trajectory.at(t);
    const ControlCommand command =
        stage.command(controller.decide(t, feedback, reference), feedback, reference);
    if (!finite(command)) {
      return fault_message("the controller produced a non-finite command", k, t);
    }
    sink.row({t, pose, reference, command}, extras, plant);
    if (k == steps) break;
    plant.apply(command.wheels);
    plant.advance(timing.dt);
    progress.advance();
  }
  return std::nullopt;
}

namespace {

// Keeps every row, as RunLog wants them.
class LogSink final : public RowSink {
 public:
  LogSink(RunLog& log, bool record_snapshots) : log_(log), record_snapshots_(record_snapshots) {}
  void row(const LogRow& row, std::span<const double> extras, const Plant& plant) override {
    log_.rows.push_back(row);
    log_.extras.insert(log_.extras.end(), extras.begin(), extras.end());
    if (record_snapshots_) log_.snapshots.push_back(plant.snapshot());
  }

 private:
  RunLog& log_;
  bool record_snapshots_;
};

}  // namespace

RunLog simulate(const Trajectory& trajectory, Controller& controller,
                const CommandSettings& command, Plant& plant, const Pose2& initial_pose,
                const SimulationTiming& timing, bool record_snapshots, const StopToken& stop,
                const Progress& progress) {
  const std::size_t steps = step_count(timing);
  RunLog log;
  log.plant = std::string(plant.name());
  log.extra_names = plant.extra_channel_names();
  log.rows.reserve(steps + 1);
  log.extras.reserve((steps + 1) * log.extra_names.size());
  LogSink sink(log, record_snapshots);
  log.failure =
      run_loop(trajectory, controller, command, plant, initial_pose, timing, sink, stop, progress);
  return log;
}

}  // namespace wmr
