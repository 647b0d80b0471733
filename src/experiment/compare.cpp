#include "experiment/compare.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "output/csv.hpp"
#include "output/output_dir.hpp"
#include "output/run_files.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// The gains as one JSON object: numbers as numbers, enum values as strings.
std::string gains_json(const ControllerSpec& spec) {
  nlohmann::json gains = nlohmann::json::object();
  for (const auto& [name, text] : gain_values(spec)) {
    double number = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (error == std::errc() && end == text.data() + text.size()) {
      gains[name] = number;
    } else {
      gains[name] = text;
    }
  }
  return gains.dump();
}

}  // namespace

std::vector<std::string> parse_controller_list(const std::vector<std::string>& names) {
  std::vector<std::string> types;
  for (const std::string& name : names) {
    if (!is_controller_name(name)) {
      std::string known;
      for (const std::string_view t : kControllerNames) {
        known += (known.empty() ? "" : ", ") + std::string(t);
      }
      throw InputError("--controllers: unknown controller \"" + shown(name) + "\"; expected " +
                       known);
    }
    if (std::find(types.begin(), types.end(), name) == types.end()) types.push_back(name);
  }
  if (types.empty()) throw InputError("--controllers: give at least one controller");
  return types;
}

std::vector<ControllerRun> run_comparison(const Scenario& base,
                                          const std::vector<std::string>& types,
                                          const std::vector<std::string>& plants,
                                          const StopToken& stop, const Progress& progress) {
  std::vector<ControllerRun> runs;
  for (const std::string& type : types) {
    ControllerRun entry{type, base, {}};
    entry.scenario.controller.type = type;
    entry.run = run_scenario(entry.scenario, plants, false, stop, progress);
    runs.push_back(std::move(entry));
  }
  return runs;
}

std::vector<CompareRow> compare_rows(const std::vector<ControllerRun>& runs) {
  std::vector<CompareRow> rows;
  for (const ControllerRun& entry : runs) {
    for (const PlantRun& p : entry.run.plants) {
      CompareRow row;
      row.controller = entry.type;
      row.plant = p.log.plant;
      row.gains = describe_gains(entry.scenario.controller);
      row.gains_json = gains_json(entry.scenario.controller);
      row.failed = p.log.failure.has_value();
      row.rms_cross_track = p.metrics.rms_cross_track;
      row.max_cross_track = p.metrics.max_cross_track;
      row.max_cross_track_settled = p.metrics.max_cross_track_settled;
      row.rms_cross_track_settled = p.metrics.rms_cross_track_settled;
      row.rms_distance_settled = p.metrics.rms_distance_settled;
      row.peak_wheel_speed = p.metrics.peak_wheel_speed;
      row.limited_fraction = p.metrics.limited_fraction;
      const ChannelSummary* slip_r = p.channel("slip_r");
      const ChannelSummary* slip_l = p.channel("slip_l");
      row.max_slip = slip_r && slip_l ? std::max(slip_r->max_abs, slip_l->max_abs) : std::nan("");
      rows.push_back(row);
    }
  }
  return rows;
}

std::string compare_csv(const std::vector<CompareRow>& rows) {
  std::string out =
      "controller,plant,status,rms_cross_track,max_cross_track,rms_cross_track_settled,"
      "max_cross_track_settled,rms_distance_settled,peak_wheel_speed,limited_fraction,max_slip,"
      "gains\n";
  for (const CompareRow& r : rows) {
    out += r.controller + "," + r.plant + (r.failed ? ",failed" : ",ok");
    for (const double v : {r.rms_cross_track, r.max_cross_track, r.rms_cross_track_settled,
                           r.max_cross_track_settled, r.rms_distance_settled, r.peak_wheel_speed,
                           r.limited_fraction, r.max_slip}) {
      out += ',';
      if (std::isfinite(v)) append_number(out, v);
    }
    // JSON, so that a reader gets each gain by name (quoted for CSV: it holds commas).
    out += "," + csv_field(r.gains_json) + "\n";
  }
  return out;
}

std::string compare_markdown(const std::vector<CompareRow>& rows) {
  std::ostringstream md;
  md << "| controller | plant | RMS cross-track [mm] | RMS cross-track, settled [mm] | "
        "max cross-track, settled [mm] | RMS distance to r(t), settled [mm] | "
        "peak wheel speed [rad/s] | limited [%] | max wheel slip [m/s] |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const CompareRow& r : rows) {
    md << "| " << r.controller << " | " << r.plant << (r.failed ? " (failed)" : "") << " | "
       << format_fixed(1e3 * r.rms_cross_track, 1) << " | "
       << format_fixed(1e3 * r.rms_cross_track_settled, 1) << " | "
       << format_fixed(1e3 * r.max_cross_track_settled, 1) << " | "
       << format_fixed(1e3 * r.rms_distance_settled, 1) << " | "
       << format_fixed(r.peak_wheel_speed, 2) << " | "
       << format_fixed(100.0 * r.limited_fraction, 1) << " | " << format_fixed(r.max_slip, 2)
       << " |\n";
  }
  return md.str();
}

std::vector<CompareRow> write_comparison_files(const fs::path& dir,
                                               const std::vector<ControllerRun>& runs,
                                               const StopToken& stop) {
  for (const ControllerRun& entry : runs) {
    const fs::path folder = dir / entry.type;
    make_output_folder(folder);
    write_run_files(folder, entry.scenario, entry.run, stop);
  }
  std::vector<CompareRow> rows = compare_rows(runs);
  write_file(dir / "compare.csv", compare_csv(rows));
  std::ostringstream md;
  const Scenario& base = runs.front().scenario;
  md << "# " << base.name << ": controllers compared\n\n"
     << "Scenario `" << base.source.string() << "`, " << format_number(base.timing.duration)
     << " s at dt = " << format_number(base.timing.dt)
     << " s. The cross-track error is the distance from R to the reference's geometric path, "
        "which every controller can be judged by; its maximum over the whole run is the start "
        "offset, the same for every controller, so only the settled one is shown. The settled "
        "columns leave out the first "
     << format_number(runs.front().run.plants.front().metrics.transient) << " s.\n\n"
     << compare_markdown(rows) << "\nGains:\n\n";
  for (const ControllerRun& entry : runs) {
    md << "- " << entry.type << ": " << describe_gains(entry.scenario.controller) << "\n";
  }
  write_file(dir / "compare.md", md.str());
  return rows;
}

}  // namespace wmr
