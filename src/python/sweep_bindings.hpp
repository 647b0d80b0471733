#pragma once

#include <pybind11/pybind11.h>

namespace wmr {

/// Binds the native halves of wmr.sweep: on this process's threads (`sweep`), and as a plan
/// of picklable tasks for a concurrent.futures executor (`SweepPlan`, `sweep_task`).
void bind_sweep(pybind11::module_& m);

}  // namespace wmr
