#include "paper/attraction.hpp"

#include <cmath>
#include <numbers>

#include "core/stop.hpp"
#include "experiment/parallel.hpp"
#include "paper/claims.hpp"
#include "paper/stability_limit.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "sim/simulation.hpp"
#include "trajectory/analytic.hpp"

namespace wmr {

bool converges(const AttractionSetup& setup, const AttractionStart& start, const StopToken& stop) {
  const DiffDriveGeometry geometry{0.1, 0.3};  // the paper's robot
  CarrotIolController controller(setup.params);
  KinematicPlant plant(geometry);
  const LineTrajectory carrot({{0.0, 0.0}, {setup.speed, 0.0}});
  // R - C = -d (cos phi, sin phi) puts R at hitch angle phi behind the eastbound carrot; the
  // bearing of C from R is then phi, and the heading phi - e_theta0 gives the heading error.
  const double distance = setup.params.rho + start.e_l0;
  const Pose2 pose{-distance * std::cos(start.hitch0), -distance * std::sin(start.hitch0),
                   start.hitch0 - start.e_theta0};
  const RunLog log =
      simulate(carrot, controller, {geometry, setup.params.rho, setup.max_wheel_speed, {}}, plant,
               pose, {setup.duration, setup.dt}, false, stop);
  if (log.failure || log.rows.empty()) return false;
  // The report's one stability reading over the run's last third: an alternation that grows,
  // however small, is not convergence (with a gain past the limit, a start could meet the
  // size bounds below while it grows).
  if (read_stability(log, 2.0 * log.rows.back().t / 3.0).grows()) return false;
  const double last_second = log.rows.back().t - 1.0;
  for (const LogRow& row : log.rows) {
    if (row.t < last_second) continue;
    if (!(std::abs(row.command.errors.e_theta) < kConvergedAngle &&
          std::abs(hitch_angle(row)) < kConvergedAngle &&
          std::abs(row.command.errors.e_l) < kConvergedDistance)) {
      return false;
    }
  }
  return true;
}

std::vector<AttractionStart> attraction_grid(const std::vector<double>& distances,
                                             std::size_t per_angle) {
  std::vector<AttractionStart> starts;
  starts.reserve(distances.size() * per_angle * per_angle);
  const double cell = 2.0 * std::numbers::pi / static_cast<double>(per_angle);
  const auto angle = [&](std::size_t i) {
    return -std::numbers::pi + (static_cast<double>(i) + 0.5) * cell;
  };
  for (const double e_l0 : distances) {
    for (std::size_t i = 0; i < per_angle; ++i) {
      for (std::size_t j = 0; j < per_angle; ++j) starts.push_back({e_l0, angle(i), angle(j)});
    }
  }
  return starts;
}

std::vector<bool> converged_starts(const AttractionSetup& setup,
                                   const std::vector<AttractionStart>& starts, unsigned jobs,
                                   const StopToken& stop) {
  // Not vector<bool>'s packed bits: the threads write neighbouring entries.
  std::vector<char> converged(starts.size(), 0);
  const int signal = parallel_for(starts.size(), jobs, [&](std::size_t i) {
    converged[i] = converges(setup, starts[i], stop) ? 1 : 0;
  });
  if (signal != 0) throw Interrupted(signal);
  return {converged.begin(), converged.end()};
}

}  // namespace wmr
