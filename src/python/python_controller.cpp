#include "python/python_controller.hpp"

#include <utility>

#include "core/diff_drive.hpp"

namespace py = pybind11;

namespace wmr {

namespace {

py::object method_or_none(const py::handle& target, const char* name) {
  if (!py::hasattr(target, name)) return py::none();
  py::object method = target.attr(name);
  return PyCallable_Check(method.ptr()) ? method : py::none();
}

}  // namespace

bool is_python_controller(const py::handle& target) {
  return !method_or_none(target, "step").is_none() || PyCallable_Check(target.ptr());
}

PythonController::PythonController(const py::handle& target, const SharedControl& shared,
                                   const DiffDriveGeometry& geometry)
    : shared_(shared), geometry_(geometry) {
  const py::gil_scoped_acquire gil;
  step_ = method_or_none(target, "step");
  if (step_.is_none()) {
    step_ = py::reinterpret_borrow<py::object>(target);
  } else {
    reset_ = method_or_none(target, "reset");
  }
}

PythonController::~PythonController() {
  // The references are dropped with the GIL held; the run's thread may not hold it here. The
  // C API, unlike pybind11's wrappers, cannot throw in a destructor.
  const PyGILState_STATE gil = PyGILState_Ensure();
  Py_XDECREF(step_.release().ptr());
  Py_XDECREF(reset_.release().ptr());
  PyGILState_Release(gil);
}

void PythonController::reset() {
  const py::gil_scoped_acquire gil;
  if (reset_ && !reset_.is_none()) reset_();
}

ControlCommand PythonController::step(double t, const Pose2& pose,
                                      const ReferenceSample& reference) {
  const py::gil_scoped_acquire gil;
  // Ctrl-C arrives as a flag that only Python code reads: read it once per controller period.
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  const PythonReference seen{reference.position.x(),     reference.position.y(),
                             reference.velocity.x(),     reference.velocity.y(),
                             reference.acceleration.x(), reference.acceleration.y()};
  const py::object out = step_(t, py::make_tuple(pose.x, pose.y, pose.theta), seen);
  if (py::isinstance<Twist>(out)) {
    return command_for_twist(out.cast<Twist>(), shared_, geometry_, pose, reference);
  }
  if (!py::isinstance<py::sequence>(out) || py::len(out) != 2) {
    throw py::type_error(
        "the controller must return (omega_r, omega_l) in rad/s or a wmr.Twist, not " +
        std::string(py::str(py::type::of(out).attr("__name__"))));
  }
  const auto wheel = py::reinterpret_borrow<py::sequence>(out);
  ControlCommand command;
  command.errors = carrot_errors(pose, reference.position, shared_.rho);
  command.wheels = {wheel[0].cast<double>(), wheel[1].cast<double>()};
  if (shared_.max_wheel_speed) {
    command.limit_scale = limit_wheel_speeds(command.wheels, *shared_.max_wheel_speed);
  }
  command.twist = wheels_to_twist(geometry_, command.wheels);
  return command;
}

}  // namespace wmr
