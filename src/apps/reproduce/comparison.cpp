#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "apps/reproduce/report.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "experiment/compare.hpp"
#include "experiment/tuning.hpp"
#include "plot/plots.hpp"

namespace fs = std::filesystem;

namespace wmr::reproduce {

namespace {

// The grid each controller is tuned on: the report's experiment design. The keys come from
// the controllers' declarations, so they cannot name a field that does not exist.
std::vector<GridAxis> default_grid(const std::string& type) {
  const auto key = [&](std::string_view field) { return controller_key(type, field); };
  if (type == "carrot_iol") {
    return {{{key("k_l")}, {"-0.1", "-0.2", "-0.5", "-1", "-2"}},
            {{key("k_theta")}, {"-2", "-5", "-10", "-20"}}};
  }
  if (type == "carrot_classic") {
    return {{{key("k_heading")}, {"0.5", "1", "2", "5", "10"}},
            {{key("k_distance")}, {"0.5", "1", "2", "5"}}};
  }
  if (type == "pure_pursuit") {
    return {{{key("lookahead")}, {"0.1", "0.2", "0.3", "0.5", "0.8"}},
            {{key("k_speed")}, {"0.2", "0.5", "1", "2", "5"}}};
  }
  if (type == "point_offset_iol") {
    return {{{key("b_offset")}, {"0.05", "0.1", "0.2", "0.3"}},
            {{key("k_x"), key("k_y")}, {"0.2", "0.5", "1", "2", "5"}}};
  }
  if (type == "kanayama") {
    return {{{key("k_x")}, {"0.2", "0.5", "1", "2", "5"}},
            {{key("k_y")}, {"2", "5", "10", "25", "50"}},
            {{key("k_theta")}, {"0.5", "1", "2", "4", "8"}}};
  }
  throw std::logic_error("no tuning grid for " + type);
}

const char* const kTrajectories[] = {"line", "circle", "sinusoid", "spiral", "mixed"};
// [rad/s], the comparison's wheel-speed limit; scenarios/training.yaml has the same.
const char* const kWheelLimit = "10";

// Each trajectory's comparison rows, by its name.
using RowsByTrajectory = std::map<std::string, std::vector<CompareRow>>;

std::vector<std::string> controller_types() {
  return {kControllerNames.begin(), kControllerNames.end()};
}

std::string axis_text(const GridAxis& axis) {
  std::string keys;
  for (const std::string& key : axis.keys) keys += (keys.empty() ? "" : " = ") + leaf_key(key);
  std::string values;
  for (const std::string& v : axis.values) values += (values.empty() ? "" : ", ") + v;
  return keys + " in {" + values + "}";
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

const CompareRow& row_of(const std::vector<CompareRow>& rows, const std::string& type,
                         const std::string& plant) {
  for (const CompareRow& r : rows) {
    if (r.controller == type && r.plant == plant) return r;
  }
  throw std::logic_error("no comparison row for " + type);
}

// [mm], or "failed".
std::string cell_mm(const CompareRow& r, double value) {
  return r.failed ? std::string("failed") : format_fixed(1e3 * value, 1);
}

// Tunes every controller on both plants: {{tuning_table}} and {{grid_edges}}.
std::vector<TuningResult> tune_all(const ReportContext& ctx, TemplateValues& values) {
  std::ostringstream table;
  table << "| controller | grid | candidates | chosen | score [m] |\n|---|---|---:|---|---:|\n";
  std::vector<TuningResult> tuned;
  std::vector<std::string> at_edge;
  for (const std::string& type : controller_types()) {
    std::cerr << "reproduce: tuning " << type << "\n";
    const std::vector<GridAxis> grid = default_grid(type);
    tuned.push_back(
        tune_controller(ctx.scenarios / "training.yaml", type, grid, kReportPlants, ctx.stop));
    const TuningResult& t = tuned.back();
    std::string axes;
    for (const GridAxis& a : grid) axes += (axes.empty() ? "" : "; ") + axis_text(a);
    table << "| " << type << " | " << axes << " | " << t.candidates << " | "
          << settings_text(t.best) << " | " << format_fixed(t.best_objective, 4) << " |\n";
    for (const std::string& key : t.edges) at_edge.push_back(type + ": " + leaf_key(key));
  }
  std::string edges = "Every chosen value lies inside its grid.";
  if (!at_edge.empty()) {
    edges = "These chosen values lie at an end of their grid, so a wider grid might do better: ";
    for (std::size_t i = 0; i < at_edge.size(); ++i) edges += (i ? ", " : "") + at_edge[i];
    edges += ".";
  }
  values["tuning_table"] = as_block(table.str());
  values["grid_edges"] = edges;
  return tuned;
}

// Every controller with its tuned settings on each trajectory's own scenario file, with the
// figures of the mixed path and the sinusoid.
RowsByTrajectory compare_all(const ReportContext& ctx, const std::vector<TuningResult>& tuned) {
  std::vector<Override> tuned_settings{{"controller.max_wheel_speed", kWheelLimit}};
  for (const TuningResult& t : tuned) {
    tuned_settings.insert(tuned_settings.end(), t.best.begin() + 1, t.best.end());
  }
  RowsByTrajectory rows;
  for (const std::string name : kTrajectories) {
    std::cerr << "reproduce: comparing controllers on " << name << "\n";
    const Scenario base = load_scenario(ctx.scenarios / (name + ".yaml"), tuned_settings);
    const std::vector<ControllerRun> runs =
        run_comparison(base, controller_types(), kReportPlants, ctx.stop);
    const fs::path dir = ctx.data / "compare" / name;
    fs::create_directories(dir);
    rows[name] = write_comparison_files(dir, runs, ctx.stop);
    const std::string problem =
        write_compare_plots(dir, base.name, controller_types(), kReportPlants, ctx.stop);
    ctx.stop.throw_if_stopped();
    if (!problem.empty()) throw std::runtime_error(problem);
    if (name != "mixed" && name != "sinusoid") continue;
    for (const std::string plot : {"paths", "cross_track", "wheels"}) {
      for (const std::string& plant : kReportPlants) {
        std::string file = plot;
        file.append("_").append(plant).append(".png");
        std::string figure = "compare_";
        figure.append(name).append("_").append(file);
        fs::copy_file(dir / file, ctx.figures / figure, fs::copy_options::overwrite_existing);
      }
    }
  }
  return rows;
}

// {{ideal_table}}: the gains the grids pick on the kinematic plant alone, on the mixed path.
std::string ideal_table(const ReportContext& ctx, const RowsByTrajectory& rows) {
  std::cerr << "reproduce: tuning on the ideal plant alone\n";
  std::ostringstream table;
  table << "| controller | chosen on the ideal plant | RMS cross-track after 10 s, kinematic [mm] "
           "| same, Bullet [mm] | chosen on both: Bullet [mm] |\n|---|---|---:|---:|---:|\n";
  for (const std::string& type : controller_types()) {
    const TuningResult ideal = tune_controller(ctx.scenarios / "training.yaml", type,
                                               default_grid(type), {"kinematic"}, ctx.stop);
    std::vector<Override> settings = ideal.best;
    settings.push_back({"controller.max_wheel_speed", kWheelLimit});
    const Scenario s = load_scenario(ctx.scenarios / "mixed.yaml", settings);
    const std::vector<CompareRow> r =
        compare_rows(run_comparison(s, {type}, kReportPlants, ctx.stop));
    const CompareRow& on_kinematic = row_of(r, type, "kinematic");
    const CompareRow& on_bullet = row_of(r, type, "bullet");
    const CompareRow& robust = row_of(rows.at("mixed"), type, "bullet");
    table << "| " << type << " | " << settings_text(ideal.best) << " | "
          << cell_mm(on_kinematic, on_kinematic.rms_cross_track_settled) << " | "
          << cell_mm(on_bullet, on_bullet.rms_cross_track_settled) << " | "
          << cell_mm(robust, robust.rms_cross_track_settled) << " |\n";
  }
  return as_block(table.str());
}

// Rows: controllers; columns: trajectories; cells: one figure of that run on `plant` [mm].
std::string summary_table(const RowsByTrajectory& rows, const std::string& plant,
                          const std::string& title, double (*value)(const CompareRow&)) {
  std::ostringstream md;
  md << "| " << title << " |";
  for (const char* t : kTrajectories) md << " " << t << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < std::size(kTrajectories); ++i) md << "---:|";
  md << "\n";
  for (const std::string& type : controller_types()) {
    md << "| " << type << " |";
    for (const char* t : kTrajectories) {
      const CompareRow& r = row_of(rows.at(t), type, plant);
      md << " " << cell_mm(r, value(r)) << " |";
    }
    md << "\n";
  }
  return as_block(md.str());
}

void add_summary_tables(const RowsByTrajectory& rows, TemplateValues& values) {
  const auto cross_track = [](const CompareRow& r) { return r.rms_cross_track_settled; };
  const auto distance = [](const CompareRow& r) { return r.rms_distance_settled; };
  values["cross_track_kinematic"] =
      summary_table(rows, "kinematic", "kinematic plant", cross_track);
  values["cross_track_bullet"] = summary_table(rows, "bullet", "Bullet plant", cross_track);
  values["distance_kinematic"] = summary_table(rows, "kinematic", "kinematic plant", distance);
  values["distance_bullet"] = summary_table(rows, "bullet", "Bullet plant", distance);
}

std::string every_run(const RowsByTrajectory& rows) {
  std::ostringstream md;
  for (const char* name : kTrajectories) {
    md << "### " << name << "\n\n" << compare_markdown(rows.at(name)) << "\n";
  }
  return as_block(md.str());
}

}  // namespace

TemplateValues comparison_values(const ReportContext& ctx) {
  TemplateValues values{{"wheel_limit", kWheelLimit}};
  const std::vector<TuningResult> tuned = tune_all(ctx, values);
  const RowsByTrajectory rows = compare_all(ctx, tuned);
  values["ideal_table"] = ideal_table(ctx, rows);
  add_summary_tables(rows, values);
  values["every_run"] = every_run(rows);
  return values;
}

}  // namespace wmr::reproduce
