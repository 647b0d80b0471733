#include "scenario/keys.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/error.hpp"
#include "core/text.hpp"
#include "output/resolved_scenario.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

// docs/scenario-keys.md is generated from the declarations (`wmr keys --markdown`); it must be
// what the code declares now.
TEST(ScenarioKeys, TheDocsPageIsTheDeclaration) {
  EXPECT_EQ(test::read_file(test::source_dir() / "docs/scenario-keys.md"),
            keys_markdown(scenario_keys()))
      << "regenerate it: build/dev/src/wmr keys --markdown > docs/scenario-keys.md";
}

// The fuzzer's dictionary names every key and every choice, so that fuzz_scenario can reach
// every section of a scenario; a key declared without its entry would go unfuzzed.
TEST(ScenarioKeys, TheFuzzDictionaryHoldsEveryKeyAndChoice) {
  std::set<std::string> entries;
  for (const std::string& line :
       test::lines_of(test::read_file(test::source_dir() / "tests/fuzz/dict/scenario.dict"))) {
    if (line.size() >= 2 && line.front() == '"' && line.back() == '"') {
      entries.insert(line.substr(1, line.size() - 2));
    }
  }
  std::size_t choices = 0;
  for (const KeyRow& row : scenario_keys()) {
    std::string leaf = leaf_key(row.key);
    if (leaf.ends_with("[]")) leaf.resize(leaf.size() - 2);
    EXPECT_TRUE(entries.count(leaf)) << row.key << ": add \"" << leaf << "\"";
    constexpr std::string_view kOneOf = "one of ";
    if (!row.type.starts_with(kOneOf)) continue;
    std::string_view list = std::string_view(row.type).substr(kOneOf.size());
    while (!list.empty()) {
      const std::size_t comma = std::min(list.find(", "), list.size());
      const std::string choice(list.substr(0, comma));
      EXPECT_TRUE(entries.count(choice)) << row.key << ": add the choice \"" << choice << "\"";
      ++choices;
      list.remove_prefix(std::min(comma + 2, list.size()));
    }
  }
  EXPECT_GT(choices, 20u);
}

// Every listed key is one the reader takes: each, set to its default through --set, loads; and
// a key that is not listed is refused.
TEST(ScenarioKeys, EveryListedKeyIsReadAndNoOther) {
  const auto file = test::source_dir() / "scenarios/line.yaml";
  std::size_t tried = 0;
  for (const KeyRow& row : scenario_keys()) {
    const bool settable = row.type != "map" && row.type != "list of maps" &&
                          row.default_value != "required" && row.default_value != "none" &&
                          row.when.empty() && row.key.find('[') == std::string::npos &&
                          row.key != "name" && row.key != "robot.model" &&
                          row.default_value.find(' ') == std::string::npos;
    if (!settable) continue;
    EXPECT_NO_THROW(load_scenario(file, {{row.key, row.default_value}})) << row.key;
    ++tried;
  }
  EXPECT_GT(tried, 40u);
  EXPECT_THROW(load_scenario(file, {{"controller.k_q", "1"}}), InputError);
}

// The resolved scenario is a complete scenario: read back, it gives the same scenario, which
// writes the same resolved text again (apart from its comment lines, which name its source).
TEST(ResolvedScenario, ReadsBackToTheSameScenario) {
  test::TempDir tmp;
  for (const char* name : {"line", "circle", "sinusoid", "spiral", "mixed", "abeam", "reversing"}) {
    const Scenario s =
        load_scenario(test::source_dir() / "scenarios" / (std::string(name) + ".yaml"),
                      {{"physics.wheel_effort", "1.5"}, {"metrics.transient", "7"}});
    const std::string first = resolved_scenario_yaml(s);
    test::write_text(tmp / "r.yaml", first);
    const Scenario again = load_scenario(tmp / "r.yaml");
    const auto body = [](const std::string& text) {
      std::string out;
      for (const std::string& line : test::lines_of(text)) {
        if (line.rfind("#", 0) != 0) out += line + "\n";
      }
      return out;
    };
    EXPECT_EQ(body(resolved_scenario_yaml(again)), body(first)) << name;
    EXPECT_EQ(again.name, s.name);
    EXPECT_EQ(*again.physics.wheel_effort, 1.5);
    EXPECT_EQ(*again.metrics.transient, 7.0);
  }
}

}  // namespace
}  // namespace wmr
