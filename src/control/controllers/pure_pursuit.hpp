#pragma once

#include <array>
#include <memory>
#include <vector>

#include "control/controller.hpp"
#include "control/gain_limit.hpp"
#include "control/tuning_window.hpp"
#include "core/params.hpp"

namespace wmr {

/// Coulter (1992): aim at the point of the geometric path `lookahead` ahead of the robot and
/// drive the circle through it, curvature 2 sin(alpha) / L. The path is the trajectory's;
/// its timing sets only the speed: v = |r_dot(t)| + k_speed * (along-track lag of R behind
/// r(t)), never negative, so the robot keeps to the schedule.
struct PurePursuitParams {
  static constexpr std::string_view kName = "pure_pursuit";
  static constexpr std::string_view kDoc = "Coulter's pure pursuit of the geometric path";
  // The window the comparison tunes the gains in (control/tuning_window.hpp).
  static constexpr std::array kTuningWindow{TuningAxis{{"lookahead"}, 0.1, 2.0, 4, 2},
                                            TuningAxis{{"k_speed"}, 0.25, 2.0, 4, 3}};
  double lookahead = 0.3;  // L [m]
  double k_speed = 1.0;    // [1/s]

  // The lag behind r(t) decays as lag' = (1 - k_speed dt) lag over a held step.
  static std::vector<GainLimit> held_step_limits(const PurePursuitParams& p, double dt,
                                                 double /*speed*/) {
    return {{"k_speed", p.k_speed, 2.0 / dt, "2/dt"}};
  }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.lookahead, {.name = "lookahead",
                          .unit = "m",
                          .doc = "distance L from R to the goal point on the path",
                          .range = positive(),
                          .gain = true});
    v.field(s.k_speed, {.name = "k_speed",
                        .unit = "1/s",
                        .doc = "extra speed per metre that R lags behind r(t)",
                        .range = non_negative_gain(),
                        .gain = true});
  }
};

/// Pure pursuit's curvature [1/m] toward `goal`: 2 sin(alpha) / |goal - R|, with alpha the
/// bearing of the goal in the robot frame. Zero when the goal is on R.
double pursuit_curvature(const Pose2& pose, const Vec2& goal);

class PurePursuitController final : public Controller {
 public:
  /// `path` must outlive the controller; its positions are the geometric path.
  PurePursuitController(const PurePursuitParams& params, const Trajectory& path)
      : params_(params), path_(path) {}
  void reset() override { nearest_time_ = 0.0; }
  ControlDecision decide(double t, const Pose2& pose, const ReferenceSample& reference) override;

  /// The goal point of the last step, for tests.
  const Vec2& goal() const { return goal_; }

 private:
  PurePursuitParams params_;
  const Trajectory& path_;
  double nearest_time_ = 0.0;  // [s], path parameter of the nearest path point, never decreasing
  Vec2 goal_ = Vec2::Zero();
};

std::unique_ptr<Controller> make_controller(const PurePursuitParams& params,
                                            const ControllerContext& context);

}  // namespace wmr
