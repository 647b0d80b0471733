#pragma once

#include <filesystem>
#include <string>

namespace wmr {

/// docs/comparison.md: the five controllers tuned by one grid search on the training
/// scenario, then run on the Fig. 5 and Fig. 6 trajectories on both plants. Runs go into
/// `data`; figures are copied into `figures` as compare_*.png. Returns the Markdown.
std::string comparison_report(const std::filesystem::path& data,
                              const std::filesystem::path& figures,
                              const std::filesystem::path& scenarios);

}  // namespace wmr
