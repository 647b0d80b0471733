#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "core/types.hpp"
#include "python/interrupts.hpp"

namespace wmr {

/// The reference at one instant as a Python controller sees it (wmr.Reference).
struct PythonReference {
  double x = 0.0, y = 0.0;    // [m], the carrot's position
  double vx = 0.0, vy = 0.0;  // [m/s]
  double ax = 0.0, ay = 0.0;  // [m/s^2]
};

PythonReference reference_of(const ReferenceSample& sample);

/// A plant's own state at one step as a Python controller sees it (wmr.PlantState): its log
/// channels by name (the physics plants' measured wheel speeds, slips, torques; none on the
/// kinematic plant) and its wheels' angles.
struct PythonPlantState {
  std::string name;
  std::vector<std::string> channel_names;
  std::vector<double> channels;
  std::optional<WheelAngles> wheel_angles;  // [rad]
};

/// What a Python controller is called with besides (t, pose, reference).
struct PythonControllerInputs {
  pybind11::handle path;  // a wmr.Path given as `path=`, or none; borrowed, as `target` is
  bool plant = false;     // a wmr.PlantState given as `plant=` each step
};

/// A controller written in Python: a callable `fn(t, pose, reference)`, or an object with
/// `step(t, pose, reference)` and optionally `reset()`. `pose` is the tuple (x, y, theta) of
/// what the robot measures (m, m, rad), `reference` a wmr.Reference; with `inputs` it also
/// gets the keywords `path` (the run's wmr.Path) and `plant` (a wmr.PlantState). It returns
/// the wheel speeds (omega_r, omega_l) [rad/s], or a wmr.Twist (v [m/s], w [rad/s]); either
/// goes through the wheel-speed limit that every built-in controller shares, and the log's
/// errors are the paper's, as for them.
///
/// Each call takes the GIL, checks `interrupts` (so Ctrl-C stops the run, on any thread) and
/// lets a Python exception out as PythonErrorPending, which ends the run. A return value of the
/// wrong kind is a TypeError.
///
/// `target` is borrowed: the caller keeps it alive for the run. So this object holds no
/// reference of its own and needs no GIL when it is destroyed (which may be while the
/// interpreter shuts down, when asking for the GIL ends the thread).
class PythonController final : public Controller {
 public:
  PythonController(const pybind11::handle& target, InterruptWatch& interrupts,
                   PythonControllerInputs inputs = {});

  void reset() override;
  ControlDecision decide(double t, const Pose2& pose, const ReferenceSample& reference) override;
  bool observes_plant() const override { return inputs_.plant; }
  void observe(const PlantObservation& observation) override;

 private:
  // decide() with the GIL held; a Python error comes out as pybind11::error_already_set.
  ControlDecision call(double t, const Pose2& pose, const ReferenceSample& reference);

  pybind11::handle target_;
  bool has_step_ = false;   // an object with step(); otherwise target_ is the function
  bool has_reset_ = false;  // and with reset()
  InterruptWatch& interrupts_;
  PythonControllerInputs inputs_;
  PythonPlantState plant_;  // the last observe()'s
};

/// Whether `target` can be a controller: callable, or with a callable `step`.
bool is_python_controller(const pybind11::handle& target);

}  // namespace wmr
