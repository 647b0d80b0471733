#include "control/controllers/carrot_classic.hpp"

#include <algorithm>

namespace wmr {

ControlCommand CarrotClassicController::step(double /*t*/, const Pose2& pose,
                                             const ReferenceSample& reference) {
  const CarrotErrors errors = carrot_errors(pose, reference.position, shared_.rho);
  const double v = params_.speed == CarrotSpeed::kReference
                       ? reference.velocity.norm()
                       : std::max(0.0, params_.k_distance * errors.e_l);
  return command_for_twist({v, params_.k_heading * errors.e_theta}, shared_, geometry_, pose,
                           reference);
}

std::unique_ptr<Controller> make_controller(const CarrotClassicParams& params,
                                            const ControllerContext& context) {
  return std::make_unique<CarrotClassicController>(params, context.shared, context.geometry);
}

}  // namespace wmr
