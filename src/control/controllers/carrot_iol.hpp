#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "control/controller.hpp"
#include "control/gain_limit.hpp"
#include "control/tuning_window.hpp"
#include "core/params.hpp"
#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// Which distance divides the error derivatives of the paper's eq. (6)-(9).
enum class DerivativeForm {
  kExact,  // d = |C_p - R|, the true derivative of d (docs/design.md, the default)
  kPaper,  // e_l = d - rho, as the paper prints it; singular where e_l -> 0
};
constexpr auto enum_names(DerivativeForm) {
  return std::array{EnumName<DerivativeForm>{DerivativeForm::kExact, "exact"},
                    EnumName<DerivativeForm>{DerivativeForm::kPaper, "paper"}};
}

/// Parameters of the Follow-the-Carrot input-output linearising controller. Its keys sit
/// directly under `controller:` (kSection is empty); rho is also the gap of every controller's
/// logged e_l.
struct CarrotIolParams {
  static constexpr std::string_view kName = "carrot_iol";
  static constexpr std::string_view kSection = "";
  // The printed gains, in the paper's notation; each {name} is a field's value.
  static constexpr std::string_view kGainsFormat = "K = diag({k_l}, {k_theta})";
  // The window the comparison tunes the gains in (control/tuning_window.hpp).
  // k_theta's window reaches one rung past the held step's limit 2/dt = 40, so that the search
  // sees the instability rather than stops short of it.
  static constexpr std::array kTuningWindow{TuningAxis{{"k_l"}, -0.25, 2.0, 4, 3},
                                            TuningAxis{{"k_theta"}, -2.5, 2.0, 4, 2}};
  double rho = 0.05;      // [m], the distance gap held between R and the carrot
  double k_l = -0.1;      // [1/s], gain on e_l
  double k_theta = -2.0;  // [1/s], gain on e_theta
  DerivativeForm derivative_form = DerivativeForm::kExact;
  // Guard for the singularity of f2 at |e_theta| = pi/2: |cos e_theta| is not allowed below
  // this in the division, which bounds the forward speed there.
  double guard_min_cos = 0.1;
  // Guard for d -> 0 (and, in the paper's form, e_l -> 0) [m]: the divisor is held at least
  // this far from zero, keeping its sign.
  double guard_min_distance = 1e-3;

  // The held step's limits (docs/design.md, discrete time): e_l' = (1 + k_l dt) e_l at rest,
  // and the heading loop's -2/dt + V/d at the pulled equilibrium, d = rho.
  static std::vector<GainLimit> held_step_limits(const CarrotIolParams& p, double dt,
                                                 double speed) {
    return {{"k_l", p.k_l, -2.0 / dt, "-2/dt"},
            {"k_theta", p.k_theta, -2.0 / dt + speed / p.rho, "-2/dt + V/rho, at d = rho"}};
  }

  // The linearised errors decay as e_l' = k_l e_l and e_theta' = k_theta e_theta.
  static std::vector<TimeConstant> time_constants(const CarrotIolParams& p) {
    return {{"k_l", 1.0 / std::abs(p.k_l)}, {"k_theta", 1.0 / std::abs(p.k_theta)}};
  }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.rho, {.name = "rho",
                    .unit = "m",
                    .doc = "distance gap held between R and the carrot; every controller's e_l "
                           "is d - rho",
                    .range = positive()});
    v.field(s.k_l, {.name = "k_l",
                    .unit = "1/s",
                    .doc = "gain on e_l: de_l/dt = k_l e_l",
                    .range = negative_gain(),
                    .gain = true});
    v.field(s.k_theta, {.name = "k_theta",
                        .unit = "1/s",
                        .doc = "gain on e_theta: de_theta/dt = k_theta e_theta",
                        .range = negative_gain(),
                        .gain = true});
    v.field(s.derivative_form, {.name = "derivative_form",
                                .doc = "exact: d divides the error derivatives; paper: e_l, as "
                                       "the paper prints them"});
    v.field(s.guard_min_cos, {.name = "guard_min_cos",
                              .doc = "floor on abs(cos e_theta) in the division by it",
                              .range = open_interval(0.0, 1.0)});
    v.field(s.guard_min_distance, {.name = "guard_min_distance",
                                   .unit = "m",
                                   .doc = "floor on the divisors d (and e_l in the paper's form)",
                                   .range = positive()});
  }
};

/// The linearising twist in closed form (docs/design.md), with the two guards, and which of
/// them acted.
ControlDecision linearizing_twist(const CarrotIolParams& params, const CarrotErrors& errors,
                                  const Vec2& carrot_velocity);

/// The control law at one step: the errors toward the carrot, then the linearising twist.
ControlDecision carrot_iol_decision(const CarrotIolParams& params, const Pose2& pose,
                                    const ReferenceSample& reference);

/// The matrices of eq. (7)-(9): de/dt = f1R r_dot + f2 u, with the chosen derivative form.
struct CarrotMatrices {
  Eigen::Matrix2d f1r;
  Eigen::Matrix2d f2;
};
CarrotMatrices carrot_matrices(DerivativeForm form, const DiffDriveGeometry& geometry,
                               const Pose2& pose, const CarrotErrors& errors);

/// Eq. (10) solved with Eigen: u = f2^-1 (K e - f1R r_dot), with no guard and no limit.
/// A second method for the tests; the closed form above is what the simulation runs.
WheelSpeeds carrot_iol_matrix_form(const CarrotIolParams& params, const DiffDriveGeometry& geometry,
                                   const Pose2& pose, const ReferenceSample& reference);

/// The paper's controller in the loop: fixed parameters, no state.
class CarrotIolController final : public Controller {
 public:
  explicit CarrotIolController(const CarrotIolParams& params) : params_(params) {}

  ControlDecision decide(double /*t*/, const Pose2& pose,
                         const ReferenceSample& reference) override {
    return carrot_iol_decision(params_, pose, reference);
  }

 private:
  CarrotIolParams params_;
};

std::unique_ptr<Controller> make_controller(const CarrotIolParams& params,
                                            const ControllerContext& context);

}  // namespace wmr
