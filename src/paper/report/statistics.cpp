#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>

#include "core/format.hpp"
#include "experiment/parallel.hpp"
#include "output/output_dir.hpp"
#include "paper/report/report.hpp"

namespace fs = std::filesystem;

namespace wmr::reproduce {

namespace {

// The experiment's size and seed: fixed, so that the report is the same bytes every time.
constexpr std::size_t kSamples = 20;
constexpr std::uint64_t kSeed = 20261213;

// A draw of the family: the start pose of R, the corners' angle, the arcs' radius and the
// carrot's speed. The default mixed path is (0, 0, 0, pi/2, 1, 0.25).
struct Draw {
  double start_dx = 0.0;          // [m], added to the scenario's start
  double start_dy = 0.0;          // [m]
  double start_heading = 0.0;     // [rad], the start heading itself
  double corner_angle = 0.0;      // [rad], every corner's magnitude (each keeps its sign)
  double arc_radius_scale = 1.0;  // every arc's radius times this
  double speed = 0.25;            // [m/s]
};

// The ranges of the draws, in the order of Draw's fields.
struct Range {
  double low, high;
};
constexpr Range kStartOffset{-0.2, 0.2};       // [m], each of x and y
constexpr Range kStartHeading{-0.6, 0.6};      // [rad]
constexpr Range kCornerAngle{1.0472, 2.0944};  // [rad], 60 to 120 degrees
constexpr Range kArcRadiusScale{0.7, 1.4};
constexpr Range kSpeed{0.15, 0.35};  // [m/s]

// splitmix64: a small generator whose output is fixed by its definition, so the draws do not
// depend on a standard library's distributions.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  double uniform(const Range& r) {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    const double unit = static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
    return r.low + (r.high - r.low) * unit;
  }

 private:
  std::uint64_t state_;
};

std::vector<Draw> draws() {
  SplitMix rng(kSeed);
  std::vector<Draw> out(kSamples);
  for (Draw& d : out) {
    d.start_dx = rng.uniform(kStartOffset);
    d.start_dy = rng.uniform(kStartOffset);
    d.start_heading = rng.uniform(kStartHeading);
    d.corner_angle = rng.uniform(kCornerAngle);
    d.arc_radius_scale = rng.uniform(kArcRadiusScale);
    d.speed = rng.uniform(kSpeed);
  }
  return out;
}

// The mixed scenario of a draw with `overrides`, its path reshaped; `base` is the file as it is.
Scenario drawn_scenario(const fs::path& mixed_file, const Scenario& base, const Draw& d,
                        std::vector<Override> overrides) {
  overrides.push_back({"initial_pose", "[" + format_number(base.initial_pose.x + d.start_dx) +
                                           ", " + format_number(base.initial_pose.y + d.start_dy) +
                                           ", " + format_number(d.start_heading) + "]"});
  overrides.push_back({"trajectory.speed", format_number(d.speed)});
  Scenario s = load_scenario(mixed_file, overrides);
  for (MixedSegment& segment : std::get<MixedParams>(s.trajectory).segments) {
    if (segment.kind == MixedSegment::Kind::kCorner) {
      segment.angle = std::copysign(d.corner_angle, segment.angle);
    } else {
      segment.turn_rate /= d.arc_radius_scale;  // same speed, radius v / turn rate
    }
  }
  return s;
}

// A scenario file of draw `index` (from 1) at the Fig. 6 gains, loadable by `wmr run`: the
// family written out, so that a reader can run any draw without rebuilding the generator.
std::string drawn_file(const Scenario& s, std::size_t index, const Draw& d) {
  const MixedParams& path = std::get<MixedParams>(s.trajectory);
  const CarrotIolParams& k = s.controller.get<CarrotIolParams>();
  std::ostringstream y;
  y << "# Draw " << index << " of " << kSamples << " of the reproduction report's family of paths "
    << "(docs/reproduction.md,\n# \"How far the verdicts carry\"; seed " << kSeed
    << "), at the Fig. 6 gains. Drawn: start offset (" << format_number(d.start_dx) << ", "
    << format_number(d.start_dy) << ") m,\n# heading " << format_number(d.start_heading)
    << " rad, corner angle " << format_number(d.corner_angle) << " rad, arc radius scale "
    << format_number(d.arc_radius_scale) << ", speed " << format_number(d.speed)
    << " m/s.\n# Written by scripts/reproduce.sh; the report's runs also vary the gains and dt.\n"
    << "name: family_" << (index < 10 ? "0" : "") << index << "\n"
    << "duration: " << format_number(s.timing.duration) << "\n"
    << "initial_pose: [" << format_number(s.initial_pose.x) << ", "
    << format_number(s.initial_pose.y) << ", " << format_number(s.initial_pose.theta) << "]\n"
    << "robot: { wheel_radius: " << format_number(s.robot.wheel_radius)
    << ", track_width: " << format_number(s.robot.track_width) << " }\n"
    << "controller: { dt: " << format_number(s.timing.dt) << ", rho: " << format_number(k.rho)
    << ", k_l: " << format_number(k.k_l) << ", k_theta: " << format_number(k.k_theta)
    << ", max_wheel_speed: " << format_number(*s.controller.max_wheel_speed)
    << ", derivative_form: exact }\n"
    << "trajectory:\n  type: mixed\n  start: [" << format_number(path.start.x()) << ", "
    << format_number(path.start.y()) << "]\n  heading: " << format_number(path.heading)
    << "\n  speed: " << format_number(path.speed) << "\n  segments:\n";
  for (const MixedSegment& segment : path.segments) {
    switch (segment.kind) {
      case MixedSegment::Kind::kStraight:
        y << "    - { type: straight, duration: " << format_number(segment.duration) << " }\n";
        break;
      case MixedSegment::Kind::kArc:
        y << "    - { type: arc, duration: " << format_number(segment.duration)
          << ", turn_rate: " << format_number(segment.turn_rate) << " }\n";
        break;
      case MixedSegment::Kind::kCorner:
        y << "    - { type: corner, angle: " << format_number(segment.angle) << " }\n";
        break;
    }
  }
  return y.str();
}

// Figs. 7 and 8 of one draw, and both at dt / 2, exact form.
FormResults run_draw(const ReportContext& ctx, const Scenario& base, const Draw& d) {
  const fs::path mixed_file = ctx.scenarios / "mixed.yaml";
  const double dt = base.timing.dt;
  const auto runs = [&](const char* varied, const char* held, const char* held_value,
                        const std::vector<const char*>& values, double step) {
    std::vector<Variant> out;
    for (const char* value : values) {
      Variant v;
      v.label = std::string(varied) + " = " + value;
      v.scenario = drawn_scenario(mixed_file, base, d,
                                  {{"controller.derivative_form", "exact"},
                                   {std::string("controller.") + held, held_value},
                                   {std::string("controller.") + varied, value},
                                   {"controller.dt", format_number(step)}});
      v.run = run_report_scenario(ctx, v.scenario);
      out.push_back(std::move(v));
    }
    return out;
  };
  FormResults r;
  const std::vector<const char*> k_theta{"-1", "-5", "-10", "-35"};
  const std::vector<const char*> k_l{"-0.1", "-0.2", "-0.5", "-1.0"};
  r.fig7 = runs("k_theta", "k_l", "-0.1", k_theta, dt);
  r.fig8 = runs("k_l", "k_theta", "-10", k_l, dt);
  r.fig7_halved_dt = runs("k_theta", "k_l", "-0.1", k_theta, dt / 2);
  r.fig8_halved_dt = runs("k_l", "k_theta", "-10", k_l, dt / 2);
  r.fig6 = {r.fig7[2]};  // k_theta = -10, k_l = -0.1: the paper's Fig. 6 gains
  return r;
}

// The 95 % Wilson score interval of a share `hits` / `n`, in per cent.
std::string wilson_interval(std::size_t hits, std::size_t n) {
  const double z = 1.959963984540054;
  const double share = static_cast<double>(hits) / static_cast<double>(n);
  const double nn = static_cast<double>(n);
  const double centre = (share + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half =
      z * std::sqrt(share * (1 - share) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  return format_fixed(100 * std::max(0.0, centre - half), 0) + "-" +
         format_fixed(100 * std::min(1.0, centre + half), 0) + " %";
}

// The claims the family is judged on (judge_claim's indices), with their numbers in the report.
constexpr std::size_t kJudged[] = {1, 2, 3, 4, 5, 6, 7};
constexpr const char* kJudgedNumbers[] = {"2", "3", "4", "5", "6", "7", "9"};

struct Tally {
  std::size_t holds = 0, qualified = 0, marginal = 0, sampling = 0;
};

constexpr double kDegreesPerRadian = 180 / std::numbers::pi;

std::string range_text(const Range& r, int digits) {
  return format_fixed(r.low, digits) + " to " + format_fixed(r.high, digits);
}

}  // namespace

TemplateValues statistics_values(const ReportContext& ctx, const std::vector<double>& corners,
                                 const ClaimThresholds& th) {
  const std::vector<Draw> family = draws();
  const Scenario base = load_scenario(ctx.scenarios / "mixed.yaml");
  fs::create_directories(ctx.figures / "family");
  for (std::size_t i = 0; i < family.size(); ++i) {
    const std::string name = std::string(i + 1 < 10 ? "draw_0" : "draw_") + std::to_string(i + 1);
    write_file(ctx.figures / "family" / (name + ".yaml"),
               drawn_file(drawn_scenario(ctx.scenarios / "mixed.yaml", base, family[i],
                                         {{"controller.derivative_form", "exact"}}),
                          i + 1, family[i]));
  }
  std::vector<FormResults> results(family.size());
  const int signal = parallel_for(
      family.size(), 0, [&](std::size_t i) { results[i] = run_draw(ctx, base, family[i]); });
  if (signal != 0) throw Interrupted(signal);

  std::ostringstream table;
  table << "| claim | plant | holds | 95 % interval | holds at least in part | marginal | a "
           "sampling effect |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < std::size(kJudged); ++c) {
    for (std::size_t plant = 0; plant < kReportPlants.size(); ++plant) {
      Tally tally;
      for (const FormResults& r : results) {
        const ClaimResult result = judge_claim(kJudged[c], r, plant, corners, th);
        tally.holds += result.verdict == Verdict::kHolds;
        tally.qualified += result.verdict == Verdict::kQualified;
        tally.marginal += !result.marginal.empty();
        tally.sampling += !result.sampling_effects.empty();
      }
      const std::string n = std::to_string(results.size());
      table << "| " << kJudgedNumbers[c] << " | " << plant_title(plant) << " | " << tally.holds
            << "/" << n << " | " << wilson_interval(tally.holds, results.size()) << " | "
            << tally.holds + tally.qualified << "/" << n << " | " << tally.marginal << "/" << n
            << " | " << tally.sampling << "/" << n << " |\n";
    }
  }
  const std::string distribution =
      std::to_string(kSamples) + " draws (seed " + std::to_string(kSeed) +
      ") of the start pose (x and y each offset by " + range_text(kStartOffset, 1) +
      " m, heading " + range_text(kStartHeading, 1) + " rad), every corner's angle (" +
      range_text({kCornerAngle.low * kDegreesPerRadian, kCornerAngle.high * kDegreesPerRadian}, 0) +
      " degrees), the arcs' radii (" + range_text(kArcRadiusScale, 1) +
      " times ours) and the carrot's speed (" + range_text(kSpeed, 2) + " m/s), all uniform";
  return {{"statistics_table", as_block(table.str())},
          {"statistics_distribution", distribution},
          {"statistics_samples", std::to_string(kSamples)}};
}

}  // namespace wmr::reproduce
