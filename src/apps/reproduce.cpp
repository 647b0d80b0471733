// wmr_reproduce: regenerates docs/reproduction.md, docs/comparison.md and docs/figures/ from
// the current code.
// Every number and figure in the report comes from runs made here; nothing is hand-edited.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#include "apps/comparison_report.hpp"
#include "apps/signals.hpp"
#include "core/angles.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "experiment/claims.hpp"
#include "experiment/run.hpp"
#include "output/output_dir.hpp"
#include "output/run_files.hpp"
#include "plot/plots.hpp"
#include "scenario/load.hpp"
#include "trajectory/mixed.hpp"

namespace fs = std::filesystem;
using namespace wmr;

namespace {

const std::vector<std::string> kBoth{"kinematic", "bullet"};
constexpr double kPi = 3.141592653589793;

struct Variant {
  std::string label;  // "k_theta = -35", "circle"
  std::string folder;
  Scenario scenario;
  ScenarioRun run;
};

// Runs gnuplot on `script` in `data` and copies the PNG it draws into the figures folder.
void draw_figure(const fs::path& data, const std::string& name, const std::string& script,
                 const fs::path& figures, const std::string& figure) {
  write_file(data / (name + ".gp"), script);
  if (run_program({"gnuplot", name + ".gp"}, data, data / (name + ".log")) != 0) {
    throw std::runtime_error("gnuplot failed on " + name + ".gp");
  }
  fs::copy_file(data / (name + ".png"), figures / figure, fs::copy_options::overwrite_existing);
}

// Runs one scenario per override set on both plants, writes each into data/<folder>/.
std::vector<Variant> run_variants(
    const fs::path& data, const fs::path& file,
    const std::vector<std::pair<std::string, std::vector<Override>>>& sets) {
  std::vector<Variant> out;
  for (const auto& [label, overrides] : sets) {
    Variant v;
    v.label = label;
    v.scenario = load_scenario(file, overrides);
    v.folder = v.scenario.name;
    for (const Override& o : overrides) v.folder += "_" + leaf_key(o.key) + "=" + o.value;
    v.run = run_scenario(v.scenario, kBoth);
    fs::create_directories(data / v.folder);
    write_run_files(data / v.folder, v.scenario, v.run);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<LabelledRun> labelled(const std::vector<Variant>& variants, std::size_t plant) {
  std::vector<LabelledRun> out;
  for (const Variant& v : variants) {
    out.push_back({v.label, &v.run.plants[plant].log, &v.run.plants[plant].metrics});
  }
  return out;
}

std::string fixed(double value, int digits = 4) { return format_fixed(value, digits); }

// Plots a variant's paths and errors and copies them into the figures folder.
void figure_pair(const fs::path& data, const fs::path& figures, const Variant& v,
                 const std::string& stem) {
  const std::string problem = write_run_plots(
      data / v.folder, {v.scenario.name, describe_controller(v.scenario.controller)},
      {"kinematic", "bullet"});
  if (!problem.empty()) throw std::runtime_error(problem);
  fs::copy_file(data / v.folder / "paths.png", figures / (stem + "_paths.png"),
                fs::copy_options::overwrite_existing);
  fs::copy_file(data / v.folder / "errors.png", figures / (stem + "_errors.png"),
                fs::copy_options::overwrite_existing);
}

void sweep_figure(const fs::path& data, const fs::path& figures, const std::vector<Variant>& vs,
                  const std::string& param, const std::string& stem) {
  std::vector<SweepCurve> curves;
  for (const Variant& v : vs) curves.push_back({v.label.substr(v.label.find('=') + 2), v.folder});
  const std::string problem =
      write_sweep_plots(data, vs.front().scenario.name, param, curves, {"kinematic", "bullet"});
  if (!problem.empty()) throw std::runtime_error(problem);
  for (const char* plant : {"kinematic", "bullet"}) {
    fs::copy_file(data / ("sweep_" + std::string(plant) + ".png"),
                  figures / (stem + "_" + plant + ".png"), fs::copy_options::overwrite_existing);
  }
}

double channel_mean(const PlantRun& p, std::string_view name) {
  const ChannelSummary* c = p.channel(name);
  return c ? c->mean : std::nan("");
}

double channel_max(const PlantRun& p, std::string_view name) {
  const ChannelSummary* c = p.channel(name);
  return c ? c->max_abs : std::nan("");
}

void metrics_table(std::ostream& md, const std::vector<Variant>& vs) {
  md << "| run | plant | RMS cross-track after 10 s [m] | final e_l [m] | max abs e_theta after 1 "
        "s [rad] "
        "| RMS e_theta after 1 s [rad] | longest alternation [steps] | e_l time constant [s] "
        "| motors saturated |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Variant& v : vs) {
    for (const PlantRun& p : v.run.plants) {
      const double saturation = channel_mean(p, "torque_saturation");
      md << "| " << v.label << " | " << p.log.plant << " | "
         << fixed(p.metrics.rms_cross_track_settled) << " | " << fixed(p.metrics.final_e_l) << " | "
         << fixed(max_abs_e_theta_from(p.log, 1.0)) << " | " << fixed(rms_e_theta_from(p.log, 1.0))
         << " | " << longest_alternation(p.log, 1.0) << " | " << fixed(e_l_time_constant(p.log), 2)
         << " | " << (p.log.plant == "bullet" ? fixed(100 * saturation, 1) + " %" : "-") << " |\n";
    }
  }
  md << "\n";
}

struct FormResults {
  std::vector<Variant> fig5, fig6, fig7, fig8;
};

FormResults run_form(const fs::path& data, const fs::path& scenarios, const std::string& form,
                     const std::vector<Override>& extra = {}, bool figures_5_and_6 = true) {
  const Override f{"controller.derivative_form", form};
  FormResults r;
  std::vector<std::pair<std::string, std::vector<Override>>> fig5;
  for (const char* name : {"line", "circle", "sinusoid", "spiral"}) {
    if (!figures_5_and_6) break;
    r.fig5.push_back(
        run_variants(data / form, scenarios / (std::string(name) + ".yaml"), {{name, {f}}})
            .front());
  }
  if (figures_5_and_6)
    r.fig6 = run_variants(data / form, scenarios / "mixed.yaml", {{"mixed", {f}}});
  std::vector<std::pair<std::string, std::vector<Override>>> k_theta, k_l;
  for (const char* k : {"-1", "-5", "-10", "-35"}) {
    std::vector<Override> o{f, {"controller.k_l", "-0.1"}, {"controller.k_theta", k}};
    o.insert(o.end(), extra.begin(), extra.end());
    k_theta.push_back({std::string("k_theta = ") + k, o});
  }
  for (const char* k : {"-0.1", "-0.2", "-0.5", "-1.0"}) {
    std::vector<Override> o{f, {"controller.k_theta", "-10"}, {"controller.k_l", k}};
    o.insert(o.end(), extra.begin(), extra.end());
    k_l.push_back({std::string("k_l = ") + k, o});
  }
  r.fig7 = run_variants(data / form / "fig7", scenarios / "mixed.yaml", k_theta);
  r.fig8 = run_variants(data / form / "fig8", scenarios / "mixed.yaml", k_l);
  return r;
}

void claims_table(std::ostream& md, const FormResults& r, const std::vector<double>& corners,
                  const ClaimThresholds& th) {
  const char* statements[] = {
      "1. All four Fig. 5 trajectories are tracked with K = diag(-0.1, -2).",
      "2. The mixed trajectory is tracked after a transient.",
      "3. The e_l curves are nearly the same for every k_theta: e_l is decoupled from e_theta.",
      "4. abs(e_theta) stays below 0.5 rad, grows with time, and oscillates at the sharp corners.",
      "5. A larger abs(k_theta) gives a smaller e_theta, but k_theta = -35 chatters.",
      "6. A larger abs(k_l) gives a faster e_l transient.",
      "7. A larger abs(k_l) gives a larger, oscillating e_theta, with chattering at k_l = -0.5 and "
      "-1.0."};
  for (int c = 0; c < 7; ++c) {
    md << "**" << statements[c] << "**\n\n";
    for (std::size_t plant = 0; plant < 2; ++plant) {
      ClaimResult result;
      switch (c) {
        case 0:
          result = claim_all_tracked(labelled(r.fig5, plant), th);
          break;
        case 1:
          result = claim_mixed_tracked(labelled(r.fig6, plant).front(), th);
          break;
        case 2:
          result = claim_e_l_decoupled(labelled(r.fig7, plant), th);
          break;
        case 3:
          result = claim_e_theta_small_growing_at_corners(labelled(r.fig7, plant), corners, th);
          break;
        case 4:
          result = claim_k_theta_effect(labelled(r.fig7, plant), th);
          break;
        case 5:
          result = claim_k_l_faster(labelled(r.fig8, plant));
          break;
        default:
          result = claim_k_l_e_theta(labelled(r.fig8, plant), th);
          break;
      }
      md << "- " << (plant == 0 ? "kinematic" : "Bullet") << ": **" << verdict_text(result.verdict)
         << "**. " << result.evidence << "\n";
    }
    md << "\n";
  }
}

// Claims 3-7 read the mixed trajectory, whose shape is ours; rerun them with the carrot at other
// speeds (which scales the path and how hard its corners are) and tabulate the verdicts.
std::string sensitivity_section(const fs::path& data, const fs::path& scenarios,
                                const std::vector<double>& corners, const ClaimThresholds& th) {
  std::ostringstream md;
  md << "## How much the verdicts depend on our mixed trajectory\n\n"
     << "Claims 3 to 7 are read on our mixed path. Rerun with the carrot at other speeds "
        "(the path scales with it, and its corners ask more or less of the robot), in the exact "
        "form, the verdicts are:\n\n"
     << "| carrot speed [m/s] | plant | claim 3 | claim 4 | claim 5 | claim 6 | claim 7 |\n"
        "|---|---|---|---|---|---|---|\n";
  // verdicts[plant][claim] per speed, to say which claims change with the path.
  std::vector<std::vector<std::vector<Verdict>>> verdicts(2, std::vector<std::vector<Verdict>>(5));
  for (const char* speed : {"0.15", "0.25", "0.4"}) {
    const FormResults r = run_form(data / (std::string("speed_") + speed), scenarios, "exact",
                                   {{"trajectory.speed", speed}}, false);
    for (std::size_t plant = 0; plant < 2; ++plant) {
      const Verdict v[5] = {
          claim_e_l_decoupled(labelled(r.fig7, plant), th).verdict,
          claim_e_theta_small_growing_at_corners(labelled(r.fig7, plant), corners, th).verdict,
          claim_k_theta_effect(labelled(r.fig7, plant), th).verdict,
          claim_k_l_faster(labelled(r.fig8, plant)).verdict,
          claim_k_l_e_theta(labelled(r.fig8, plant), th).verdict};
      md << "| " << speed << " | " << (plant == 0 ? "kinematic" : "Bullet");
      for (int c = 0; c < 5; ++c) {
        md << " | " << verdict_text(v[c]);
        verdicts[plant][c].push_back(v[c]);
      }
      md << " |\n";
    }
  }
  md << "\n";
  for (std::size_t plant = 0; plant < 2; ++plant) {
    std::string changing;
    for (int c = 0; c < 5; ++c) {
      const auto& v = verdicts[plant][c];
      if (std::adjacent_find(v.begin(), v.end(), std::not_equal_to<>()) != v.end()) {
        changing += (changing.empty() ? "" : ", ") + std::to_string(c + 3);
      }
    }
    md << "On the " << (plant == 0 ? "kinematic plant" : "Bullet robot") << ", "
       << (changing.empty() ? std::string("no verdict changes with the speed")
                            : "the verdicts of claims " + changing + " change with the speed")
       << ". ";
  }
  md << "Claims whose verdicts change rest on the sizes of the corner peaks, which follow from our "
        "choice of path; the others follow from the error dynamics.\n\n";
  return md.str();
}

// Max |e_theta| after 5 s on the mixed trajectory over a grid of dt and k_theta (kinematic).
std::string stability_map(const fs::path& data, const fs::path& figures,
                          const fs::path& scenarios) {
  const std::vector<double> dts{0.01, 0.02, 0.025, 0.05, 0.1};
  const std::vector<double> gains{-2,  -5,  -10, -15, -20,  -30,  -35,  -40,
                                  -45, -50, -60, -80, -100, -150, -200, -250};
  std::ostringstream table, points;
  table << "| dt [s] | bound -2/dt [1/s] | last stable k_theta measured | first unstable |\n"
           "|---|---|---|---|\n";
  for (const double dt : dts) {
    double stable = 0.0, unstable = std::nan("");
    for (const double k : gains) {
      const Scenario s = load_scenario(
          scenarios / "mixed.yaml",
          {{"controller.dt", format_number(dt)}, {"controller.k_theta", format_number(k)}});
      const ScenarioRun run = run_scenario(s, {"kinematic"});
      const double worst = max_abs_e_theta_from(run.plants[0].log, 5.0);
      // Unstable: the one-step map's alternation never dies out (it lasts 5 s or more; a
      // stable ratio of -0.95 dies out within 80 steps), or e_theta grows past 0.3 rad. The
      // wheel-speed limit bounds an unstable alternation to about w_max dt / 2, which at small
      // dt stays below any fixed size, so the alternation is the better sign.
      const double alternating =
          dt * static_cast<double>(longest_alternation(run.plants[0].log, 5.0));
      const bool ok = worst < 0.3 && alternating < 5.0;
      points << dt << " " << k << " " << std::log10(std::max(worst, 1e-6)) << "\n";
      if (ok && std::isnan(unstable)) stable = k;
      if (!ok && std::isnan(unstable)) unstable = k;
    }
    table << "| " << format_number(dt) << " | " << format_number(-2.0 / dt) << " | "
          << format_number(stable) << " | "
          << (std::isnan(unstable) ? "-" : format_number(unstable)) << " |\n";
  }
  write_file(data / "stability.dat", points.str());
  std::ostringstream gp;
  gp << "set terminal pngcairo size 800,600 font 'Sans,10'\nset output 'stability.png'\n"
     << "set title 'Max |e_theta| after 5 s on the mixed trajectory (log10 rad), kinematic plant' "
        "noenhanced\n"
     << "set xlabel 'controller dt [s]'\nset ylabel 'k_theta [1/s]' noenhanced\nset logscale x\n"
     << "set xrange [0.008:0.12]\nset yrange [-260:0]\nset cblabel 'log10 max |e_theta| [rad]' "
        "noenhanced\n"
     << "set palette defined (-4 '#1a9850', -2 '#fee08b', 0 '#d73027')\nset grid\n"
     << "plot 'stability.dat' using 1:2:3 with points pt 7 ps 2.5 palette title 'runs', \\\n"
     << "     -2/x with lines lw 2 lc rgb 'black' title 'bound k_theta = -2/dt'\n";
  draw_figure(data, "stability", gp.str(), figures, "stability_map.png");
  return table.str();
}

// The first time [s] after which |e_theta| stays below `band` [rad] to the end.
double heading_settled(const RunLog& log, double band) {
  return settling_time(log, band, [](const LogRow& row) { return row.command.errors.e_theta; });
}

std::string singularity_section(const fs::path& scenarios) {
  std::ostringstream md;
  md << "## Past the paper: the singularity at abs(e_theta) = pi/2\n\n"
     << "f2 is singular where the carrot is abeam of the robot (det f2 = -(r^2/b) cos e_theta); "
        "the law's v = (...) / cos(e_theta) grows without bound there. `scenarios/abeam.yaml` "
        "starts the robot with the carrot exactly abeam (e_theta = -pi/2). The guard holds "
        "abs(cos e_theta) at `guard_min_cos` or more in the division, and the wheel-speed limit "
        "scales both wheels down by one factor. The runaway limits (`physics.max_speed`, "
        "`max_spin`) are lifted for this table, so that it shows what the law asks for:\n\n"
     << "| guard_min_cos | max_wheel_speed [rad/s] | plant | guarded rows | limited rows | peak "
        "wheel "
        "speed [rad/s] | e_theta within 0.1 rad from [s] | max cross-track [m] | motors saturated "
        "|\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const char* guard : {"0.1", "0.01"}) {
    for (const char* limit : {"30", "1e9"}) {
      // The runaway limits are lifted: the table shows what the law asks for, which would
      // stop the unlimited ideal robot as a runaway on its first step.
      const Scenario s =
          load_scenario(scenarios / "abeam.yaml", {{"controller.guard_min_cos", guard},
                                                   {"controller.max_wheel_speed", limit},
                                                   {"physics.max_speed", "1e6"},
                                                   {"physics.max_spin", "1e6"}});
      const ScenarioRun run = run_scenario(s, kBoth);
      for (const PlantRun& p : run.plants) {
        md << "| " << guard << " | " << (std::string(limit) == "1e9" ? "none" : limit) << " | "
           << p.log.plant << " | " << fixed(100 * p.metrics.guarded_fraction, 1) << " % | "
           << fixed(100 * p.metrics.limited_fraction, 1) << " % | "
           << fixed(p.metrics.peak_wheel_speed, 1) << " | " << fixed(heading_settled(p.log, 0.1), 2)
           << " | " << fixed(p.metrics.max_cross_track, 3) << " | "
           << (p.log.plant == "bullet" ? fixed(100 * channel_mean(p, "torque_saturation"), 1) + " %"
                                       : "-")
           << " |\n";
      }
    }
  }
  md << "\nWithout the limit the ideal robot is asked for the guard's full speed at the start; "
        "a weaker guard asks for ten times more. The limit caps it while keeping the curvature, "
        "so the robot turns toward the carrot on the same arc, only slower; on the physics robot "
        "the motors' torque limit caps it anyway.\n\n";
  return md.str();
}

double hitch_offset_from_ahead(const LogRow& row) { return wrap_angle(hitch_angle(row) - kPi); }

std::string internal_dynamics_section(const fs::path& data, const fs::path& figures,
                                      const fs::path& scenarios) {
  const Scenario s = load_scenario(scenarios / "reversing.yaml");
  const ScenarioRun run = run_scenario(s, kBoth);
  const double speed = std::get<MixedParams>(s.trajectory).speed;
  std::ostringstream md, dat;
  md << "## Past the paper: the internal dynamics\n\n"
     << "Two outputs steer three states; the bearing of R around the carrot (the hitch angle "
        "phi, 0 when R trails the carrot) is left free. With e_theta ~ 0 the robot drives "
        "straight at the carrot and holds its distance d, so it moves like a trailer on a hitch "
        "of length d: while the carrot pulls, phi decays as e^(-v t / d); while it pushes "
        "(phi ~ pi), the offset from pi grows as e^(+v t / d). `scenarios/reversing.yaml` runs "
        "the carrot east for 10 s, reverses it at once, and runs it back west.\n\n"
     << "| plant | pulling: rate of phi [1/s] | v / mean d [1/s] | pushing: rate of phi - pi [1/s] "
        "| v / rho [1/s] | R trails again from [s] |\n|---|---|---|---|---|---|\n";
  for (const PlantRun& p : run.plants) {
    double d_sum = 0.0;
    int d_n = 0;
    for (const LogRow& row : p.log.rows) {
      if (row.t >= 0.5 && row.t <= 5.0) {
        d_sum += row.command.errors.distance;
        ++d_n;
      }
    }
    const double pull = exponential_rate(p.log, 0.5, 5.0, 1e-12, 0.3, hitch_angle);
    const double push = exponential_rate(p.log, 10.0, 25.0, 1e-15, 0.1, hitch_offset_from_ahead);
    double trails = std::nan("");
    for (const LogRow& row : p.log.rows) {
      if (row.t > 10.0 && std::abs(hitch_angle(row)) < 0.1) {
        trails = row.t;
        break;
      }
    }
    md << "| " << p.log.plant << " | " << fixed(pull, 2) << " | "
       << fixed(-speed / (d_sum / d_n), 2) << " | " << fixed(push, 2) << " | "
       << fixed(speed / s.controller.get<CarrotIolParams>().rho, 2) << " | " << fixed(trails, 2)
       << " |\n";
  }
  for (std::size_t i = 0; i < run.plants[0].log.rows.size(); ++i) {
    dat << run.plants[0].log.rows[i].t;
    for (const PlantRun& p : run.plants)
      dat << " " << hitch_angle(p.log.rows[std::min(i, p.log.rows.size() - 1)]);
    dat << "\n";
  }
  write_file(data / "hitch.dat", dat.str());
  draw_figure(data, "hitch",
              "set terminal pngcairo size 800,400 font 'Sans,10'\nset output 'hitch.png'\n"
              "set title 'Hitch angle phi of R around the reversing carrot' noenhanced\n"
              "set xlabel 't [s]'\nset ylabel 'phi [rad]'\nset grid\nset key top left\n"
              "plot 'hitch.dat' using 1:2 with lines lw 2 dt 2 lc rgb '#9a4dcc' title 'kinematic', "
              "'' using 1:3 with lines lw 2 lc rgb '#1a40f2' title 'bullet'\n",
              figures, "hitch_angle.png");
  md << "\n![hitch angle](figures/hitch_angle.png)\n\n"
     << "The pulled equilibrium is stable and the pushed one unstable, at the trailer's rates. "
        "On the ideal plant the pushed robot stays ahead for seconds, until the rounding-level "
        "offset has grown; the physics robot's own small disturbances start the swing sooner. "
        "Either way it swings round and falls in behind the carrot again: a robot that must "
        "reverse along a path cannot do it with this controller, it turns round first.\n\n";
  return md.str();
}

std::string dynamics_section(const fs::path& data, const fs::path& figures,
                             const fs::path& scenarios) {
  struct SweepSpec {
    std::string key, label;
    std::vector<std::string> values;
  };
  const std::vector<SweepSpec> sweeps{
      {"trajectory.speed", "carrot speed [m/s]", {"0.1", "0.25", "0.5", "0.75", "1.0"}},
      {"physics.wheel_effort", "motor effort [N m]", {"0.1", "0.2", "0.35", "0.5", "1.0", "2.0"}},
      {"physics.friction", "wheel friction", {"0.05", "0.1", "0.2", "0.5", "1.0"}}};
  constexpr double kGoodEnough = 0.05;  // [m], RMS gap after the transient
  std::ostringstream md;
  md << "## Past the paper: where the dynamics matter\n\n"
     << "The mixed trajectory on both plants, varying one thing at a time from the defaults "
        "(0.25 m/s, 1 N m motors, friction 1). The kinematic design is taken to stop predicting "
        "the physics robot when their RMS gap after the 10 s transient passes "
     << format_number(100 * kGoodEnough)
     << " cm, a sixth of the track width. Scaling the speed scales the whole path, since the "
        "segments keep their durations.\n\n";
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,300 font 'Sans,10'\nset output 'dynamics.png'\n"
     << "set multiplot layout 1,3 title 'RMS gap between the plants after 10 s, mixed trajectory'\n"
     << "set grid\nset ylabel 'RMS gap [m]'\nset logscale y\nset key off\n";
  int index = 0;
  for (const SweepSpec& sweep : sweeps) {
    md << "| " << sweep.label
       << " | RMS gap after 10 s [m] | max gap [m] | motors saturated | max "
          "wheel slip [m/s] |\n|---|---|---|---|---|\n";
    std::ostringstream dat;
    std::string within;
    for (const std::string& value : sweep.values) {
      const Scenario s = load_scenario(scenarios / "mixed.yaml", {{sweep.key, value}});
      const ScenarioRun run = run_scenario(s, kBoth);
      double rms = 0.0, max = 0.0;
      for (const MetricField& f : run.gap->fields()) {
        if (f.name == "rms_position_gap_settled") rms = f.value;
        if (f.name == "max_position_gap") max = f.value;
      }
      const PlantRun& bullet = run.plants[1];
      md << "| " << value << " | " << fixed(rms) << " | " << fixed(max) << " | "
         << fixed(100 * channel_mean(bullet, "torque_saturation"), 1) << " % | "
         << fixed(std::max(channel_max(bullet, "slip_r"), channel_max(bullet, "slip_l")), 3)
         << " |\n";
      dat << value << " " << rms << "\n";
      if (rms <= kGoodEnough) within += (within.empty() ? "" : ", ") + value;
    }
    const std::string name = "dynamics_" + std::to_string(index++) + ".dat";
    write_file(data / name, dat.str());
    gp << "set xlabel '" << sweep.label << "' noenhanced\nplot '" << name
       << "' using 1:2 with linespoints lw 2 pt 7 lc rgb '#1a40f2', " << kGoodEnough
       << " with lines dt 2 lc rgb 'black'\n";
    md << "\nThe RMS gap stays under " << format_number(100 * kGoodEnough) << " cm at "
       << sweep.label << " = " << (within.empty() ? std::string("none of these values") : within)
       << ".\n\n";
  }
  gp << "unset multiplot\n";
  draw_figure(data, "dynamics", gp.str(), figures, "dynamics.png");
  md << "![gap against speed, effort and friction](figures/dynamics.png)\n\n"
     << "On this path the kinematic design predicts the physics robot well only when the corners "
        "ask little of the motors: slower than the paper's mixed-path speed, or with stronger "
        "motors. At 0.25 m/s with 1 N m motors the gap is already past the mark, set by the "
        "corners (the smooth Fig. 5 paths stay within millimetres, see the README).\n\n"
     << "Below friction 0.2 the tyres' grip (about 18 N times the friction, times 0.1 m) falls "
        "under the 1 N m motors, the wheels slide, and Bullet's sliding friction depends on the "
        "heading in the world (README, Known limitations): read those rows as a qualitative "
        "warning only.\n\n";
  return md.str();
}

}  // namespace

// The scratch folder of the runs, removed however main() ends.
struct ScratchFolder {
  fs::path path = fs::temp_directory_path() / ("wmr_reproduce_" + std::to_string(::getpid()));
  ScratchFolder() { fs::create_directories(path); }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

int main(int argc, char** argv) {
  StopSource stop;
  install_signal_handlers(stop);
  try {
    const fs::path root = argc > 1 ? fs::path(argv[1]) : fs::current_path();
    const fs::path scenarios = root / "scenarios";
    const ScratchFolder scratch;
    const fs::path& data = scratch.path;
    StagedDirectory figures_dir(root / "docs/figures", "reproduce");
    const fs::path figures = figures_dir.path();

    std::cerr << "reproduce: exact form\n";
    const FormResults exact = run_form(data, scenarios, "exact");
    std::cerr << "reproduce: the paper's form\n";
    const FormResults paper = run_form(data, scenarios, "paper");
    const std::vector<double> corners =
        MixedTrajectory(std::get<MixedParams>(exact.fig6.front().scenario.trajectory))
            .corner_times();
    const ClaimThresholds th;

    for (const Variant& v : exact.fig5) figure_pair(data / "exact", figures, v, "fig5_" + v.label);
    figure_pair(data / "exact", figures, exact.fig6.front(), "fig6");
    sweep_figure(data / "exact/fig7", figures, exact.fig7, "controller.k_theta", "fig7");
    sweep_figure(data / "exact/fig8", figures, exact.fig8, "controller.k_l", "fig8");
    sweep_figure(data / "paper/fig7", figures, paper.fig7, "controller.k_theta", "fig7_paper_form");
    sweep_figure(data / "paper/fig8", figures, paper.fig8, "controller.k_l", "fig8_paper_form");
    std::cerr << "reproduce: stability map\n";
    const std::string stability = stability_map(data, figures, scenarios);

    std::ostringstream md;
    md << "# Reproduction of the paper's results on both plants\n\n"
       << "Generated by `scripts/reproduce.sh` from the current code; every table and figure below "
          "comes from runs made by it. Do not edit by hand.\n\n"
       << "Both plants run every scenario: the ideal kinematic unicycle and the Bullet robot of "
          "`models/diff_drive.urdf` (see the README). The controller is the exact form of "
          "DESIGN.md unless a section says `derivative_form: paper`.\n\n"
       << "**Our mixed trajectory is not the paper's.** The paper does not publish the shape of "
          "its Fig. 6 path, only that it mixes smooth and sharp sections with corners at t = 5, "
          "15, 25 and 35 s. Ours (`scenarios/mixed.yaml`) has 90-degree corners at those times "
          "and arcs of radius 0.8 and 1.6 m between them, at 0.25 m/s. Claims 1, 6 and the "
          "decoupling of claim 3 follow from the error dynamics whatever the path; the sizes of "
          "the e_theta peaks (claims 4, 5 and 7) scale with how sharp the corners are and how "
          "fast the carrot moves, so their numbers, and the 0.5 rad bound of claim 4, depend on "
          "our choice.\n\n";
    md << "## How the verdicts are decided\n\n"
       << "- tracked: RMS distance from R to the path after the 10 s transient below "
       << format_number(th.tracked_cross_track) << " m, and final abs(e_l) below "
       << format_number(th.tracked_final_e_l) << " m;\n"
       << "- decoupled: the e_l curves of the four k_theta runs differ by less than "
       << format_number(100 * th.decoupled_spread) << " % of the largest abs(e_l) (below "
       << format_number(100 * th.decoupled_qualified) << " %: with qualification);\n"
       << "- chattering: a run of at least " << th.chatter_run
       << " consecutive steps in which e_theta's increment changes sign. A one-step error map "
          "with a negative ratio (1 + k dt < 0) alternates like that after every disturbance; a "
          "smooth response does not;\n"
       << "- a claim with several parts holds when all do, holds with qualification when some "
          "do, and does not hold when none do.\n\n";
    md << "## The paper's claims, exact form\n\n";
    claims_table(md, exact, corners, th);
    md << "## The paper's claims, with the paper's literal form (`derivative_form: paper`)\n\n"
       << "The paper's eq. (6)-(9) divide by e_l where the derivative of d needs d (DESIGN.md). "
          "Run that way, the controller no longer imposes de/dt = K e:\n\n";
    claims_table(md, paper, corners, th);

    md << "## Fig. 5: line, circle, sinusoid, spiral at K = diag(-0.1, -2)\n\n";
    for (const Variant& v : exact.fig5)
      md << "![" << v.label << "](figures/fig5_" << v.label << "_paths.png)\n";
    md << "\n";
    metrics_table(md, exact.fig5);
    md << "## Fig. 6: the mixed trajectory at K = diag(-0.1, -10)\n\n"
       << "![paths](figures/fig6_paths.png)\n![errors](figures/fig6_errors.png)\n\n";
    metrics_table(md, exact.fig6);
    md << "## Fig. 7: k_theta in {-1, -5, -10, -35} at k_l = -0.1\n\n"
       << "![kinematic](figures/fig7_kinematic.png)\n![Bullet](figures/fig7_bullet.png)\n\n";
    metrics_table(md, exact.fig7);
    md << "## Fig. 8: k_l in {-0.1, -0.2, -0.5, -1.0} at k_theta = -10\n\n"
       << "![kinematic](figures/fig8_kinematic.png)\n![Bullet](figures/fig8_bullet.png)\n\n";
    metrics_table(md, exact.fig8);
    md << "## Figs. 7 and 8 with the paper's literal form\n\n"
       << "![Fig. 7, paper's form, kinematic](figures/fig7_paper_form_kinematic.png)\n"
       << "![Fig. 8, paper's form, kinematic](figures/fig8_paper_form_kinematic.png)\n\n";
    metrics_table(md, paper.fig7);
    metrics_table(md, paper.fig8);

    md << "## Past the paper: discrete-time stability\n\n"
       << "The controller holds its command for dt. With the exact form, one held step maps the "
          "errors as e[k+1] = (1 + K dt) e[k] to first order (a test checks this exactly for a "
          "resting carrot). The map is stable for abs(1 + K dt) < 1, that is -2/dt < K < 0; it "
          "alternates in sign for K < -1/dt. At dt = 0.05 s: stable for k_theta > -40, alternating "
          "below -20. k_theta = -35 gives 1 + K dt = -0.75, so every disturbance (each corner) "
          "decays in alternating steps: the paper's bounded chattering is this effect. At -40 the "
          "ratio is -1 and the alternation never decays; past it, it grows until the cosine guard "
          "and the angle wrap bound it.\n\n"
       << "![stability map](figures/stability_map.png)\n\n"
       << stability << "\n";
    std::cerr << "reproduce: sensitivity to the mixed path\n";
    md << sensitivity_section(data, scenarios, corners, th);
    std::cerr << "reproduce: past the paper\n";
    md << singularity_section(scenarios) << internal_dynamics_section(data, figures, scenarios)
       << dynamics_section(data, figures, scenarios);

    const std::string comparison = comparison_report(data, figures, scenarios);

    write_file(figures / "index.txt",
               "Figures of docs/reproduction.md and docs/comparison.md, made by "
               "scripts/reproduce.sh.\n");
    figures_dir.commit();
    for (const auto& [name, text] :
         {std::pair{"reproduction.md", md.str()}, std::pair{"comparison.md", comparison}}) {
      const fs::path report = root / "docs" / name;
      fs::path partial = report;
      partial += ".partial";
      write_file(partial, text);
      fs::rename(partial, report);
      std::cerr << "reproduce: wrote " << report.string() << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "wmr_reproduce: " << e.what() << "\n";
    return 1;
  }
}
