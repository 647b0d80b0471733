// The paper's claims as regression tests on the kinematic plant (and one on Bullet), with the
// verdict rules of paper/claims.hpp. A claim that does not hold is tested as not holding.
#include "paper/claims.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

Runs halved(const Runs& runs, const std::string& key, const std::vector<Override>& base = {}) {
  std::vector<Override> o = base;
  o.push_back({"controller.dt", "0.025"});
  return sweep(key, runs.labels, o);
}

std::vector<LabelledRun> with_halved(const Runs& runs, const Runs& half) {
  std::vector<LabelledRun> out = runs.labelled();
  for (std::size_t i = 0; i < out.size(); ++i) out[i].halved_dt = &half.runs[i].plants[0].log;
  return out;
}

// Claim 4: each 90-degree corner turns the bearing of the carrot by an amount that grows as
// the robot closes in (the bearing's sensitivity goes as 1/d, and d shrinks with e_l), so the
// corner peaks grow from corner to corner. They are errors of the hold: the carrot moves V dt
// during a step, so the bearing error a corner leaves is proportional to dt, and halving dt
// halves them. After a corner e_theta decays as (1 + k_theta dt)^k with a positive ratio at
// k_theta >= -10, so it does not oscillate; at -35 its alternation stays below 1 mrad.
TEST(PaperClaims, HeadingErrorIsSmallAndGrowsAsASamplingEffectButDoesNotOscillate) {
  const Runs fig7 = sweep("controller.k_theta", {"-1", "-5", "-10", "-35"});
  const Runs half = halved(fig7, "controller.k_theta");
  const ClaimResult r =
      claim_e_theta_small_growing_at_corners(with_halved(fig7, half), corners(), kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kQualified) << r.evidence;
  ASSERT_EQ(r.sampling_effects.size(), 1u) << verdict_label(r);
  for (std::size_t i = 0; i < fig7.runs.size(); ++i) {
    const auto at_dt = corner_peaks(fig7.runs[i].plants[0].log, corners());
    const auto at_half = corner_peaks(half.runs[i].plants[0].log, corners());
    for (std::size_t c = 0; c < at_dt.size(); ++c) {
      EXPECT_NEAR(at_half[c] / at_dt[c], 0.5, 0.1) << fig7.labels[i] << " corner " << c;
    }
    EXPECT_FALSE(e_theta_oscillates(fig7.runs[i].plants[0].log, 5.0, 40.0, 1e-3));
  }
}

// Claim 5: after a corner e_theta decays as (1 + k_theta dt)^k, faster for larger |k_theta|.
// At k_theta = -35 the ratio is -0.75: the start pose's transient alternates (at a 1e-4 rad
// floor, from 1 s, for more than 5 steps), but the corners' kicks are under 6 mrad and their
// alternation never shows 1 mrad steps: no visible chattering, so the claim holds only in part.
TEST(PaperClaims, LargerHeadingGainIsSmallerAndMinus35DoesNotChatterVisibly) {
  const Runs fig7 = sweep("controller.k_theta", {"-1", "-5", "-10", "-35"});
  const ClaimResult r = claim_k_theta_effect(fig7.labelled(), corners(), kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kQualified) << r.evidence;
  const RunLog& minus_35 = fig7.runs[3].plants[0].log;
  EXPECT_GE(longest_alternation(minus_35, 1.0), 5u);
  EXPECT_LT(longest_alternation(minus_35, 5.0, kThresholds.visible_e_theta), 5u);
  EXPECT_LT(max_abs_e_theta_from(minus_35, 5.0), 6e-3);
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
// holds only in part. With the paper's literal form its effective heading gain grows as e_l
// falls, and it chatters visibly for hundreds of steps from k_l = -0.2 on, which a larger |k_l|
// reaches sooner.
TEST(PaperClaims, LinearGainChatteringComesFromThePapersForm) {
  const Runs exact =
      sweep("controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0"}, {{"controller.k_theta", "-10"}});
  const ClaimResult e = claim_k_l_e_theta(exact.labelled(), corners(), kThresholds);
  EXPECT_EQ(e.verdict, Verdict::kQualified) << e.evidence;
  for (const ScenarioRun& run : exact.runs) {
    EXPECT_LT(longest_alternation(run.plants[0].log, 5.0, kThresholds.visible_e_theta), 5u);
  }
  const Runs paper =
      sweep("controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0"},
            {{"controller.k_theta", "-10"}, {"controller.derivative_form", "paper"}});
  const ClaimResult p = claim_k_l_e_theta(paper.labelled(), corners(), kThresholds);
  EXPECT_NE(p.verdict, Verdict::kDoesNotHold) << p.evidence;
  for (std::size_t i = 2; i < 4; ++i) {
    EXPECT_GT(longest_alternation(paper.runs[i].plants[0].log, 5.0, kThresholds.visible_e_theta),
              100u)
        << paper.labels[i];
  }
}

// A part of a claim that holds only as an error of the hold does not make the claim hold. On
// the ideal robot claim 7's one holding part, an RMS e_theta that grows with |k_l|, halves
// with dt: it is reported as a sampling effect, and the claim does not hold.
TEST(PaperClaims, APartThatIsTheHoldsErrorDoesNotCount) {
  const Runs fig8 =
      sweep("controller.k_l", {"-0.1", "-0.2", "-0.5", "-1.0"}, {{"controller.k_theta", "-10"}});
  const Runs half = halved(fig8, "controller.k_l", {{"controller.k_theta", "-10"}});
  const std::vector<LabelledRun> runs = with_halved(fig8, half);
  std::vector<double> rms;
  for (const LabelledRun& r : runs) {
    rms.push_back(rms_e_theta_from(*r.log, 1.0));
    EXPECT_LT(rms_e_theta_from(*r.halved_dt, 1.0) / rms.back(), kThresholds.halved_ratio)
        << r.label;
  }
  EXPECT_TRUE(std::is_sorted(rms.begin(), rms.end()));  // the part, as measured
  const ClaimResult r = claim_k_l_e_theta(runs, corners(), kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kDoesNotHold) << verdict_label(r);
  ASSERT_EQ(r.sampling_effects.size(), 1u) << verdict_label(r);
  EXPECT_NE(verdict_label(r).find("sampling effect, not counted"), std::string::npos);
}

// Claim 8: at dt = 0.05 s, V = 0.25 m/s and d -> rho = 0.05 m the pulled loop's limit is
// k_theta > -2/dt + V/d = -35. Run to 90 s, five inside it the run converges; five outside,
// with K still negative, the alternation grows until the wheel limit holds it: eq. (11)'s "if"
// fails.
TEST(PaperClaims, ANegativeGainPastTheDiscreteLimitDoesNotConverge) {
  const Runs straddling = sweep("controller.k_theta", {"-30", "-40"}, {{"duration", "90"}});
  // The labels are the values: "-30", "-40".
  const ScenarioRun pushed =
      run_scenario(load_scenario(test::source_dir() / "scenarios/reversing.yaml"), {"kinematic"});
  const ClaimResult r =
      claim_converges_iff_negative({straddling.labelled()[0],
                                    straddling.labelled()[1],
                                    {"reversing", &pushed.plants[0].log, &pushed.plants[0].metrics},
                                    -35.0,
                                    10.0},
                                   kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kDoesNotHold) << r.evidence;
  EXPECT_NE(r.evidence.find("-30 converges"), std::string::npos) << r.evidence;
  EXPECT_NE(r.evidence.find("-40 does not converge (the wheel limit acts"), std::string::npos)
      << r.evidence;
}

// A plant whose straddling gains both converge is still refuted by its own scan when any gain
// of it fails; the evidence says whether the failing gains form one interval.
TEST(PaperClaims, AnyFailingGainOfAPlantsScanRefutesClaimEight) {
  const Runs inside = sweep("controller.k_theta", {"-30", "-34"}, {{"duration", "90"}});
  const ScenarioRun pushed =
      run_scenario(load_scenario(test::source_dir() / "scenarios/reversing.yaml"), {"kinematic"});
  PlantLimit scan;
  scan.scanned = 81;
  scan.failing = 3;
  scan.step = 0.25;
  scan.last_converging = -37.5;
  scan.first_failing = -37.75;
  scan.steepest_converging = -41.0;  // past the first failure: the verdicts interleave
  scan.failing_run.failed = true;
  ConvergenceRuns runs{inside.labelled()[0],
                       inside.labelled()[1],
                       {"reversing", &pushed.plants[0].log, &pushed.plants[0].metrics},
                       -35.0,
                       10.0,
                       &scan};
  ClaimResult r = claim_converges_iff_negative(runs, kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kDoesNotHold) << r.evidence;
  EXPECT_FALSE(scan.monotone());
  EXPECT_NE(r.evidence.find("a chaotic band, not a boundary"), std::string::npos) << r.evidence;
  scan.failing = 0;
  scan.first_failing = std::nan("");
  scan.steepest_converging = -50.0;
  r = claim_converges_iff_negative(runs, kThresholds);
  EXPECT_EQ(r.verdict, Verdict::kHolds) << r.evidence;
}

// A run of rows at dt = 0.05 s with e_l and e_theta given as functions of t.
RunLog synthetic_log(double duration, double (*e_l)(double), double (*e_theta)(double)) {
  RunLog log;
  for (int k = 0; k * 0.05 <= duration; ++k) {
    LogRow row;
    row.t = k * 0.05;
    row.command.errors.e_l = e_l(row.t);
    row.command.errors.e_theta = e_theta(row.t);
    log.rows.push_back(row);
  }
  return log;
}

// The convergence reading sees size, trend and the torque limit, each on its own: a run that
// decays converges; one that drifts behind the carrot by 2 mm/s (within the size bound for
// the whole window) does not; nor one that stays at 6 cm; nor one whose motors touch their
// torque limit in a single row of the second half.
TEST(ConvergenceReading, SeesSizeTrendAndTheTorqueLimit) {
  const ClaimThresholds th;
  const auto decaying = [](double t) { return 0.03 * std::exp(-t / 10.0); };
  const auto level = [](double) { return 0.0; };
  const RunLog settled = synthetic_log(90.0, decaying, level);
  EXPECT_TRUE(read_convergence(settled, th).converged(th))
      << read_convergence(settled, th).why_not(th);

  const RunLog drifting = synthetic_log(
      90.0, [](double t) { return 0.002 * (t - 70.0); }, level);
  const ConvergenceReading d = read_convergence(drifting, th);
  EXPECT_LT(d.final_e_l, th.tracked_final_e_l);
  EXPECT_NEAR(d.e_l_trend, 0.002 * 10.0, 1e-3);  // the halves' means are 10 s apart
  EXPECT_NE(d.why_not(th).find("mean |e_l| grows"), std::string::npos) << d.why_not(th);

  const RunLog behind = synthetic_log(
      90.0, [](double) { return 0.06; }, level);
  EXPECT_NE(read_convergence(behind, th).why_not(th).find("|e_l| reaches 0.06"), std::string::npos);

  RunLog clipped = settled;
  clipped.extra_names = {"torque_saturation"};
  clipped.extras.assign(clipped.rows.size(), 0.0);
  clipped.extras[clipped.rows.size() - 3] = 0.5;  // half the physics steps of one period
  const ConvergenceReading c = read_convergence(clipped, th);
  const auto second_half = std::count_if(clipped.rows.begin(), clipped.rows.end(),
                                         [](const LogRow& row) { return row.t >= 80.0; });
  EXPECT_DOUBLE_EQ(c.saturated_share, 1.0 / static_cast<double>(second_half));  // one row
  EXPECT_FALSE(c.converged(th));

  // A NaN error in the window would pass every comparison: it reads as a stopped run.
  RunLog broken = settled;
  broken.rows[broken.rows.size() - 5].command.errors.e_l = std::nan("");
  EXPECT_TRUE(read_convergence(broken, th).failed);
  EXPECT_FALSE(c.converged(th));
}

// A swing's end: the last row from `from` on with a visible e_theta, or, from its own start,
// a motor at its torque limit. e_theta = 0.1 exp(-t / 2) rad falls below 1 mrad after
// 2 ln(100) = 9.21 s, so its last visible row is 9.2 s; a saturated row at 15 s counts only
// where saturation is read from before it, and a log without the channel reads e_theta alone.
TEST(SwingEnd, IsTheLastVisibleOrSaturatedRow) {
  const auto decaying = [](double t) { return 0.1 * std::exp(-t / 2.0); };
  const auto level = [](double) { return 0.0; };
  RunLog log = synthetic_log(30.0, level, decaying);
  const double visible = 1e-3;
  EXPECT_NEAR(swing_end(log, 0.0, 0.0, visible), 9.2, 1e-9);
  EXPECT_NEAR(swing_end(log, 20.0, 20.0, visible), 20.0, 1e-9);  // nothing from 20 s on
  log.extra_names = {"torque_saturation"};
  log.extras.assign(log.rows.size(), 0.0);
  log.extras[300] = 0.2;  // t = 15 s
  EXPECT_NEAR(swing_end(log, 0.0, 2.0, visible), 15.0, 1e-9);
  EXPECT_NEAR(swing_end(log, 0.0, 16.0, visible), 9.2, 1e-9);
}

// A loop just past its limit: e_theta's alternation (-1)^k grows 2 % a second from 1e-6 rad,
// far below every size bound and the visible step over the whole window, so only the growth
// reading can see it; the same alternation shrinking 2 % a second converges.
TEST(ConvergenceReading, SeesAnAlternationGrowTooSmallToSee) {
  const ClaimThresholds th;
  const auto level = [](double) { return 0.0; };
  const auto growing = [](double t) {
    return 1e-6 * std::exp(0.02 * (t - 70.0)) * (std::lround(t / 0.05) % 2 == 0 ? 1.0 : -1.0);
  };
  const auto shrinking = [](double t) {
    return 1e-6 * std::exp(-0.02 * (t - 70.0)) * (std::lround(t / 0.05) % 2 == 0 ? 1.0 : -1.0);
  };
  const ConvergenceReading grows = read_convergence(synthetic_log(90.0, level, growing), th);
  EXPECT_TRUE(grows.alternation_grows);
  // (x[k+1] - 2 x[k] + x[k-1]) / 4 of a pure (-1)^k mode is its size: 1e-6 e^0.4 at 90 s.
  EXPECT_NEAR(grows.later_alternation, 1e-6 * std::exp(0.4), 1e-8);
  EXPECT_NE(grows.why_not(th).find("its alternating component grows"), std::string::npos)
      << grows.why_not(th);
  EXPECT_FALSE(grows.converged(th));
  const ConvergenceReading shrinks = read_convergence(synthetic_log(90.0, level, shrinking), th);
  EXPECT_FALSE(shrinks.alternation_grows);
  EXPECT_TRUE(shrinks.converged(th)) << shrinks.why_not(th);
}

// Claim 9: the conclusion says e_theta gets worse with |k_theta|; Section 4 (claim 5) and the
// law's e_theta' = k_theta e_theta say it gets better, and on the ideal plant it does at every
// step of the sweep.
TEST(PaperClaims, TheConclusionsHeadingClaimContradictsSectionFour) {
  const Runs fig7 = sweep("controller.k_theta", {"-1", "-5", "-10", "-35"});
  const ClaimResult r = claim_e_theta_worse_with_k_theta(fig7.labelled());
  EXPECT_EQ(r.verdict, Verdict::kDoesNotHold) << r.evidence;
}

// A verdict whose measure sits within 5 % of its threshold says so, with both numbers.
TEST(ClaimLabels, AKnifeEdgeVerdictIsMarkedMarginal) {
  RunMetrics metrics;
  metrics.rms_cross_track_settled = 0.0498;
  metrics.final_e_l = 0.01;
  const RunLog log;
  const ClaimResult near = claim_mixed_tracked({"mixed", &log, &metrics}, kThresholds);
  EXPECT_EQ(near.verdict, Verdict::kHolds);
  EXPECT_EQ(verdict_label(near), "holds (marginal: RMS cross-track [m] 0.0498 against 0.05)");
  metrics.rms_cross_track_settled = 0.04;
  EXPECT_EQ(verdict_label(claim_mixed_tracked({"mixed", &log, &metrics}, kThresholds)), "holds");
}

// An oscillation is two sign changes with visible excursions; a one-sided decay is not, nor is
// a wiggle under the floor.
TEST(ClaimMeasures, OscillationNeedsVisibleSignChanges) {
  const auto log_of = [](double amplitude, bool one_sided) {
    RunLog log;
    for (int k = 0; k <= 100; ++k) {
      LogRow row;
      row.t = 0.05 * k;
      const double decay = amplitude * std::exp(-row.t);
      row.command.errors.e_theta = one_sided ? decay : decay * std::cos(4.0 * row.t);
      log.rows.push_back(row);
    }
    return log;
  };
  EXPECT_TRUE(e_theta_oscillates(log_of(0.1, false), 0.0, 5.0, 1e-3));
  EXPECT_FALSE(e_theta_oscillates(log_of(0.1, true), 0.0, 5.0, 1e-3));
  EXPECT_FALSE(e_theta_oscillates(log_of(5e-4, false), 0.0, 5.0, 1e-3));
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
