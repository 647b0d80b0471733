#pragma once

#include <array>
// A controller in one file: the parameters, the law and its factory. (The longer laws keep a
// source beside their header; both forms are picked up from list.cmake.)

#include <cmath>
#include <memory>
#include <vector>

#include "control/controller.hpp"
#include "control/gain_limit.hpp"
#include "control/tuning_window.hpp"
#include "core/params.hpp"

namespace wmr {

/// Input-output linearisation of the point B = R + b_offset (cos theta, sin theta), which
/// tracks r(t) with feedforward: B_dot = r_dot + K (r - B), so e = r - B obeys e_dot = -K e.
struct PointOffsetIolParams {
  static constexpr std::string_view kName = "point_offset_iol";
  static constexpr std::string_view kDoc =
      "input-output linearisation of a point ahead of the axle";
  // The window the comparison tunes the gains in (control/tuning_window.hpp).
  static constexpr std::array kTuningWindow{TuningAxis{{"b_offset"}, 0.025, 2.0, 4, 2},
                                            TuningAxis{{"k_x", "k_y"}, 0.5, 2.0, 4, 3}};
  double b_offset = 0.1;  // [m], how far B is ahead of the axle
  double k_x = 1.0;       // [1/s], gain on the world-x error of B
  double k_y = 1.0;       // [1/s], gain on the world-y error of B

  // Each component of B's error decays as e' = (1 - k dt) e over a held step.
  static std::vector<GainLimit> held_step_limits(const PointOffsetIolParams& p, double dt,
                                                 double /*speed*/) {
    return {{"k_x", p.k_x, 2.0 / dt, "2/dt"}, {"k_y", p.k_y, 2.0 / dt, "2/dt"}};
  }

  // Each component of B's error decays as e' = -k e.
  static std::vector<TimeConstant> time_constants(const PointOffsetIolParams& p) {
    return {{"k_x", 1.0 / std::abs(p.k_x)}, {"k_y", 1.0 / std::abs(p.k_y)}};
  }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.b_offset, {.name = "b_offset",
                         .unit = "m",
                         .doc = "how far the tracked point B is ahead of the axle",
                         .range = positive(),
                         .gain = true});
    v.field(s.k_x, {.name = "k_x",
                    .unit = "1/s",
                    .doc = "gain on B's world-x error",
                    .range = positive_gain(),
                    .gain = true});
    v.field(s.k_y, {.name = "k_y",
                    .unit = "1/s",
                    .doc = "gain on B's world-y error",
                    .range = positive_gain(),
                    .gain = true});
  }
};

/// The position of B for the pose.
inline Vec2 offset_point(const PointOffsetIolParams& params, const Pose2& pose) {
  return pose.position() + params.b_offset * Vec2{std::cos(pose.theta), std::sin(pose.theta)};
}

/// The point-offset twist that makes B_dot = r_dot + K (r - B) (no limit).
inline Twist point_offset_twist(const PointOffsetIolParams& params, const Pose2& pose,
                                const ReferenceSample& reference) {
  const Vec2 error = reference.position - offset_point(params, pose);
  const Vec2 wanted = reference.velocity + Vec2{params.k_x * error.x(), params.k_y * error.y()};
  // B_dot = [c, -b s; s, b c] (v, w); the matrix's determinant is b, never zero.
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  return {c * wanted.x() + s * wanted.y(), (-s * wanted.x() + c * wanted.y()) / params.b_offset};
}

class PointOffsetIolController final : public Controller {
 public:
  explicit PointOffsetIolController(const PointOffsetIolParams& params) : params_(params) {}
  ControlDecision decide(double /*t*/, const Pose2& pose,
                         const ReferenceSample& reference) override {
    return {.request = point_offset_twist(params_, pose, reference)};
  }

 private:
  PointOffsetIolParams params_;
};

inline std::unique_ptr<Controller> make_controller(const PointOffsetIolParams& params,
                                                   const ControllerContext& /*context*/) {
  return std::make_unique<PointOffsetIolController>(params);
}

}  // namespace wmr
