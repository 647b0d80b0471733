#include "control/controllers/carrot_classic.hpp"

#include <algorithm>

namespace wmr {

ControlDecision CarrotClassicController::decide(double /*t*/, const Pose2& pose,
                                                const ReferenceSample& reference) {
  const CarrotErrors errors = carrot_errors(pose, reference.position, rho_);
  const double v = params_.speed == CarrotSpeed::kReference
                       ? reference.velocity.norm()
                       : std::max(0.0, params_.k_distance * errors.e_l);
  return {.request = Twist{v, params_.k_heading * errors.e_theta}};
}

std::unique_ptr<Controller> make_controller(const CarrotClassicParams& params,
                                            const ControllerContext& context) {
  return std::make_unique<CarrotClassicController>(params, context.rho);
}

}  // namespace wmr
