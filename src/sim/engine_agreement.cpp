#include "sim/engine_agreement.hpp"

#include <algorithm>
#include <cmath>

#include "sim/metrics.hpp"

namespace wmr {

namespace {

const PlantPair* find_pair(const ScenarioRun& run, std::size_t a, std::size_t b) {
  for (const PlantPair& pair : run.pairs) {
    if (pair.a == a && pair.b == b) return &pair;
  }
  return nullptr;
}

double field_value(const std::vector<MetricField>& fields, const std::string& name) {
  for (const MetricField& f : fields) {
    if (f.name == name) return f.value;
  }
  return kAbsent;
}

}  // namespace

double agreement_tolerance(const std::string& unit, double larger,
                           const AgreementTolerance& tolerance) {
  double floor = 0.0;
  if (unit == "m") floor = tolerance.length;
  if (unit == "rad") floor = tolerance.angle;
  return std::max(floor, tolerance.relative * std::abs(larger));
}

MetricAgreement agree_on(const std::string& name, const std::string& unit,
                         const std::vector<std::pair<std::string, double>>& engines,
                         double engines_gap, const AgreementTolerance& tolerance) {
  MetricAgreement out{name, unit, engines, 0.0, 0.0, engines_gap, "unknown"};
  const bool all_finite = std::isfinite(engines_gap) &&
                          std::all_of(engines.begin(), engines.end(),
                                      [](const auto& e) { return std::isfinite(e.second); });
  if (engines.size() < 2 || !all_finite) {
    out.difference = out.tolerance = kAbsent;
    return out;
  }
  const auto [low, high] =
      std::minmax_element(engines.begin(), engines.end(),
                          [](const auto& x, const auto& y) { return x.second < y.second; });
  out.difference = high->second - low->second;
  out.tolerance = agreement_tolerance(unit, high->second, tolerance);
  out.verdict = engines_gap < out.tolerance ? "physics" : "engine effect";
  return out;
}

std::optional<EngineAgreement> engine_agreement(const ScenarioRun& run,
                                                const AgreementTolerance& tolerance) {
  EngineAgreement out;
  std::optional<std::size_t> reference;
  std::vector<std::size_t> engines;
  for (std::size_t i = 0; i < run.plants.size(); ++i) {
    if (run.plants[i].physics) {
      engines.push_back(i);
      out.engines.push_back(run.plants[i].log.plant);
    } else if (!reference) {
      reference = i;
      out.reference = run.plants[i].log.plant;
    }
  }
  if (!reference || engines.size() < 2) return std::nullopt;
  std::vector<std::vector<MetricField>> to_reference;
  for (std::size_t e : engines) {
    const PlantPair* pair = find_pair(run, std::min(*reference, e), std::max(*reference, e));
    if (!pair) return std::nullopt;
    to_reference.push_back(pair->gap.fields());
  }
  std::vector<std::vector<MetricField>> between;
  for (std::size_t i = 0; i < engines.size(); ++i) {
    for (std::size_t j = i + 1; j < engines.size(); ++j) {
      const PlantPair* pair = find_pair(run, engines[i], engines[j]);
      if (pair) between.push_back(pair->gap.fields());
    }
  }
  for (const MetricField& head : to_reference.front()) {
    std::vector<std::pair<std::string, double>> values;
    for (std::size_t k = 0; k < engines.size(); ++k) {
      values.emplace_back(out.engines[k], field_value(to_reference[k], head.name));
    }
    double engines_gap = kAbsent;  // absent if any is
    for (std::size_t k = 0; k < between.size(); ++k) {
      const double v = field_value(between[k], head.name);
      engines_gap = k == 0 || std::isnan(v) ? v : std::max(engines_gap, v);
    }
    out.metrics.push_back(agree_on(head.name, head.unit, values, engines_gap, tolerance));
  }
  return out;
}

}  // namespace wmr
