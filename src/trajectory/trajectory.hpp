#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/params.hpp"
#include "core/types.hpp"

namespace wmr {

/// [m/s]: below this speed a reference is taken as standing still: it has no heading.
inline constexpr double kStandingSpeed = 1e-9;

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
  static constexpr std::string_view kType = "line";
  Vec2 start{0.0, 0.0};     // [m]
  Vec2 velocity{0.2, 0.0};  // [m/s]

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.start, {.name = "start", .unit = "m", .doc = "where the carrot is at t = 0"});
    v.field(s.velocity, {.name = "velocity", .unit = "m/s", .doc = "the carrot's velocity"});
  }
};

/// `p = center + radius (cos(w t + phase), sin(w t + phase))`; the sign of w is the direction.
struct CircleParams {
  static constexpr std::string_view kType = "circle";
  Vec2 center{0.0, 0.0};
  double radius = 1.0;         // [m]
  double angular_speed = 0.2;  // w [rad/s]
  double phase = 0.0;          // [rad]

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.center, {.name = "center", .unit = "m"});
    v.field(s.radius, {.name = "radius", .unit = "m", .range = positive(), .required = true});
    v.field(s.angular_speed, {.name = "angular_speed",
                              .unit = "rad/s",
                              .doc = "w; its sign is the direction",
                              .required = true});
    v.field(s.phase, {.name = "phase", .unit = "rad", .doc = "angle of the carrot at t = 0"});
  }
};

/// The paper's sinusoid: `p = (x0 + A sin(w t), y0 + vy t)`, so the y velocity is constant.
struct SinusoidParams {
  static constexpr std::string_view kType = "sinusoid";
  Vec2 origin{0.0, 0.0};
  double amplitude = 1.0;          // A [m]
  double angular_frequency = 0.3;  // w [rad/s]
  double speed_y = 0.2;            // vy [m/s]

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.origin, {.name = "origin", .unit = "m"});
    v.field(s.amplitude, {.name = "amplitude", .unit = "m", .doc = "A", .required = true});
    v.field(s.angular_frequency,
            {.name = "angular_frequency", .unit = "rad/s", .doc = "w", .required = true});
    v.field(s.speed_y,
            {.name = "speed_y", .unit = "m/s", .doc = "the constant y velocity", .required = true});
  }
};

/// `p = scale e^(growth t) (cos(w t), sin(w t))`: a spiral whose speed grows exponentially.
struct SpiralParams {
  static constexpr std::string_view kType = "spiral";
  double scale = 0.5;          // a [m]
  double growth = 0.04;        // g [1/s]
  double angular_speed = 0.3;  // w [rad/s]

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.scale,
            {.name = "scale", .unit = "m", .doc = "a", .range = positive(), .required = true});
    v.field(s.growth, {.name = "growth", .unit = "1/s", .doc = "g", .required = true});
    v.field(s.angular_speed,
            {.name = "angular_speed", .unit = "rad/s", .doc = "w", .required = true});
  }
};

/// One piece of a `mixed` trajectory. Corners take no time; they turn the heading at once,
/// which makes the reference velocity jump in direction.
struct MixedSegment {
  enum class Kind { kStraight, kArc, kCorner };
  Kind kind = Kind::kStraight;
  double duration = 0.0;   // [s], straight and arc
  double turn_rate = 0.0;  // [rad/s], arc; positive turns left
  double angle = 0.0;      // [rad], corner; positive turns left

  // The fields that follow `type` depend on it; a key lister visits each kind.
  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.kind, {.name = "type", .doc = "what the segment is", .required = true});
    if (s.kind != Kind::kCorner) {
      v.field(s.duration, {.name = "duration",
                           .unit = "s",
                           .doc = "straight, arc: how long the carrot takes over it",
                           .range = positive(),
                           .required = true});
    }
    if (s.kind == Kind::kArc) {
      v.field(s.turn_rate, {.name = "turn_rate",
                            .unit = "rad/s",
                            .doc = "arc: positive turns left",
                            .required = true});
    }
    if (s.kind == Kind::kCorner) {
      v.field(s.angle, {.name = "angle",
                        .unit = "rad",
                        .doc = "corner: the turn, at once; positive turns left",
                        .required = true});
    }
  }
};
constexpr auto enum_names(MixedSegment::Kind) {
  using Kind = MixedSegment::Kind;
  return std::array{EnumName<Kind>{Kind::kStraight, "straight"}, EnumName<Kind>{Kind::kArc, "arc"},
                    EnumName<Kind>{Kind::kCorner, "corner"}};
}

/// A path made of straight lines and circular arcs at one constant speed, joined smoothly or
/// through sharp corners. After the last segment the carrot goes on straight.
struct MixedParams {
  static constexpr std::string_view kType = "mixed";
  Vec2 start{0.0, 0.0};  // [m]
  double heading = 0.0;  // [rad], initial direction of travel
  double speed = 0.25;   // [m/s]
  std::vector<MixedSegment> segments;

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.start, {.name = "start", .unit = "m"});
    v.field(s.heading, {.name = "heading", .unit = "rad", .doc = "initial direction of travel"});
    v.field(s.speed, {.name = "speed", .unit = "m/s", .range = positive(), .required = true});
    v.items(s.segments, {.name = "segments",
                         .doc = "straight lines, arcs and corners, in order; after the last the "
                                "carrot goes on straight",
                         .required = true});
  }
};

/// Carrot positions sampled at strictly increasing times, interpolated with a C1 cubic.
struct SamplesParams {
  static constexpr std::string_view kType = "samples";
  std::string file = {};             // the CSV they were read from (absolute once loaded)
  std::optional<double> speed = {};  // [m/s], drives a file of points (no t column) at this speed
  bool closed = false;         // with speed: the path returns from its last point to its first
  std::vector<double> t = {};  // [s]
  std::vector<double> x = {};  // [m]
  std::vector<double> y = {};  // [m]

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.file, {.name = "file",
                     .doc = "a CSV with a header naming its columns t, x, y (or t_s, x_m, y_m; "
                            "others are read past), relative to the scenario's folder",
                     .required = true});
    v.field(s.speed, {.name = "speed",
                      .unit = "m/s",
                      .doc = "for a file with no t column: its points are driven at this "
                             "constant speed, timed by their arc length",
                      .range = positive()});
    v.field(s.closed, {.name = "closed",
                       .doc = "for a file with no t column: the path goes on from its last "
                              "point back to its first"});
  }
};

using TrajectoryParams = std::variant<LineParams, CircleParams, SinusoidParams, SpiralParams,
                                      MixedParams, SamplesParams>;

/// The trajectory that the parameters describe. Parameters must be validated beforehand.
std::unique_ptr<Trajectory> make_trajectory(const TrajectoryParams& params);

/// The name of the trajectory type as written in a scenario (`line`, `circle`, ...).
std::string_view trajectory_type_name(const TrajectoryParams& params);

}  // namespace wmr
