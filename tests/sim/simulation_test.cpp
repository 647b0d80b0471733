#include "sim/simulation.hpp"

#include <gtest/gtest.h>

#include "control/controllers/carrot_iol.hpp"
#include "core/diff_drive.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "test_support.hpp"
#include "trajectory/analytic.hpp"

namespace wmr {
namespace {

using test::kShippedGeometry;

TEST(StepCount, RoundsDurationOverDt) {
  EXPECT_EQ(step_count({40.0, 0.05}), 800u);
  EXPECT_EQ(step_count({1.01, 0.05}), 20u);  // 20.2 rounds down
  EXPECT_EQ(step_count({1.03, 0.05}), 21u);  // 20.6 rounds up
}

TEST(Simulate, FollowsTheDiscreteTimeContract) {
  const CircleTrajectory circle({{0.0, 0.0}, 2.0, 0.15, 0.0});
  CarrotIolParams params;
  CarrotIolController controller(params);
  // A wheel limit low enough to act in the start-up.
  const CommandSettings limit{kShippedGeometry, params.rho, 3.0, {}};
  KinematicPlant plant(kShippedGeometry);
  const Pose2 start{1.5, -0.3, 0.0};
  const SimulationTiming timing{2.03, 0.05};  // N = round(40.6) = 41
  const RunLog log = simulate(circle, controller, limit, plant, start, timing);

  ASSERT_EQ(log.rows.size(), 42u);
  EXPECT_FALSE(log.failure);
  Pose2 expected = start;
  bool any_limited = false;
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const LogRow& row = log.rows[k];
    // Row k: t_k = k dt; the pose measured at t_k; the reference at t_k; the command computed
    // from them; and the pose of row k+1 is that command held over dt.
    EXPECT_DOUBLE_EQ(row.t, static_cast<double>(k) * timing.dt);
    EXPECT_EQ(row.pose.x, expected.x);
    EXPECT_EQ(row.pose.y, expected.y);
    EXPECT_EQ(row.pose.theta, expected.theta);
    EXPECT_EQ(row.reference.position, circle.at(row.t).position);
    EXPECT_EQ(row.reference.velocity, circle.at(row.t).velocity);
    CommandStage stage(limit, timing.dt);
    const ControlCommand command = stage.command(
        controller.decide(row.t, expected, circle.at(row.t)), expected, circle.at(row.t));
    EXPECT_EQ(row.command.wheels.right, command.wheels.right);
    EXPECT_EQ(row.command.wheels.left, command.wheels.left);
    EXPECT_LE(std::max(std::abs(row.command.wheels.right), std::abs(row.command.wheels.left)),
              3.0 + 1e-12);
    any_limited |= row.command.limited();
    expected =
        integrate_unicycle(expected, wheels_to_twist(kShippedGeometry, command.wheels), timing.dt);
  }
  EXPECT_TRUE(any_limited);
}

// A plant whose pose turns to NaN after a few steps, to check the loop stops where it enters.
class FaultyPlant final : public Plant {
 public:
  std::string_view name() const override { return "faulty"; }
  void reset(const Pose2& pose) override { pose_ = pose; }
  void apply(const WheelSpeeds&) override {}
  void advance(double) override {
    if (++steps_ == 3) pose_.x = std::nan("");
  }
  Pose2 pose() const override { return pose_; }
  RobotSnapshot snapshot() const override { return {}; }

 private:
  Pose2 pose_;
  int steps_ = 0;
};

TEST(Simulate, StopsAtTheFirstNonFinitePose) {
  const LineTrajectory line({{1.0, 0.0}, {0.1, 0.0}});
  CarrotIolController controller(CarrotIolParams{});
  FaultyPlant plant;
  const RunLog log =
      simulate(line, controller, {kShippedGeometry, 0.05, {}, {}}, plant, {}, {1.0, 0.05});
  ASSERT_TRUE(log.failure);
  EXPECT_EQ(log.rows.size(), 3u);
  EXPECT_NE(log.failure->find("step 3"), std::string::npos) << *log.failure;
}

}  // namespace
}  // namespace wmr
