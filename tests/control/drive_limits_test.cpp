#include "control/drive_limits.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace wmr {
namespace {

// The limiter against a table of command sequences and the outputs ROS's limiter gives for
// them: ros2_controllers' diff_drive_controller SpeedLimiter (speed_limiter.hpp at 03163aad),
// which is control_toolbox's RateLimiter (rate_limiter.hpp at 8c7c7a8e). The outputs were
// worked out by hand from that source, step by step as the comments show, and checked with a
// separate transcription of it that takes ROS's signed parameters (kept out of the
// repository). Both ROS and wmr start from rest: the last two commands are 0.
//
// ROS's rules, in wmr's magnitudes (A = max_acceleration, D = max_deceleration,
// Ar = max_acceleration_reverse, Dr = max_deceleration_reverse, J = max_jerk,
// Jm = min_jerk; v0 and v1 the last two commands let through):
//   jerk:     if (dv - dv0) dv > 0, with dv = v - v0 and dv0 = v0 - v1,
//             v = v0 + dv0 + clamp(dv - dv0, -Jm dt^2, J dt^2);
//   then acceleration: v = v0 + clamp(v - v0, lo, hi), where (lo, hi) is (-D dt, A dt) if
//             v0 > 0, (-Ar dt, Dr dt) if v0 < 0 and (-Ar dt, A dt) if v0 = 0;
//   then velocity: clamp(v, -min_velocity, max_velocity).
// Defaults: Ar = A, D = Ar, Dr = A (not D), Jm = J, min_velocity = max_velocity.
struct LimiterRow {
  std::string_view what;
  AxisLimits limits;
  double dt;  // [s]
  std::vector<double> commands;
  std::vector<double> expected;
};

std::vector<double> repeated(double value, int times, std::vector<double> after = {}) {
  std::vector<double> values(static_cast<std::size_t>(times), value);
  values.insert(values.end(), after.begin(), after.end());
  return values;
}

const std::vector<LimiterRow>& limiter_table() {
  static const std::vector<LimiterRow> rows = {
      {"without limits the command passes through", {}, 0.125, {3.0, -7.0, 0.0}, {3.0, -7.0, 0.0}},

      // The case: max_acceleration alone, 0.05 s a period. Up at 0.025 m/s a step to
      // 0.5; then, asked for -0.5, ROS brakes at max_acceleration too (D defaults to Ar = A):
      // 0.475, 0.45, 0.425. (wmr's old limiter took an unset deceleration as unlimited and
      // jumped to -0.025.)
      {"an unset max_deceleration brakes at max_acceleration",
       {.max_acceleration = 0.5},
       0.05,
       repeated(0.5, 20, {-0.5, -0.5, -0.5}),
       {0.025, 0.05, 0.075, 0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25, 0.275, 0.3,
        0.325, 0.35, 0.375, 0.4, 0.425, 0.45, 0.475, 0.5, 0.475, 0.45, 0.425}},

      // A = 2, D = 4 at 0.125 s: up 0.25 a step to 1, down 0.5 a step to 0. From rest the
      // bounds are (-Ar dt, A dt) = (-0.25, 0.25), so -0.25; backwards, (-Ar dt, Dr dt), down
      // to -1. Braking backwards then goes at Dr = A = 2, 0.25 a step, not at D.
      {"acceleration and deceleration set; braking backwards defaults to max_acceleration",
       {.max_acceleration = 2.0, .max_deceleration = 4.0},
       0.125,
       {1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, -1.0, -1.0, -1.0, -1.0, 0.0, 0.0},
       {0.25, 0.5, 0.75, 1.0, 0.5, 0.0, 0.0, -0.25, -0.5, -0.75, -1.0, -0.75, -0.5}},

      // A = 1, D = 4 at 0.125 s: 0.125, 0.25. Asked for -1 with v0 = 0.25 > 0 the bounds are
      // (-D dt, A dt) = (-0.5, 0.125): -0.25, through zero in one step at the braking rate.
      // Then v0 < 0: (-Ar dt, Dr dt) with Ar = A, 0.125 a step.
      {"a zero crossing goes at the rate of the side it starts from",
       {.max_acceleration = 1.0, .max_deceleration = 4.0},
       0.125,
       {0.25, 0.25, -1.0, -1.0, -1.0, -1.0},
       {0.125, 0.25, -0.25, -0.375, -0.5, -0.625}},

      // A = 2, D = 1, Ar = 4, Dr = 8 at 0.125 s, steps of 0.25, 0.125, 0.5 and 1. From rest
      // backwards: -0.5 (Ar), then -1. Forwards from -1: +1 (Dr) to 0; from rest forwards
      // +0.25 (A), 0.5; then braking forwards at 0.125 (D): 0.375, 0.25.
      {"reverse limits apart from the forward ones",
       {.max_acceleration = 2.0,
        .max_deceleration = 1.0,
        .max_acceleration_reverse = 4.0,
        .max_deceleration_reverse = 8.0},
       0.125,
       {-1.0, -1.0, 1.0, 1.0, 1.0, 0.0, 0.0},
       {-0.5, -1.0, 0.0, 0.25, 0.5, 0.375, 0.25}},

      // A = 1, Ar = 4, D unset at 0.125 s: forwards 0.125, 0.25; braking forwards defaults to
      // Ar (0.5 a step), so -0.25; backwards Ar again, -0.75, -1.
      {"an unset max_deceleration follows max_acceleration_reverse",
       {.max_acceleration = 1.0, .max_acceleration_reverse = 4.0},
       0.125,
       {0.25, 0.25, -1.0, -1.0, -1.0},
       {0.125, 0.25, -0.25, -0.75, -1.0}},

      {"the velocity is clamped apart each way",
       {.max_velocity = 0.5, .min_velocity = 0.25},
       0.125,
       {2.0, -2.0, 0.3, -0.1, -0.25},
       {0.5, -0.25, 0.3, -0.1, -0.25}},

      {"min_velocity 0 forbids reversing",
       {.max_velocity = 1.0, .min_velocity = 0.0},
       0.125,
       {-1.0, 0.5, -0.5},
       {0.0, 0.5, 0.0}},

      // The velocity clamp comes last: A = 2 at 0.125 s ramps 0.25, 0.5 and the clamp holds
      // 0.5; back down at 0.25 a step to the clamp at -0.5 (min_velocity = max_velocity).
      {"the velocity is clamped after the acceleration",
       {.max_velocity = 0.5, .max_acceleration = 2.0},
       0.125,
       {3.0, 3.0, 3.0, -3.0, -3.0, -3.0, -3.0, -3.0},
       {0.25, 0.5, 0.5, 0.25, 0.0, -0.25, -0.5, -0.5}},

      // J = 4 at 0.125 s (the step may change by 0.0625 a period): up 0.0625, 0.1875, 0.375,
      // and the acceleration's fall toward zero is free, so 0.5 at once. Asked for 0.4 then,
      // the acceleration (+1 m/s^2 the last period) may fall only to +0.5 m/s^2: 0.5625, which
      // the velocity clamp, coming last, cuts to 0.5; then 0.4375, and 0.4 (a fall toward
      // zero). Without max_velocity ROS would overshoot to 0.5625, twice.
      {"the velocity is clamped after the jerk",
       {.max_velocity = 0.5, .max_jerk = 4.0},
       0.125,
       {0.5, 0.5, 0.5, 0.5, 0.4, 0.4, 0.4},
       {0.0625, 0.1875, 0.375, 0.5, 0.5, 0.4375, 0.4}},

      // ROS turns the velocity, acceleration and jerk families on by their max_* alone.
      {"reverse and braking limits act only beside their max_*",
       {.min_velocity = 0.25,
        .max_deceleration = 1.0,
        .max_acceleration_reverse = 1.0,
        .max_deceleration_reverse = 1.0,
        .min_jerk = 1.0},
       0.125,
       {3.0, -3.0, 0.0},
       {3.0, -3.0, 0.0}},

      // J = 4, A = 2 at 0.125 s: J dt^2 = 0.0625, so the acceleration rises 0.5 a period,
      // 0.5, 1, 1.5, 2 (= A): v = 0.0625, 0.1875, 0.375, 0.625; then A holds, 0.875, 1.125.
      // Asked for 1.25 then, the step 0.125 is smaller than the last (0.25): the acceleration
      // falls toward zero, which ROS does not hold back, so 1.25 at once.
      {"the jerk ramps the acceleration up but not down",
       {.max_acceleration = 2.0, .max_jerk = 4.0},
       0.125,
       repeated(1.25, 9),
       {0.0625, 0.1875, 0.375, 0.625, 0.875, 1.125, 1.25, 1.25, 1.25}},

      // As above to 1.25, then asked for 0 (D = 4, 0.5 a step): the braking grows by J dt^2 =
      // 0.0625 a step, -0.5, -1, -1.5, -2, -2.5 m/s^2: 1.1875, 1.0625, 0.875, 0.625, 0.3125;
      // then the step asked (-0.3125) equals the last, no jerk is applied, and it stops at 0.
      {"the jerk shapes the start of braking",
       {.max_acceleration = 2.0, .max_deceleration = 4.0, .max_jerk = 4.0},
       0.125,
       repeated(1.25, 9, repeated(0.0, 7)),
       {0.0625, 0.1875, 0.375, 0.625, 0.875, 1.125, 1.25, 1.25, 1.25, 1.1875, 1.0625, 0.875, 0.625,
        0.3125, 0.0, 0.0}},

      // Jm = 8 and J = 4 at 0.125 s let the step change by 0.125 down and 0.0625 up a period;
      // A = Ar = Dr = 2 (0.25 a step), D = 4. Backwards from rest the acceleration falls by
      // Jm: -0.125, -0.375; then Ar holds: -0.625, -0.875; the last step to -1 (-0.125, after
      // -0.25) brings the acceleration back toward zero, which is free. Asked for +1 then, the
      // acceleration (-1 m/s^2 the last period) may rise only 0.5 m/s^2 a period, so the
      // speed first grows backwards past the -1 asked before: -1.0625, -1.0625, -1, -0.875,
      // -0.6875, -0.4375; then Dr (0.25 a step) holds: -0.1875; across zero from the
      // backward side, +0.0625; then A: 0.3125.
      {"min_jerk bounds the fall, and a reversal overshoots as the jerk allows",
       {.max_acceleration = 2.0, .max_deceleration = 4.0, .max_jerk = 4.0, .min_jerk = 8.0},
       0.125,
       repeated(-1.0, 5, repeated(1.0, 9)),
       {-0.125, -0.375, -0.625, -0.875, -1.0, -1.0625, -1.0625, -1.0, -0.875, -0.6875, -0.4375,
        -0.1875, 0.0625, 0.3125}},
  };
  return rows;
}

TEST(AxisLimiter, FollowsRosSpeedLimiterOnTheTable) {
  for (const LimiterRow& row : limiter_table()) {
    ASSERT_EQ(row.commands.size(), row.expected.size()) << row.what;
    AxisLimiter limiter{row.limits};
    for (std::size_t k = 0; k < row.commands.size(); ++k) {
      EXPECT_NEAR(limiter.limit(row.commands[k], row.dt), row.expected[k], 1e-12)
          << row.what << ", step " << k + 1;
    }
  }
}

TEST(AxisLimiter, ResetForgetsThePreviousCommands) {
  AxisLimiter limiter{{.max_acceleration = 0.5}};
  for (int k = 0; k < 5; ++k) limiter.limit(1.0, 0.1);
  limiter.reset();
  EXPECT_NEAR(limiter.limit(1.0, 0.1), 0.05, 1e-12);  // from rest again: 0.5 m/s^2 x 0.1 s
}

}  // namespace
}  // namespace wmr
