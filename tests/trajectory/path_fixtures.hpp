#pragma once

#include <cmath>
#include <cstddef>

#include "core/types.hpp"
#include "trajectory/polyline.hpp"

namespace wmr::test {

// Compiled optimised (tests/CMakeLists.txt), unlike the test files: the scans are the slow part
// of the tests that use them.

/// The direction [rad] of a vector in the plane.
inline double direction(const Vec2& v) { return std::atan2(v.y(), v.x()); }

/// The distance [m] from `point` to `path` by a plain scan of every segment: the answer the
/// pruned tree search must give.
double brute_force_distance(const Polyline& path, const Vec2& point);

/// `laps` laps of a 2 m circle about the origin in `segments` segments, that never quite close
/// (a samples file's, with no period to sample once): the cross-track search's worst case for
/// a point near the centre, where every box and segment is about as far as the nearest.
Polyline laps_of_a_circle(std::size_t segments, double laps);

}  // namespace wmr::test
