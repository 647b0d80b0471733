#include "experiment/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <map>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/text.hpp"
#include "experiment/parallel.hpp"
#include "output/csv.hpp"
#include "output/output_dir.hpp"
#include "output/run_files.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

// NAME_MAX of Linux file systems [bytes].
constexpr std::size_t kMaxFolderName = 255;

std::string folder_name(const std::string& param, const std::string& value) {
  std::string name = leaf_key(param) + "=";
  for (const char c : value) {
    const bool safe =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == '_';
    name += safe ? c : '_';
  }
  return name;
}

std::size_t parse_count(const std::string& text, const std::string& whole) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw InputError("--shard " + shown(whole) + ": expected K/N with whole numbers, 0 <= K < N");
  }
  return value;
}

// What the sweep table keeps of a run once its files are written: the logs can be large,
// and a sweep of thousands of values must not hold them all.
struct SweepResult {
  std::vector<std::pair<std::string, RunMetrics>> plants;  // plant name, metrics
  // Each pair's gap: with two plants one pair named "", with more named "<a>_<b>".
  std::vector<std::pair<std::string, std::vector<MetricField>>> gaps;
  bool failed = false;
  bool finished = false;  // false: a signal stopped it or kept it from starting
};

SweepResult summarise(const ScenarioRun& run) {
  SweepResult result;
  for (const PlantRun& p : run.plants) result.plants.emplace_back(p.log.plant, p.metrics);
  for (const PlantPair& pair : run.pairs) {
    const std::string name = run.pairs.size() == 1 ? "" : run.pair_name(pair, '_');
    result.gaps.emplace_back(name, pair.gap.fields());
  }
  result.failed = run.failed();
  result.finished = true;
  return result;
}

std::string sweep_csv(const std::vector<SweepPoint>& points,
                      const std::vector<SweepResult>& results, const SweepOptions& options) {
  // The columns come from a finished run; every finished run has the same ones.
  const auto shape =
      std::find_if(results.begin(), results.end(), [](const SweepResult& r) { return r.finished; });
  std::size_t metric_cells = 0;
  std::string out = "index," + options.param;
  if (shape != results.end()) {
    for (const auto& [plant, metrics] : shape->plants) {
      for (const MetricField& f : metrics.fields()) {
        out += "," + plant + "." + f.name;
        ++metric_cells;
      }
    }
    for (const auto& [pair_name, fields] : shape->gaps) {
      for (const MetricField& f : fields) {
        out += ",gap." + (pair_name.empty() ? "" : pair_name + ".") + f.name;
        ++metric_cells;
      }
    }
  }
  out += ",status\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    out += std::to_string(points[i].index) + "," + csv_field(points[i].value);
    if (!results[i].finished) {
      out += std::string(metric_cells, ',') + ",interrupted\n";
      continue;
    }
    auto cell = [&](double value) {
      out += ',';
      if (std::isfinite(value)) append_number(out, value);
    };
    for (const auto& entry : results[i].plants) {
      for (const MetricField& f : entry.second.fields()) cell(f.value);
    }
    for (const auto& entry : results[i].gaps) {
      for (const MetricField& f : entry.second) cell(f.value);
    }
    out += results[i].failed ? ",failed\n" : ",ok\n";
  }
  return out;
}

}  // namespace

std::vector<std::string> split_values(const std::string& list) {
  std::vector<std::string> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    values.push_back(list.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

void parse_shard(const std::string& text, SweepOptions& options) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw InputError("--shard " + shown(text) + ": expected K/N with whole numbers, 0 <= K < N");
  }
  const std::size_t index = parse_count(text.substr(0, slash), text);
  const std::size_t count = parse_count(text.substr(slash + 1), text);
  if (count == 0 || index >= count) {
    throw InputError("--shard " + shown(text) + ": expected K/N with whole numbers, 0 <= K < N");
  }
  options.shard_index = index;
  options.shard_count = count;
}

std::vector<SweepPoint> prepare_sweep(const fs::path& scenario_file,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options) {
  return prepare_sweep(
      [&](const std::vector<Override>& with_value) {
        return load_scenario(scenario_file, with_value);
      },
      overrides, options);
}

std::vector<SweepPoint> prepare_sweep(const ScenarioLoader& load,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options) {
  if (options.values.empty()) throw InputError("--values: give at least one value");
  // The values and their folder names first, all of them: cheap, and wrong before any load.
  std::vector<SweepPoint> all(options.values.size());
  std::map<std::string, std::string> folders;  // folder name -> the value that has it
  for (std::size_t i = 0; i < options.values.size(); ++i) {
    SweepPoint& point = all[i];
    point.index = i;
    point.value = options.values[i];
    const std::string which = "--values: value " + std::to_string(i + 1);
    if (point.value.empty()) throw InputError(which + " is empty");
    if (has_control_character(point.value)) {
      throw InputError(which + " (\"" + shown(point.value) + "\") holds a control character");
    }
    point.folder = folder_name(options.param, point.value);
    if (point.folder.size() > kMaxFolderName) {
      throw InputError(which + " (\"" + shown(point.value) +
                       "\") is too long to name its folder (" +
                       std::to_string(point.folder.size()) + " bytes; the limit is " +
                       std::to_string(kMaxFolderName) + ")");
    }
    if (const auto [at, fresh] = folders.emplace(point.folder, point.value); !fresh) {
      throw InputError(at->second == point.value
                           ? "--values: \"" + shown(point.value) + "\" is given twice"
                           : "--values: \"" + shown(at->second) + "\" and \"" + shown(point.value) +
                                 "\" would share the folder " + shown(point.folder));
    }
  }
  std::vector<SweepPoint> points;
  for (SweepPoint& point : all) {
    // Every shard validates every value, so that all shards of a sweep fail alike.
    std::vector<Override> with_value = overrides;
    with_value.push_back({options.param, point.value, "--values"});
    point.scenario = load(with_value);
    check_run_budget(point.scenario, options.plants);
    if (point.index % options.shard_count == options.shard_index) {
      points.push_back(std::move(point));
    }
  }
  return points;
}

SweepOutcome run_sweep(const std::vector<SweepPoint>& points, const SweepOptions& options,
                       const fs::path& dir, const StopToken& stop) {
  std::vector<SweepResult> results(points.size());
  const int signal = parallel_for(points.size(), options.jobs, [&](std::size_t i) {
    stop.throw_if_stopped();
    const ScenarioRun run = run_scenario(points[i].scenario, options.plants, false, stop);
    // Written under a temporary name and renamed when whole, so that a run stopped while
    // writing leaves no folder at all.
    const fs::path folder = dir / points[i].folder;
    fs::path partial = folder;
    partial += ".partial";
    try {
      fs::create_directory(partial);
      write_run_files(partial, points[i].scenario, run, stop);
      fs::rename(partial, folder);
    } catch (...) {
      std::error_code ec;
      fs::remove_all(partial, ec);
      throw;
    }
    results[i] = summarise(run);
  });
  write_file(dir / "sweep.csv", sweep_csv(points, results, options));
  SweepOutcome outcome;
  outcome.signal = signal;
  for (const SweepResult& r : results) {
    outcome.failed += r.finished && r.failed;
    outcome.interrupted += !r.finished;
  }
  return outcome;
}

}  // namespace wmr
