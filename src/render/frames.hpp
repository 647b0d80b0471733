#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "render/render_params.hpp"
#include "render/scene.hpp"
#include "scenario/scenario.hpp"
#include "sim/run_log.hpp"

namespace wmr {

/// One plant's run to draw; its log must hold snapshots.
struct PlantToDraw {
  const RunLog* log = nullptr;
  bool ghost = false;  // drawn translucent, with a dashed trail of its own colour
};

/// The number of frames for a run: round(duration * fps) + 1; frame k shows t = k / fps.
std::size_t frame_count(double duration, double fps);

/// `frame_00000.png` and so on.
std::string frame_name(std::size_t index);

/// What the frame at time `t` [s] shows: each plant's robot, trail and carrot link
/// (interpolated between log rows), the carrot on `trajectory`, and the text overlay.
FrameContent frame_content(const Scenario& scenario, const Trajectory& trajectory,
                           const std::vector<PlantToDraw>& plants, double t);

/// Reports frames done out of the total.
using FrameProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Renders every frame of the run into `dir` (which must exist) as PNGs. One thread draws
/// while the others encode and write, at most `encoders` of them (0: one per core). Throws
/// on the first failure; frames already written stay whole.
void render_frames(const std::filesystem::path& dir, const Scenario& scenario,
                   const std::vector<PlantToDraw>& plants, const RenderParams& params,
                   const FrameProgress& progress, unsigned encoders = 0);

}  // namespace wmr
