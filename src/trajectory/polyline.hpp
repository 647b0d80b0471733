#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// A reference path as a dense polyline, for distances from a point to the geometric path.
///
/// Its segments sit in a bounding-box tree over runs of consecutive segments (the path's own
/// order keeps each run compact), so a distance query descends only into boxes nearer than
/// the best distance found so far: about log(n) boxes for a point near an open path, instead
/// of every segment. A query may start from the leaf that answered the previous one, which
/// for a robot's successive positions gives a tight bound at once. A path that passes k times
/// over the same ground makes a query there look at k times as many segments, and a point about
/// as far from every part of a long path (the centre of a circle of many laps) at all of them:
/// proving which segment is nearest then takes a test of nearly every one. The budgeted query
/// bounds that work up front.
class Polyline {
 public:
  explicit Polyline(std::vector<Vec2> vertices);

  /// The path of `trajectory` over [0, duration] [s], sampled every `step` [s] (and at the end);
  /// over one period only when the trajectory repeats itself sooner (Trajectory::period).
  static Polyline sample(const Trajectory& trajectory, double duration, double step);

  /// The shortest distance [m] from `point` to the polyline.
  double distance(const Vec2& point) const;

  /// The same, starting from leaf `hint` (any value is safe) and setting it to the leaf that
  /// holds the nearest segment, for the next query near this one.
  double distance(const Vec2& point, std::size_t& hint) const;

  /// The same within `budget` tests (the distance to one box or to one segment each), which it
  /// lowers by those it makes; nothing if they run out before the nearest segment is proven
  /// (`budget` is then 0). An answer is always the exact one, never an estimate.
  std::optional<double> distance(const Vec2& point, std::size_t& hint, std::uint64_t& budget) const;

  const std::vector<Vec2>& vertices() const { return vertices_; }

 private:
  // A box over the segments [first, last) and, for inner nodes, its two children.
  struct Node {
    Vec2 low = Vec2::Zero();   // [m]
    Vec2 high = Vec2::Zero();  // [m]
    std::uint32_t first = 0;
    std::uint32_t last = 0;
    std::int32_t left = -1;  // -1: a leaf
    std::int32_t right = -1;
  };
  static constexpr std::size_t kLeafSegments = 8;

  std::int32_t build(std::uint32_t first, std::uint32_t last);
  double segments_distance_sq(const Node& leaf, const Vec2& point) const;

  std::vector<Vec2> vertices_;
  std::vector<Node> nodes_;           // nodes_[0] is the root, when there is a segment
  std::vector<std::int32_t> leaves_;  // node index of each leaf, in path order
};

}  // namespace wmr
