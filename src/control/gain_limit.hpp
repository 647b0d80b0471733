#pragma once

#include <string_view>

namespace wmr {

/// A gain beside the limit the zero-order hold puts on it: a controller's parameter struct may
/// declare `static std::vector<GainLimit> held_step_limits(const Params&, double dt, double
/// speed)`, the limits at controller period dt [s] and reference speed [m/s], for the checks
/// before a run (experiment/scenario_checks.hpp).
struct GainLimit {
  std::string_view name;  // the gain's field
  double value = 0.0;     // the gain set
  double limit = 0.0;     // past it (further from zero, the gain's sign) the held loop diverges
  std::string_view rule;  // how the limit is worked out, for the message: "-2/dt + V/rho"

  bool past() const { return limit < 0.0 ? value < limit : value > limit; }
};

/// A time constant of a controller's error dynamics, for the check that a run lasts long enough
/// to show its errors settle: a parameter struct whose loop is linear in its errors (the
/// linearising laws) may declare `static std::vector<TimeConstant> time_constants(const
/// Params&)`, each error's 1/|gain|.
struct TimeConstant {
  std::string_view gain;  // the gain's field
  double seconds = 0.0;   // [s]
};

}  // namespace wmr
