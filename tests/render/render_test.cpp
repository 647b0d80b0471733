#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/format.hpp"
#include "experiment/run.hpp"
#include "plant/kinematic_plant.hpp"
#include "render/camera.hpp"
#include "render/frames.hpp"
#include "render/png.hpp"
#include "render/scene_renderer.hpp"
#include "scenario/load.hpp"
#include "test_support.hpp"
#include "trajectory/polyline.hpp"

namespace fs = std::filesystem;

namespace wmr {
namespace {

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Eigen::Vector3i at(int x, int y) const {
    const std::uint8_t* p = &rgb[3u * (y * width + x)];
    return {p[0], p[1], p[2]};
  }
};

Decoded decode(const std::string& png) {
  Decoded d;
  int channels = 0;
  unsigned char* data =
      stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                            static_cast<int>(png.size()), &d.width, &d.height, &channels, 3);
  if (data) {
    d.rgb.assign(data, data + 3u * d.width * d.height);
    stbi_image_free(data);
  }
  return d;
}

bool near_colour(const Eigen::Vector3i& pixel, const Eigen::Vector3i& expected, int tolerance) {
  return (pixel - expected).cwiseAbs().maxCoeff() <= tolerance;
}

Eigen::Vector3i to_bytes(const Eigen::Vector3f& c) {
  return (c * 255.0f).array().round().cast<int>();
}

double distance_to_polyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector2d ab = line[i + 1] - line[i];
    const double s =
        std::clamp((p - line[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (p - line[i] - s * ab).norm());
  }
  return best;
}

// One frame of a known state: the robot still at (1.0, -1.2) heading 0.3 rad beside a circle
// of radius 2 m, seen by the top camera, with no trail, carrot or text.
class KnownFrame : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario = load_scenario(test::source_dir() / "scenarios/circle.yaml");
    const auto circle = make_trajectory(scenario.trajectory);
    backdrop.reference = Polyline::sample(*circle, 2 * std::numbers::pi / 0.15, 0.05).vertices();
    camera = top_camera(backdrop.reference, 640, 480, 0.5);
    KinematicPlant plant(scenario.robot, scenario.model.get());
    plant.reset(robot_pose);
    frame.robots.push_back({scenario.model.get(), plant.snapshot(), false});
    SceneRenderer renderer(640, 480, 2);
    png = encode_png(renderer.render(backdrop, frame, camera));
    image = decode(png);
  }
  Eigen::Vector2d pixel_of(double x, double y, double z = 0.0) const {
    return camera.project({x, y, z});
  }

  const Pose2 robot_pose{1.0, -1.2, 0.3};
  Scenario scenario;
  SceneBackdrop backdrop;
  FrameContent frame;
  Camera camera;
  std::string png;
  Decoded image;
};

TEST_F(KnownFrame, HasTheRequestedSize) {
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
}

// The chassis is the URDF's (0.15, 0.35, 0.75) on its top face, lit by ambient 0.45 plus
// diffuse 0.6 times n.l = 1 / |(0.35, 0.25, 1)| = 0.917: a factor of 1.0, so about
// (38, 89, 191). It must show where the chassis box projects, and nowhere farther than the
// box's half-diagonal (0.24 m) from its centre.
TEST_F(KnownFrame, ShowsTheChassisWhereTheRobotIs) {
  const Eigen::Vector3i chassis{38, 89, 191};
  const Vec2 heading{std::cos(robot_pose.theta), std::sin(robot_pose.theta)};
  const Vec2 centre = robot_pose.position() - 0.10 * heading;  // the box sits 0.1 m behind R
  const Eigen::Vector2d centre_px = pixel_of(centre.x(), centre.y(), 0.2);
  EXPECT_TRUE(near_colour(
      image.at(static_cast<int>(centre_px.x()), static_cast<int>(centre_px.y())), chassis, 12));
  const double metre_px = (pixel_of(1, 0) - pixel_of(0, 0)).norm();
  int chassis_pixels = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!near_colour(image.at(x, y), chassis, 12)) continue;
      ++chassis_pixels;
      EXPECT_LT((Eigen::Vector2d(x + 0.5, y + 0.5) - centre_px).norm(), 0.24 * metre_px + 2.0)
          << x << "," << y;
    }
  }
  // The top face is 0.42 x 0.22 m; most of it shows (the wheels cover none of it).
  EXPECT_GT(chassis_pixels, 0.7 * 0.42 * 0.22 * metre_px * metre_px);
}

// Every clearly red pixel lies within the line's half-width (2.5 px at the output, plus a
// pixel of smoothing) of the projected reference, and the red line is there along all of it.
TEST_F(KnownFrame, DrawsTheReferenceInRedOnItsProjection) {
  std::vector<Eigen::Vector2d> projected;
  for (const Vec2& p : backdrop.reference) projected.push_back(pixel_of(p.x(), p.y()));
  int red = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector3i c = image.at(x, y);
      if (!(c.x() > 150 && c.y() < 90 && c.z() < 90)) continue;
      ++red;
      EXPECT_LT(distance_to_polyline({x + 0.5, y + 0.5}, projected), 3.0) << x << "," << y;
    }
  }
  const double circumference_px =
      2 * std::numbers::pi * 2.0 * (pixel_of(1, 0) - pixel_of(0, 0)).norm();
  EXPECT_GT(red, 1.5 * circumference_px);
}

// Far from the path and the robot, and between grid lines, the ground shows unchanged.
TEST_F(KnownFrame, ShowsTheBackgroundWhereNothingIsDrawn) {
  const Eigen::Vector3i ground = to_bytes(scene_colour::kBackground);
  int checked = 0;
  // The camera shows y in [-2.5, 2.5] m (the circle and its margin) and x wider.
  for (double x = -2.5; x <= 2.5; x += 1.0) {
    for (double y = -1.5; y <= 1.5; y += 1.0) {
      const double from_path = std::abs(std::hypot(x, y) - 2.0);
      const double from_robot = std::hypot(x - robot_pose.x, y - robot_pose.y);
      if (from_path < 0.3 || from_robot < 0.5) continue;
      const Eigen::Vector2d px = pixel_of(x, y);
      ++checked;
      EXPECT_TRUE(
          near_colour(image.at(static_cast<int>(px.x()), static_cast<int>(px.y())), ground, 1))
          << x << "," << y;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST_F(KnownFrame, RendersTheSameBytesTwice) {
  SceneRenderer renderer(640, 480, 2);
  EXPECT_EQ(encode_png(renderer.render(backdrop, frame, camera)), png);
}

Scenario short_scenario(double fps) {
  return load_scenario(
      test::source_dir() / "scenarios/circle.yaml",
      {{"duration", "1.0"}, {"render.enabled", "true"}, {"render.fps", format_number(fps)}});
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// A reference far beyond 2^53 m once made the grid loop `x += 1` run for ever (x + 1 == x).
// The scenario validator refuses such a render; the renderer itself must still end, drawing
// a grid of bounded line count, for a path as far away and as wide as a double allows.
TEST(SceneRenderer, EndsForAPathFarBeyondTwoToTheFiftyThreeMetres) {
  for (const double far : {1e16, 1e300, 1.7e308}) {
    SceneBackdrop backdrop;
    backdrop.reference = {{far, 0.0}, {far + far / 4, far / 8}, {-far, -far}};
    const Camera camera = top_camera(backdrop.reference, 64, 48, 0.5);
    SceneRenderer renderer(64, 48, 1);
    const Image image = renderer.render(backdrop, FrameContent{}, camera);
    EXPECT_EQ(image.width, 64);
  }
}

// The render of a scenario's run of its first plant into `dir`.
FrameJob job_of(const fs::path& dir, const Scenario& s, const ScenarioRun& run,
                unsigned encoders = 0) {
  FrameJob job;
  job.dir = dir;
  job.model = s.model.get();
  job.trajectory = s.trajectory;
  job.timing = s.timing;
  job.plants = {{&run.plants[0].log, false}};
  job.params = s.render;
  job.encoders = encoders;
  return job;
}

TEST(RenderFrames, CountAndNamesFollowTheRule) {
  for (const double fps : {20.0, 7.0}) {
    const Scenario s = short_scenario(fps);
    const ScenarioRun run = run_scenario(s, {"kinematic"}, true);
    test::TempDir dir;
    render_frames(job_of(dir.path(), s, run));
    // round(duration * fps) + 1 frames, frame_00000.png upwards, nothing else.
    const std::size_t count = static_cast<std::size_t>(std::llround(1.0 * fps)) + 1;
    EXPECT_EQ(frame_count(1.0, fps), count);
    std::vector<std::string> expected;
    for (std::size_t k = 0; k < count; ++k) expected.push_back(frame_name(k));
    EXPECT_EQ(listing(dir.path()), expected) << "fps " << fps;
    EXPECT_EQ(decode(test::read_file(dir / "frame_00003.png")).width, 640);
  }
  EXPECT_EQ(frame_name(12), "frame_00012.png");
}

TEST(RenderFrames, TwoRendersGiveIdenticalFiles) {
  const Scenario s = short_scenario(20.0);
  const ScenarioRun run = run_scenario(s, {"kinematic"}, true);
  test::TempDir a, b;
  render_frames(job_of(a.path(), s, run));
  render_frames(job_of(b.path(), s, run));
  for (const std::string& name : listing(a.path())) {
    EXPECT_EQ(test::read_file(a / name), test::read_file(b / name)) << name;
  }
}

// A frame that cannot be written (its name is taken by a folder) fails the render; no
// half-written PNG is left, and every PNG there decodes whole.
TEST(RenderFrames, AFailedRenderLeavesNoHalfWrittenPng) {
  const Scenario s = short_scenario(20.0);
  const ScenarioRun run = run_scenario(s, {"kinematic"}, true);
  test::TempDir dir;
  fs::create_directory(dir / "frame_00005.png");
  test::write_text(dir / "frame_00005.png/keep", "x");
  EXPECT_THROW(render_frames(job_of(dir.path(), s, run, 1)), InputError);
  for (const std::string& name : listing(dir.path())) {
    EXPECT_EQ(name.find(".partial"), std::string::npos) << name;
    if (name == "frame_00005.png") continue;
    EXPECT_EQ(decode(test::read_file(dir / name)).width, 640) << name;
  }
}

TEST(Camera, TopCameraKeepsMetresSquareAndFitsThePath) {
  const std::vector<Vec2> path{{0, 0}, {4, 0}, {4, 1}};
  const Camera c = top_camera(path, 640, 480, 0.5);
  const Eigen::Vector2d origin = c.project({0, 0, 0});
  const double x_scale = (c.project({1, 0, 0}) - origin).norm();
  const double y_scale = (c.project({0, 1, 0}) - origin).norm();
  EXPECT_NEAR(x_scale, y_scale, 1e-9);
  // 5 m across (4 m plus two margins) fill the 640 px width.
  EXPECT_NEAR(x_scale, 640.0 / 5.0, 1e-9);
  for (const Vec2& p : path) {
    const Eigen::Vector2d px = c.project({p.x(), p.y(), 0});
    EXPECT_GE(px.x(), 0);
    EXPECT_LE(px.x(), 640);
    EXPECT_GE(px.y(), 0);
    EXPECT_LE(px.y(), 480);
  }
  EXPECT_LT(c.project({0, 1, 0}).y(), origin.y());  // +y is up in the image
}

}  // namespace
}  // namespace wmr
