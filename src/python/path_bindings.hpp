#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "scenario/scenario.hpp"

namespace wmr {

/// Binds wmr.Reference, wmr.Path, wmr.PathPoint and wmr.PlantState: what a Python controller
/// is given.
void bind_path_types(pybind11::module_& m);

/// `values` as a new numpy array.
pybind11::array_t<double> array_of(const std::vector<double>& values);

/// The scenario's reference as a wmr.Path, with a trajectory of its own. With the GIL held.
pybind11::object make_path(const Scenario& scenario);

}  // namespace wmr
