#pragma once

#include "core/params.hpp"

namespace wmr {

/// The most controller samples of feedback latency a scenario may ask for. Two already halve
/// the heading loop's stability range (docs/physics.md); more is kept for experiments only.
inline constexpr int kMaxLatencySamples = 10;

/// The sensors between the robot and its controller (scenario key `sensors`), on every plant.
/// With the defaults the feedback is ideal and nothing is added to the loop. With an encoder
/// resolution or noise, the pose fed back is dead reckoning (plant/odometry.hpp, with the
/// geometry of robot.calibration) over the wheel angles read once per controller period,
/// quantised and noisy; latency then delays whichever pose is fed back.
struct SensorParams {
  int latency = 0;             // [controller samples] the pose fed back is this many periods old
  int encoder_resolution = 0;  // [ticks per wheel revolution], 0: the angle is read exactly
  double encoder_noise = 0.0;  // [rad], standard deviation added to each wheel angle reading
  int seed = 1;                // of the encoder noise's own generator

  /// Whether the feedback comes from the encoders rather than the plant.
  bool encoders() const { return encoder_resolution > 0 || encoder_noise > 0.0; }
  /// Whether anything at all stands between the plant and the controller.
  bool active() const { return latency > 0 || encoders(); }

  template <class S, class V>
  static void fields(S& s, V& v) {
    v.field(s.latency, {.name = "latency",
                        .unit = "samples",
                        .doc = "the pose fed back is this many controller periods old",
                        .range = whole(0, kMaxLatencySamples)});
    v.field(s.encoder_resolution,
            {.name = "encoder_resolution",
             .unit = "ticks/rev",
             .doc = "wheel encoder ticks per revolution; any value feeds back odometry over "
                    "the encoders, on every plant; 0: the angle is read exactly",
             .range = whole(0, 1048576)});
    v.field(s.encoder_noise,
            {.name = "encoder_noise",
             .unit = "rad",
             .doc = "standard deviation of the Gaussian noise on each wheel angle reading, "
                    "before quantisation; any value feeds back odometry over the encoders",
             .range = non_negative()});
    v.field(s.seed, {.name = "seed",
                     .doc = "of the encoder noise's own random generator: a seed gives the "
                            "same noise on every run and plant",
                     .range = whole(0, 2147483647)});
  }
};

}  // namespace wmr
