#pragma once

#include <tuple>
#include <type_traits>
#include <utility>

namespace wmr {

/// Calls `visit(settings)` for each plant's own settings in `plants` (a PlantParamsSet, const or
/// not) that has a physics step of its own (kStepKey, plant/<name>/<name>_params.hpp).
template <class Set, class Visit>
void for_each_stepped_plant(Set& plants, Visit&& visit) {
  std::apply(
      [&](auto&... settings) {
        const auto one = [&](auto& s) {
          if constexpr (requires { std::decay_t<decltype(s)>::kStepKey; }) visit(s);
        };
        (one(settings), ...);
      },
      plants);
}

}  // namespace wmr
