#include "apps/console.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>

#include "core/format.hpp"
#include "core/text.hpp"
#include "experiment/step_refinement.hpp"
#include "sim/engine_agreement.hpp"

namespace fs = std::filesystem;

namespace wmr {

namespace {

std::string with_unit(double value, const std::string& unit) {
  return format_significant(value, 3) + (unit.empty() ? "" : " " + unit);
}

// One line per gap metric: each engine's gap to the ideal plant, and whether they agree.
void print_agreement(std::ostream& out, const EngineAgreement& agreement) {
  const AgreementTolerance& t = kEngineAgreementTolerance;
  out << "is the gap to the " << agreement.reference
      << " plant physics? (only if the engines are closer to each other than max("
      << format_number(1000 * t.length) << " mm or " << format_number(1000 * t.angle) << " mrad, "
      << format_number(100 * t.relative) << " % of the larger gap))\n";
  for (const MetricAgreement& m : agreement.metrics) {
    out << "  " << m.name << ": ";
    for (std::size_t k = 0; k < m.engines.size(); ++k) {
      out << (k == 0 ? "" : ", ") << m.engines[k].first << " "
          << with_unit(m.engines[k].second, m.unit);
    }
    if (m.verdict == "physics") {
      out << "; the engines are " << with_unit(m.engines_gap, m.unit) << " apart, within "
          << with_unit(m.tolerance, m.unit) << ": physics";
    } else if (m.verdict == "engine effect") {
      out << "; the engines disagree, " << with_unit(m.engines_gap, m.unit) << " apart, over "
          << with_unit(m.tolerance, m.unit) << ": engine effect";
    } else {
      out << ": unknown";
    }
    out << '\n';
  }
}

}  // namespace

Progress work_progress(std::ostream& err, bool quiet) {
  return Progress(err, progress_style_for(STDERR_FILENO, quiet));
}

FrameProgress progress_reporter(std::ostream& err, bool quiet) {
  if (quiet) return {};
  const bool terminal = ::isatty(STDERR_FILENO);
  return
      [&err, terminal, next_report = std::size_t{0}](std::size_t done, std::size_t total) mutable {
        if (terminal) {
          constexpr int kWidth = 40;
          const int filled = static_cast<int>(kWidth * done / total);
          err << "\rframes [" << std::string(filled, '#') << std::string(kWidth - filled, ' ')
              << "] " << done << "/" << total << (done == total ? "\n" : "") << std::flush;
        } else if (done * 4 >= next_report * total || done == total) {
          err << "frames: " << done << "/" << total << "\n";
          next_report = done * 4 / total + 1;
        }
      };
}

void print_summary(std::ostream& out, const Scenario& scenario, const ScenarioRun& run,
                   const fs::path& dir) {
  out << scenario.name << ": " << step_count(scenario.timing) + 1
      << " rows at dt = " << format_number(scenario.timing.dt) << " s, "
      << describe_controller(scenario.controller) << "\n";
  // Columns of 32 and 16 characters, wider where a label, a plant's name or a value needs it,
  // so that two columns always stay apart.
  const auto& heads = run.plants.front().metrics.fields();
  const auto label_of = [](const MetricField& head) {
    return head.unit.empty() ? head.name : head.name + " [" + head.unit + "]";
  };
  const auto cell = [](double v) { return std::isfinite(v) ? format_significant(v, 4) : "-"; };
  std::size_t label_width = 32;
  std::size_t column_width = 16;
  for (const MetricField& head : heads)
    label_width = std::max(label_width, label_of(head).size() + 2);
  for (const PlantRun& p : run.plants) {
    column_width = std::max(column_width, p.log.plant.size() + 2);
    for (const MetricField& f : p.metrics.fields()) {
      column_width = std::max(column_width, cell(f.value).size() + 2);
    }
  }
  const auto label_column = static_cast<int>(label_width);
  const auto plant_column = static_cast<int>(column_width);
  out << std::left << std::setw(label_column) << "metric";
  for (const PlantRun& p : run.plants) out << std::setw(plant_column) << p.log.plant;
  out << '\n';
  for (std::size_t i = 0; i < heads.size(); ++i) {
    out << std::setw(label_column) << label_of(heads[i]);
    for (const PlantRun& p : run.plants)
      out << std::setw(plant_column) << cell(p.metrics.fields()[i].value);
    out << '\n';
  }
  for (const PlantPair& pair : run.pairs) {
    out << "gap between " << run.plants[pair.a].log.plant << " and " << run.plants[pair.b].log.plant
        << ":\n";
    for (const MetricField& f : pair.gap.fields()) {
      out << "  " << std::setw(30) << (f.name + " [" + f.unit + "]")
          << format_significant(f.value, 4) << '\n';
    }
  }
  if (const auto agreement = engine_agreement(run)) print_agreement(out, *agreement);
  for (const PlantRun& p : run.plants) {
    // An unconverged refinement says the same as a warning, on stderr.
    if (p.refinement && p.refinement->refined() && p.refinement->converged) {
      out << "step refinement: " << p.log.plant << ": " << describe_refinement(*p.refinement)
          << '\n';
    }
  }
  if (run.step_checks.empty() && run.checked_steps) {
    out << "step check: no physics plant in this run, so no step to check\n";
  }
  for (const StepCheck& c : run.step_checks) {
    out << "step check: " << c.plant << " " << c.half_step_setting() << " moves by "
        << format_significant(c.rms_position_gap, 3) << " m RMS, "
        << format_significant(c.max_position_gap, 3) << " m at most ("
        << (c.rms_position_gap <= c.tolerance ? "within " : "over ") << format_number(c.tolerance)
        << " m)\n";
  }
  for (const PlantRun& p : run.plants) {
    if (p.log.failure) out << p.log.plant << " FAILED: " << *p.log.failure << '\n';
  }
  out << "outputs: " << shown(dir.string(), 200) << "/\n";
}

void print_warnings(std::ostream& err, const ScenarioRun& run, const std::string& what) {
  for (const std::string& w : run.warnings) err << "wmr: warning: " << what << w << '\n';
  for (const PlantRun& p : run.plants) {
    for (const std::string& w : p.warnings) {
      err << "wmr: warning: " << what << p.log.plant << ": " << w << '\n';
    }
  }
}

}  // namespace wmr
