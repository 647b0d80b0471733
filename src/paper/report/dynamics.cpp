#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/format.hpp"
#include "model/static_load.hpp"
#include "output/output_dir.hpp"
#include "paper/report/report.hpp"
#include "plant/mujoco/mujoco_params.hpp"
#include "sim/engine_agreement.hpp"

namespace wmr::reproduce {

namespace {

// [m], the RMS gap after the transient up to which the kinematic design predicts the physics
// robot: a sixth of the track width.
constexpr double kGoodEnough = 0.05;
constexpr const char* kSettledGap = "rms_position_gap_settled";

// One thing varied from the defaults, the others held, with `held` overrides for every row.
struct DynamicsSweep {
  std::string key, label;
  std::vector<std::string> values;
  std::vector<Override> held;
};

const std::vector<DynamicsSweep>& dynamics_sweeps() {
  static const std::vector<DynamicsSweep> sweeps{
      {"trajectory.speed", "carrot speed [m/s]", {"0.1", "0.25", "0.5", "0.75", "1.0"}, {}},
      {"physics.wheel_effort",
       "motor effort [N m]",
       {"0.1", "0.2", "0.35", "0.5", "1.0", "2.0"},
       {}},
      {"physics.friction", "wheel friction", {"0.05", "0.1", "0.2", "0.5", "1.0"}, {}}};
  return sweeps;
}

// The plants of this section: the ideal robot and both engines, so that each row says
// whether its gap is the robot's physics or one engine's.
const std::vector<std::string> kDynamicsPlants{"kinematic", "bullet", "mujoco"};

double gap_field(const ScenarioRun& run, const char* a, const char* b, std::string_view name) {
  const PlantGap* gap = run.gap_between(a, b);
  if (!gap) throw std::logic_error(std::string("no gap between ") + a + " and " + b);
  for (const MetricField& f : gap->fields()) {
    if (f.name == name) return f.value;
  }
  throw std::logic_error("no gap metric " + std::string(name));
}

// The engines' verdict on the RMS gap after the transient: "physics" or "engine effect".
std::string settled_gap_verdict(const ScenarioRun& run) {
  const std::optional<EngineAgreement> agreement = engine_agreement(run);
  if (agreement) {
    for (const MetricAgreement& m : agreement->metrics) {
      if (m.name == "rms_position_gap_settled") return m.verdict;
    }
  }
  return "unknown";
}

// One row: a value of the swept key on the mixed path, on the three plants.
std::string sweep_row(const std::string& value, const ScenarioRun& run) {
  const PlantRun& bullet = run.plants.at(1);  // kDynamicsPlants' order
  if (bullet.log.plant != "bullet") throw std::logic_error("the second plant is not bullet");
  std::ostringstream md;
  md << "| " << value << " | " << fixed(gap_field(run, "kinematic", "bullet", kSettledGap)) << " | "
     << fixed(gap_field(run, "kinematic", "mujoco", kSettledGap)) << " | "
     << fixed(gap_field(run, "bullet", "mujoco", kSettledGap)) << " | " << settled_gap_verdict(run)
     << " | " << fixed(gap_field(run, "kinematic", "bullet", "max_position_gap")) << " | "
     << fixed(100 * channel_mean(bullet, "torque_saturation"), 1) << " % | "
     << fixed(std::max(channel_max(bullet, "slip_r"), channel_max(bullet, "slip_l")), 3) << " |\n";
  return md.str();
}

// One sweep's table and its verdict sentence; its points go to `data_file` for the figure.
std::string sweep_table(const ReportContext& ctx, const DynamicsSweep& sweep,
                        const std::string& data_file) {
  std::ostringstream md, dat;
  md << "| " << sweep.label
     << " | RMS gap after 10 s, Bullet [m] | same, MuJoCo [m] | Bullet to MuJoCo [m] | the "
        "engines say | max gap, Bullet [m] | Bullet's motors saturated | Bullet's max wheel slip "
        "[m/s] |\n|---|---|---|---|---|---|---|---|\n";
  std::string within;
  for (const std::string& value : sweep.values) {
    std::vector<Override> overrides = sweep.held;
    overrides.push_back({sweep.key, value});
    const Scenario s = load_scenario(ctx.scenarios / "mixed.yaml", overrides);
    const ScenarioRun run = run_report_scenario(ctx, s, kDynamicsPlants);
    const double rms = gap_field(run, "kinematic", "bullet", kSettledGap);
    md << sweep_row(value, run);
    dat << value << " " << rms << " " << gap_field(run, "kinematic", "mujoco", kSettledGap) << "\n";
    if (rms <= kGoodEnough) within += (within.empty() ? "" : ", ") + value;
  }
  write_file(ctx.data / data_file, dat.str());
  md << "\n";
  if (within.empty()) {
    md << "The RMS gap to the Bullet robot passes " << format_number(100 * kGoodEnough)
       << " cm at every " << sweep.label << " here.\n\n";
  } else {
    md << "The RMS gap to the Bullet robot stays under " << format_number(100 * kGoodEnough)
       << " cm at " << sweep.label << " = " << within << ".\n\n";
  }
  return md.str();
}

// The friction below which a drive wheel's grip is less than the torque its motor can apply,
// and the numbers behind it, for the mixed scenario's robot.
TemplateValues grip_values(const ReportContext& ctx) {
  const Scenario s = load_scenario(ctx.scenarios / "mixed.yaml");
  const RobotDescription& robot = *s.model;
  const double load = static_drive_wheel_load(robot, s.physics.gravity);
  const double radius = robot.drive.wheel_radius;
  const double grip_limit = wheels_grip_limit(s);
  // MuJoCo's default steps where a wheel may slide and where the wheels grip
  // (scenario/load.cpp), as scenarios far below and far above the grip limit show them.
  const auto mujoco_step = [&](const char* friction) {
    return std::get<MujocoParams>(
               load_scenario(ctx.scenarios / "mixed.yaml", {{"physics.friction", friction}}).plants)
        .timestep;
  };
  const double sliding_step = mujoco_step("0.01");
  const double gripping_step = mujoco_step("100");
  return {{"sliding_mujoco_step_ms", format_number(1e3 * sliding_step)},
          {"gripping_mujoco_step_ms", format_significant(1e3 * gripping_step, 3)},
          {"sliding_margin", format_number(kSlidingFrictionMargin)},
          {"wheel_load_n", format_number(std::round(10 * load) / 10)},
          {"wheel_radius_m", format_number(radius)},
          {"wheel_effort_nm", format_number(drive_wheel_effort(s))},
          {"sliding_friction", fixed(grip_limit, 2)},
          {"sliding_margin_friction", fixed(kSlidingFrictionMargin * grip_limit, 2)}};
}

}  // namespace

TemplateValues dynamics_values(const ReportContext& ctx) {
  std::ostringstream tables, gp;
  gp << "set multiplot layout 1,3 title 'RMS gap between the plants after 10 s, mixed trajectory'\n"
     << "set grid\nset ylabel 'RMS gap [m]'\nset logscale y\nset key top left\n";
  int index = 0;
  for (const DynamicsSweep& sweep : dynamics_sweeps()) {
    const std::string data_file = "dynamics_" + std::to_string(index++) + ".dat";
    tables << sweep_table(ctx, sweep, data_file);
    // A tick at each value swept, on a log axis (the values span a decade): the automatic
    // ticks every 0.1 ran together in a panel a third of the figure wide.
    // A value closer than a factor kLabelRatio to the last labelled one is a tick without a
    // label, so that labels never touch (0.35 beside 0.5).
    constexpr double kLabelRatio = 1.6;
    std::string tics;
    double labelled = 0.0;
    double lowest = 0.0, highest = 0.0;
    for (const std::string& value : sweep.values) {
      double at = 0.0;
      std::from_chars(value.data(), value.data() + value.size(), at);
      lowest = lowest == 0.0 ? at : std::min(lowest, at);
      highest = std::max(highest, at);
      const bool shown = labelled == 0.0 || at >= kLabelRatio * labelled;
      if (shown) labelled = at;
      if (!tics.empty()) tics += ", ";
      tics += '\'';
      if (shown) tics += value;
      tics.append("' ").append(value);
    }
    // The axis ends a tenth of a decade past the values swept: autoscaled, a log axis runs on
    // to the next power of ten.
    constexpr double kMargin = 1.26;  // 10^0.1
    gp << "set logscale x\nset xrange [" << format_number(lowest / kMargin) << ":"
       << format_number(highest * kMargin) << "]\nset xtics (" << tics << ")\nset xlabel '"
       << sweep.label << "' noenhanced\nplot '" << data_file
       << "' using 1:2 with linespoints lw 2 pt 7 lc rgb '#1a40f2' title 'Bullet', '' "
          "using 1:3 with linespoints lw 2 pt 6 dt 2 lc rgb '#e07000' title 'MuJoCo', "
       << kGoodEnough << " with lines dt 2 lc rgb 'black' notitle\n"
       << "unset key\n";  // one legend, in the first panel
  }
  gp << "unset multiplot\n";
  draw_figure(ctx, ctx.data, "dynamics", 1200, 400, gp.str());
  TemplateValues values = grip_values(ctx);
  values.insert({{"good_enough_cm", format_number(100 * kGoodEnough)},
                 {"dynamics_tables", as_block(tables.str())}});
  return values;
}

}  // namespace wmr::reproduce
