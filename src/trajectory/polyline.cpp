#include "trajectory/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wmr {

namespace {

// The squared distance [m^2] from `point` to the box [low, high]; 0 inside it.
double box_distance_sq(const Vec2& low, const Vec2& high, const Vec2& point) {
  const double dx = std::max({low.x() - point.x(), 0.0, point.x() - high.x()});
  const double dy = std::max({low.y() - point.y(), 0.0, point.y() - high.y()});
  return dx * dx + dy * dy;
}

}  // namespace

Polyline::Polyline(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  if (vertices_.empty()) throw std::invalid_argument("a polyline needs a vertex");
  if (vertices_.size() - 1 > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("a polyline of more than 2^32 segments");
  }
  const auto segments = static_cast<std::uint32_t>(vertices_.size() - 1);
  if (segments == 0) return;
  nodes_.reserve(2 * (segments / kLeafSegments + 1));
  build(0, segments);
}

std::int32_t Polyline::build(std::uint32_t first, std::uint32_t last) {
  // Depth is log2(segments / kLeafSegments), under 30 for any polyline that fits in memory.
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  if (last - first <= kLeafSegments) {
    Vec2 low = vertices_[first];
    Vec2 high = low;
    for (std::uint32_t i = first + 1; i <= last; ++i) {
      low = low.cwiseMin(vertices_[i]);
      high = high.cwiseMax(vertices_[i]);
    }
    nodes_[index] = {low, high, first, last, -1, -1};
    leaves_.push_back(index);
    return index;
  }
  const std::uint32_t middle = first + (last - first) / 2;
  const std::int32_t left = build(first, middle);
  const std::int32_t right = build(middle, last);
  nodes_[index] = {nodes_[left].low.cwiseMin(nodes_[right].low),
                   nodes_[left].high.cwiseMax(nodes_[right].high),
                   first,
                   last,
                   left,
                   right};
  return index;
}

Polyline Polyline::sample(const Trajectory& trajectory, double run_duration, double step) {
  // Laps over the same ground would add nothing but work: each repeat puts as many segments
  // near every point of the path, and a query must look at them all.
  const double duration = std::min(run_duration, trajectory.period().value_or(run_duration));
  const auto intervals = static_cast<std::size_t>(std::ceil(duration / step));
  std::vector<Vec2> vertices;
  vertices.reserve(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    const double t = std::min(duration, static_cast<double>(i) * step);
    vertices.push_back(trajectory.at(t).position);
  }
  return Polyline(std::move(vertices));
}

double Polyline::segments_distance_sq(const Node& leaf, const Vec2& point) const {
  double best_sq = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = leaf.first; i < leaf.last; ++i) {
    const Vec2 a = vertices_[i];
    const Vec2 ab = vertices_[i + 1] - a;
    const Vec2 ap = point - a;
    const double length_sq = ab.squaredNorm();
    const double along = length_sq > 0.0 ? std::clamp(ap.dot(ab) / length_sq, 0.0, 1.0) : 0.0;
    best_sq = std::min(best_sq, (ap - along * ab).squaredNorm());
  }
  return best_sq;
}

double Polyline::distance(const Vec2& point) const {
  std::size_t hint = 0;
  return distance(point, hint);
}

double Polyline::distance(const Vec2& point, std::size_t& hint) const {
  std::uint64_t unlimited = std::numeric_limits<std::uint64_t>::max();
  return *distance(point, hint, unlimited);
}

std::optional<double> Polyline::distance(const Vec2& point, std::size_t& hint,
                                         std::uint64_t& budget) const {
  if (nodes_.empty()) return (point - vertices_.front()).norm();
  // Takes `tests` from the budget; false, with the budget spent, when it has not that many.
  const auto spend = [&budget](std::uint64_t tests) {
    if (tests > budget) {
      budget = 0;
      return false;
    }
    budget -= tests;
    return true;
  };
  if (hint >= leaves_.size()) hint = 0;
  const Node& start = nodes_[leaves_[hint]];
  if (!spend(start.last - start.first)) return std::nullopt;  // its segments
  double best_sq = segments_distance_sq(start, point);
  std::int32_t best_leaf = leaves_[hint];
  // Depth-first, nearer child first; a box no nearer than the best so far is skipped whole.
  // Each box is measured once, when its parent is opened, and carried on the stack.
  struct Pending {
    std::int32_t node;
    double box_sq;
  };
  Pending stack[64];
  int top = 0;
  if (!spend(1)) return std::nullopt;  // the root's box
  stack[top++] = {0, box_distance_sq(nodes_[0].low, nodes_[0].high, point)};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.box_sq >= best_sq) continue;
    const Node& node = nodes_[pending.node];
    if (node.left < 0) {
      if (!spend(node.last - node.first)) return std::nullopt;
      const double d_sq = segments_distance_sq(node, point);
      if (d_sq < best_sq) {
        best_sq = d_sq;
        best_leaf = pending.node;
      }
      continue;
    }
    if (!spend(2)) return std::nullopt;
    const Node& left = nodes_[node.left];
    const Node& right = nodes_[node.right];
    const double left_sq = box_distance_sq(left.low, left.high, point);
    const double right_sq = box_distance_sq(right.low, right.high, point);
    const bool left_nearer = left_sq <= right_sq;
    stack[top++] = left_nearer ? Pending{node.right, right_sq} : Pending{node.left, left_sq};
    stack[top++] = left_nearer ? Pending{node.left, left_sq} : Pending{node.right, right_sq};
  }
  // Leaves are numbered in path order, as build() made them; find the one that answered.
  const auto found = std::lower_bound(
      leaves_.begin(), leaves_.end(), best_leaf,
      [&](std::int32_t a, std::int32_t b) { return nodes_[a].first < nodes_[b].first; });
  hint = static_cast<std::size_t>(found - leaves_.begin());
  return std::sqrt(best_sq);
}

}  // namespace wmr
