#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/format.hpp"
#include "core/text.hpp"
#include "experiment/compare.hpp"
#include "paper/report/report.hpp"
#include "paper/tuning.hpp"
#include "plot/plots.hpp"
#include "sim/effort_metrics.hpp"
#include "sim/engine_agreement.hpp"

namespace fs = std::filesystem;

namespace wmr::reproduce {

namespace {

// Gain sets every controller's search may score: one budget for all, whatever its number of
// gains. Two-gain controllers start from a 4 x 4 grid, Kanayama's three from 3 x 3 x 3.
constexpr std::size_t kTuningBudget = 48;

// The ladders each controller is tuned on: the windows the controllers declare beside their
// parameters (kTuningWindow), as keys. Every axis doubles per rung; the initial grids hold the
// old grids' middles, and the widening bounds reach the discrete-time limit 2/dt = 40 of the
// carrot and classic gains, so that the search sees the instability rather than stops short.
// controller_key refuses a field the declaration does not have.
std::vector<LadderAxis> ladders(const std::string& type) {
  std::vector<LadderAxis> axes;
  for (const TuningAxis& axis : tuning_window(type)) {
    LadderAxis ladder{{}, axis.first, axis.ratio, axis.count, axis.max_widening};
    for (std::string_view field : axis.fields) {
      if (!field.empty()) ladder.keys.push_back(controller_key(type, field));
    }
    axes.push_back(std::move(ladder));
  }
  return axes;
}

// The trajectories of the tables, by scenario file; mixed_rounded is the mixed path with its
// corners made feasible.
const char* const kTrajectories[] = {"line",   "circle", "sinusoid",
                                     "spiral", "mixed",  "mixed_rounded"};
// [rad/s], the comparison's wheel-speed limit; scenarios/training.yaml has the same.
const char* const kComparisonWheelLimit = "10";
// The label of the paper's controller with the paper's own gains (each scenario file's K).
const char* const kPaperRow = "carrot_iol, paper's K";

std::vector<std::string> controller_types() {
  return {kControllerNames.begin(), kControllerNames.end()};
}

// The tuned controllers, then the paper's baseline.
std::vector<std::string> row_labels() {
  std::vector<std::string> labels = controller_types();
  labels.emplace_back(kPaperRow);
  return labels;
}

// Every plant this program has: the ideal one and both engines when built with them.
std::vector<std::string> comparison_plants() { return parse_plant_names({"all"}); }

// One controller on one plant of one trajectory: the table's row and its effort.
struct Judged {
  CompareRow row;
  EffortMetrics effort;
};

// One controller on one trajectory: a row per plant, and what the engines say about its gap.
struct Entry {
  std::string label;
  std::vector<Judged> plants;
  std::optional<EngineAgreement> engines;
};

using EntriesByTrajectory = std::map<std::string, std::vector<Entry>>;

std::vector<Entry> judge(const std::vector<ControllerRun>& runs, const std::string& label) {
  std::vector<Entry> out;
  for (const ControllerRun& run : runs) {
    Entry entry{label.empty() ? run.type : label, {}, engine_agreement(run.run)};
    const std::vector<CompareRow> rows = compare_rows({run});
    for (std::size_t p = 0; p < rows.size(); ++p) {
      const PlantRun& plant = run.run.plants[p];
      Judged j{rows[p], effort_metrics(plant.log, plant.metrics.transient)};
      j.row.controller = entry.label;
      entry.plants.push_back(j);
    }
    out.push_back(std::move(entry));
  }
  return out;
}

const Entry& entry_of(const std::vector<Entry>& entries, const std::string& label) {
  for (const Entry& e : entries) {
    if (e.label == label) return e;
  }
  throw std::logic_error("no comparison entry for " + label);
}

const Judged& judged_on(const Entry& entry, const std::string& plant) {
  for (const Judged& j : entry.plants) {
    if (j.row.plant == plant) return j;
  }
  throw std::logic_error("no comparison row for " + entry.label + " on " + plant);
}

// "k_l = -1, k_theta = -5": a tuning result's settings, without its controller.type.
std::string settings_text(const std::vector<Override>& settings) {
  std::string text;
  for (const Override& o : settings) {
    if (o.key == "controller.type") continue;
    text += (text.empty() ? "" : ", ") + leaf_key(o.key) + " = " + o.value;
  }
  return text;
}

std::string axis_name(const LadderAxis& axis) {
  std::string keys;
  for (const std::string& key : axis.keys) keys += (keys.empty() ? "" : " = ") + leaf_key(key);
  return keys;
}

// "k_l: {-0.25 .. -2} x2, searched -0.25 .. -16".
std::string axis_text(const LadderAxis& axis, const SearchResult& search, std::size_t a) {
  return axis_name(axis) + ": " + format_number(ladder_value(axis, 0)) + " .. " +
         format_number(ladder_value(axis, (axis.count - 1) * kRungUnits)) + ", searched " +
         format_number(search.window_low[a]) + " .. " + format_number(search.window_high[a]);
}

// [mm], or "failed".
std::string cell_mm(const CompareRow& r, double value) {
  return r.failed ? std::string("failed") : format_fixed(1e3 * value, 1);
}

// Tunes every controller on every plant: {{tuning_table}} and {{grid_edges}}.
std::vector<TuningResult> tune_all(const ReportContext& ctx, const std::vector<std::string>& plants,
                                   TemplateValues& values) {
  std::ostringstream table;
  table << "| controller | initial grid, then the window searched | gain sets scored | unfit "
           "| rungs added | chosen | score [mm] |\n|---|---|---:|---:|---:|---|---:|\n";
  std::vector<TuningResult> tuned;
  std::vector<std::string> at_edge;
  for (const std::string& type : controller_types()) {
    std::cerr << "reproduce: tuning " << type << "\n";
    tuned.push_back(tune_controller(ctx.scenarios / "training.yaml", type, ladders(type), plants,
                                    kTuningBudget, ctx.stop));
    const TuningResult& t = tuned.back();
    std::string axes;
    std::string added;
    for (std::size_t a = 0; a < t.axes.size(); ++a) {
      axes += (a ? "; " : "") + axis_text(t.axes[a], t.search, a);
      added += (a ? ", " : "") + std::to_string(t.search.widened[a]);
      if (t.search.at_edge[a]) {
        at_edge.push_back(type + ": " + axis_name(t.axes[a]) + " (" +
                          (t.search.at_bound[a] ? "at the widening bound" : "out of budget") + ")");
      }
    }
    table << "| " << type << " | " << axes << " | " << t.search.evaluated << " | " << t.unfit
          << " | " << added << " | " << settings_text(t.best) << " | "
          << format_fixed(1e3 * t.best_objective, 2) << " |\n";
  }
  std::string edges =
      "Every chosen value lies inside its searched window: a rung beyond it on either side "
      "scored worse.";
  if (!at_edge.empty()) {
    edges =
        "These chosen values still lie at an end of their searched window, so a wider "
        "search might do better: ";
    for (std::size_t i = 0; i < at_edge.size(); ++i) edges += (i ? ", " : "") + at_edge[i];
    edges += ".";
  }
  values["tuning_table"] = as_block(table.str());
  values["grid_edges"] = edges;
  values["tuning_budget"] = std::to_string(kTuningBudget);
  return tuned;
}

// The scenario `name` with `settings` and the comparison's wheel-speed limit.
Scenario comparison_scenario(const ReportContext& ctx, const std::string& name,
                             std::vector<Override> settings) {
  settings.push_back({"controller.max_wheel_speed", kComparisonWheelLimit});
  return load_scenario(ctx.scenarios / (name + ".yaml"), settings);
}

// The figures the template shows: (trajectory, plot, plant).
struct FigureChoice {
  const char* trajectory;
  const char* plot;
  const char* plant;
};
const FigureChoice kFigures[] = {
    {"mixed", "paths", "kinematic"},
    {"mixed", "paths", "bullet"},
    {"mixed", "cross_track", "bullet"},
    {"mixed", "cross_track", "mujoco"},
    {"mixed", "wheels", "bullet"},
    {"mixed_rounded", "paths", "bullet"},
    {"mixed_rounded", "cross_track", "bullet"},
    {"mixed_rounded", "wheels", "bullet"},
    {"sinusoid", "paths", "bullet"},
    {"sinusoid", "cross_track", "bullet"},
};

void copy_figures(const ReportContext& ctx, const fs::path& dir, const std::string& name,
                  const std::vector<std::string>& plants) {
  for (const FigureChoice& f : kFigures) {
    if (f.trajectory != name) continue;
    std::string file = std::string(f.plot) + "_" + f.plant;
    if (std::find(plants.begin(), plants.end(), f.plant) == plants.end()) continue;
    std::string figure = "compare_";
    figure.append(name).append("_").append(file);
    copy_figure(ctx, dir / file, figure);
  }
}

// Every controller with its tuned settings on each trajectory's own scenario file, and the
// paper's controller with that file's own gains, with the figures.
EntriesByTrajectory compare_all(const ReportContext& ctx, const std::vector<TuningResult>& tuned,
                                const std::vector<std::string>& plants) {
  std::vector<Override> tuned_settings;
  for (const TuningResult& t : tuned) {
    tuned_settings.insert(tuned_settings.end(), t.best.begin() + 1, t.best.end());
  }
  EntriesByTrajectory entries;
  for (const std::string name : kTrajectories) {
    std::cerr << "reproduce: comparing controllers on " << name << "\n";
    const Scenario base = comparison_scenario(ctx, name, tuned_settings);
    const std::vector<ControllerRun> runs =
        run_comparison(base, controller_types(), plants, ctx.stop);
    const fs::path dir = ctx.data / "compare" / name;
    fs::create_directories(dir);
    write_comparison_files(dir, runs, ctx.stop);
    const std::string problem =
        write_compare_plots(dir, base.name, controller_types(), plants, ctx.stop, ctx.formats);
    ctx.stop.throw_if_stopped();
    if (!problem.empty()) throw std::runtime_error(problem);
    copy_figures(ctx, dir, name, plants);
    entries[name] = judge(runs, "");

    // The baseline: the paper's controller with the gains of the scenario file (the paper's).
    const Scenario paper = comparison_scenario(ctx, name, {{"controller.type", "carrot_iol"}});
    const std::vector<ControllerRun> paper_runs =
        run_comparison(paper, {"carrot_iol"}, plants, ctx.stop);
    const fs::path paper_dir = dir / "paper_gains";
    fs::create_directories(paper_dir);
    write_comparison_files(paper_dir, paper_runs, ctx.stop);
    for (Entry& e : judge(paper_runs, kPaperRow)) entries[name].push_back(std::move(e));
  }
  return entries;
}

// {{paper_gains}}: the gains of the baseline row, per trajectory.
std::string paper_gains_text(const ReportContext& ctx) {
  std::string text;
  for (const std::string name : kTrajectories) {
    const Scenario s = comparison_scenario(ctx, name, {});
    const CarrotIolParams& k = s.controller.get<CarrotIolParams>();
    text += (text.empty() ? "" : "; ") + name + " K = diag(" + format_number(k.k_l) + ", " +
            format_number(k.k_theta) + ")";
  }
  return text;
}

// {{ideal_table}}: the gains the same search picks on the kinematic plant alone, on the mixed
// path, against the gains chosen on every plant.
std::string ideal_table(const ReportContext& ctx, const EntriesByTrajectory& entries,
                        const std::vector<std::string>& plants) {
  std::cerr << "reproduce: tuning on the ideal plant alone\n";
  std::ostringstream table;
  table << "| controller | chosen on the ideal plant |";
  for (const std::string& p : plants) table << " " << p << " [mm] |";
  table << " chosen on all plants: worst physics plant [mm] |\n|---|---|";
  for (std::size_t i = 0; i <= plants.size(); ++i) table << "---:|";
  table << "\n";
  for (const std::string& type : controller_types()) {
    const TuningResult ideal = tune_controller(ctx.scenarios / "training.yaml", type, ladders(type),
                                               {"kinematic"}, kTuningBudget, ctx.stop);
    const std::vector<Entry> on_mixed = judge(
        run_comparison(comparison_scenario(ctx, "mixed", ideal.best), {type}, plants, ctx.stop),
        "");
    table << "| " << type << " | " << settings_text(ideal.best) << " |";
    for (const Judged& j : on_mixed.front().plants) {
      table << " " << cell_mm(j.row, j.row.rms_cross_track_settled) << " |";
    }
    const Entry& robust = entry_of(entries.at("mixed"), type);
    std::string worst = "-";
    double worst_value = -1.0;
    for (const Judged& j : robust.plants) {
      if (j.row.plant == "kinematic") continue;
      const double v =
          j.row.failed ? std::numeric_limits<double>::infinity() : j.row.rms_cross_track_settled;
      if (v > worst_value) {
        worst_value = v;
        worst = cell_mm(j.row, v) + " (" + j.row.plant + ")";
      }
    }
    table << " " << worst << " |\n";
  }
  return as_block(table.str());
}

// Rows: controllers; columns: trajectories; cells: the settled cross-track error on `plant`.
std::string cross_track_table(const EntriesByTrajectory& entries, const std::string& plant) {
  std::ostringstream md;
  md << "| " << plant << " |";
  for (const char* t : kTrajectories) md << " " << t << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < std::size(kTrajectories); ++i) md << "---:|";
  md << "\n";
  for (const std::string& label : row_labels()) {
    md << "| " << label << " |";
    for (const char* t : kTrajectories) {
      const CompareRow& r = judged_on(entry_of(entries.at(t), label), plant).row;
      md << " " << cell_mm(r, r.rms_cross_track_settled) << " |";
    }
    md << "\n";
  }
  return md.str();
}

// One trajectory's error and effort, a row per controller and plant.
std::string effort_table(const std::vector<Entry>& entries) {
  std::ostringstream md;
  md << "| controller | plant | cross-track, settled [mm] | distance to r(t), settled [mm] | "
        "RMS wheel acceleration [rad/s^2] | wheel reversals | saturated [%] |\n"
     << "|---|---|---:|---:|---:|---:|---:|\n";
  for (const Entry& e : entries) {
    for (const Judged& j : e.plants) {
      md << "| " << e.label << " | " << j.row.plant << (j.row.failed ? " (failed)" : "") << " | "
         << cell_mm(j.row, j.row.rms_cross_track_settled) << " | "
         << cell_mm(j.row, j.row.rms_distance_settled) << " | "
         << format_fixed(j.effort.rms_wheel_acceleration, 1) << " | " << j.effort.wheel_reversals
         << " | " << format_fixed(100.0 * j.effort.saturation_share, 1) << " |\n";
    }
  }
  return md.str();
}

// {{engine_table}}: per controller and trajectory, each engine's settled RMS gap to the ideal
// robot and whether they agree on it; {{engine_summary}}: how often they do.
void add_engine_tables(const EntriesByTrajectory& entries, TemplateValues& values) {
  std::ostringstream md;
  md << "| controller |";
  for (const char* t : kTrajectories) md << " " << t << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < std::size(kTrajectories); ++i) md << "---|";
  md << "\n";
  std::size_t agree = 0;
  std::size_t judged = 0;
  std::vector<std::string> disagreements;
  for (const std::string& label : row_labels()) {
    md << "| " << label << " |";
    for (const char* t : kTrajectories) {
      const Entry& e = entry_of(entries.at(t), label);
      const MetricAgreement* gap = nullptr;
      if (e.engines) {
        for (const MetricAgreement& m : e.engines->metrics) {
          if (m.name == "rms_position_gap_settled") gap = &m;
        }
      }
      if (!gap) {
        md << " - |";
        continue;
      }
      std::string cell;
      for (const auto& [engine, value] : gap->engines) {
        cell += (cell.empty() ? "" : " / ") + format_fixed(1e3 * value, 1);
      }
      const bool same = gap->verdict == "physics";
      ++judged;
      agree += same;
      if (!same) disagreements.push_back(label + " on " + t);
      // The engines' own gap beside the verdict it decides.
      const std::string apart = std::isfinite(gap->engines_gap)
                                    ? ", " + format_fixed(1e3 * gap->engines_gap, 1) + " apart"
                                    : std::string();
      md << " " << cell << apart
         << (same                        ? ": agree"
             : gap->verdict == "unknown" ? ": unknown"
                                         : ": **differ**")
         << " |";
    }
    md << "\n";
  }
  std::string summary;
  if (judged == 0) {
    summary = "This build has fewer than two physics engines, so there is no agreement to judge.";
  } else {
    summary = "The engines agree on " + std::to_string(agree) + " of " + std::to_string(judged) +
              " runs.";
    if (!disagreements.empty()) {
      summary += " They differ on: ";
      for (std::size_t i = 0; i < disagreements.size(); ++i) {
        summary += (i ? ", " : "") + disagreements[i];
      }
      summary +=
          "; there the physics robot's gap is partly one engine's, and that plant's "
          "rows say more about the engine than about the controller.";
    }
  }
  values["engine_table"] = as_block(md.str());
  values["engine_summary"] = summary;
}

std::string every_run(const EntriesByTrajectory& entries) {
  std::ostringstream md;
  for (const char* name : kTrajectories) {
    std::vector<CompareRow> rows;
    for (const Entry& e : entries.at(name)) {
      for (const Judged& j : e.plants) rows.push_back(j.row);
    }
    md << "### " << name << "\n\n"
       << compare_markdown(rows) << "\n"
       << effort_table(entries.at(name)) << "\n";
  }
  return as_block(md.str());
}

}  // namespace

TemplateValues comparison_values(const ReportContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t start_cpu = std::clock();
  const std::vector<std::string> plants = comparison_plants();
  TemplateValues values{{"wheel_limit", kComparisonWheelLimit}};
  std::string plant_list;
  for (const std::string& p : plants) plant_list += (plant_list.empty() ? "" : ", ") + p;
  values["plants"] = plant_list;
  const std::vector<TuningResult> tuned = tune_all(ctx, plants, values);
  const EntriesByTrajectory entries = compare_all(ctx, tuned, plants);
  values["paper_gains"] = paper_gains_text(ctx);
  values["ideal_table"] = ideal_table(ctx, entries, plants);
  std::string cross_track;
  for (const std::string& p : plants) cross_track += cross_track_table(entries, p) + "\n";
  values["cross_track_tables"] = as_block(cross_track);
  for (const char* name : {"mixed", "mixed_rounded", "sinusoid"}) {
    values[std::string("effort_") + name] = as_block(effort_table(entries.at(name)));
  }
  add_engine_tables(entries, values);
  values["every_run"] = every_run(entries);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  // CPU time over all threads: on a loaded machine it tells what an idle one would take.
  const double cpu = static_cast<double>(std::clock() - start_cpu) / CLOCKS_PER_SEC;
  std::cerr << "reproduce: the comparison took " << format_fixed(took.count(), 0) << " s, "
            << format_fixed(cpu, 0) << " s of CPU\n";
  return values;
}

}  // namespace wmr::reproduce
