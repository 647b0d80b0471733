#include "experiment/sweep.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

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

// A run's folder name [bytes]: NAME_MAX of Linux file systems, less the room its temporary
// names add to it: `.partial`, and before that a retry's `.<pid>-<n>` (make_attempt_folder:
// a pid of up to 7 digits, a count of up to 10).
constexpr std::size_t kMaxFileName = 255;
constexpr std::size_t kTemporaryNameRoom = kPartialSuffix.size() + 1 + 7 + 1 + 10;
constexpr std::size_t kMaxFolderName = kMaxFileName - kTemporaryNameRoom;
// The terminal's table stops after this many rows; sweep.md has them all.
constexpr std::size_t kMaxPrintedRows = 20;

// A value as it may appear in a folder name: unsafe characters become '_'.
std::string safe_value(const std::string& value) {
  std::string name;
  for (const char c : value) {
    const bool safe =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == '_';
    name += safe ? c : '_';
  }
  return name;
}

// "003_k_theta=-35_k_l=-1": the index padded to `width` digits, so that folders sort by index.
std::string folder_name(const SweepOptions& options, std::size_t index,
                        const std::vector<std::string>& values, std::size_t width) {
  std::string name = std::to_string(index);
  name.insert(0, width - std::min(width, name.size()), '0');
  for (std::size_t a = 0; a < options.axes.size(); ++a) {
    name += "_" + leaf_key(options.axes[a].param) + "=" + safe_value(values[a]);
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

std::string sweep_csv(const std::vector<SweepPoint>& points,
                      const std::vector<SweepRunSummary>& results, const SweepOptions& options) {
  // The columns come from a finished run; every finished run has the same ones.
  const auto shape = std::find_if(results.begin(), results.end(),
                                  [](const SweepRunSummary& r) { return r.finished; });
  std::size_t metric_cells = 0;
  std::string out = "index";
  for (const SweepAxis& axis : options.axes) out += "," + csv_field(axis.param);
  if (shape != results.end()) {
    for (const auto& [plant, metrics] : shape->plants) {
      for (const MetricField& f : metrics) {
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
    out += std::to_string(points[i].index);
    for (const std::string& value : points[i].values) out += "," + csv_field(value);
    if (!results[i].finished) {
      out += std::string(metric_cells, ',') + ",interrupted\n";
      continue;
    }
    auto cell = [&](double value) {
      out += ',';
      if (std::isfinite(value)) append_number(out, value);
    };
    for (const auto& entry : results[i].plants) {
      for (const MetricField& f : entry.second) cell(f.value);
    }
    for (const auto& entry : results[i].gaps) {
      for (const MetricField& f : entry.second) cell(f.value);
    }
    out += results[i].failed ? ",failed\n" : ",ok\n";
  }
  return out;
}

double metric_value(const std::vector<MetricField>& metrics, const std::string& name) {
  for (const MetricField& f : metrics) {
    if (f.name == name) return f.value;
  }
  return std::nan("");
}

// Lengths in mm and the rest in their own unit, for tables people read.
std::pair<double, std::string> shown_in(double value, const std::string& unit) {
  if (unit == "m") return {1e3 * value, "mm"};
  return {value, unit};
}

std::string metric_cell(double value, const std::string& unit) {
  if (!std::isfinite(value)) return "-";
  const auto [shown, shown_unit] = shown_in(value, unit);
  // A length past 1.8e305 m overflows in mm: that one cell says its unit.
  if (!std::isfinite(shown)) return format_significant(value, 4) + " " + unit;
  return format_significant(shown, 4);
}

}  // namespace

std::string SweepPoint::label(const SweepOptions& options) const {
  std::string text;
  for (std::size_t a = 0; a < values.size() && a < options.axes.size(); ++a) {
    text += (a ? ", " : "") + leaf_key(options.axes[a].param) + " = " + values[a];
  }
  return text;
}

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

SweepMetric parse_sweep_metric(const SweepOptions& options) {
  SweepMetric metric;
  metric.name = options.metric;
  metric.plant = options.plants.empty() ? 0 : options.plants.size() - 1;
  if (const std::size_t dot = options.metric.find('.'); dot != std::string::npos) {
    const std::string plant = options.metric.substr(0, dot);
    const auto found = std::find(options.plants.begin(), options.plants.end(), plant);
    if (found == options.plants.end()) {
      throw InputError("--metric " + shown(options.metric) + ": the plant \"" + shown(plant) +
                       "\" is not among the sweep's plants");
    }
    metric.plant = static_cast<std::size_t>(found - options.plants.begin());
    metric.name = options.metric.substr(dot + 1);
  }
  std::string known;
  for (const MetricField& f : RunMetrics{}.fields()) {
    if (f.name == metric.name) {
      metric.unit = f.unit;
      return metric;
    }
    known += (known.empty() ? "" : ", ") + f.name;
  }
  throw InputError("--metric: unknown metric \"" + shown(metric.name) + "\"; expected one of " +
                   known + " (optionally after <plant>.)");
}

std::vector<SweepPoint> prepare_sweep(const fs::path& scenario_file,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options, const StopToken& stop) {
  return prepare_sweep(
      [&](const std::vector<Override>& with_values) {
        return load_scenario(scenario_file, with_values);
      },
      overrides, options, stop);
}

std::vector<SweepPoint> plan_sweep(const SweepOptions& options) {
  if (options.axes.empty()) throw InputError("--param: give at least one key to sweep");
  parse_sweep_metric(options);
  std::size_t total = 1;
  for (const SweepAxis& axis : options.axes) {
    const std::string which = "--values of " + shown(axis.param);
    if (axis.values.empty()) throw InputError(which + ": give at least one value");
    std::map<std::string, std::string> names;  // value as in a folder name -> the value
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      const std::string& value = axis.values[i];
      const std::string item = which + ": value " + std::to_string(i + 1);
      if (value.empty()) throw InputError(item + " is empty");
      if (has_control_character(value)) {
        throw InputError(item + " (\"" + shown(value) + "\") holds a control character");
      }
      if (const auto [at, fresh] = names.emplace(safe_value(value), value); !fresh) {
        throw InputError(at->second == value
                             ? which + ": \"" + shown(value) + "\" is given twice"
                             : which + ": \"" + shown(at->second) + "\" and \"" + shown(value) +
                                   "\" would look the same in folder names");
      }
    }
    if (axis.values.size() > kMaxSweepRuns / total) {
      throw InputError("--values: the sweep would hold more than " + std::to_string(kMaxSweepRuns) +
                       " runs");
    }
    total *= axis.values.size();
  }
  for (std::size_t a = 0; a < options.axes.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (options.axes[a].param == options.axes[b].param) {
        throw InputError("--param " + shown(options.axes[a].param) + " is given twice");
      }
    }
  }
  const std::size_t width = std::max<std::size_t>(3, std::to_string(total - 1).size());
  std::vector<SweepPoint> points(total);
  for (std::size_t index = 0; index < total; ++index) {
    SweepPoint& point = points[index];
    point.index = index;
    // Row-major: the last axis varies fastest.
    std::size_t rest = index;
    point.values.resize(options.axes.size());
    for (std::size_t a = options.axes.size(); a-- > 0;) {
      const std::vector<std::string>& values = options.axes[a].values;
      point.values[a] = values[rest % values.size()];
      rest /= values.size();
    }
    point.folder = folder_name(options, index, point.values, width);
    if (point.folder.size() > kMaxFolderName) {
      throw InputError("--values: run " + std::to_string(index + 1) + " (\"" +
                       shown(point.label(options)) + "\") is too long to name its folder (" +
                       std::to_string(point.folder.size()) + " bytes; the limit is " +
                       std::to_string(kMaxFolderName) + ", " + std::to_string(kMaxFileName) +
                       " less room for its temporary names)");
    }
  }
  return points;
}

std::vector<Override> sweep_point_overrides(const std::vector<Override>& overrides,
                                            const SweepOptions& options, const SweepPoint& point) {
  std::vector<Override> with_values = overrides;
  for (std::size_t a = 0; a < options.axes.size(); ++a) {
    with_values.push_back({options.axes[a].param, point.values[a], "--values"});
  }
  return with_values;
}

void validate_sweep_point(const ScenarioLoader& load, const std::vector<Override>& overrides,
                          const SweepOptions& options, SweepPoint& point, const StopToken& stop) {
  point.scenario = load(sweep_point_overrides(overrides, options, point));
  check_run_budget(point.scenario, options.plants);
  // A value may change what an engine builds (the model, its physics keys).
  check_plants_build(point.scenario, options.plants, stop);
}

std::vector<SweepPoint> prepare_sweep(const ScenarioLoader& load,
                                      const std::vector<Override>& overrides,
                                      const SweepOptions& options, const StopToken& stop) {
  std::vector<SweepPoint> points = plan_sweep(options);
  // Every shard validates every run, so that all shards of a sweep fail alike; on the sweep's
  // threads, and the first bad value by index is the one reported, as one by one.
  const int signal = parallel_for(points.size(), options.jobs, [&](std::size_t i) {
    stop.throw_if_stopped();
    validate_sweep_point(load, overrides, options, points[i], stop);
  });
  if (signal != 0) throw Interrupted(signal);
  std::vector<SweepPoint> shard;
  for (SweepPoint& point : points) {
    if (point.index % options.shard_count == options.shard_index) shard.push_back(std::move(point));
  }
  return shard;
}

SweepRunSummary summarise_sweep_run(const ScenarioRun& run) {
  SweepRunSummary result;
  for (const PlantRun& p : run.plants) result.plants.emplace_back(p.log.plant, p.metrics.fields());
  for (const PlantPair& pair : run.pairs) {
    const std::string name = run.pairs.size() == 1 ? "" : run.pair_name(pair, '_');
    result.gaps.emplace_back(name, pair.gap.fields());
  }
  result.failed = run.failed();
  result.warned =
      !run.warnings.empty() || std::any_of(run.plants.begin(), run.plants.end(),
                                           [](const PlantRun& p) { return !p.warnings.empty(); });
  result.finished = true;
  return result;
}

namespace {

// A folder of this attempt's own for a run's files: `folder`.partial, or where another attempt
// of the same run holds that name (an executor's retry of a task it thought lost),
// `folder`.<pid>-<n>.partial.
fs::path make_attempt_folder(const fs::path& folder) {
  fs::path partial = folder;
  partial += kPartialSuffix;
  std::error_code ec;
  if (fs::create_directory(partial, ec) && !ec) return partial;
  if (ec) {
    // Not taken, but refused (no room, no permission, a name too long): said as the user will
    // find the folder, not under a retry's name.
    make_output_folder(partial);
    return partial;
  }
  static std::atomic<unsigned> attempts{0};
  fs::path own = folder;
  own += "." + std::to_string(::getpid()) + "-" + std::to_string(++attempts) +
         std::string(kPartialSuffix);
  make_output_folder(own);
  return own;
}

}  // namespace

void write_sweep_run(const fs::path& dir, const SweepPoint& point, const ScenarioRun& run,
                     const StopToken& stop) {
  // Written under a temporary name and renamed when whole, so that a run stopped while
  // writing leaves no folder at all.
  const fs::path folder = dir / point.folder;
  const fs::path partial = make_attempt_folder(folder);
  try {
    write_run_files(partial, point.scenario, run, stop);
    std::error_code ec;
    fs::rename(partial, folder, ec);
    if (ec) {
      // Another attempt of this run got there first: its folder was renamed only when whole,
      // and a run gives the same bytes every time, so this attempt's copy goes.
      if (!fs::is_directory(folder)) fs::rename(partial, folder);  // throws with the reason
      fs::remove_all(partial, ec);  // at best: the run's folder is whole either way
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(partial, ec);  // this attempt's own folder, never another's
    throw;
  }
}

void remove_lost_attempts(const fs::path& dir, const std::vector<SweepPoint>& points) {
  std::set<std::string> folders;
  for (const SweepPoint& p : points) folders.insert(p.folder);
  // An attempt's folder is `folder`.partial or `folder`.<pid>-<n>.partial (make_attempt_folder).
  const auto attempt_of_a_point = [&](std::string name) {
    name.resize(name.size() - kPartialSuffix.size());
    if (folders.contains(name)) return true;
    const std::size_t retry = name.rfind('.');
    return retry != std::string::npos && folders.contains(name.substr(0, retry));
  };
  std::vector<fs::path> lost;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(kPartialSuffix) || !entry.is_directory()) continue;
    if (attempt_of_a_point(name)) lost.push_back(entry.path());
  }
  // At best: an attempt the executor gave up on may still be writing into its folder, and a
  // removal it races must not discard the whole sweep.
  std::error_code ec;
  for (const fs::path& folder : lost) fs::remove_all(folder, ec);
}

void remove_interrupted_runs(const fs::path& dir, const SweepOutcome& outcome) {
  for (const SweepRow& row : outcome.rows) {
    std::error_code ec;  // at best: a folder left is one sweep.csv still marks interrupted
    if (row.status == "interrupted") fs::remove_all(dir / row.folder, ec);
  }
}

SweepOutcome finish_sweep(const std::vector<SweepPoint>& points,
                          const std::vector<SweepRunSummary>& results, const SweepOptions& options,
                          const fs::path& dir) {
  const SweepMetric metric = parse_sweep_metric(options);
  write_file(dir / "sweep.csv", sweep_csv(points, results, options));
  SweepOutcome outcome;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SweepRunSummary& r = results[i];
    outcome.failed += r.finished && r.failed;
    outcome.interrupted += !r.finished;
    outcome.warned += r.finished && r.warned;
    SweepRow row{points[i].index, points[i].values, points[i].folder, {}, "interrupted"};
    if (r.finished) row.status = r.failed ? "failed" : "ok";
    for (const std::string& plant : options.plants) {
      const auto found = std::find_if(r.plants.begin(), r.plants.end(),
                                      [&](const auto& entry) { return entry.first == plant; });
      row.metric.push_back(found == r.plants.end() ? std::nan("")
                                                   : metric_value(found->second, metric.name));
    }
    outcome.rows.push_back(std::move(row));
  }
  write_file(dir / "sweep.md", sweep_table(outcome.rows, options, true));
  return outcome;
}

SweepOutcome run_sweep(const std::vector<SweepPoint>& points, const SweepOptions& options,
                       const fs::path& dir, const StopToken& stop, const Progress& progress) {
  parse_sweep_metric(options);
  std::vector<SweepRunSummary> results(points.size());
  progress.start(points.size(), "sweep");
  const int signal = parallel_for(points.size(), options.jobs, [&](std::size_t i) {
    stop.throw_if_stopped();
    const ScenarioRun run = run_scenario(points[i].scenario, options.plants, false, stop);
    write_sweep_run(dir, points[i], run, stop);
    results[i] = summarise_sweep_run(run);
    progress.advance();
  });
  progress.finish();
  SweepOutcome outcome = finish_sweep(points, results, options, dir);
  outcome.signal = signal;
  return outcome;
}

std::vector<std::size_t> sweep_ranking(const std::vector<SweepRow>& rows, std::size_t plant) {
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto ranked = [&](std::size_t i) {
    return rows[i].status == "ok" && plant < rows[i].metric.size() &&
           std::isfinite(rows[i].metric[plant]);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (ranked(a) != ranked(b)) return ranked(a);
    return ranked(a) && rows[a].metric[plant] < rows[b].metric[plant];
  });
  return order;
}

std::string sweep_table(const std::vector<SweepRow>& rows, const SweepOptions& options,
                        bool markdown) {
  const SweepMetric metric = parse_sweep_metric(options);
  const std::string unit = shown_in(0.0, metric.unit).second;
  const std::string unit_suffix = unit.empty() ? "" : " [" + unit + "]";
  const std::vector<std::size_t> order = sweep_ranking(rows, metric.plant);
  const bool has_best = !order.empty() && rows[order.front()].status == "ok" &&
                        std::isfinite(rows[order.front()].metric[metric.plant]);
  std::vector<std::string> header{"rank", "run"};
  for (const SweepAxis& axis : options.axes) header.push_back(leaf_key(axis.param));
  for (const std::string& plant : options.plants) header.push_back(plant + unit_suffix);
  header.emplace_back("status");
  std::vector<std::vector<std::string>> table;
  const std::size_t shown_rows = markdown ? order.size() : std::min(order.size(), kMaxPrintedRows);
  for (std::size_t r = 0; r < shown_rows; ++r) {
    const SweepRow& row = rows[order[r]];
    std::vector<std::string> cells{
        std::to_string(r + 1), markdown ? row.folder : row.folder.substr(0, row.folder.find('_'))};
    for (const std::string& value : row.values)
      cells.push_back(markdown ? shown(value, 80) : shown(value, 24));
    for (const double v : row.metric) cells.push_back(metric_cell(v, metric.unit));
    cells.push_back(row.status + (r == 0 && has_best ? (markdown ? " (best)" : "  <- best") : ""));
    table.push_back(std::move(cells));
  }
  std::ostringstream text;
  const std::string sorted_by = "sorted by " + metric.name + " on " + options.plants[metric.plant] +
                                unit_suffix + ", smallest first";
  if (markdown) {
    text << "# Sweep of";
    for (const SweepAxis& axis : options.axes) text << " `" << shown(axis.param, 200) << "`";
    text << "\n\n"
         << rows.size() << " runs, " << sorted_by
         << "; failed and interrupted runs last. Each run's files are in its folder.\n\n|";
    for (const std::string& h : header) text << " " << h << " |";
    text << "\n|";
    // The rank and the metrics are numbers: right-aligned.
    const std::size_t first_metric = 2 + options.axes.size();
    for (std::size_t c = 0; c < header.size(); ++c) {
      const bool number = c == 0 || (c >= first_metric && c < first_metric + options.plants.size());
      text << (number ? "---:|" : "---|");
    }
    text << "\n";
    for (const auto& cells : table) {
      text << "|";
      // A | in a value would split the cell.
      for (std::string cell : cells) {
        for (std::size_t at = cell.find('|'); at != std::string::npos;
             at = cell.find('|', at + 2)) {
          cell.replace(at, 1, "\\|");
        }
        text << " " << cell << " |";
      }
      text << "\n";
    }
    return text.str();
  }
  text << sorted_by << ":\n";
  std::vector<std::size_t> widths(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) widths[c] = header[c].size();
  for (const auto& cells : table) {
    for (std::size_t c = 0; c < cells.size(); ++c) widths[c] = std::max(widths[c], cells[c].size());
  }
  const auto line = [&](const std::vector<std::string>& cells) {
    text << " ";
    for (std::size_t c = 0; c < cells.size(); ++c) {
      // The last column unpadded: no trailing blanks.
      const int width = c + 1 < cells.size() ? static_cast<int>(widths[c]) : 0;
      text << " " << std::left << std::setw(width) << cells[c];
    }
    text << "\n";
  };
  line(header);
  for (const auto& cells : table) line(cells);
  if (shown_rows < order.size()) {
    text << "  ... and " << order.size() - shown_rows << " more in sweep.md\n";
  }
  return text.str();
}

}  // namespace wmr
