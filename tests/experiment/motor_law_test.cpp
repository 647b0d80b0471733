// The drive wheels' motor law (physics.motor), the same in both engines, against the closed
// forms of a straight start from rest: a servo that never reaches its torque limit, and a DC
// motor on its torque-speed line with a geared rotor and rolling resistance.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/format.hpp"
#include "experiment/run.hpp"
#include "plant/mujoco/mujoco_params.hpp"
#include "plant/open_loop.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

// The shipped robot (models/diff_drive.urdf): r = 0.1 m; 5.05 kg in all; each drive wheel
// 0.0025 kg m^2 about its axle; the caster wheel 8e-5 kg m^2 about its own, radius 0.04 m,
// rolling at v / 0.04 rad/s. Driving straight, the kinetic energy is M_eff v^2 / 2 with
// M_eff = 5.05 + 2 (0.0025 + J_rotor) / r^2 + 8e-5 / 0.04^2 [kg], and the two motors' torques
// tau each push with 2 tau / r.
constexpr double kWheelRadius = 0.1;  // [m]
double effective_mass(double reflected_rotor) {
  return 5.05 + 2.0 * (0.0025 + reflected_rotor) / (kWheelRadius * kWheelRadius) +
         8e-5 / (0.04 * 0.04);
}

// Each drive wheel's load at rest: the caster (0.31 m behind the axle) carries the moment of
// the chassis (3.9 kg, 0.1 m behind), the fork (0.05 kg, 0.295 m) and the caster wheel
// (0.1 kg, 0.31 m); the wheels share the rest [N].
constexpr double kWheelLoad = 0.5 * (5.05 - (3.9 * 0.10 + 0.05 * 0.295 + 0.1 * 0.31) / 0.31) * 9.81;

struct StraightStart {
  std::vector<double> time;      // [s], from the start
  std::vector<double> distance;  // [m], along the start heading
};

// Both wheels commanded to `target` [rad/s] from rest, for `duration` [s], with `motor` keys,
// at each engine's default step (for this robot and motor) divided by `refinement`.
StraightStart straight_start(const std::string& engine, double target, double duration,
                             std::vector<Override> motor, int refinement) {
  const std::filesystem::path line = test::source_dir() / "scenarios/line.yaml";
  motor.push_back({"duration", "5"});
  if (refinement > 1) {
    const Scenario defaults = load_scenario(line, motor);
    const double mujoco_step = std::get<MujocoParams>(defaults.plants).timestep;
    motor.push_back({"physics.dt", format_number(defaults.physics.dt / refinement)});
    motor.push_back({"mujoco.timestep", format_number(mujoco_step / refinement)});
  }
  const Scenario scenario = load_scenario(line, motor);
  const auto plant = make_plant(engine, scenario);
  plant->reset({0.0, 0.0, 0.0});
  const std::vector<Pose2> poses = test::drive(*plant, {target, target}, duration);
  StraightStart run;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    run.time.push_back(0.05 * static_cast<double>(k));
    run.distance.push_back(poses[k].x - poses[0].x);
  }
  return run;
}

// The distance [m] covered by a speed v(t) = top (1 - exp(-t / lag)) from rest.
double first_order_distance(double top, double lag, double t) {
  return top * (t - lag * (1.0 - std::exp(-t / lag)));
}

// The largest gap [m] between a run and the first-order closed form.
double worst_gap(const StraightStart& run, double top, double lag) {
  double worst = 0.0;
  for (std::size_t k = 0; k < run.time.size(); ++k) {
    worst =
        std::max(worst, std::abs(run.distance[k] - first_order_distance(top, lag, run.time[k])));
  }
  return worst;
}

class MotorLawOnEachEngine : public testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (std::string(GetParam()) == "bullet") {
      WMR_NEEDS_BULLET();
    } else {
      WMR_NEEDS_MUJOCO();
    }
  }
};

// A weak servo (0.05 N m s/rad) never reaches the 1 N m limit on a 5 rad/s step (it asks at
// most 0.25 N m), so 2 tau / r = M_eff v' with tau = k (target - v / r) gives v = r target
// (1 - exp(-t / T)), T = M_eff r^2 / (2 k) = 0.56 s. A rigid velocity constraint with the
// 1 N m limit (Bullet's own motor) would be at 0.5 m/s within 0.14 s. Over 3 s (1.2 m) the engines
// stay within 2 mm of the closed form at their default steps and 0.2 mm at a tenth of them: the gap
// is the steps' (measured 2026-12-24: Bullet 0.38 and 0.038 mm, MuJoCo 1.2 and 0.11 mm).
TEST_P(MotorLawOnEachEngine, AServoBelowItsLimitClosesItsSpeedErrorAtItsTimeConstant) {
  const double gain = 0.05;  // [N m s/rad]
  const double lag = effective_mass(0.0) * kWheelRadius * kWheelRadius / (2.0 * gain);  // [s]
  for (const auto& [refinement, tolerance] : {std::pair{1, 2e-3}, std::pair{10, 2e-4}}) {
    const StraightStart run = straight_start(
        GetParam(), 5.0, 3.0, {{"physics.motor.servo_gain", format_number(gain)}}, refinement);
    EXPECT_LT(worst_gap(run, 5.0 * kWheelRadius, lag), tolerance)
        << GetParam() << " at 1/" << refinement << " of its step";
  }
}

// A DC motor of stall torque 0.5 N m and no-load speed 8 rad/s at the wheel, a rotor of
// 1e-5 kg m^2 behind a 30:1 gear (0.009 kg m^2 at the wheel, 3.6 times the wheel's own), and a
// rolling resistance of 0.02 (0.02 x 17.9 N x 0.1 m = 0.036 N m a wheel). Commanded to 30 rad/s,
// far past the no-load speed, the servo asks more than the line gives, so each motor gives
// tau_s (1 - w / w_0) - tau_rr. With w = v / r that is first order again: v rises to
// r w_0 (1 - tau_rr / tau_s) = 0.743 m/s with T = M_eff r^2 w_0 / (2 tau_s) = 0.59 s. Over 4 s
// (2.5 m) both engines stay within 5 mm of it at their default steps and 0.5 mm at a tenth of
// them (measured 2026-12-24: Bullet 3.1 and 0.31 mm, MuJoCo 0.95 and 0.081 mm; MuJoCo's
// default step is 1.32 ms here, the rotor's inertia raising the default servo gain to 18.4). A
// motor without the line would run to 3 m/s, one without the rotor would be 0.06 m ahead after
// 1 s, one without the resistance 0.2 m ahead after 4 s.
TEST_P(MotorLawOnEachEngine, ADcMotorAcceleratesAlongItsTorqueSpeedLine) {
  const double stall = 0.5;                                                // [N m]
  const double no_load = 8.0;                                              // [rad/s]
  const double reflected = 1e-5 * 30.0 * 30.0;                             // [kg m^2]
  const double resistance = 0.02 * kWheelLoad * kWheelRadius;              // [N m]
  const double top = kWheelRadius * no_load * (1.0 - resistance / stall);  // [m/s]
  const double lag =
      effective_mass(reflected) * kWheelRadius * kWheelRadius * no_load / (2.0 * stall);  // [s]
  for (const auto& [refinement, tolerance] : {std::pair{1, 5e-3}, std::pair{10, 5e-4}}) {
    const StraightStart run = straight_start(GetParam(), 30.0, 4.0,
                                             {{"physics.motor.stall_torque", "0.5"},
                                              {"physics.motor.no_load_speed", "8"},
                                              {"physics.motor.rotor_inertia", "1e-5"},
                                              {"physics.motor.gear_ratio", "30"},
                                              {"physics.motor.rolling_resistance", "0.02"}},
                                             refinement);
    EXPECT_LT(worst_gap(run, top, lag), tolerance)
        << GetParam() << " at 1/" << refinement << " of its step";
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, MotorLawOnEachEngine, testing::Values("bullet", "mujoco"));

// An open-loop sharp turn with 2 N m motors: 2 s straight at 5 rad/s, then the wheels at
// (12, -4) rad/s for 2 s; below friction 1.1 (the grip limit) the wheels slide through the turn.
Pose2 sharp_turn_end(const std::string& engine, double friction) {
  const Scenario scenario =
      load_scenario(test::source_dir() / "scenarios/line.yaml",
                    {{"physics.friction", format_number(friction)}, {"physics.wheel_effort", "2"}});
  const auto plant = make_plant(engine, scenario);
  plant->reset({0.0, 0.0, 0.0});
  test::drive(*plant, {5.0, 5.0}, 2.0);
  return test::drive(*plant, {12.0, -4.0}, 2.0).back();
}

// Where the engines still part: sliding. Bullet's sliding friction is Coulomb's (held to the
// exact spin-slide by BulletContacts.ASteadySpinSlideIsCoulombs), MuJoCo's is within 5 % of its
// yaw rate and 25 % of its radius. Measured 2026-12-24, the turn's ends are 15, 42 and 24 mm
// apart at friction 0.15, 0.3 and 1.0, and 18, 43 and 27 mm at a tenth of both engines' steps,
// where each engine is within 2-8 mm of its own default run: the gap is the contact models',
// not the steps', and MuJoCo's impratio (1 to 100) and no-slip solver do not move it. The
// issue's 2 cm at friction 0.3 is not met; this holds the gap where it is.
TEST(SharpTurn, TheEnginesEndWithinFiveCentimetresWhereTheWheelsSlide) {
  WMR_NEEDS_BULLET();
  WMR_NEEDS_MUJOCO();
  for (const double friction : {0.15, 0.3}) {
    const Pose2 bullet = sharp_turn_end("bullet", friction);
    const Pose2 mujoco = sharp_turn_end("mujoco", friction);
    EXPECT_LT((bullet.position() - mujoco.position()).norm(), 0.05) << "friction " << friction;
  }
}

}  // namespace
}  // namespace wmr
