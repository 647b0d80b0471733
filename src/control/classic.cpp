#include "control/classic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"

namespace wmr {

namespace {

// Pure pursuit walks the path in steps of its time parameter. At the scenarios' speeds
// (0.2-0.75 m/s) a step is 2-8 mm of path, and the goal is interpolated between steps.
constexpr double kPathStep = 0.01;  // [s]
// The nearest point is searched from the last one to this far past the schedule, so a robot
// that runs ahead of its reference still finds itself, and a path that comes back near
// itself later (a circle) does not capture the search.
constexpr double kNearestWindow = 2.0;  // [s]
// Where no path point lies a lookahead away (the path stops), the goal is the farthest one
// found within this much path time.
constexpr double kLookaheadHorizon = 20.0;  // [s]
// Below this speed [m/s] the reference is taken as standing still: it has no heading.
constexpr double kStandingSpeed = 1e-9;

ControlCommand finish(const Twist& twist, const SharedControl& shared,
                      const DiffDriveGeometry& geometry, const Pose2& pose,
                      const ReferenceSample& reference) {
  ControlCommand command;
  command.errors = carrot_errors(pose, reference.position, shared.rho);
  command_wheels(geometry, twist, shared.max_wheel_speed, command);
  return command;
}

// A unit vector along the reference's motion, or along the robot where it stands still.
Vec2 along_track(const ReferenceSample& reference, const Pose2& pose) {
  const double speed = reference.velocity.norm();
  if (speed > kStandingSpeed) return reference.velocity / speed;
  return {std::cos(pose.theta), std::sin(pose.theta)};
}

}  // namespace

ReferenceMotion reference_motion(const ReferenceSample& reference, double held_heading) {
  const Vec2& v = reference.velocity;
  const Vec2& a = reference.acceleration;
  const double speed_sq = v.squaredNorm();
  ReferenceMotion motion;
  motion.pose = {reference.position.x(), reference.position.y(), held_heading};
  if (std::sqrt(speed_sq) <= kStandingSpeed) return motion;
  motion.pose.theta = std::atan2(v.y(), v.x());
  // The heading's rate: the curvature (v x a) / |v|^3 times the speed |v|.
  motion.twist = {std::sqrt(speed_sq), (v.x() * a.y() - v.y() * a.x()) / speed_sq};
  return motion;
}

Twist kanayama_twist(const KanayamaParams& params, const Pose2& pose,
                     const ReferenceMotion& reference) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double dx = reference.pose.x - pose.x;
  const double dy = reference.pose.y - pose.y;
  const double e_x = c * dx + s * dy;
  const double e_y = -s * dx + c * dy;
  const double e_theta = wrap_angle(reference.pose.theta - pose.theta);
  const double v_r = reference.twist.linear;
  return {v_r * std::cos(e_theta) + params.k_x * e_x,
          reference.twist.angular + v_r * (params.k_y * e_y + params.k_theta * std::sin(e_theta))};
}

double pursuit_curvature(const Pose2& pose, const Vec2& goal) {
  const Vec2 offset = goal - pose.position();
  const double distance = offset.norm();
  if (distance == 0.0) return 0.0;
  // sin(alpha) is the goal's lateral coordinate in the robot frame over its distance.
  const double lateral = -std::sin(pose.theta) * offset.x() + std::cos(pose.theta) * offset.y();
  return 2.0 * (lateral / distance) / distance;
}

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

ControlCommand CarrotClassicController::step(double /*t*/, const Pose2& pose,
                                             const ReferenceSample& reference) {
  const CarrotErrors errors = carrot_errors(pose, reference.position, shared_.rho);
  const double v = params_.speed == CarrotSpeed::kReference
                       ? reference.velocity.norm()
                       : std::max(0.0, params_.k_distance * errors.e_l);
  return finish({v, params_.k_heading * errors.e_theta}, shared_, geometry_, pose, reference);
}

ControlCommand PurePursuitController::step(double t, const Pose2& pose,
                                           const ReferenceSample& reference) {
  const Vec2 robot = pose.position();
  const auto path_at = [&](double s) { return path_.at(s).position; };

  // The nearest path point, searched forward only.
  const double search_end = std::max(nearest_time_, t) + kNearestWindow;
  double nearest = nearest_time_;
  double nearest_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0;; ++i) {
    const double s = nearest_time_ + static_cast<double>(i) * kPathStep;
    if (s > search_end) break;
    const double d_sq = (path_at(s) - robot).squaredNorm();
    if (d_sq < nearest_sq) {
      nearest_sq = d_sq;
      nearest = s;
    }
  }
  nearest_time_ = nearest;

  // The goal: the first path point past the nearest one that lies a lookahead away,
  // interpolated between path steps. Off the path by more than L, it is the nearest point.
  Vec2 previous = path_at(nearest);
  double previous_distance = std::sqrt(nearest_sq);
  goal_ = previous;
  double farthest = previous_distance;
  if (previous_distance < params_.lookahead) {
    for (std::size_t i = 1;; ++i) {
      const double s = nearest + static_cast<double>(i) * kPathStep;
      if (s > nearest + kLookaheadHorizon) break;
      const Vec2 point = path_at(s);
      const double distance = (point - robot).norm();
      if (distance >= params_.lookahead) {
        const double fraction =
            (params_.lookahead - previous_distance) / (distance - previous_distance);
        goal_ = previous + fraction * (point - previous);
        break;
      }
      if (distance > farthest) {
        farthest = distance;
        goal_ = point;
      }
      previous = point;
      previous_distance = distance;
    }
  }

  const double lag = (reference.position - robot).dot(along_track(reference, pose));
  const double v = std::max(0.0, reference.velocity.norm() + params_.k_speed * lag);
  return finish({v, pursuit_curvature(pose, goal_) * v}, shared_, geometry_, pose, reference);
}

ControlCommand PointOffsetIolController::step(double /*t*/, const Pose2& pose,
                                              const ReferenceSample& reference) {
  return finish(point_offset_twist(params_, pose, reference), shared_, geometry_, pose, reference);
}

ControlCommand KanayamaController::step(double /*t*/, const Pose2& pose,
                                        const ReferenceSample& reference) {
  const ReferenceMotion motion = reference_motion(reference, held_heading_.value_or(pose.theta));
  held_heading_ = motion.pose.theta;
  return finish(kanayama_twist(params_, pose, motion), shared_, geometry_, pose, reference);
}

}  // namespace wmr
