#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "control/controller.hpp"
#include "control/gain_limit.hpp"
#include "control/tuning_window.hpp"
#include "core/params.hpp"

namespace wmr {

/// Kanayama et al. (1990): the reference pose has the heading of r_dot and the twist
/// (|r_dot|, curvature * |r_dot|); with the error (e_x, e_y, e_theta) in the robot frame,
///   v = v_r cos e_theta + k_x e_x,  w = w_r + v_r (k_y e_y + k_theta sin e_theta).
struct KanayamaParams {
  static constexpr std::string_view kName = "kanayama";
  static constexpr std::string_view kDoc = "Kanayama's tracking law on the reference pose";
  // The window the comparison tunes the gains in (control/tuning_window.hpp).
  static constexpr std::array kTuningWindow{TuningAxis{{"k_x"}, 2.5, 2.0, 3, 3},
                                            TuningAxis{{"k_y"}, 25.0, 2.0, 3, 3},
                                            TuningAxis{{"k_theta"}, 4.0, 2.0, 3, 3}};
  double k_x = 1.0;      // [1/s]
  double k_y = 10.0;     // [1/m^2]
  double k_theta = 4.0;  // [1/m]

  // The along-track error decays as e_x' = (1 - k_x dt) e_x over a held step.
  static std::vector<GainLimit> held_step_limits(const KanayamaParams& p, double dt,
                                                 double /*speed*/) {
    return {{"k_x", p.k_x, 2.0 / dt, "2/dt"}};
  }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.k_x, {.name = "k_x",
                    .unit = "1/s",
                    .doc = "gain on the along-track error",
                    .range = positive_gain(),
                    .gain = true});
    v.field(s.k_y, {.name = "k_y",
                    .unit = "1/m^2",
                    .doc = "gain on the cross-track error",
                    .range = positive_gain(),
                    .gain = true});
    v.field(s.k_theta, {.name = "k_theta",
                        .unit = "1/m",
                        .doc = "gain on the heading error",
                        .range = positive_gain(),
                        .gain = true});
  }
};

/// The reference pose and twist of a trajectory sample, as Kanayama's law reads them.
/// Where the reference stands still its heading is undefined; `held_heading` is used then.
struct ReferenceMotion {
  Pose2 pose;
  Twist twist;
};
ReferenceMotion reference_motion(const ReferenceSample& reference, double held_heading);

/// Kanayama's twist for the robot at `pose` and the reference motion (no limit).
Twist kanayama_twist(const KanayamaParams& params, const Pose2& pose,
                     const ReferenceMotion& reference);

class KanayamaController final : public Controller {
 public:
  explicit KanayamaController(const KanayamaParams& params) : params_(params) {}
  void reset() override { held_heading_.reset(); }
  ControlDecision decide(double t, const Pose2& pose, const ReferenceSample& reference) override;

 private:
  KanayamaParams params_;
  std::optional<double> held_heading_;  // [rad], the reference heading last seen moving
};

std::unique_ptr<Controller> make_controller(const KanayamaParams& params,
                                            const ControllerContext& context);

}  // namespace wmr
