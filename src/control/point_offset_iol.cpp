#include "control/point_offset_iol.hpp"

#include <cmath>

namespace wmr {

Vec2 offset_point(const PointOffsetIolParams& params, const Pose2& pose) {
  return pose.position() + params.b_offset * Vec2{std::cos(pose.theta), std::sin(pose.theta)};
}

Twist point_offset_twist(const PointOffsetIolParams& params, const Pose2& pose,
                         const ReferenceSample& reference) {
  const Vec2 error = reference.position - offset_point(params, pose);
  const Vec2 wanted = reference.velocity + Vec2{params.k_x * error.x(), params.k_y * error.y()};
  // B_dot = [c, -b s; s, b c] (v, w); the matrix's determinant is b, never zero.
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  return {c * wanted.x() + s * wanted.y(), (-s * wanted.x() + c * wanted.y()) / params.b_offset};
}

ControlCommand PointOffsetIolController::step(double /*t*/, const Pose2& pose,
                                              const ReferenceSample& reference) {
  return command_for_twist(point_offset_twist(params_, pose, reference), shared_, geometry_, pose,
                           reference);
}

std::unique_ptr<Controller> make_controller(const PointOffsetIolParams& params,
                                            const ControllerContext& context) {
  return std::make_unique<PointOffsetIolController>(params, context.shared, context.geometry);
}

}  // namespace wmr
