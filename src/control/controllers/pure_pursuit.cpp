#include "control/controllers/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// A unit vector along the reference's motion, or along the robot where it stands still.
Vec2 along_track(const ReferenceSample& reference, const Pose2& pose) {
  const double speed = reference.velocity.norm();
  if (speed > kStandingSpeed) return reference.velocity / speed;
  return {std::cos(pose.theta), std::sin(pose.theta)};
}

}  // namespace

double pursuit_curvature(const Pose2& pose, const Vec2& goal) {
  const Vec2 offset = goal - pose.position();
  const double distance = offset.norm();
  if (distance == 0.0) return 0.0;
  // sin(alpha) is the goal's lateral coordinate in the robot frame over its distance.
  const double lateral = -std::sin(pose.theta) * offset.x() + std::cos(pose.theta) * offset.y();
  return 2.0 * (lateral / distance) / distance;
}

ControlDecision PurePursuitController::decide(double t, const Pose2& pose,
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
  return {.request = Twist{v, pursuit_curvature(pose, goal_) * v}};
}

std::unique_ptr<Controller> make_controller(const PurePursuitParams& params,
                                            const ControllerContext& context) {
  return std::make_unique<PurePursuitController>(params, *context.trajectory);
}

}  // namespace wmr
