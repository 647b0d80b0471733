#pragma once

#include <optional>

#include "control/controller.hpp"
#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

// The classic tracking controllers that users compare the paper's with. Each one maps the
// pose and the reference to a twist; the shared wheel-speed limit (command_wheels) and the
// shared error columns (carrot_errors at `rho`) are applied the same way for all of them.

/// What every controller shares: the wheel-speed limit and the gap used for the logged errors.
struct SharedControl {
  double rho = 0.05;                      // [m], the carrot gap of the logged e_l
  std::optional<double> max_wheel_speed;  // [rad/s]
};

/// How the classic Follow-the-Carrot chooses its forward speed.
enum class CarrotSpeed {
  kDistance,   // v = k_distance (d - rho), never negative: it closes on the carrot
  kReference,  // v = |r_dot(t)|, the carrot's own speed
};

/// Barton (2001): steer toward the carrot (the timed reference point) in proportion to the
/// bearing error; drive at the chosen speed.
struct CarrotClassicParams {
  double k_heading = 2.0;  // [1/s], w = k_heading * e_theta
  CarrotSpeed speed = CarrotSpeed::kDistance;
  double k_distance = 1.0;  // [1/s], for CarrotSpeed::kDistance
};

/// Coulter (1992): aim at the point of the geometric path `lookahead` ahead of the robot and
/// drive the circle through it, curvature 2 sin(alpha) / L. The path is the trajectory's;
/// its timing sets only the speed: v = |r_dot(t)| + k_speed * (along-track lag of R behind
/// r(t)), never negative, so the robot keeps to the schedule.
struct PurePursuitParams {
  double lookahead = 0.3;  // L [m]
  double k_speed = 1.0;    // [1/s]
};

/// Input-output linearisation of the point B = R + b_offset (cos theta, sin theta), which
/// tracks r(t) with feedforward: B_dot = r_dot + K (r - B), so e = r - B obeys e_dot = -K e.
struct PointOffsetIolParams {
  double b_offset = 0.1;  // [m], how far B is ahead of the axle
  double k_x = 1.0;       // [1/s], gain on the world-x error of B
  double k_y = 1.0;       // [1/s], gain on the world-y error of B
};

/// Kanayama et al. (1990): the reference pose has the heading of r_dot and the twist
/// (|r_dot|, curvature * |r_dot|); with the error (e_x, e_y, e_theta) in the robot frame,
///   v = v_r cos e_theta + k_x e_x,  w = w_r + v_r (k_y e_y + k_theta sin e_theta).
struct KanayamaParams {
  double k_x = 1.0;      // [1/s]
  double k_y = 10.0;     // [1/m^2]
  double k_theta = 4.0;  // [1/m]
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

/// Pure pursuit's curvature [1/m] toward `goal`: 2 sin(alpha) / |goal - R|, with alpha the
/// bearing of the goal in the robot frame. Zero when the goal is on R.
double pursuit_curvature(const Pose2& pose, const Vec2& goal);

/// The point-offset twist that makes B_dot = r_dot + K (r - B) (no limit).
Twist point_offset_twist(const PointOffsetIolParams& params, const Pose2& pose,
                         const ReferenceSample& reference);

/// The position of B for the pose.
Vec2 offset_point(const PointOffsetIolParams& params, const Pose2& pose);

class CarrotClassicController final : public Controller {
 public:
  CarrotClassicController(const CarrotClassicParams& params, const SharedControl& shared,
                          const DiffDriveGeometry& geometry)
      : params_(params), shared_(shared), geometry_(geometry) {}
  ControlCommand step(double t, const Pose2& pose, const ReferenceSample& reference) override;

 private:
  CarrotClassicParams params_;
  SharedControl shared_;
  DiffDriveGeometry geometry_;
};

class PurePursuitController final : public Controller {
 public:
  /// `path` must outlive the controller; its positions are the geometric path.
  PurePursuitController(const PurePursuitParams& params, const SharedControl& shared,
                        const DiffDriveGeometry& geometry, const Trajectory& path)
      : params_(params), shared_(shared), geometry_(geometry), path_(path) {}
  void reset() override { nearest_time_ = 0.0; }
  ControlCommand step(double t, const Pose2& pose, const ReferenceSample& reference) override;

  /// The goal point of the last step, for tests.
  const Vec2& goal() const { return goal_; }

 private:
  PurePursuitParams params_;
  SharedControl shared_;
  DiffDriveGeometry geometry_;
  const Trajectory& path_;
  double nearest_time_ = 0.0;  // [s], path parameter of the nearest path point, never decreasing
  Vec2 goal_ = Vec2::Zero();
};

class PointOffsetIolController final : public Controller {
 public:
  PointOffsetIolController(const PointOffsetIolParams& params, const SharedControl& shared,
                           const DiffDriveGeometry& geometry)
      : params_(params), shared_(shared), geometry_(geometry) {}
  ControlCommand step(double t, const Pose2& pose, const ReferenceSample& reference) override;

 private:
  PointOffsetIolParams params_;
  SharedControl shared_;
  DiffDriveGeometry geometry_;
};

class KanayamaController final : public Controller {
 public:
  KanayamaController(const KanayamaParams& params, const SharedControl& shared,
                     const DiffDriveGeometry& geometry)
      : params_(params), shared_(shared), geometry_(geometry) {}
  void reset() override { held_heading_.reset(); }
  ControlCommand step(double t, const Pose2& pose, const ReferenceSample& reference) override;

 private:
  KanayamaParams params_;
  SharedControl shared_;
  DiffDriveGeometry geometry_;
  std::optional<double> held_heading_;  // [rad], the reference heading last seen moving
};

}  // namespace wmr
