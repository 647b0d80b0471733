#include "python/path_bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "python/interrupts.hpp"
#include "python/python_controller.hpp"
#include "python/python_path.hpp"
#include "trajectory/trajectory.hpp"

namespace py = pybind11;

namespace wmr {

namespace {

using Times = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A long query's check for Ctrl-C, on whichever thread it runs.
struct QueryWatch {
  InterruptWatch watch;
  PythonPath::Interrupted check() {
    return [this] {
      if (watch.raise_if_any()) throw py::error_already_set();
    };
  }
};

// The samples of the path at each of `times`, checked first.
std::vector<ReferenceSample> samples_at(const PythonPath& path, const Times& times) {
  if (times.ndim() > 1) throw py::value_error("t: give a number or a one-dimensional array");
  const double* t = times.data();
  const auto n = static_cast<std::size_t>(times.size());
  if (n > PythonPath::kMaxPathSamples) {
    throw py::value_error("t: at most " + std::to_string(PythonPath::kMaxPathSamples) +
                          " times at once");
  }
  QueryWatch watch;
  const PythonPath::Interrupted interrupted = watch.check();
  std::vector<ReferenceSample> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 65536 == 65535) interrupted();
    out.push_back(path.at(t[i]));
  }
  return out;
}

py::array_t<double> column(const std::vector<ReferenceSample>& samples,
                           double (*value)(const ReferenceSample&)) {
  py::array_t<double> out(static_cast<py::ssize_t>(samples.size()));
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < samples.size(); ++i) data[i] = value(samples[i]);
  return out;
}

double window_end(const PythonPath& path, const py::object& t_to) {
  return t_to.is_none() ? path.duration() : t_to.cast<double>();
}

std::string number(double value) { return py::repr(py::float_(value)); }

void bind_reference(py::module_& m) {
  py::class_<PythonReference>(m, "Reference", "The reference (the carrot) at one instant")
      .def_readonly("x", &PythonReference::x, "[m]")
      .def_readonly("y", &PythonReference::y, "[m]")
      .def_readonly("vx", &PythonReference::vx, "[m/s]")
      .def_readonly("vy", &PythonReference::vy, "[m/s]")
      .def_readonly("ax", &PythonReference::ax, "[m/s^2]")
      .def_readonly("ay", &PythonReference::ay, "[m/s^2]")
      .def_property_readonly(
          "speed", [](const PythonReference& r) { return std::hypot(r.vx, r.vy); }, "[m/s]")
      .def_property_readonly(
          "heading",
          [](const PythonReference& r) {
            return reference_heading({{r.x, r.y}, {r.vx, r.vy}, {r.ax, r.ay}});
          },
          "[rad], of the direction of travel; NaN where the reference stands still")
      .def_property_readonly(
          "curvature",
          [](const PythonReference& r) {
            return reference_curvature({{r.x, r.y}, {r.vx, r.vy}, {r.ax, r.ay}});
          },
          "[1/m], positive turning left; NaN where the reference stands still")
      .def("__repr__", [](const PythonReference& r) {
        return "Reference(x=" + number(r.x) + ", y=" + number(r.y) + ", vx=" + number(r.vx) +
               ", vy=" + number(r.vy) + ", ax=" + number(r.ax) + ", ay=" + number(r.ay) + ")";
      });
}

void bind_path_point(py::module_& m) {
  py::class_<NearestPathPoint>(m, "PathPoint", "The point of a path nearest to a point")
      .def_readonly("t", &NearestPathPoint::t, "[s], the path's time parameter there")
      .def_property_readonly(
          "x", [](const NearestPathPoint& p) { return p.position.x(); }, "[m]")
      .def_property_readonly(
          "y", [](const NearestPathPoint& p) { return p.position.y(); }, "[m]")
      .def_readonly("distance", &NearestPathPoint::distance, "[m], from the point asked about")
      .def_readonly("cross_track", &NearestPathPoint::cross_track,
                    "[m], signed: positive when the point asked about is left of the path (the "
                    "distance, with no side, where the path stands still)")
      .def_readonly("s", &NearestPathPoint::arc_length, "[m], the path's length up to here")
      .def_readonly("heading", &NearestPathPoint::heading,
                    "[rad], of the path's direction of travel (NaN where it stands)")
      .def_readonly("curvature", &NearestPathPoint::curvature,
                    "[1/m], positive turning left (NaN where the path stands)")
      .def("__repr__", [](const NearestPathPoint& p) {
        return "PathPoint(t=" + number(p.t) + ", x=" + number(p.position.x()) +
               ", y=" + number(p.position.y()) + ", s=" + number(p.arc_length) +
               ", distance=" + number(p.distance) + ", cross_track=" + number(p.cross_track) + ")";
      });
}

// The positions at each of `t`: an (n, 2) array [m].
py::array_t<double> positions_at(const PythonPath& p, const Times& t) {
  const std::vector<ReferenceSample> samples = samples_at(p, t);
  py::array_t<double> out({static_cast<py::ssize_t>(samples.size()), py::ssize_t{2}});
  auto cells = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto row = static_cast<py::ssize_t>(i);
    cells(row, 0) = samples[i].position.x();
    cells(row, 1) = samples[i].position.y();
  }
  return out;
}

// Every quantity of the reference at each of `t`, by name.
py::dict quantities_at(const PythonPath& p, const Times& t) {
  const std::vector<ReferenceSample> samples = samples_at(p, t);
  py::dict out;
  out["x"] = column(samples, [](const ReferenceSample& s) { return s.position.x(); });
  out["y"] = column(samples, [](const ReferenceSample& s) { return s.position.y(); });
  out["vx"] = column(samples, [](const ReferenceSample& s) { return s.velocity.x(); });
  out["vy"] = column(samples, [](const ReferenceSample& s) { return s.velocity.y(); });
  out["ax"] = column(samples, [](const ReferenceSample& s) { return s.acceleration.x(); });
  out["ay"] = column(samples, [](const ReferenceSample& s) { return s.acceleration.y(); });
  out["heading"] = column(samples, &reference_heading);
  out["curvature"] = column(samples, &reference_curvature);
  return out;
}

// The geometric path every `step` over the window: t, points and s.
py::dict polyline_of(PythonPath& p, double step, double t_from, const py::object& t_to) {
  QueryWatch watch;
  const PythonPath::Interrupted interrupted = watch.check();
  const std::vector<double> times = p.sample_times(t_from, window_end(p, t_to), step, interrupted);
  py::array_t<double> points({static_cast<py::ssize_t>(times.size()), py::ssize_t{2}});
  auto cells = points.mutable_unchecked<2>();
  std::vector<double> lengths(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Vec2 at = p.at(times[i]).position;
    const auto row = static_cast<py::ssize_t>(i);
    cells(row, 0) = at.x();
    cells(row, 1) = at.y();
    lengths[i] = p.arc_length(times[i], interrupted);
  }
  py::dict out;
  out["t"] = array_of(times);
  out["points"] = points;
  out["s"] = array_of(lengths);
  return out;
}

void bind_path(py::module_& m) {
  py::class_<PythonPath>(m, "Path",
                         "A run's reference: the carrot at any time, and the geometric path")
      .def_property_readonly("duration", &PythonPath::duration, "[s], the scenario's")
      .def_property_readonly("period", &PythonPath::period,
                             "[s] after which the path repeats itself, or None")
      .def(
          "at", [](const PythonPath& p, double t) { return reference_of(p.at(t)); }, py::arg("t"),
          "The reference at t [s], a wmr.Reference")
      .def("positions", &positions_at, py::arg("t"),
           "The positions at the times t [s] (an array): an (n, 2) array [m]")
      .def("samples", &quantities_at, py::arg("t"),
           "Every quantity of the reference at the times t [s]: a dict of arrays x, y [m], vx, "
           "vy [m/s], ax, ay [m/s^2], heading [rad], curvature [1/m]")
      .def(
          "arc_length",
          [](PythonPath& p, double t) {
            QueryWatch watch;
            return p.arc_length(t, watch.check());
          },
          py::arg("t"), "The path's length [m] from t = 0 to t [s]")
      .def("polyline", &polyline_of, py::arg("step") = PythonPath::kArcStep,
           py::arg("t_from") = 0.0, py::arg("t_to") = py::none(),
           "The geometric path sampled every `step` [s] from t_from to t_to (default: the "
           "scenario's duration): a dict of t [s], points (n, 2) [m] and s, the arc length [m]")
      .def(
          "nearest",
          [](PythonPath& p, double x, double y, double t_from, const py::object& t_to,
             double step) {
            if (!std::isfinite(x) || !std::isfinite(y)) {
              throw py::value_error("nearest: x and y must be finite numbers");
            }
            QueryWatch watch;
            return p.nearest({x, y}, t_from, window_end(p, t_to), step, watch.check());
          },
          py::arg("x"), py::arg("y"), py::arg("t_from") = 0.0, py::arg("t_to") = py::none(),
          py::arg("step") = PythonPath::kArcStep,
          "The point of the path between t_from and t_to [s] (default: the scenario's "
          "duration) nearest to (x, y) [m], a wmr.PathPoint: searched every `step` [s], then "
          "refined between the samples")
      .def("__repr__", [](const PythonPath& p) {
        return "<wmr.Path over " + number(p.duration()) + " s" +
               (p.period() ? ", repeating every " + number(*p.period()) + " s>" : ">");
      });
}

void bind_plant_state(py::module_& m) {
  py::class_<PythonPlantState>(m, "PlantState",
                               "A plant's own state at one step: its log channels by name")
      .def_readonly("name", &PythonPlantState::name, "the plant's name")
      .def_property_readonly(
          "channels",
          [](const PythonPlantState& s) {
            py::dict out;
            for (std::size_t i = 0; i < s.channels.size(); ++i) {
              out[py::str(s.channel_names[i])] = s.channels[i];
            }
            return out;
          },
          "the plant's own channels (its CSV's columns after the common ones), by name")
      .def_property_readonly(
          "wheel_angles",
          [](const PythonPlantState& s) -> py::object {
            if (!s.wheel_angles) return py::none();
            return py::make_tuple(s.wheel_angles->right, s.wheel_angles->left);
          },
          "(right, left) [rad], the wheels' true angles, or None")
      .def("keys", [](const PythonPlantState& s) { return s.channel_names; })
      .def("__contains__",
           [](const PythonPlantState& s, const std::string& name) {
             return std::find(s.channel_names.begin(), s.channel_names.end(), name) !=
                    s.channel_names.end();
           })
      .def("__getitem__",
           [](const PythonPlantState& s, const std::string& name) {
             for (std::size_t i = 0; i < s.channel_names.size(); ++i) {
               if (s.channel_names[i] == name) return s.channels[i];
             }
             std::string known;
             for (const std::string& n : s.channel_names) known += (known.empty() ? "" : ", ") + n;
             throw py::key_error("the " + s.name + " plant has no channel \"" + name + "\"" +
                                 (known.empty() ? " (it has none)" : "; it has " + known));
           })
      .def("__repr__", [](const PythonPlantState& s) {
        return "<wmr.PlantState " + s.name + ": " + std::to_string(s.channels.size()) +
               " channels>";
      });
}

}  // namespace

py::array_t<double> array_of(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

void bind_path_types(py::module_& m) {
  bind_reference(m);
  bind_path_point(m);
  bind_path(m);
  bind_plant_state(m);
}

py::object make_path(const Scenario& scenario) {
  return py::cast(
      PythonPath(std::shared_ptr<const Trajectory>(make_trajectory(scenario.trajectory)),
                 scenario.timing.duration));
}

}  // namespace wmr
