#include "python/python_controller.hpp"

#include <algorithm>
#include <string>

namespace py = pybind11;

namespace wmr {

namespace {

bool has_method(const py::handle& target, const char* name) {
  if (!py::hasattr(target, name)) return false;
  return PyCallable_Check(target.attr(name).ptr()) != 0;
}

// One wheel speed of what the controller returned, as a double; anything float() refuses
// (text, None) is a TypeError naming what came.
double wheel_speed(const py::handle& value, const char* which) {
  const double speed = PyFloat_AsDouble(value.ptr());
  if (speed == -1.0 && PyErr_Occurred() != nullptr) {
    if (PyErr_ExceptionMatches(PyExc_TypeError) == 0) throw py::error_already_set();
    PyErr_Clear();
    throw py::type_error(std::string("the controller must return (omega_r, omega_l) in rad/s or a "
                                     "wmr.Twist; its ") +
                         which + " is a " +
                         std::string(py::str(py::type::of(value).attr("__name__"))) +
                         ", not a number");
  }
  return speed;
}

}  // namespace

PythonReference reference_of(const ReferenceSample& sample) {
  return {sample.position.x(), sample.position.y(),     sample.velocity.x(),
          sample.velocity.y(), sample.acceleration.x(), sample.acceleration.y()};
}

bool is_python_controller(const py::handle& target) {
  return has_method(target, "step") || PyCallable_Check(target.ptr()) != 0;
}

PythonController::PythonController(const py::handle& target, InterruptWatch& interrupts,
                                   PythonControllerInputs inputs)
    : target_(target), interrupts_(interrupts), inputs_(inputs) {
  const py::gil_scoped_acquire gil;
  has_step_ = has_method(target, "step");
  has_reset_ = has_step_ && has_method(target, "reset");
}

void PythonController::reset() {
  if (!has_reset_) return;
  const py::gil_scoped_acquire gil;
  try {
    target_.attr("reset")();
  } catch (py::error_already_set& error) {
    error.restore();
    throw PythonErrorPending();
  }
}

void PythonController::observe(const PlantObservation& observation) {
  if (plant_.name != observation.plant) plant_.name = observation.plant;
  if (!std::equal(plant_.channel_names.begin(), plant_.channel_names.end(),
                  observation.channel_names.begin(), observation.channel_names.end())) {
    plant_.channel_names.assign(observation.channel_names.begin(), observation.channel_names.end());
  }
  plant_.channels.assign(observation.channels.begin(), observation.channels.end());
  plant_.wheel_angles = observation.wheel_angles;
}

ControlDecision PythonController::decide(double t, const Pose2& pose,
                                         const ReferenceSample& reference) {
  const py::gil_scoped_acquire gil;
  try {
    return call(t, pose, reference);
  } catch (py::error_already_set& error) {
    error.restore();
    throw PythonErrorPending();
  }
}

ControlDecision PythonController::call(double t, const Pose2& pose,
                                       const ReferenceSample& reference) {
  // Ctrl-C arrives as a flag that only Python code reads: read it once per controller period.
  if (interrupts_.raise_if_any()) throw py::error_already_set();
  const PythonReference seen = reference_of(reference);
  const py::tuple measured = py::make_tuple(pose.x, pose.y, pose.theta);
  py::dict keywords;
  if (inputs_.path) keywords["path"] = inputs_.path;
  // A copy: the controller may keep it past this step.
  if (inputs_.plant) keywords["plant"] = py::cast(plant_);
  const py::object function =
      has_step_ ? target_.attr("step") : py::reinterpret_borrow<py::object>(target_);
  const py::object out = function(t, measured, seen, **keywords);
  if (py::isinstance<Twist>(out)) {
    return {.request = out.cast<Twist>()};
  }
  if (!py::isinstance<py::sequence>(out) || py::len(out) != 2) {
    throw py::type_error(
        "the controller must return (omega_r, omega_l) in rad/s or a wmr.Twist, not " +
        std::string(py::str(py::type::of(out).attr("__name__"))));
  }
  const auto wheel = py::reinterpret_borrow<py::sequence>(out);
  return {.request =
              WheelSpeeds{wheel_speed(wheel[0], "omega_r"), wheel_speed(wheel[1], "omega_l")}};
}

}  // namespace wmr
