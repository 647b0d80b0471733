#include "render/frames.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "render/camera.hpp"
#include "render/drawn_shapes.hpp"
#include "render/overlay.hpp"
#include "render/png.hpp"
#include "render/scene_renderer.hpp"
#include "render/video.hpp"
#include "trajectory/polyline.hpp"

namespace wmr {

namespace {

// The row before time t and how far t lies towards the next row, in [0, 1).
std::pair<std::size_t, double> locate(const RunLog& log, double dt, double t) {
  const double position = t / dt;
  std::size_t row = static_cast<std::size_t>(std::max(0.0, std::floor(position + 1e-9)));
  if (row + 1 >= log.rows.size()) return {log.rows.size() - 1, 0.0};
  return {row, std::clamp(position - static_cast<double>(row), 0.0, 1.0)};
}

RobotSnapshot blend(const RobotSnapshot& a, const RobotSnapshot& b, double s) {
  RobotSnapshot out;
  out.root.translation() = (1.0 - s) * a.root.translation() + s * b.root.translation();
  out.root.linear() = Eigen::Quaterniond(a.root.linear())
                          .slerp(s, Eigen::Quaterniond(b.root.linear()))
                          .toRotationMatrix();
  out.joints = a.joints;
  for (std::size_t j = 0; j < out.joints.size() && j < b.joints.size(); ++j) {
    out.joints[j] = (1.0 - s) * a.joints[j] + s * b.joints[j];
  }
  return out;
}

std::string format(const char* pattern, double a, double b) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

using SharedImage = std::shared_ptr<const Image>;

// A queue of rendered frames between the drawing thread and the writers (the PNG encoders,
// the video's pipe), bounded so that drawing cannot run far ahead of writing. Frames leave
// in the order they came.
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity) {}

  // False once the queue is closed (by a failure).
  bool push(std::size_t index, SharedImage image) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < capacity_ || closed_; });
    if (closed_) return false;
    queue_.emplace_back(index, std::move(image));
    ready_.notify_one();
    return true;
  }
  std::optional<std::pair<std::size_t, SharedImage>> pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || finished_ || closed_; });
    if (queue_.empty() || closed_) return std::nullopt;
    auto item = std::move(queue_.front());
    queue_.pop_front();
    space_.notify_one();
    return item;
  }
  void finish() {
    std::lock_guard lock(mutex_);
    finished_ = true;
    ready_.notify_all();
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    ready_.notify_all();
    space_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<std::pair<std::size_t, SharedImage>> queue_;
  std::size_t capacity_;
  bool finished_ = false;
  bool closed_ = false;
};

// The threads that take the drawn frames: `encoders` PNG encoders and writers, and, for a
// video, one thread that writes them into ffmpeg's pipe in order, which `stop` ends too when
// ffmpeg has stopped reading. The first failure closes both queues, and stops a write into the
// pipe (an ffmpeg that stopped reading would hold it); finish() rethrows it.
class FrameWriters {
 public:
  FrameWriters(const std::filesystem::path& dir, unsigned encoders, const VideoPlan* plan,
               const FrameSettings& params, const StopToken& stop)
      : dir_(dir),
        stop_(stop),
        writing_(stop),
        png_queue_(2 * std::size_t{std::max(encoders, 1u)}),
        video_queue_(4) {
    if (plan) {
      video_ =
          std::make_unique<VideoStream>(dir, *plan, params.width, params.height, params.container);
    }
    for (unsigned i = 0; i < encoders; ++i) {
      threads_.emplace_back([this] {
        while (auto item = png_queue_.pop()) {
          try {
            write_png(dir_ / frame_name(item->first), encode_png(*item->second));
          } catch (...) {
            fail(std::current_exception());
          }
        }
      });
    }
    if (video_) {
      threads_.emplace_back([this] {
        while (auto item = video_queue_.pop()) {
          try {
            video_->write(*item->second, writing_.token());
          } catch (...) {
            fail(std::current_exception());
          }
        }
      });
    }
  }
  // Unfinished (a failure is unwinding), it stops the threads; the video then stops ffmpeg
  // and removes its partial file.
  ~FrameWriters() {
    png_queue_.close();
    video_queue_.close();
    threads_.clear();
  }
  FrameWriters(const FrameWriters&) = delete;
  FrameWriters& operator=(const FrameWriters&) = delete;

  // False once a failure closed the queues.
  bool push(std::size_t index, const SharedImage& image, bool png, bool video) {
    if (png && !png_queue_.push(index, image)) return false;
    return !(video && video_ && !video_queue_.push(index, image));
  }
  void fail(const std::exception_ptr& e) {
    std::lock_guard lock(failure_mutex_);
    if (!failure_) failure_ = e;
    png_queue_.close();
    video_queue_.close();
    // The write stops as if interrupted; that second failure is not the one kept.
    writing_.request(SIGTERM);
  }
  // Waits for every frame to be written and the video to be whole; rethrows the first failure.
  void finish() {
    png_queue_.finish();
    video_queue_.finish();
    threads_.clear();  // joins
    if (failure_) std::rethrow_exception(failure_);
    if (video_) video_->finish(stop_);
  }

 private:
  std::filesystem::path dir_;
  StopToken stop_;
  StopSource writing_;  // the video's writes: stop_, or a failure of the frames
  FrameQueue png_queue_, video_queue_;
  std::unique_ptr<VideoStream> video_;  // before the threads, so that it outlives them
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
  std::vector<std::jthread> threads_;
};

// The radius [m] of a circle about the root link's origin that holds all of the robot's
// visual geometry, seen from above, whatever its joints' angles (each shape's bounding sphere).
double footprint_radius(const RobotDescription& model) {
  const std::vector<Eigen::Isometry3d> poses = model.link_poses(Eigen::Isometry3d::Identity(), {});
  double radius = 0.0;
  for (std::size_t i = 0; i < model.links.size() && i < poses.size(); ++i) {
    for (const ShapeDescription& shape : drawn_shapes(model.links[i])) {
      const Eigen::Vector3d centre = (poses[i] * shape.origin).translation();
      double extent = shape.radius;
      if (shape.kind == ShapeDescription::Kind::kBox) extent = 0.5 * shape.box_size.norm();
      if (shape.kind == ShapeDescription::Kind::kCylinder) {
        extent = std::hypot(shape.radius, 0.5 * shape.length);
      }
      if (shape.kind == ShapeDescription::Kind::kMesh) {
        for (const Eigen::Vector3f& corner : shape.mesh->corners) {
          extent = std::max(extent, shape.mesh_scale.cwiseProduct(corner.cast<double>()).norm());
        }
      }
      radius = std::max(radius, centre.head<2>().norm() + extent);
    }
  }
  return radius;
}

// Everything the top camera must show: the reference, and where every plant's robot goes in
// the whole run (its root link, or its logged pose when there are no snapshots).
std::vector<Vec2> framed_points(const FrameJob& job, const SceneBackdrop& backdrop) {
  std::vector<Vec2> points = backdrop.reference;
  for (const PlantToDraw& plant : job.plants) {
    const RunLog& log = *plant.log;
    if (!log.snapshots.empty()) {
      for (const RobotSnapshot& s : log.snapshots) points.push_back(s.root.translation().head<2>());
    }
    for (const LogRow& row : log.rows) points.push_back(row.pose.position());
  }
  return points;
}

}  // namespace

std::size_t frame_count(double duration, double fps) {
  return static_cast<std::size_t>(std::llround(duration * fps)) + 1;
}

std::string frame_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", index);
  return name;
}

FrameContent frame_content(const FrameJob& job, const Trajectory& trajectory, double t) {
  FrameContent frame;
  const double dt = job.timing.dt;
  frame.carrot = trajectory.at(t).position;
  frame.time_text = format("t = %.2f s", t, 0.0);
  for (const PlantToDraw& plant : job.plants) {
    const RunLog& log = *plant.log;
    if (log.rows.empty()) continue;
    const auto [row, s] = locate(log, dt, t);
    const std::size_t next = std::min(row + 1, log.rows.size() - 1);
    const LogRow& a = log.rows[row];
    const LogRow& b = log.rows[next];
    const Vec2 r = (1.0 - s) * a.pose.position() + s * b.pose.position();
    const Eigen::Vector3f colour = scene_colour::of_plant(log.plant);
    if (!log.snapshots.empty()) {
      frame.robots.push_back(
          {job.model, blend(log.snapshots[row], log.snapshots[next], s), plant.ghost, colour});
    }
    TrailInScene trail;
    trail.colour = colour;
    trail.dashed = plant.ghost;
    for (std::size_t i = 0; i <= row; ++i) trail.points.push_back(log.rows[i].pose.position());
    trail.points.push_back(r);
    frame.trails.push_back(std::move(trail));
    frame.carrot_from.push_back(r);
    const double e_l = (1.0 - s) * a.command.errors.e_l + s * b.command.errors.e_l;
    const double e_theta = (1.0 - s) * a.command.errors.e_theta + s * b.command.errors.e_theta;
    frame.labels.push_back({log.plant + (plant.ghost ? " (ghost)" : "") +
                                format(":  e_l = %+.3f m   e_θ = %+.3f rad", e_l, e_theta),
                            colour, plant.ghost});
  }
  return frame;
}

// The follow camera's overview: the top camera's view of everything, in the scene's top-right
// corner, a third of its width and height.
SceneOverview overview_of(const FrameJob& job, const SceneBackdrop& backdrop,
                          const FrameSettings& params, int scene_height, double margin) {
  constexpr double kShare = 1.0 / 3.0;
  constexpr int kPadding = 6;  // [px] from the scene's edges
  const int width = std::max(16, static_cast<int>(kShare * params.width));
  const int height = std::max(16, static_cast<int>(kShare * scene_height));
  return {top_camera(framed_points(job, backdrop), width, height, margin),
          params.width - width - kPadding, kPadding};
}

void render_frames(const FrameJob& job) {
  const FrameSettings& params = job.params;
  const std::size_t total = frame_count(job.timing.duration, params.fps);
  std::optional<VideoPlan> plan;
  if (params.video) plan = video_plan(total, params.fps, params.speed, params.container);
  // Without PNGs only the video's frames are drawn.
  const auto wanted = [&](std::size_t k) { return params.png || (plan && k % plan->stride == 0); };
  const std::size_t drawn = params.png ? total : plan ? plan->frames : 0;
  if (drawn == 0) return;
  SceneRenderer renderer(params.width, params.height, params.supersample);
  const auto trajectory = make_trajectory(job.trajectory);
  const SceneBackdrop backdrop{
      Polyline::sample(*trajectory, job.timing.duration, job.timing.dt / 4).vertices()};
  // Every frame has the same rows of text, so the same panel and scene above it.
  const int scene_height =
      panel_layout(frame_content(job, *trajectory, 0.0), params.height).scene_height;
  const double margin = 0.3 + (job.model ? footprint_radius(*job.model) : 0.0);  // [m]
  const Camera top = top_camera(framed_points(job, backdrop), params.width, scene_height, margin);
  std::optional<SceneOverview> corner;
  if (params.camera == FrameCamera::kFollow && params.overview) {
    corner = overview_of(job, backdrop, params, scene_height, margin);
  }

  const unsigned encoders = !params.png    ? 0u
                            : job.encoders ? job.encoders
                                           : std::max(1u, std::thread::hardware_concurrency());
  FrameWriters writers(job.dir, encoders, plan ? &*plan : nullptr, params, job.stop);
  try {
    std::size_t done = 0;
    for (std::size_t k = 0; k < total; ++k) {
      job.stop.throw_if_stopped();
      if (!wanted(k)) continue;
      const double t = static_cast<double>(k) / params.fps;
      const FrameContent frame = frame_content(job, *trajectory, t);
      Camera camera = top;
      const SceneOverview* overview = nullptr;
      if (params.camera != FrameCamera::kTop && !job.plants.empty() &&
          !job.plants[0].log->rows.empty()) {
        const RunLog& lead = *job.plants[0].log;
        const auto [row, s] = locate(lead, job.timing.dt, t);
        if (params.camera == FrameCamera::kChase) {
          camera = chase_camera(lead.rows[row].pose, params.width, scene_height);
        } else {
          camera = follow_camera(lead.rows[row].pose.position(), params.view_width, params.width,
                                 scene_height);
          if (corner) overview = &*corner;
        }
      }
      const auto image =
          std::make_shared<const Image>(renderer.render(backdrop, frame, camera, overview));
      if (!writers.push(k, image, params.png, plan && k % plan->stride == 0)) break;
      if (job.progress) job.progress(++done, drawn);
    }
  } catch (...) {
    writers.fail(std::current_exception());
  }
  writers.finish();
}

}  // namespace wmr
