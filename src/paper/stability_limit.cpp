#include "paper/stability_limit.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "experiment/run.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "plant/sensed_plant.hpp"
#include "sim/simulation.hpp"
#include "trajectory/analytic.hpp"
#include "trajectory/mixed.hpp"

namespace wmr {

bool StabilityReading::grows() const {
  const bool heading_grew =
      later_alternation > kRoundingAlternation && later_alternation > earlier_alternation;
  const bool distance_grew = later_e_l_alternation > kRoundingAlternation &&
                             later_e_l_alternation > earlier_e_l_alternation;
  return heading_grew || distance_grew;
}

bool StabilityReading::unstable() const { return failed || grows() || later_limited_share > 0.0; }

StabilityReading read_stability(const RunLog& log, double from, double to) {
  StabilityReading reading;
  reading.failed = log.failure.has_value();
  if (log.rows.size() < 3) return reading;
  const double middle = 0.5 * (from + std::min(to, log.rows.back().t));
  std::size_t rows = 0, limited = 0, guarded = 0, later_rows = 0, later_limited = 0;
  for (std::size_t k = 1; k + 1 < log.rows.size(); ++k) {
    const LogRow& row = log.rows[k];
    if (row.t < from) continue;
    if (row.t > to) break;
    // Wrapped increments, so that an oscillation across +-pi reads as its size.
    const double after =
        wrap_angle(log.rows[k + 1].command.errors.e_theta - row.command.errors.e_theta);
    const double before =
        wrap_angle(row.command.errors.e_theta - log.rows[k - 1].command.errors.e_theta);
    const double alternation = std::abs(after - before) / 4.0;
    const double e_l_alternation =
        std::abs(log.rows[k + 1].command.errors.e_l - 2.0 * row.command.errors.e_l +
                 log.rows[k - 1].command.errors.e_l) /
        4.0;
    const bool later = row.t >= middle;
    double& largest = later ? reading.later_alternation : reading.earlier_alternation;
    largest = std::max(largest, alternation);
    double& largest_e_l = later ? reading.later_e_l_alternation : reading.earlier_e_l_alternation;
    largest_e_l = std::max(largest_e_l, e_l_alternation);
    ++rows;
    limited += row.command.limited() ? 1 : 0;
    guarded += row.command.guard_cos ? 1 : 0;
    if (later) {
      ++later_rows;
      later_limited += row.command.limited() ? 1 : 0;
    }
  }
  if (rows > 0) {
    reading.limited_share = static_cast<double>(limited) / static_cast<double>(rows);
    reading.guard_share = static_cast<double>(guarded) / static_cast<double>(rows);
  }
  if (later_rows > 0) {
    reading.later_limited_share =
        static_cast<double>(later_limited) / static_cast<double>(later_rows);
  }
  return reading;
}

StabilityBracket bisect_stability_limit(const std::function<bool(double)>& unstable_at,
                                        double stable, double unstable, double tolerance,
                                        int max_iterations, const StopToken& stop,
                                        int interior_checks) {
  StabilityBracket bracket{stable, unstable, 0, false, false};
  stop.throw_if_stopped();
  if (unstable_at(stable)) return bracket;
  stop.throw_if_stopped();
  if (!unstable_at(unstable)) return bracket;
  bracket.valid = true;
  while (std::abs(bracket.stable - bracket.unstable) > tolerance &&
         bracket.iterations < max_iterations) {
    stop.throw_if_stopped();
    const double middle = bracket.midpoint();
    (unstable_at(middle) ? bracket.unstable : bracket.stable) = middle;
    ++bracket.iterations;
  }
  bracket.monotone = interior_checks > 0;  // unchecked, it is not known to be
  for (int i = 1; i <= interior_checks && bracket.monotone; ++i) {
    const double share = static_cast<double>(i) / (interior_checks + 1);
    stop.throw_if_stopped();
    bracket.monotone = !unstable_at(stable + share * (bracket.stable - stable));
    stop.throw_if_stopped();
    bracket.monotone =
        bracket.monotone && unstable_at(bracket.unstable + share * (unstable - bracket.unstable));
  }
  return bracket;
}

RunLog straight_carrot_run(const CarrotIolParams& params,
                           const std::optional<double>& max_wheel_speed,
                           const StraightCarrot& setting, const StopToken& stop) {
  const DiffDriveGeometry geometry{0.1, 0.3};  // the paper's robot; the map does not depend on it
  CarrotIolController controller(params);
  std::unique_ptr<Plant> plant = std::make_unique<KinematicPlant>(geometry, nullptr, std::nullopt,
                                                                  setting.motor_time_constant);
  if (setting.latency > 0) {
    SensorParams sensors;
    sensors.latency = setting.latency;
    plant = std::make_unique<SensedPlant>(std::move(plant), sensors, geometry, false);
  }
  const LineTrajectory carrot({{0.0, 0.0}, {setting.speed, 0.0}});
  // R on the x axis behind the carrot sees it straight ahead at bearing 0; its heading
  // -e_theta0 makes the heading error e_theta0.
  const double behind = params.rho - setting.speed * setting.latency * setting.dt + setting.e_l0;
  return simulate(carrot, controller, {geometry, params.rho, max_wheel_speed, {}}, *plant,
                  {-behind, 0.0, -setting.e_theta0}, {setting.duration, setting.dt}, false, stop);
}

StabilityBracket straight_carrot_limit(const CarrotIolParams& params,
                                       const std::optional<double>& max_wheel_speed,
                                       const StraightCarrot& setting, double tolerance,
                                       const StopToken& stop) {
  constexpr int kInteriorChecks = 8;
  return bisect_stability_limit(
      [&](double k_theta) {
        CarrotIolParams gains = params;
        gains.k_theta = k_theta;
        const RunLog log = straight_carrot_run(gains, max_wheel_speed, setting, stop);
        const auto left_linear = std::find_if(
            log.rows.begin(), log.rows.end(),
            [](const LogRow& r) { return std::abs(r.command.errors.e_theta) > kLinearHeading; });
        const double from = setting.duration / 3.0;
        if (left_linear == log.rows.end()) return read_stability(log, from).unstable();
        return left_linear->t < from || read_stability(log, from, left_linear->t).unstable();
      },
      -0.5, -8.0 / setting.dt, tolerance, kMaxBisections, stop, kInteriorChecks);
}

double mean_corner_peak(const Scenario& mixed, double dt, double window, const StopToken& stop) {
  Scenario s = mixed;
  s.timing.dt = dt;
  const ScenarioRun run = run_scenario(s, {"kinematic"}, false, stop);
  const std::vector<double> corners =
      MixedTrajectory(std::get<MixedParams>(s.trajectory)).corner_times();
  const RunLog& log = run.plants.at(0).log;
  double sum = 0.0;
  for (const double corner : corners) {
    double peak = 0.0;
    for (const LogRow& row : log.rows) {
      if (row.t >= corner && row.t < corner + window) {
        peak = std::max(peak, std::abs(row.command.errors.e_theta));
      }
    }
    sum += peak;
  }
  return corners.empty() ? std::nan("") : sum / static_cast<double>(corners.size());
}

double mean_distance_from(const RunLog& log, double from) {
  double sum = 0.0;
  std::size_t count = 0;
  for (const LogRow& row : log.rows) {
    if (row.t < from) continue;
    sum += row.command.errors.distance;
    ++count;
  }
  return count == 0 ? std::nan("") : sum / static_cast<double>(count);
}

double corner_peak_ratio_on_halving(const Scenario& mixed, double dt, const StopToken& stop) {
  constexpr double kWindow = 1.0;  // [s]: the corner transient decays within it at k_theta = -10
  return mean_corner_peak(mixed, dt / 2.0, kWindow, stop) /
         mean_corner_peak(mixed, dt, kWindow, stop);
}

Scenario mixed_variant(const Scenario& mixed, double speed, double dt, double k_theta, double k_l) {
  Scenario s = mixed;
  s.timing.dt = dt;
  std::get<MixedParams>(s.trajectory).speed = speed;
  CarrotIolParams& params = s.controller.get<CarrotIolParams>();
  params.k_theta = k_theta;
  params.k_l = k_l;
  return s;
}

namespace {

RunLog kinematic_log(const Scenario& s, const StopToken& stop) {
  return std::move(run_scenario(s, {"kinematic"}, false, stop).plants.at(0).log);
}

}  // namespace

LimitCheck mixed_path_limits(const Scenario& mixed, double speed, double dt,
                             const StopToken& stop) {
  const CarrotIolParams& gains = mixed.controller.get<CarrotIolParams>();
  const double settled_from = mixed.timing.duration - kSettledWindow;
  LimitCheck check{speed, dt, 0.0, {}, {}, {}};
  constexpr double kTolerance = 0.1;  // [1/s]
  constexpr int kInteriorChecks = 4;  // gains judged on each side of each bracket
  // Stable ends well inside the bounds, unstable ends past -2/dt (the resting carrot's limit,
  // which the moving carrot's only narrows): the brackets do not lean on the analytic value.
  const double past_resting_limit = -2.5 / dt;
  check.k_theta = bisect_stability_limit(
      [&](double k_theta) {
        const Scenario s = mixed_variant(mixed, speed, dt, k_theta, gains.k_l);
        return read_stability(kinematic_log(s, stop), settled_from).unstable();
      },
      -1.0, past_resting_limit, kTolerance, kMaxBisections, stop, kInteriorChecks);
  check.k_l = bisect_stability_limit(
      [&](double k_l) {
        CarrotIolParams params = gains;
        params.k_l = k_l;
        constexpr double kDuration = 6.0;     // [s]: 60 steps at dt = 0.1 s, 240 at 0.025 s
        constexpr double kStartError = 1e-3;  // [m]
        const RunLog log = straight_carrot_run(
            params, mixed.controller.max_wheel_speed,
            {.speed = speed, .dt = dt, .duration = kDuration, .e_l0 = kStartError}, stop);
        return read_stability(log, kDuration / 3.0).unstable();
      },
      -0.1, past_resting_limit, kTolerance, kMaxBisections, stop, kInteriorChecks);
  const Scenario at_limit = mixed_variant(mixed, speed, dt, check.k_theta.stable, gains.k_l);
  check.settled_distance = mean_distance_from(kinematic_log(at_limit, stop), settled_from);
  check.analytic = held_step_gain_bounds(speed, check.settled_distance, dt);
  return check;
}

}  // namespace wmr
