#pragma once

#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "core/types.hpp"

namespace wmr {

/// Where the carrot is at one instant, and how fast it moves.
struct ReferenceSample {
  Vec2 position = Vec2::Zero();      // [m]
  Vec2 velocity = Vec2::Zero();      // [m/s]
  Vec2 acceleration = Vec2::Zero();  // [m/s^2]; zero at a corner, where the velocity jumps
};

/// A time-parametrised reference for the carrot point.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// The reference at time `t` [s]; defined for every finite t >= 0.
  virtual ReferenceSample at(double t) const = 0;

  /// The time [s] after which the geometric path repeats itself exactly, if it does (a
  /// circle's lap). A path sampled over one period is the whole path, however long the run.
  virtual std::optional<double> period() const { return std::nullopt; }
};

/// `p = start + velocity t`.
struct LineParams {
  Vec2 start{0.0, 0.0};     // [m]
  Vec2 velocity{0.2, 0.0};  // [m/s]
};

/// `p = center + radius (cos(w t + phase), sin(w t + phase))`; the sign of w is the direction.
struct CircleParams {
  Vec2 center{0.0, 0.0};
  double radius = 1.0;         // [m]
  double angular_speed = 0.2;  // w [rad/s]
  double phase = 0.0;          // [rad]
};

/// The paper's sinusoid: `p = (x0 + A sin(w t), y0 + vy t)`, so the y velocity is constant.
struct SinusoidParams {
  Vec2 origin{0.0, 0.0};
  double amplitude = 1.0;          // A [m]
  double angular_frequency = 0.3;  // w [rad/s]
  double speed_y = 0.2;            // vy [m/s]
};

/// `p = scale e^(growth t) (cos(w t), sin(w t))`: a spiral whose speed grows exponentially.
struct SpiralParams {
  double scale = 0.5;          // a [m]
  double growth = 0.04;        // g [1/s]
  double angular_speed = 0.3;  // w [rad/s]
};

/// One piece of a `mixed` trajectory. Corners take no time; they turn the heading at once,
/// which makes the reference velocity jump in direction.
struct MixedSegment {
  enum class Kind { kStraight, kArc, kCorner };
  Kind kind = Kind::kStraight;
  double duration = 0.0;   // [s], straight and arc
  double turn_rate = 0.0;  // [rad/s], arc; positive turns left
  double angle = 0.0;      // [rad], corner; positive turns left
};

/// A path made of straight lines and circular arcs at one constant speed, joined smoothly or
/// through sharp corners. After the last segment the carrot goes on straight.
struct MixedParams {
  Vec2 start{0.0, 0.0};  // [m]
  double heading = 0.0;  // [rad], initial direction of travel
  double speed = 0.25;   // [m/s]
  std::vector<MixedSegment> segments;
};

/// Carrot positions sampled at strictly increasing times, interpolated with a C1 cubic.
struct SamplesParams {
  std::vector<double> t;  // [s]
  std::vector<double> x;  // [m]
  std::vector<double> y;  // [m]
};

using TrajectoryParams = std::variant<LineParams, CircleParams, SinusoidParams, SpiralParams,
                                      MixedParams, SamplesParams>;

/// The trajectory that the parameters describe. Parameters must be validated beforehand.
std::unique_ptr<Trajectory> make_trajectory(const TrajectoryParams& params);

/// The name of the trajectory type as written in a scenario (`line`, `circle`, ...).
const char* trajectory_type_name(const TrajectoryParams& params);

}  // namespace wmr
