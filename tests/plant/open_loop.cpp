#include "plant/open_loop.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/angles.hpp"
#include "test_support.hpp"

namespace wmr::test {

const RobotDescription& shipped_robot() {
  static const RobotDescription robot =
      load_robot_description(source_dir() / "models/diff_drive.urdf");
  return robot;
}

std::vector<Pose2> drive(Plant& plant, const WheelSpeeds& wheels, double duration) {
  plant.apply(wheels);
  std::vector<Pose2> poses{plant.pose()};
  for (long k = 0; k < std::lround(duration / 0.05); ++k) {
    plant.advance(0.05);
    poses.push_back(plant.pose());
  }
  return poses;
}

Circle fit_circle(const std::vector<Pose2>& poses) {
  Eigen::MatrixXd a(poses.size(), 3);
  Eigen::VectorXd rhs(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    a.row(static_cast<Eigen::Index>(i)) << poses[i].x, poses[i].y, 1.0;
    rhs(static_cast<Eigen::Index>(i)) = -(poses[i].x * poses[i].x + poses[i].y * poses[i].y);
  }
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(rhs);
  Circle c;
  c.centre = {-def(0) / 2, -def(1) / 2};
  c.radius = std::sqrt(c.centre.squaredNorm() - def(2));
  double sum = 0.0;
  for (const Pose2& p : poses) {
    const double e = (p.position() - c.centre).norm() - c.radius;
    sum += e * e;
  }
  c.residual_rms = std::sqrt(sum / static_cast<double>(poses.size()));
  return c;
}

SteadyTurn steady_turn(Plant& plant, const WheelSpeeds& wheels, double settle, double measure) {
  plant.reset({0.0, 0.0, 0.0});
  drive(plant, wheels, settle);
  const std::vector<Pose2> poses = drive(plant, wheels, measure);
  double turned = 0.0;  // [rad], unwrapped
  for (std::size_t i = 1; i < poses.size(); ++i) {
    turned += wrap_angle(poses[i].theta - poses[i - 1].theta);
  }
  return {turned / measure, fit_circle(poses)};
}

}  // namespace wmr::test
