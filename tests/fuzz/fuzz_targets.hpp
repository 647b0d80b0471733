#pragma once

// The bodies of the fuzz targets, shared by the libFuzzer programs (tests/fuzz/fuzz_*.cpp)
// and by the replay test that runs the corpus and every past crash under the normal suite.
// Bad input must end in InputError; any other exception, a crash, or a sanitizer report is
// a bug. A parse that succeeds must also keep the validator's promises.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "model/robot_description.hpp"
#include "scenario/load.hpp"
#include "scenario/samples_csv.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A broken promise is a bug even without a crash: abort, so that libFuzzer keeps the input.
inline void require(bool promise) {
  if (!promise) std::abort();
}

inline void scenario(const std::uint8_t* data, std::size_t size) {
  try {
    const Scenario s = parse_scenario(as_text(data, size), "fuzz.yaml", WMR_FUZZ_BASE_DIR, {});
    require(s.timing.dt > 0.0 && s.timing.duration > 0.0 && std::isfinite(s.timing.duration));
    require(s.robot.wheel_radius > 0.0 && s.robot.track_width > 0.0);
    // The validator promises a finite reference over the whole run.
    const auto trajectory = make_trajectory(s.trajectory);
    for (const double t : {0.0, 0.5 * s.timing.duration, s.timing.duration}) {
      const ReferenceSample r = trajectory->at(t);
      require(r.position.allFinite() && r.velocity.allFinite());
    }
  } catch (const InputError&) {
  }
}

// Each input twice: as a file with times, and as points driven at a speed (closed or not, by
// the input's length), so that timing by arc length is fuzzed too.
inline void samples_csv(const std::uint8_t* data, std::size_t size) {
  for (const PathTiming& timing :
       {PathTiming{}, PathTiming{.speed = 0.5, .closed = size % 2 == 1}}) {
    try {
      const SamplesParams p = parse_samples_csv(as_text(data, size), "fuzz.csv", timing);
      require(p.t.size() >= 2 && p.t.size() == p.x.size() && p.t.size() == p.y.size());
      for (std::size_t i = 1; i < p.t.size(); ++i) require(p.t[i] > p.t[i - 1]);
    } catch (const InputError&) {
    }
  }
}

inline void urdf(const std::uint8_t* data, std::size_t size) {
  try {
    const RobotDescription robot =
        parse_robot_description(std::string(as_text(data, size)), "fuzz.urdf");
    require(robot.drive.wheel_radius > 0.0 && robot.drive.track_width > 0.0);
    require(robot.joints.size() + 1 == robot.links.size());
  } catch (const InputError&) {
  }
}

}  // namespace wmr::fuzz
