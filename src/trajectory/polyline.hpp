#pragma once

#include <vector>

#include "core/types.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// A reference path as a dense polyline, for distances from a point to the geometric path.
class Polyline {
 public:
  explicit Polyline(std::vector<Vec2> vertices);

  /// The path of `trajectory` over [0, duration] [s], sampled every `step` [s] (and at the end).
  static Polyline sample(const Trajectory& trajectory, double duration, double step);

  /// The shortest distance [m] from `point` to the polyline.
  double distance(const Vec2& point) const;

  const std::vector<Vec2>& vertices() const { return vertices_; }

 private:
  // Consecutive segments are grouped in blocks, each with a circle that holds all of them.
  // A block whose circle is farther than the best distance so far cannot hold the nearest
  // point, so a query scans only a few blocks instead of every segment.
  struct Block {
    std::size_t first;  // index of the first vertex; the block ends at first + kBlockSegments
    Vec2 centre;
    double radius;  // [m]
  };
  static constexpr std::size_t kBlockSegments = 32;

  double block_distance_sq(const Block& block, const Vec2& point) const;

  std::vector<Vec2> vertices_;
  std::vector<Block> blocks_;
};

}  // namespace wmr
