#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/controllers/carrot_iol.hpp"
#include "core/stop.hpp"

namespace wmr {

// The region of attraction of the pulled equilibrium (R trailing a straight carrot at d = rho,
// e = 0), sampled: starts on a fixed grid of (e_l0, e_theta0, hitch angle phi0), short runs on
// the kinematic plant.

/// One start, in the errors' own terms: R at distance rho + e_l0 from the carrot, at hitch
/// angle phi0 from behind it, with heading error e_theta0.
struct AttractionStart {
  double e_l0 = 0.0;      // [m]
  double e_theta0 = 0.0;  // [rad]
  double hitch0 = 0.0;    // [rad]
};

/// The loop the starts run in: the controller, the carrot's speed east, the period and the
/// run's length.
struct AttractionSetup {
  CarrotIolParams params;
  std::optional<double> max_wheel_speed;  // [rad/s]
  double speed = 0.25;                    // [m/s]
  double dt = 0.05;                       // [s]
  double duration = 15.0;                 // [s]
};

/// Converged: the run did not stop early, its alternating component does not grow over its
/// last third (StabilityReading::grows, the report's one stability reading), and over its last
/// second |e_theta| and |phi| stay below kConvergedAngle and |e_l| below kConvergedDistance: R
/// trails the carrot at rho.
constexpr double kConvergedAngle = 0.01;     // [rad]
constexpr double kConvergedDistance = 1e-3;  // [m]
bool converges(const AttractionSetup& setup, const AttractionStart& start,
               const StopToken& stop = {});

/// The grid: every e_l0 of `distances` with `per_angle` values of e_theta0 and of phi0, each
/// at the midpoints of per_angle equal cells of (-pi, pi) (so none sits on +-pi or on a cell
/// edge). e_l0 varies slowest, then e_theta0, then phi0.
std::vector<AttractionStart> attraction_grid(const std::vector<double>& distances,
                                             std::size_t per_angle);

/// Whether each start converges (in the grid's order), run on `jobs` threads (0: every core).
std::vector<bool> converged_starts(const AttractionSetup& setup,
                                   const std::vector<AttractionStart>& starts, unsigned jobs,
                                   const StopToken& stop = {});

}  // namespace wmr
