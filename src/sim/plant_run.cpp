#include "sim/plant_run.hpp"

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/format.hpp"

namespace wmr {

const ChannelSummary* PlantRun::channel(std::string_view name) const {
  for (const ChannelSummary& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::string StepCheck::half_step_setting() const {
  return "at half its step (" + step_key + " = " + format_significant(0.5 * step, 4) + " s)";
}

std::vector<MetricField> PlantGap::fields() const {
  RmsAndMax gap, heading_gap, gap_settled;
  for (std::size_t i = 0; i < t.size(); ++i) {
    gap.add(position[i]);
    heading_gap.add(heading[i]);
    if (t[i] >= transient) gap_settled.add(position[i]);
  }
  return {{"rms_position_gap", "m", gap.rms()},
          {"max_position_gap", "m", gap.max()},
          {"rms_heading_gap", "rad", heading_gap.rms()},
          {"max_heading_gap", "rad", heading_gap.max()},
          {"rms_position_gap_settled", "m", gap_settled.rms()},
          {"max_position_gap_settled", "m", gap_settled.max()}};
}

PlantGap compare_runs(const PlantRun& a, const PlantRun& b, double transient) {
  PlantGap gap;
  gap.transient = transient;
  const std::size_t rows = std::min(a.log.rows.size(), b.log.rows.size());
  for (std::size_t i = 0; i < rows; ++i) {
    const Pose2& pa = a.log.rows[i].pose;
    const Pose2& pb = b.log.rows[i].pose;
    gap.t.push_back(a.log.rows[i].t);
    gap.position.push_back(std::hypot(pb.x - pa.x, pb.y - pa.y));
    gap.heading.push_back(wrap_angle(pb.theta - pa.theta));
  }
  return gap;
}

std::vector<PlantPair> compare_all(const std::vector<PlantRun>& plants, double transient) {
  std::vector<PlantPair> pairs;
  for (std::size_t a = 0; a < plants.size(); ++a) {
    for (std::size_t b = a + 1; b < plants.size(); ++b) {
      pairs.push_back({a, b, compare_runs(plants[a], plants[b], transient)});
    }
  }
  return pairs;
}

const PlantGap* ScenarioRun::gap() const { return pairs.empty() ? nullptr : &pairs.front().gap; }

const PlantGap* ScenarioRun::gap_between(std::string_view a, std::string_view b) const {
  for (const PlantPair& pair : pairs) {
    if (plants[pair.a].log.plant == a && plants[pair.b].log.plant == b) return &pair.gap;
  }
  return nullptr;
}

std::string ScenarioRun::pair_name(const PlantPair& pair, char separator) const {
  return plants[pair.a].log.plant + separator + plants[pair.b].log.plant;
}

bool ScenarioRun::failed() const {
  return std::any_of(plants.begin(), plants.end(),
                     [](const PlantRun& p) { return p.log.failure.has_value(); });
}

}  // namespace wmr
