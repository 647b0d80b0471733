#pragma once

#include <array>
#include <memory>
#include <vector>

#include "control/controller.hpp"
#include "control/gain_limit.hpp"
#include "control/tuning_window.hpp"
#include "core/params.hpp"

namespace wmr {

/// How the classic Follow-the-Carrot chooses its forward speed.
enum class CarrotSpeed {
  kDistance,   // v = k_distance (d - rho), never negative: it closes on the carrot
  kReference,  // v = |r_dot(t)|, the carrot's own speed
};
constexpr auto enum_names(CarrotSpeed) {
  return std::array{EnumName<CarrotSpeed>{CarrotSpeed::kDistance, "distance"},
                    EnumName<CarrotSpeed>{CarrotSpeed::kReference, "reference"}};
}

/// Barton (2001): steer toward the carrot (the timed reference point) in proportion to the
/// bearing error; drive at the chosen speed.
struct CarrotClassicParams {
  static constexpr std::string_view kName = "carrot_classic";
  static constexpr std::string_view kDoc = "Barton's Follow-the-Carrot: w = k_heading e_theta";
  // The window the comparison tunes the gains in (control/tuning_window.hpp).
  static constexpr std::array kTuningWindow{TuningAxis{{"k_heading"}, 1.25, 2.0, 4, 2},
                                            TuningAxis{{"k_distance"}, 0.625, 2.0, 4, 3}};
  double k_heading = 2.0;  // [1/s], w = k_heading * e_theta
  CarrotSpeed speed = CarrotSpeed::kDistance;
  double k_distance = 1.0;  // [1/s], for CarrotSpeed::kDistance

  // Each error decays as e' = (1 - k dt) e over a held step: past 2/dt it alternates and grows.
  static std::vector<GainLimit> held_step_limits(const CarrotClassicParams& p, double dt,
                                                 double /*speed*/) {
    return {{"k_heading", p.k_heading, 2.0 / dt, "2/dt"},
            {"k_distance", p.k_distance, 2.0 / dt, "2/dt"}};
  }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.k_heading, {.name = "k_heading",
                          .unit = "1/s",
                          .doc = "turn rate per radian of bearing error",
                          .range = positive_gain(),
                          .gain = true});
    v.field(s.speed, {.name = "speed",
                      .doc = "forward speed: k_distance (d - rho), or the carrot's own",
                      .gain = true});
    v.field(s.k_distance, {.name = "k_distance",
                           .unit = "1/s",
                           .doc = "forward speed per metre of e_l, with speed: distance",
                           .range = positive_gain(),
                           .gain = true});
  }
};

class CarrotClassicController final : public Controller {
 public:
  /// `rho` [m] is the gap the distance speed closes to.
  CarrotClassicController(const CarrotClassicParams& params, double rho)
      : params_(params), rho_(rho) {}
  ControlDecision decide(double t, const Pose2& pose, const ReferenceSample& reference) override;

 private:
  CarrotClassicParams params_;
  double rho_;  // [m]
};

std::unique_ptr<Controller> make_controller(const CarrotClassicParams& params,
                                            const ControllerContext& context);

}  // namespace wmr
