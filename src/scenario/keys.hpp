#pragma once

#include <string>
#include <vector>

namespace wmr {

/// One scenario key as its declaration describes it.
struct KeyRow {
  std::string key;   // dotted: "controller.k_l", "trajectory.segments[].duration"
  std::string when;  // for keys of one trajectory type or segment type: "circle", "arc"
  std::string type;  // "number", "whole number", "true or false", "text", "one of ...", ...
  std::string unit;  // "m", "1/s", ... or ""
  std::string default_value;  // "required" when the scenario must give it
  std::string range;          // "> 0", "(0, 1)", "< 0, a gain", ... or ""
  std::string doc;
};

/// Every scenario key, in the declaration's order: the walk of Scenario::fields that
/// `wmr keys` prints and docs/scenario-keys.md holds.
std::vector<KeyRow> scenario_keys();

/// The keys as a plain table for a terminal.
std::string keys_text(const std::vector<KeyRow>& rows);

/// The keys as the Markdown page docs/scenario-keys.md (a test keeps the two equal).
std::string keys_markdown(const std::vector<KeyRow>& rows);

}  // namespace wmr
