#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/plant_run.hpp"

namespace wmr {

/// How close two physics engines must be to each other for their gap to the ideal plant to be
/// taken for physics: the engines' own gap (the same metric between the two engine runs) under
/// max(floor, relative x the larger of their gaps to the ideal plant), with the floor by unit.
/// Both engines seeing a similar gap is not enough: two robots 10 cm off on either side of the
/// ideal one have equal gaps and are 20 cm apart. So the rule asks that the effect measured be
/// ten times what separates the engines.
/// - relative 10 %: the engines model contact, friction and the motors independently (Bullet's
///   constraint solver, MuJoCo's soft contacts); a gap both reproduce, robot by robot, to within
///   a tenth of itself is a property of the robot, not of one engine's contact model.
/// - floor 5 mm for lengths: a gap smaller than that is below what the reports call a good
///   prediction (5 cm) by a factor 10, and of the order of the engines' own settling sag, so
///   two engines within it agree whatever the gap.
/// - floor 5 mrad for angles: the same 5 mm seen at a lever arm of 1 m (about 0.29 degrees).
struct AgreementTolerance {
  double relative = 0.0;  // of the larger value
  double length = 0.0;    // [m], floor for metrics in m
  double angle = 0.0;     // [rad], floor for metrics in rad
};
inline constexpr AgreementTolerance kEngineAgreementTolerance{0.10, 0.005, 0.005};

/// The tolerance for a gap metric in `unit` ("m", "rad") whose larger engine value is `larger`.
double agreement_tolerance(const std::string& unit, double larger,
                           const AgreementTolerance& tolerance = kEngineAgreementTolerance);

/// One gap metric: each engine's gap to the ideal plant, and whether the engines agree on it.
struct MetricAgreement {
  std::string name;
  std::string unit;
  std::vector<std::pair<std::string, double>> engines;  // engine plant, its gap to the ideal one
  double difference = 0.0;                              // largest minus smallest of those
  double tolerance = 0.0;                               // agreement_tolerance of the largest
  double engines_gap = 0.0;  // the metric between the engines themselves (largest over pairs)
  /// "physics" (engines_gap < tolerance: the engines are closer to each other than the rule
  /// asks, so the gap to the ideal plant is the physics'), "engine effect" (they are further
  /// apart: the gap is partly one engine's), or "unknown" (a value is absent, e.g. a run that
  /// ended before the transient).
  std::string verdict;
};

/// Is each gap to the ideal plant physics (the engines close to each other) or an engine effect?
struct EngineAgreement {
  std::string reference;                 // the first plant without physics ("kinematic")
  std::vector<std::string> engines;      // the physics plants, in the run's order
  std::vector<MetricAgreement> metrics;  // one per PlantGap::fields(), in that order
};

/// The verdict of one metric, from each engine's gap to the reference and the engines' own gap
/// (AgreementTolerance says the rule).
MetricAgreement agree_on(const std::string& name, const std::string& unit,
                         const std::vector<std::pair<std::string, double>>& engines,
                         double engines_gap,
                         const AgreementTolerance& tolerance = kEngineAgreementTolerance);

/// With a plant without physics and two or more physics plants in `run` (and their pairs'
/// gaps), the engines' agreement; otherwise none.
std::optional<EngineAgreement> engine_agreement(
    const ScenarioRun& run, const AgreementTolerance& tolerance = kEngineAgreementTolerance);

}  // namespace wmr
