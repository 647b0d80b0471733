#pragma once

#include <pybind11/pybind11.h>

#include "control/controller.hpp"
#include "core/types.hpp"

namespace wmr {

/// The reference at one instant as a Python controller sees it (wmr.Reference).
struct PythonReference {
  double x = 0.0, y = 0.0;    // [m], the carrot's position
  double vx = 0.0, vy = 0.0;  // [m/s]
  double ax = 0.0, ay = 0.0;  // [m/s^2]
};

/// A controller written in Python: a callable `fn(t, pose, reference)`, or an object with
/// `step(t, pose, reference)` and optionally `reset()`. `pose` is the tuple (x, y, theta) of
/// what the robot measures (m, m, rad), `reference` a wmr.Reference. It returns the wheel
/// speeds (omega_r, omega_l) [rad/s], or a wmr.Twist (v [m/s], w [rad/s]); either goes through
/// the wheel-speed limit that every built-in controller shares, and the log's errors are the
/// paper's, as for them.
///
/// Each call takes the GIL, checks for pending signals (so Ctrl-C stops the run) and lets a
/// Python exception out as pybind11::error_already_set, which ends the run.
class PythonController final : public Controller {
 public:
  PythonController(const pybind11::handle& target, const SharedControl& shared,
                   const DiffDriveGeometry& geometry);
  ~PythonController() override;
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  void reset() override;
  ControlCommand step(double t, const Pose2& pose, const ReferenceSample& reference) override;

 private:
  // Held only while the GIL is held; released in the destructor under the GIL.
  pybind11::object step_;
  pybind11::object reset_;
  SharedControl shared_;
  DiffDriveGeometry geometry_;
};

/// Whether `target` can be a controller: callable, or with a callable `step`.
bool is_python_controller(const pybind11::handle& target);

}  // namespace wmr
