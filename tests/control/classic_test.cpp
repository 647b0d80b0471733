#include <gtest/gtest.h>

#include <cmath>

#include "control/controller_spec.hpp"
#include "core/diff_drive.hpp"
#include "experiment/run.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "scenario/load.hpp"
#include "sim/simulation.hpp"
#include "test_support.hpp"
#include "trajectory/analytic.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;

// The twist a controller asked for; every law here asks for a twist.
Twist twist_of(const ControlDecision& decision) { return std::get<Twist>(decision.request); }

// On a circle of radius R at angular speed w the reference twist is (R |w|, w), whatever the
// sign of w; Kanayama's law must output exactly that when the robot sits on the reference.
TEST(Kanayama, OnTheReferenceOutputsTheReferenceTwist) {
  for (const double w : {0.15, -0.15, 0.4}) {
    const CircleTrajectory circle({{1.0, 2.0}, 2.0, w, 0.4});
    KanayamaController controller(KanayamaParams{});
    for (double t = 0.0; t < 30.0; t += 2.7) {
      const ReferenceSample r = circle.at(t);
      const Pose2 on_reference{r.position.x(), r.position.y(),
                               std::atan2(r.velocity.y(), r.velocity.x())};
      const Twist twist = twist_of(controller.decide(t, on_reference, r));
      EXPECT_NEAR(twist.linear, 2.0 * std::abs(w), 1e-12) << "w=" << w << " t=" << t;
      EXPECT_NEAR(twist.angular, w, 1e-12) << "w=" << w << " t=" << t;
    }
  }
}

// A second method for the yaw rate: the reference heading differentiated numerically.
TEST(Kanayama, ReferenceYawRateIsTheHeadingsDerivative) {
  const SinusoidTrajectory sinusoid({{0.0, 0.0}, 1.0, 0.3, 0.2});
  const auto heading = [&](double t) {
    const Vec2 v = sinusoid.at(t).velocity;
    return std::atan2(v.y(), v.x());
  };
  constexpr double h = 1e-5;
  for (double t = 0.3; t < 40.0; t += 1.7) {
    const ReferenceMotion m = reference_motion(sinusoid.at(t), 0.0);
    EXPECT_NEAR(m.pose.theta, heading(t), 1e-15);
    EXPECT_NEAR(m.twist.angular, (heading(t + h) - heading(t - h)) / (2 * h), 1e-8) << t;
    EXPECT_NEAR(m.twist.linear, sinusoid.at(t).velocity.norm(), 1e-15);
  }
}

TEST(Kanayama, HoldsTheLastHeadingWhereTheReferenceStops) {
  const ReferenceSample standing{{1.0, 1.0}, Vec2::Zero(), Vec2::Zero()};
  const ReferenceMotion m = reference_motion(standing, 0.7);
  EXPECT_EQ(m.pose.theta, 0.7);
  EXPECT_EQ(m.twist.linear, 0.0);
  EXPECT_EQ(m.twist.angular, 0.0);
}

// The circle through R tangent to the heading and through the goal has the curvature
// 2 sin(alpha) / L: its centre lies on R's normal, equally far from R and from the goal.
TEST(PurePursuit, CurvatureIsThatOfTheTangentCircleThroughTheGoal) {
  for (const double heading : {0.0, 0.7, -2.5}) {
    for (const double alpha : {0.3, -0.9, 1.4}) {
      const Pose2 pose{1.0, 2.0, heading};
      const double lookahead = 0.4;
      const Vec2 goal =
          pose.position() + lookahead * Vec2{std::cos(heading + alpha), std::sin(heading + alpha)};
      const double curvature = pursuit_curvature(pose, goal);
      EXPECT_NEAR(curvature, 2.0 * std::sin(alpha) / lookahead, 1e-12);
      const Vec2 normal{-std::sin(heading), std::cos(heading)};
      const Vec2 centre = pose.position() + normal / curvature;
      EXPECT_NEAR((goal - centre).norm(), std::abs(1.0 / curvature), 1e-12);
    }
  }
}

// On a straight path at lateral offset h the goal a lookahead L away is at
// (sqrt(L^2 - h^2), h) in the robot frame, so the curvature is 2 h / L^2. The goal is
// interpolated linearly between path steps 2 mm apart, along which the distance to R bends
// by less than (2 mm)^2 / (2 L): 4 um at most.
TEST(PurePursuit, FindsTheGoalOnAStraightPath) {
  const double offset = 0.1;
  const LineTrajectory line({{-0.2, offset}, {0.2, 0.0}});
  PurePursuitParams params;
  params.lookahead = 0.5;
  PurePursuitController controller(params, line);
  controller.reset();
  const Twist twist = twist_of(controller.decide(1.0, {0.0, 0.0, 0.0}, line.at(1.0)));
  EXPECT_NEAR(controller.goal().x(), std::sqrt(0.25 - offset * offset), 4e-6);
  EXPECT_NEAR(controller.goal().y(), offset, 1e-12);
  // R is abeam of r(1 s), so the speed is the reference's, 0.2 m/s.
  EXPECT_NEAR(twist.linear, 0.2, 1e-12);
  EXPECT_NEAR(twist.angular / twist.linear, 2.0 * offset / 0.25, 2e-5);
}

// B = R + b (cos, sin) with B_dot = r_dot + K (r - B) makes each world component of
// e = r - B decay as e^(-k t). The zero-order hold at dt = 1 ms changes each rate by about
// k dt / 2 and B's velocity turns within a period; both stay under 0.5 % of e(0) here.
TEST(PointOffsetIol, PointBFollowsItsLinearErrorDynamics) {
  PointOffsetIolParams params;
  params.b_offset = 0.15;
  params.k_x = 1.0;
  params.k_y = 2.5;
  const CircleTrajectory circle({{0.0, 0.0}, 1.0, 0.2, 0.0});
  PointOffsetIolController controller(params);
  KinematicPlant plant(kShippedGeometry);
  const RunLog log = simulate(circle, controller, {kShippedGeometry, 0.05, {}, {}}, plant,
                              {0.3, -0.4, 0.5}, {4.0, 0.001});
  ASSERT_FALSE(log.failure);
  const Vec2 e0 = log.rows.front().reference.position - offset_point(params, log.rows.front().pose);
  ASSERT_GT(e0.norm(), 0.3);
  for (std::size_t k = 0; k < log.rows.size(); k += 250) {
    const LogRow& row = log.rows[k];
    const Vec2 e = row.reference.position - offset_point(params, row.pose);
    EXPECT_NEAR(e.x(), e0.x() * std::exp(-params.k_x * row.t), 0.005 * e0.norm()) << row.t;
    EXPECT_NEAR(e.y(), e0.y() * std::exp(-params.k_y * row.t), 0.005 * e0.norm()) << row.t;
  }
}

TEST(CarrotClassic, SteersByTheBearingAndDrivesByTheDistance) {
  CarrotClassicParams params;
  params.k_heading = 1.5;
  params.k_distance = 0.8;
  constexpr double kRho = 0.05;  // [m]
  CarrotClassicController controller(params, kRho);
  const ReferenceSample carrot{{1.0, 1.0}, {0.2, 0.0}, Vec2::Zero()};
  const Pose2 pose{0.0, 0.0, 0.2};
  const Twist twist = twist_of(controller.decide(0.0, pose, carrot));
  EXPECT_NEAR(twist.angular, 1.5 * (M_PI / 4 - 0.2), 1e-12);
  EXPECT_NEAR(twist.linear, 0.8 * (std::sqrt(2.0) - kRho), 1e-12);

  params.speed = CarrotSpeed::kReference;
  CarrotClassicController at_reference_speed(params, kRho);
  EXPECT_NEAR(twist_of(at_reference_speed.decide(0.0, pose, carrot)).linear, 0.2, 1e-15);
  // Closer than rho it stops rather than backs up.
  const ReferenceSample close{{0.01, 0.0}, {0.2, 0.0}, Vec2::Zero()};
  EXPECT_EQ(twist_of(controller.decide(0.0, pose, close)).linear, 0.0);
}

TEST(SharedLimit, EveryControllerGoesThroughTheSameWheelSpeedLimit) {
  const LineTrajectory line({{0.0, 0.0}, {0.2, 0.0}});
  for (const std::string_view type : kControllerNames) {
    ControllerSpec spec;
    spec.type = type;
    spec.max_wheel_speed = 0.5;
    const auto controller = make_controller(spec, kShippedGeometry, line);
    CommandStage stage(spec.command_settings(kShippedGeometry), 0.05);
    // Far off the path: every law asks for more than 0.5 rad/s.
    const Pose2 pose{-1.0, 1.5, 2.0};
    const ControlCommand c =
        stage.command(controller->decide(0.0, pose, line.at(0.0)), pose, line.at(0.0));
    EXPECT_TRUE(c.limited()) << type;
    EXPECT_NEAR(std::max(std::abs(c.wheels.right), std::abs(c.wheels.left)), 0.5, 1e-12) << type;
    const Twist back = wheels_to_twist(kShippedGeometry, c.wheels);
    EXPECT_NEAR(back.linear, c.twist.linear, 1e-12);
    EXPECT_NEAR(back.angular, c.twist.angular, 1e-12);
  }
}

// Every controller, at its documented defaults, tracks the shipped line and circle on the
// ideal plant: after the 10 s transient R stays within 1 cm RMS of the path, and the robot
// keeps to the schedule, within 0.4 m RMS of r(t) (the carrot controllers trail by design).
struct TrackingCase {
  std::string_view type;
  const char* scenario;
};

class ClassicTracking : public ::testing::TestWithParam<TrackingCase> {};

TEST_P(ClassicTracking, TracksOnTheKinematicPlant) {
  Scenario s = load_scenario(test::source_dir() / "scenarios" /
                             (std::string(GetParam().scenario) + ".yaml"));
  s.controller.type = GetParam().type;
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  ASSERT_FALSE(run.failed());
  const PlantRun& p = run.plants.front();
  EXPECT_LT(p.metrics.rms_cross_track_settled, 0.01);
  EXPECT_LT(p.metrics.rms_distance_settled, 0.4);
}

std::vector<TrackingCase> tracking_cases() {
  std::vector<TrackingCase> cases;
  for (const std::string_view type : kControllerNames) {
    for (const char* scenario : {"line", "circle"}) cases.push_back({type, scenario});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllControllers, ClassicTracking, ::testing::ValuesIn(tracking_cases()),
                         [](const ::testing::TestParamInfo<TrackingCase>& param_info) {
                           return std::string(param_info.param.type) + "_" +
                                  param_info.param.scenario;
                         });

}  // namespace
}  // namespace wmr
