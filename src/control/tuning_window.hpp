#pragma once

#include <array>
#include <string_view>

namespace wmr {

/// One axis of the window a controller's gains are tuned in (the comparison's grid search,
/// paper/tuning.hpp): the values first * ratio^k, given to every field of `fields` at once (so
/// that k_x = k_y can be one axis). Each controller declares its window beside its parameters
/// (kTuningWindow); controller_spec.hpp refuses a controller without one.
struct TuningAxis {
  std::array<std::string_view, 2> fields;  // gain fields of the controller; the second may be ""
  double first = 1.0;    // the initial grid's first value; its sign is every value's
  double ratio = 2.0;    // > 1: between neighbouring values
  int count = 4;         // values of the initial grid, >= 2
  int max_widening = 2;  // rungs the search may add beyond either end, >= 0
};

}  // namespace wmr
