#include "render/frames.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "render/camera.hpp"
#include "render/png.hpp"
#include "render/scene_renderer.hpp"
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

// A queue of rendered frames between the drawing thread and the encoders, bounded so that
// drawing cannot run far ahead of writing.
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity) {}

  // False once the queue is closed (by a failure).
  bool push(std::size_t index, Image image) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < capacity_ || closed_; });
    if (closed_) return false;
    queue_.emplace_back(index, std::move(image));
    ready_.notify_one();
    return true;
  }
  std::optional<std::pair<std::size_t, Image>> pop() {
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
  std::deque<std::pair<std::size_t, Image>> queue_;
  std::size_t capacity_;
  bool finished_ = false;
  bool closed_ = false;
};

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
  frame.text.push_back(format("t = %.2f s", t, 0.0));
  for (const PlantToDraw& plant : job.plants) {
    const RunLog& log = *plant.log;
    if (log.rows.empty()) continue;
    const auto [row, s] = locate(log, dt, t);
    const std::size_t next = std::min(row + 1, log.rows.size() - 1);
    const LogRow& a = log.rows[row];
    const LogRow& b = log.rows[next];
    const Vec2 r = (1.0 - s) * a.pose.position() + s * b.pose.position();
    if (!log.snapshots.empty()) {
      frame.robots.push_back(
          {job.model, blend(log.snapshots[row], log.snapshots[next], s), plant.ghost});
    }
    TrailInScene trail;
    trail.colour = plant.ghost       ? scene_colour::kGhostTrail
                   : plant.alternate ? scene_colour::kAlternateTrail
                                     : scene_colour::kTrail;
    trail.dashed = plant.ghost;
    for (std::size_t i = 0; i <= row; ++i) trail.points.push_back(log.rows[i].pose.position());
    trail.points.push_back(r);
    frame.trails.push_back(std::move(trail));
    frame.carrot_from.push_back(r);
    const double e_l = (1.0 - s) * a.command.errors.e_l + s * b.command.errors.e_l;
    const double e_theta = (1.0 - s) * a.command.errors.e_theta + s * b.command.errors.e_theta;
    frame.text.push_back(log.plant + (plant.ghost ? " (ghost)" : "") +
                         format(":  e_l = %+.3f m   e_theta = %+.3f rad", e_l, e_theta));
  }
  return frame;
}

void render_frames(const FrameJob& job) {
  const RenderParams& params = job.params;
  const std::size_t total = frame_count(job.timing.duration, params.fps);
  SceneRenderer renderer(params.width, params.height, params.supersample);
  const auto trajectory = make_trajectory(job.trajectory);
  const SceneBackdrop backdrop{
      Polyline::sample(*trajectory, job.timing.duration, job.timing.dt / 4).vertices()};
  const Camera top = top_camera(backdrop.reference, params.width, params.height, 0.5);

  const unsigned encoders =
      job.encoders ? job.encoders : std::max(1u, std::thread::hardware_concurrency());
  FrameQueue queue(2 * std::size_t{encoders});
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto fail = [&](const std::exception_ptr& e) {
    std::lock_guard lock(failure_mutex);
    if (!failure) failure = e;
    queue.close();
  };
  std::vector<std::jthread> pool;
  for (unsigned i = 0; i < encoders; ++i) {
    pool.emplace_back([&] {
      while (auto item = queue.pop()) {
        try {
          write_png(job.dir / frame_name(item->first), encode_png(item->second));
        } catch (...) {
          fail(std::current_exception());
        }
      }
    });
  }
  try {
    for (std::size_t k = 0; k < total; ++k) {
      job.stop.throw_if_stopped();
      const double t = static_cast<double>(k) / params.fps;
      const FrameContent frame = frame_content(job, *trajectory, t);
      Camera camera = top;
      if (params.camera == CameraKind::kChase && !job.plants.empty() &&
          !job.plants[0].log->rows.empty()) {
        const RunLog& lead = *job.plants[0].log;
        const auto [row, s] = locate(lead, job.timing.dt, t);
        camera = chase_camera(lead.rows[row].pose, params.width, params.height);
      }
      if (!queue.push(k, renderer.render(backdrop, frame, camera))) break;
      if (job.progress) job.progress(k + 1, total);
    }
  } catch (...) {
    fail(std::current_exception());
  }
  queue.finish();
  pool.clear();  // joins
  if (failure) std::rethrow_exception(failure);
}

}  // namespace wmr
