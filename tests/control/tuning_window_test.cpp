// Each controller's tuning window (kTuningWindow beside its parameters): what the comparison's
// grid search needs of it, checked against the controller's own declaration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "control/controller_spec.hpp"
#include "core/format.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

TEST(TuningWindow, EveryControllerTunesGainsOfItsOwnAtValuesItsDeclarationAccepts) {
  for (const std::string_view name : kControllerNames) {
    SCOPED_TRACE(std::string(name));
    ControllerSpec spec;
    spec.type = std::string(name);
    std::vector<std::string> gains;
    for (const auto& [gain, value] : gain_values(spec)) gains.push_back(gain);

    const std::vector<TuningAxis> window = tuning_window(name);
    ASSERT_FALSE(window.empty());
    std::vector<Override> at_both_ends{{"controller.type", std::string(name)}};
    std::vector<Override> widest{{"controller.type", std::string(name)}};
    for (const TuningAxis& axis : window) {
      EXPECT_NE(axis.first, 0.0);
      EXPECT_GT(axis.ratio, 1.0);
      EXPECT_GE(axis.count, 2);
      EXPECT_GE(axis.max_widening, 0);
      ASSERT_FALSE(axis.fields[0].empty());
      for (const std::string_view field : axis.fields) {
        if (field.empty()) continue;
        EXPECT_NE(std::find(gains.begin(), gains.end(), field), gains.end())
            << field << " is not a gain of " << name;
        // The first value, and the farthest one the search may widen to, must be settings the
        // scenario accepts.
        const double last = axis.first * std::pow(axis.ratio, axis.count - 1 + axis.max_widening);
        const double first =
            axis.first / std::pow(axis.ratio, static_cast<double>(axis.max_widening));
        at_both_ends.push_back({controller_key(name, field), format_number(first)});
        widest.push_back({controller_key(name, field), format_number(last)});
      }
    }
    const std::filesystem::path scenario = test::source_dir() / "scenarios" / "training.yaml";
    at_both_ends.push_back({"controller.allow_unstable_gains", "false"});
    EXPECT_NO_THROW(load_scenario(scenario, at_both_ends));
    EXPECT_NO_THROW(load_scenario(scenario, widest));
  }
}

TEST(TuningWindow, AnUnknownControllerHasNone) {
  EXPECT_THROW(tuning_window("no_such_controller"), std::logic_error);
}

}  // namespace
}  // namespace wmr
