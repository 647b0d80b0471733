// The paper's claims as regression tests on the kinematic plant (and one on Bullet), with the
// verdict rules of experiment/claims.hpp. A claim that does not hold is tested as not holding.
#include "experiment/claims.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "experiment/run.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"
#include "trajectory/mixed.hpp"

namespace wmr {
namespace {

struct Runs {
  std::vector<ScenarioRun> runs;
  std::vector<std::string> labels;
  std::vector<LabelledRun> labelled(std::size_t plant = 0) const {
    std::vector<LabelledRun> out;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      out.push_back({labels[i], &runs[i].plants[plant].log, &runs[i].plants[plant].metrics});
    }
    return out;
  }
};

Runs sweep(const std::string& key, const std::vector<std::string>& values,
           const std::vector<Override>& base = {},
           std::vector<std::string> plants = {"kinematic"}) {
  Runs r;
  for (const std::string& v : values) {
    std::vector<Override> o = base;
    o.push_back({key, v});
    r.runs.push_back(
        run_scenario(load_scenario(test::source_dir() / "scenarios/mixed.yaml", o), plants));
    r.labels.push_back(v);
  }
  return r;
}

const std::vector<double>& corners() {
  static const std::vector<double> c =
      MixedTrajectory(std::get<MixedParams>(
                          load_scenario(test::source_dir() / "scenarios/mixed.yaml").trajectory))
          .corner_times();
  return c;
}

const ClaimThresholds kThresholds;

// Claims 1 and 2: with the exact form e_l follows e_l0 exp(k_l t) and the robot sits on the
// line to the carrot, so after the 10 s transient it is within millimetres of the path.
TEST(PaperClaims, TrackingHoldsOnAllTrajectories) {
  Runs fig5;
  for (const char* name : {"line", "circle", "sinusoid", "spiral"}) {
    fig5.runs.push_back(run_scenario(
        load_scenario(test::source_dir() / "scenarios" / (std::string(name) + ".yaml")),
        {"kinematic"}));
    fig5.labels.push_back(name);
  }
  EXPECT_EQ(claim_all_tracked(fig5.labelled(), kThresholds).verdict, Verdict::kHolds);
  const Runs fig6 = sweep("controller.k_theta", {"-10"});
  EXPECT_EQ(claim_mixed_tracked(fig6.labelled().front(), kThresholds).verdict, Verdict::kHolds);
}

// Claim 3: the exact form makes de_l/dt = k_l e_l whatever k_theta, so the four e_l curves
// differ only by the hold's O(dt) error: far under 10 % of e_l's size.
TEST(PaperClaims, LinearErrorIsDecoupledFromTheHeadingGain) {
  const Runs fig7 = sweep("controller.k_theta", {"-1", "-5", "-10", "-35"});
  const ClaimResult r = claim_e_l_decoupled(fig7.labelled(), kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kHolds) << r.evidence;
  std::vector<const RunLog*> logs;
  for (const ScenarioRun& run : fig7.runs) logs.push_back(&run.plants[0].log);
  EXPECT_LT(e_l_spread(logs), 0.01 * max_abs_e_l(logs));
}

// Claim 4: each 90-degree corner turns the bearing of the carrot by an amount that grows as
// the robot closes in (the bearing's sensitivity goes as 1/d, and d shrinks with e_l), so the
// corner peaks of e_theta grow from corner to corner, and they are where the peaks are.
TEST(PaperClaims, HeadingErrorIsSmallGrowsAndPeaksAtCorners) {
  const Runs fig7 = sweep("controller.k_theta", {"-1", "-5", "-10", "-35"});
  const ClaimResult r =
      claim_e_theta_small_growing_at_corners(fig7.labelled(), corners(), kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kHolds) << r.evidence;
}

// Claim 5: after a corner e_theta decays as (1 + k_theta dt)^k, faster for larger |k_theta|;
// at k_theta = -35 the ratio is -0.75, so it alternates for ln(1e-4 / 0.005) / ln(0.75) ~ 14
// steps after a 0.005 rad kick: at least 5 in a row. At -10 (ratio +0.5) it never alternates.
TEST(PaperClaims, LargerHeadingGainIsSmallerButMinus35Chatters) {
  const Runs fig7 = sweep("controller.k_theta", {"-1", "-5", "-10", "-35"});
  const ClaimResult r = claim_k_theta_effect(fig7.labelled(), kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kHolds) << r.evidence;
  EXPECT_GE(longest_alternation(fig7.runs[3].plants[0].log, 1.0), 5u);
  EXPECT_LE(longest_alternation(fig7.runs[2].plants[0].log, 1.0), 1u);
}

// Claim 6: e_l's time constant is 1/|k_l|: 10, 5, 2 and 1 s, within the hold's error and the
// disturbance of the first corner (20 %).
TEST(PaperClaims, LargerLinearGainIsFaster) {
  const Runs fig8 =
      sweep("controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0"}, {{"controller.k_theta", "-10"}});
  EXPECT_EQ(claim_k_l_faster(fig8.labelled()).verdict, Verdict::kHolds);
  for (std::size_t i = 0; i < fig8.runs.size(); ++i) {
    const double k_l = std::stod(fig8.labels[i]);
    EXPECT_NEAR(e_l_time_constant(fig8.runs[i].plants[0].log), 1.0 / std::abs(k_l),
                0.2 / std::abs(k_l));
  }
}

// Claim 7, exact form: e_theta's dynamics do not involve k_l, so it only grows a little with
// |k_l| (a faster robot meets the corners closer to the carrot) and never chatters: the claim
// holds only in part. With the paper's literal form it chatters at k_l = -0.5 and -1.0: the
// form's 1/e_l^2 terms blow up as e_l shrinks, which a larger |k_l| makes it do sooner.
TEST(PaperClaims, LinearGainChatteringComesFromThePapersForm) {
  const Runs exact =
      sweep("controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0"}, {{"controller.k_theta", "-10"}});
  const ClaimResult e = claim_k_l_e_theta(exact.labelled(), kThresholds);
  EXPECT_EQ(e.verdict, Verdict::kQualified) << e.evidence;
  for (const ScenarioRun& run : exact.runs)
    EXPECT_LT(longest_alternation(run.plants[0].log, 1.0), 5u);
  const Runs paper =
      sweep("controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0"},
            {{"controller.k_theta", "-10"}, {"controller.derivative_form", "paper"}});
  const ClaimResult p = claim_k_l_e_theta(paper.labelled(), kThresholds);
  EXPECT_EQ(p.verdict, Verdict::kHolds) << p.evidence;
}

// The discrete-time bound |1 + k_theta dt| < 1: at dt = 0.05 s, k_theta = -35 (ratio -0.75)
// alternates and dies out; -45 (ratio -1.25) alternates for the rest of the run.
TEST(DiscreteTimeStability, CrossingTheBoundKeepsTheAlternationAlive) {
  const Runs runs = sweep("controller.k_theta", {"-35", "-45"});
  const double dt = 0.05;
  EXPECT_LT(dt * static_cast<double>(longest_alternation(runs.runs[0].plants[0].log, 5.0)), 2.0);
  EXPECT_GT(dt * static_cast<double>(longest_alternation(runs.runs[1].plants[0].log, 5.0)), 30.0);
}

double offset_from_ahead(const LogRow& row) {
  return wrap_angle(hitch_angle(row) - 3.141592653589793);
}

// The free bearing behaves like a trailer on a hitch of length d: pulled, the hitch angle
// decays at v/d; pushed, its offset from pi grows at v/d (here d -> rho = 0.05 m, v = 0.25 m/s,
// so 5 /s). The hold changes a rate of r over one step of dt by up to r dt / 2 = 12 %, hence
// the 15 % tolerance.
TEST(InternalDynamics, PulledIsStableAndPushedUnstableAtTheTrailersRate) {
  const Scenario s = load_scenario(test::source_dir() / "scenarios/reversing.yaml");
  const ScenarioRun run = run_scenario(s, {"kinematic"});
  const RunLog& log = run.plants[0].log;
  double d_sum = 0.0;
  int d_n = 0;
  for (const LogRow& row : log.rows) {
    if (row.t >= 0.5 && row.t <= 5.0) {
      d_sum += row.command.errors.distance;
      ++d_n;
    }
  }
  const double pull = exponential_rate(log, 0.5, 5.0, 1e-12, 0.3, hitch_angle);
  EXPECT_NEAR(pull, -0.25 / (d_sum / d_n), 0.15 * 0.25 / (d_sum / d_n));
  const double push = exponential_rate(log, 10.0, 25.0, 1e-15, 0.1, offset_from_ahead);
  EXPECT_NEAR(push, 0.25 / 0.05, 0.15 * 0.25 / 0.05);
  // It ends trailing the carrot again.
  EXPECT_LT(std::abs(hitch_angle(log.rows.back())), 0.01);
}

// At the abeam start the law's v goes as 1 / max(|cos e_theta|, guard): a guard ten times
// weaker asks for several times the wheel speed (less than ten times, since w's share does
// not grow), and the limit caps either at 30 rad/s while the run still converges.
TEST(Singularity, GuardBoundsTheCommandAndTheLimitCapsIt) {
  auto peak = [](const char* guard, const char* limit) {
    const Scenario s =
        load_scenario(test::source_dir() / "scenarios/abeam.yaml",
                      {{"controller.guard_min_cos", guard}, {"controller.max_wheel_speed", limit}});
    return run_scenario(s, {"kinematic"}).plants[0].metrics;
  };
  const RunMetrics free_strong = peak("0.1", "1e9");
  const RunMetrics free_weak = peak("0.01", "1e9");
  const RunMetrics capped = peak("0.01", "30");
  EXPECT_GT(free_strong.guarded_fraction, 0.0);
  EXPECT_GT(free_weak.peak_wheel_speed, 5.0 * free_strong.peak_wheel_speed);
  EXPECT_LT(free_weak.peak_wheel_speed, 10.0 * free_strong.peak_wheel_speed);
  EXPECT_DOUBLE_EQ(capped.peak_wheel_speed, 30.0);
  EXPECT_GT(capped.limited_fraction, 0.0);
  EXPECT_LT(std::abs(capped.final_e_l), 0.02);
}

// On the physics robot claim 6 still holds: the motors follow k_l's slow transient easily.
TEST(PaperClaimsOnBullet, LargerLinearGainIsFaster) {
  WMR_NEEDS_BULLET();
  const Runs fig8 = sweep("controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0"},
                          {{"controller.k_theta", "-10"}}, {"bullet"});
  EXPECT_EQ(claim_k_l_faster(fig8.labelled()).verdict, Verdict::kHolds);
}

}  // namespace
}  // namespace wmr
