#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "core/stop.hpp"
#include "model/robot_description.hpp"
#include "render/frame_settings.hpp"
#include "render/scene.hpp"
#include "sim/run_log.hpp"
#include "sim/simulation.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

/// One plant's run to draw; its log must hold snapshots.
struct PlantToDraw {
  const RunLog* log = nullptr;
  bool ghost = false;  // drawn translucent, with a dashed trail; every plant has its colour
};

/// Reports frames done out of the total.
using FrameProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Everything a render needs, and nothing of the scenario it does not.
struct FrameJob {
  std::filesystem::path dir;                // must exist; the PNGs and the video go here
  const RobotDescription* model = nullptr;  // the robot drawn for every plant
  TrajectoryParams trajectory;              // the reference, drawn whole and as the carrot
  SimulationTiming timing;                  // the run's duration and controller period
  std::vector<PlantToDraw> plants;          // the first one leads the chase camera
  FrameSettings params;
  FrameProgress progress;  // may be empty
  StopToken stop;          // checked before every frame
  unsigned encoders = 0;   // threads that encode and write; 0: one per core
};

/// The number of frames for a run: round(duration * fps) + 1; frame k shows t = k / fps.
std::size_t frame_count(double duration, double fps);

/// `frame_00000.png` and so on.
std::string frame_name(std::size_t index);

/// What the frame at time `t` [s] shows: each plant's robot, trail and carrot link
/// (interpolated between log rows), the carrot on `trajectory`, and the text overlay.
FrameContent frame_content(const FrameJob& job, const Trajectory& trajectory, double t);

/// Renders the job's frames: as PNGs (params.png), and streamed into ffmpeg as a video
/// (params.video; render/video.hpp), drawing only the frames that either needs. One thread
/// draws while the others encode and write. The top camera shows the reference and every
/// robot's whole run, above the text panel. Throws on the first failure; frames already
/// written stay whole, and no partial video is left.
void render_frames(const FrameJob& job);

}  // namespace wmr
