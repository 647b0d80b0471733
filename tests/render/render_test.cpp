#include <gtest/gtest.h>
#include <stb_image.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <thread>
#include <tuple>

#include "apps/wmr_process.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "experiment/frames_plugin.hpp"
#include "experiment/run.hpp"
#include "model/robot_description.hpp"
#include "plant/kinematic/kinematic_plant.hpp"
#include "render/camera.hpp"
#include "render/font.hpp"
#include "render/frames.hpp"
#include "render/overlay.hpp"
#include "render/png.hpp"
#include "render/scene_renderer.hpp"
#include "render/video.hpp"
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
    frame.robots.push_back({scenario.model.get(), plant.snapshot(), false, std::nullopt});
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
// (The world's x axis, red as in RViz, is the one other red line.)
TEST_F(KnownFrame, DrawsTheReferenceInRedOnItsProjection) {
  std::vector<Eigen::Vector2d> projected;
  for (const Vec2& p : backdrop.reference) projected.push_back(pixel_of(p.x(), p.y()));
  const std::vector<Eigen::Vector2d> x_axis{pixel_of(0, 0), pixel_of(1, 0)};
  int red = 0;
  int on_the_axis = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector3i c = image.at(x, y);
      if (!(c.x() > 150 && c.y() < 90 && c.z() < 90)) continue;
      if (distance_to_polyline({x + 0.5, y + 0.5}, x_axis) < 3.0) {
        ++on_the_axis;
        continue;
      }
      ++red;
      EXPECT_LT(distance_to_polyline({x + 0.5, y + 0.5}, projected), 3.0) << x << "," << y;
    }
  }
  EXPECT_GT(on_the_axis, 0.8 * (pixel_of(1, 0) - pixel_of(0, 0)).norm());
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

// The pixels where a frame with `model` standing at the origin differs from the same frame
// without it, seen from above over a 1.2 m square; `metre_px` is the scale.
struct RobotPixels {
  std::vector<Eigen::Vector2d> pixels;
  Eigen::Vector2d origin_px;
  Eigen::Vector2d behind_px;  // where (-1, 0, 0) projects: 1 m behind R
  double metre_px = 0.0;
};
RobotPixels robot_pixels(const RobotDescription& model, const DiffDriveGeometry& geometry) {
  SceneBackdrop backdrop;
  backdrop.reference = {{-0.6, -0.6}, {0.6, -0.6}, {0.6, 0.6}, {-0.6, 0.6}, {-0.6, -0.6}};
  const Camera camera = top_camera(backdrop.reference, 640, 480, 0.1);
  KinematicPlant plant(geometry, &model);
  plant.reset({0.0, 0.0, 0.0});
  FrameContent with;
  with.robots.push_back({&model, plant.snapshot(), false, std::nullopt});
  SceneRenderer renderer(640, 480, 2);
  const Decoded bare = decode(encode_png(renderer.render(backdrop, FrameContent{}, camera)));
  const Decoded drawn = decode(encode_png(renderer.render(backdrop, with, camera)));
  RobotPixels out;
  out.origin_px = camera.project({0.0, 0.0, 0.0});
  out.behind_px = camera.project({-1.0, 0.0, 0.0});
  out.metre_px = (camera.project({1.0, 0.0, 0.0}) - out.origin_px).norm();
  for (int y = 0; y < drawn.height; ++y) {
    for (int x = 0; x < drawn.width; ++x) {
      if (!near_colour(drawn.at(x, y), bare.at(x, y), 8)) out.pixels.emplace_back(x + 0.5, y + 0.5);
    }
  }
  return out;
}

// The TurtleBot3 Burger's visuals are meshes that are not shipped: the frames draw its
// collision shapes instead (the 0.14 m base box, its lidar puck of r = 0.055 m, its wheels), so
// the robot shows, about the size its physics has, where it stands.
TEST(RobotInFrames, TheBurgerShowsThoughItsMeshesAreMissing) {
  WMR_NEEDS_FRAMES();
  const RobotDescription burger =
      load_robot_description(test::source_dir() / "models/turtlebot3_burger.urdf");
  const RobotPixels seen = robot_pixels(burger, {0.033, 0.160});
  const double px2 = seen.metre_px * seen.metre_px;
  // The base box's top, 0.14 x 0.14 m, most of it in view (the lidar on top covers part).
  EXPECT_GT(static_cast<double>(seen.pixels.size()), 0.8 * 0.14 * 0.14 * px2);
  // Nothing farther from R than the box's corner (0.032 m behind it, half-diagonal 0.099 m).
  for (const Eigen::Vector2d& p : seen.pixels) {
    EXPECT_LT((p - seen.origin_px).norm(), (0.032 + 0.099) * seen.metre_px + 3.0);
  }
}

// A mesh that is found is drawn: the Burger with its base's mesh replaced by a cube of 300 mm
// (scaled by the URDF's 0.001) shows a 0.3 m square, twice the collision box's side.
TEST(RobotInFrames, AFoundStlMeshIsDrawnAtItsScale) {
  WMR_NEEDS_FRAMES();
  test::TempDir tmp;
  std::string cube = "solid cube\n";
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-150.0, 150.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto corner = [&](double a, double b) {
        Eigen::Vector3d p;
        p[axis] = side;
        p[u] = a;
        p[v] = b;
        return "vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
               std::to_string(p.z()) + "\n";
      };
      cube += corner(-150, -150) + corner(150, -150) + corner(150, 150);
      cube += corner(-150, -150) + corner(150, 150) + corner(-150, 150);
    }
  }
  test::write_text(tmp / "cube.stl", cube + "endsolid cube\n");
  std::string urdf = test::read_file(test::source_dir() / "models/turtlebot3_burger.urdf");
  const std::string base = "package://turtlebot3_description/meshes/bases/burger_base.stl";
  urdf.replace(urdf.find(base), base.size(), "cube.stl");
  test::write_text(tmp / "robot.urdf", urdf);
  const RobotDescription robot = load_robot_description(tmp / "robot.urdf");
  const RobotPixels seen = robot_pixels(robot, {0.033, 0.160});
  const double px2 = seen.metre_px * seen.metre_px;
  EXPECT_GT(static_cast<double>(seen.pixels.size()), 0.85 * 0.3 * 0.3 * px2);
  EXPECT_LT(static_cast<double>(seen.pixels.size()), 1.3 * 0.3 * 0.3 * px2);
  // Its centre is 0.032 m behind R (the visual's origin); its corners 0.212 m from there. The
  // pixels' centroid is there too (the lidar and the wheels on it are nearly symmetric about
  // it), within 1.5 cm: a cube drawn about R or the link's origin would be 3 cm off.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : seen.pixels) {
    EXPECT_LT((p - seen.origin_px).norm(), (0.032 + 0.213) * seen.metre_px + 3.0);
    centroid += p / static_cast<double>(seen.pixels.size());
  }
  const Eigen::Vector2d behind_px = (seen.behind_px - seen.origin_px) * 0.032;
  EXPECT_LT((centroid - (seen.origin_px + behind_px)).norm(), 0.015 * seen.metre_px)
      << centroid.transpose() << " against " << (seen.origin_px + behind_px).transpose();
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
  job.params = frame_settings(s.render);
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
  EXPECT_THROW(render_frames(job_of(dir.path(), s, run, 1)), ExternalFailure);
  for (const std::string& name : listing(dir.path())) {
    EXPECT_EQ(name.find(".partial"), std::string::npos) << name;
    if (name == "frame_00005.png") continue;
    EXPECT_EQ(decode(test::read_file(dir / name)).width, 640) << name;
  }
}

// The rows and columns holding dark grey pixels (the text's; no colour of the scene).
struct InkBox {
  int left = 1 << 30, right = -1, top = 1 << 30, bottom = -1;
  int height() const { return bottom - top + 1; }
  int width() const { return right - left + 1; }
};

InkBox ink_box(const Image& image, const PixelRect& area) {
  InkBox box;
  for (int y = area.y; y < area.y + area.height; ++y) {
    for (int x = area.x; x < area.x + area.width; ++x) {
      const std::uint8_t* p = &image.rgb[3u * (static_cast<std::size_t>(y) * image.width + x)];
      if (std::max({p[0], p[1], p[2]}) >= 128) continue;
      box.left = std::min(box.left, x);
      box.right = std::max(box.right, x);
      box.top = std::min(box.top, y);
      box.bottom = std::max(box.bottom, y);
    }
  }
  return box;
}

Image blank(int width, int height) {
  return {width, height, std::vector<std::uint8_t>(3u * width * height, 255)};
}

// DejaVu Sans's capitals are 1493 of its 2048 units per em high (its OS/2 cap height), and
// its H is 1532 units wide with 201-unit side bearings: at 40 px per em, an H is 29.2 px high
// and 22.1 px wide; at 20 px, half that. FreeType's hinting may move an edge by a pixel.
TEST(Font, DrawsDejaVuSansCapitalsAtTheirSize) {
  Font font(find_font());
  for (const int em : {40, 20}) {
    Image image = blank(120, 80);
    font.draw(image, 10, 60, em, "H", {0.0f, 0.0f, 0.0f});
    const InkBox box = ink_box(image, {0, 0, 120, 80});
    EXPECT_NEAR(box.height(), 1493.0 / 2048 * em, 1.5) << em;
    EXPECT_NEAR(box.width(), (1532.0 - 2 * 201) / 2048 * em, 1.5) << em;
    EXPECT_EQ(box.bottom, 59) << em;  // the baseline is the row below the ink
    EXPECT_NEAR(box.left, 10 + 201.0 / 2048 * em, 1.5) << em;
    EXPECT_NEAR(font.width("HH", em), 2 * 1532.0 / 2048 * em, 1.0) << em;
  }
}

// Text is UTF-8: the panel's e_θ is one Greek letter, not the two '?' its bytes once drew; a
// byte that is not UTF-8, a truncated sequence or a control character draws as '?' exactly.
TEST(Font, DrawsUtf8AndMarksWhatIsNot) {
  Font font(find_font());
  constexpr int kEm = 30;
  const auto drawn = [&](std::string_view text) {
    Image image = blank(120, 60);
    font.draw(image, 10, 45, kEm, text, {0.0f, 0.0f, 0.0f});
    return image.rgb;
  };
  const auto theta = drawn("\xce\xb8");  // U+03B8
  EXPECT_NE(theta, drawn("??"));
  EXPECT_NE(theta, drawn("?"));
  EXPECT_NE(theta, blank(120, 60).rgb);
  EXPECT_LT(font.width("\xce\xb8", kEm), font.width("??", kEm));
  for (const std::string_view bad : {"\xff", "\xce", "\x07", "\xc0"}) {
    EXPECT_EQ(drawn(bad), drawn("?")) << static_cast<int>(static_cast<unsigned char>(bad[0]));
  }
  // An overlong '/' (0xc0 0xaf) is two bad bytes, not a slash.
  EXPECT_EQ(drawn("\xc0\xaf"), drawn("??"));
}

// The text panel is a band below the scene: the frame's rows at the bottom, sized to the
// frame (its em is height / 34), the time on its first row at that size.
TEST(TextPanel, SitsBelowTheSceneAndIsReadableAtTheFrameSize) {
  FrameContent frame;
  frame.time_text = "t = 12.35 s";
  frame.labels = {{"bullet:  e_l = +0.012 m", scene_colour::of_plant("bullet"), false}};
  for (const int height : {480, 1080}) {
    const PanelLayout layout = panel_layout(frame, height);
    const int em = static_cast<int>(std::lround(height / 34.0));
    EXPECT_EQ(layout.font_px, em);
    // Two rows of 1.35 em and 0.4 em above and below them.
    EXPECT_NEAR(height - layout.scene_height, 2 * 1.35 * em + 0.8 * em, 2.0) << height;
    const int width = height * 4 / 3;
    SceneRenderer renderer(width, height, 1);
    const Camera camera = top_camera({{0, 0}, {4, 3}}, width, layout.scene_height, 0.5);
    const Image image = renderer.render(SceneBackdrop{}, frame, camera);
    // The time: digits and '=' at the em's size; its ink is 0.73 em high (cap height).
    const InkBox time = ink_box(image, {0, layout.scene_height + 1, layout.reference_swatch.x,
                                        layout.padding + layout.row_height});
    EXPECT_NEAR(time.height(), 0.729 * em, 1.5) << height;
    EXPECT_GT(time.width(), 4 * em) << height;  // "t = 12.35 s" is about 5 em wide
    EXPECT_EQ(time.bottom, layout.baseline(0) - 1) << height;
    // Nothing dark (no text, no scale bar) above the panel: the scene has only grid and axes.
    const InkBox scene = ink_box(image, {0, 0, width, layout.scene_height});
    EXPECT_LT(scene.bottom, 0) << height;
  }
}

TEST(TextPanel, ScaleBarIsTheLargestRoundLengthThatFits) {
  EXPECT_DOUBLE_EQ(scale_bar_length(100.0, 115.0), 1.0);
  EXPECT_DOUBLE_EQ(scale_bar_length(100.0, 250.0), 2.0);
  EXPECT_DOUBLE_EQ(scale_bar_length(10.0, 99.0), 5.0);
  EXPECT_DOUBLE_EQ(scale_bar_length(1000.0, 150.0), 0.1);
}

// A run of the mixed scenario, its kinematic log copied as two more plants 0.25 m and 0.5 m
// to the side, so that a frame shows three robots and trails apart.
struct ThreePlants {
  Scenario scenario = load_scenario(test::source_dir() / "scenarios/mixed.yaml",
                                    {{"render.enabled", "true"}, {"render.fps", "0.5"}});
  ScenarioRun run = run_scenario(scenario, {"kinematic"}, true);
  RunLog bullet, mujoco;
  FrameJob job;

  ThreePlants() {
    bullet = shifted(run.plants[0].log, "bullet", 0.25);
    mujoco = shifted(run.plants[0].log, "mujoco", 0.5);
    job.model = scenario.model.get();
    job.trajectory = scenario.trajectory;
    job.timing = scenario.timing;
    job.params = frame_settings(scenario.render);
    job.plants = {{&mujoco, false}, {&bullet, false}, {&run.plants[0].log, true}};
  }
  // Renders the job's frames into `dir`; the layout its frames share.
  PanelLayout render_into(const fs::path& dir) {
    job.dir = dir;
    render_frames(job);
    const auto trajectory = make_trajectory(scenario.trajectory);
    return panel_layout(frame_content(job, *trajectory, 0.0), scenario.render.height);
  }
  static RunLog shifted(const RunLog& log, const std::string& name, double dy) {
    RunLog copy = log;
    copy.plant = name;
    for (LogRow& row : copy.rows) row.pose.y += dy;
    for (RobotSnapshot& s : copy.snapshots) s.root.translation().y() += dy;
    return copy;
  }
};

TEST(FrameContentColours, EveryPlantHasItsOwnBodyTrailAndLegendColour) {
  ThreePlants three;
  const auto trajectory = make_trajectory(three.scenario.trajectory);
  const FrameContent frame = frame_content(three.job, *trajectory, 20.0);
  ASSERT_EQ(frame.robots.size(), 3u);
  ASSERT_EQ(frame.labels.size(), 3u);
  const std::vector<Eigen::Vector3f> expected{scene_colour::of_plant("mujoco"),
                                              scene_colour::of_plant("bullet"),
                                              scene_colour::of_plant("kinematic")};
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(frame.robots[i].body_colour.has_value());
    EXPECT_EQ(*frame.robots[i].body_colour, expected[i]) << i;
    EXPECT_EQ(frame.trails[i].colour, expected[i]) << i;
    EXPECT_EQ(frame.labels[i].colour, expected[i]) << i;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((expected[i] - expected[j]).cwiseAbs().maxCoeff(), 0.3f) << i << " " << j;
    }
    // Far from the reference's red and the carrot's orange too.
    EXPECT_GT((expected[i] - scene_colour::kReference).cwiseAbs().maxCoeff(), 0.3f) << i;
    EXPECT_GT((expected[i] - scene_colour::kCarrot).cwiseAbs().maxCoeff(), 0.3f) << i;
  }
  EXPECT_NE(frame.labels[0].text.find("mujoco"), std::string::npos);
  EXPECT_TRUE(frame.labels[2].dashed);  // the ghost
}

struct ColourBox {
  int count = 0, in_panel = 0;
  int left = 1 << 30, right = -1, top = 1 << 30, bottom = -1;
};

// The pixels near `colour`: how many, their bounding box above the panel, and how many lie
// in the panel outside the legend's swatches.
ColourBox colour_box(const Decoded& image, const Eigen::Vector3f& colour, int tolerance,
                     const PanelLayout& layout) {
  const Eigen::Vector3i target = to_bytes(colour);
  ColourBox box;
  std::vector<PixelRect> swatches = layout.plant_swatches;
  swatches.push_back(layout.reference_swatch);
  swatches.push_back(layout.carrot_swatch);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!near_colour(image.at(x, y), target, tolerance)) continue;
      if (y >= layout.scene_height) {
        const bool swatch = std::any_of(swatches.begin(), swatches.end(),
                                        [&](const PixelRect& r) { return r.contains(x, y); });
        if (!swatch) ++box.in_panel;
        continue;
      }
      ++box.count;
      box.left = std::min(box.left, x);
      box.right = std::max(box.right, x);
      box.top = std::min(box.top, y);
      box.bottom = std::max(box.bottom, y);
    }
  }
  return box;
}

// The top camera frames the reference and every robot's whole run above the panel: at t = 0
// (the robot starts off the path) and at t = 40 s (every trail whole, the last straight at
// the bottom of the scene), the robots', trails' and reference's pixels are all in the scene,
// clear of its edges, and none is in the panel but the legend's swatches.
TEST(RenderFrames, TheTopCameraFramesEveryPathAboveThePanel) {
  ThreePlants three;
  test::TempDir dir;
  const PanelLayout layout = three.render_into(dir.path());
  ASSERT_LT(layout.scene_height, three.scenario.render.height);
  // 40 s at 0.5 frames per second: frames 0 to 20.
  for (const char* name : {"frame_00000.png", "frame_00020.png"}) {
    const Decoded image = decode(test::read_file(dir / name));
    for (const Eigen::Vector3f& colour :
         {scene_colour::kReference, scene_colour::of_plant("bullet"),
          scene_colour::of_plant("mujoco")}) {
      const ColourBox box = colour_box(image, colour, 10, layout);
      EXPECT_GT(box.count, 50) << name << " " << colour.transpose();
      EXPECT_EQ(box.in_panel, 0) << name << " " << colour.transpose();
      EXPECT_GT(box.left, 0) << name << " " << colour.transpose();
      EXPECT_LT(box.right, image.width - 1) << name << " " << colour.transpose();
      EXPECT_GT(box.top, 0) << name << " " << colour.transpose();
      EXPECT_LT(box.bottom, layout.scene_height - 1) << name << " " << colour.transpose();
    }
  }
}

TEST(VideoPlan, ShowsSpeedTimesRealTimeWithinTheFormatsRate) {
  // 801 frames at 20 fps, 4x: 80 frames per second of video, more than MP4's 60: every
  // second frame at 40 fps, 401 frames, 10.025 s.
  const VideoPlan mp4 = video_plan(801, 20.0, 4.0, VideoContainer::kMp4);
  EXPECT_EQ(mp4.stride, 2u);
  EXPECT_DOUBLE_EQ(mp4.rate, 40.0);
  EXPECT_EQ(mp4.frames, 401u);
  // GIF at most 25: every fourth at 20 fps.
  const VideoPlan gif = video_plan(801, 20.0, 4.0, VideoContainer::kGif);
  EXPECT_EQ(gif.stride, 4u);
  EXPECT_DOUBLE_EQ(gif.rate, 20.0);
  EXPECT_EQ(gif.frames, 201u);
  // Real time at 20 fps: every frame.
  const VideoPlan real = video_plan(801, 20.0, 1.0, VideoContainer::kMp4);
  EXPECT_EQ(real.stride, 1u);
  EXPECT_EQ(real.frames, 801u);
  const std::vector<std::string> argv = ffmpeg_arguments(mp4, 640, 480, VideoContainer::kMp4, "v");
  EXPECT_EQ(argv.front(), "ffmpeg");
  EXPECT_EQ(argv.back(), "v");
}

// What ffprobe says of a video: its frame count and duration [s].
std::pair<long, double> probe(const fs::path& video) {
  const fs::path dir = video.parent_path();
  const int status = run_program({"ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                  "v:0", "-show_entries", "stream=nb_read_frames:format=duration",
                                  "-of", "default=noprint_wrappers=1", video.string()},
                                 dir, dir / "probe.txt");
  EXPECT_EQ(status, 0);
  long frames = -1;
  double duration = -1.0;
  for (const std::string& line : test::lines_of(test::read_file(dir / "probe.txt"))) {
    if (line.rfind("nb_read_frames=", 0) == 0) frames = std::stol(line.substr(15));
    if (line.rfind("duration=", 0) == 0) duration = std::stod(line.substr(9));
  }
  fs::remove(dir / "probe.txt");
  return {frames, duration};
}

// A 2 s run at 20 fps is 41 frames; at 4x real time that is 80 frames per second of video:
// MP4 takes every second frame at 40 fps (21 frames, 0.525 s), GIF every fourth at 20 fps
// (11 frames, 0.55 s). No PNG is written, and no partial file or log is left.
TEST(RenderFrames, StreamsAVideoOfTheRightLengthWithoutPngs) {
  if (!find_program("ffmpeg") || !find_program("ffprobe")) GTEST_SKIP() << "no ffmpeg";
  for (const auto& [format, frames, duration] : {std::tuple{VideoContainer::kMp4, 21L, 0.525},
                                                 std::tuple{VideoContainer::kGif, 11L, 0.55}}) {
    const Scenario s = load_scenario(test::source_dir() / "scenarios/circle.yaml",
                                     {{"duration", "2.0"}, {"render.enabled", "true"}});
    const ScenarioRun run = run_scenario(s, {"kinematic"}, true);
    test::TempDir dir;
    FrameJob job = job_of(dir.path(), s, run);
    job.params.png = false;
    job.params.video = true;
    job.params.container = format;
    render_frames(job);
    const std::string name = video_name(format);
    EXPECT_EQ(listing(dir.path()), std::vector<std::string>{name});
    const auto [probed_frames, probed_duration] = probe(dir / name);
    EXPECT_EQ(probed_frames, frames) << name;
    EXPECT_NEAR(probed_duration, duration, 0.021) << name;
  }
}

// Frame k of a small clip of moving gradients, which encodes to some 30 kB.
Image clip_frame(std::size_t k) {
  constexpr std::size_t kWidth = 160, kHeight = 120;
  Image image{kWidth, kHeight, std::vector<std::uint8_t>(kWidth * kHeight * 3)};
  for (std::size_t y = 0; y < kHeight; ++y) {
    for (std::size_t x = 0; x < kWidth; ++x) {
      std::uint8_t* pixel = &image.rgb[3 * (y * kWidth + x)];
      pixel[0] = static_cast<std::uint8_t>((7 * x + 13 * y + 5 * k) % 256);
      pixel[1] = static_cast<std::uint8_t>((x + 3 * k) % 256);
      pixel[2] = static_cast<std::uint8_t>(2 * y % 256);
    }
  }
  return image;
}

constexpr std::size_t kClipFrames = 30;

// The clip of kClipFrames frames streamed into a video in `dir`; what finish() threw, or "".
std::string stream_clip(const fs::path& dir, VideoContainer format) {
  try {
    VideoStream video(dir, VideoPlan{1, kClipFrames, 20.0}, 160, 120, format);
    for (std::size_t k = 0; k < kClipFrames; ++k) video.write(clip_frame(k), {});
    video.finish({});
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// The check of ffmpeg's output, on videos that the real ffmpeg made: whole, they pass; cut
// anywhere, or with a byte more, or held to another count of frames, they fail.
TEST(VideoCheck, PassesWholeVideosAndFailsCutOnes) {
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  for (const VideoContainer format : {VideoContainer::kMp4, VideoContainer::kGif}) {
    test::TempDir dir;
    ASSERT_EQ(stream_clip(dir.path(), format), "");
    const std::string name = video_name(format);
    const fs::path video = dir / name;
    EXPECT_EQ(video_file_problem(video, format, kClipFrames), "") << name;
    EXPECT_NE(video_file_problem(video, format, kClipFrames + 1).find("frames of the 31 sent"),
              std::string::npos)
        << name;
    const std::string bytes = test::read_file(video);
    const fs::path cut = dir / "cut";
    const std::size_t step = std::max<std::size_t>(1, bytes.size() / 300);
    for (std::size_t length = 0; length < bytes.size(); length += step) {
      test::write_text(cut, bytes.substr(0, length));
      EXPECT_NE(video_file_problem(cut, format, kClipFrames), "") << name << " cut to " << length;
    }
    test::write_text(cut, bytes.substr(0, bytes.size() - 1));
    EXPECT_NE(video_file_problem(cut, format, kClipFrames), "") << name << " less its last byte";
    test::write_text(cut, bytes + '\0');
    EXPECT_NE(video_file_problem(cut, format, kClipFrames), "") << name << " and a byte more";
    EXPECT_NE(video_file_problem(dir / "absent", format, kClipFrames), "");
  }
}

// ffmpeg 5.1 exits with 0 when a full disk cut its output short, so that a run committed an
// unplayable video. The video, larger than the file system, must fail with a message that
// names it, and leave nothing of it. The message said "no message" (ffmpeg had no room for
// its log either): it says that the disk is full.
TEST(VideoStream, AVideoCutShortByAFullDiskFails) {
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  for (const VideoContainer format : {VideoContainer::kMp4, VideoContainer::kGif}) {
    const test::SmallFileSystem disk("16k");
    if (!disk.mounted()) GTEST_SKIP() << disk.why();
    const std::string failure = stream_clip(disk.path(), format);
    const std::string name = video_name(format);
    EXPECT_EQ(failure.rfind((disk.path() / name).string() + ": ffmpeg ", 0), 0u) << failure;
    EXPECT_TRUE(failure.ends_with(": the disk holding it has no room left")) << failure;
    EXPECT_FALSE(fs::exists(disk.path() / name));
    EXPECT_FALSE(fs::exists(disk.path() / (name + ".partial")));
  }
}

// The same through the real binary: a run whose video does not fit on its disk exits with 1,
// naming the video, and commits nothing (its staging folder goes too). The disk has room for
// everything else the run writes, measured by a run without the video.
TEST(RenderFrames, AVideoOntoAFullDiskFailsTheRunAndCommitsNothing) {
  WMR_NEEDS_FRAMES();
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  const std::vector<std::string> run{
      "run",        (test::source_dir() / "scenarios/mixed.yaml").string(),
      "--plant",    "kinematic",
      "--set",      "duration=10",
      "--no-plots", "-q",
      "--out"};
  test::TempDir tmp;
  std::vector<std::string> without_video = run;
  without_video.push_back((tmp / "measure").string());
  ASSERT_EQ(test::run_wmr(without_video, tmp / "log.txt"), 0) << test::read_file(tmp / "log.txt");
  std::uintmax_t pages = 2;  // a tmpfs holds a file in pages of 4 KiB; a little room to spare
  for (const auto& e : fs::recursive_directory_iterator(tmp / "measure")) {
    if (e.is_regular_file()) pages += (e.file_size() + 4095) / 4096;
  }
  const test::SmallFileSystem disk(std::to_string(4 * pages) + "k");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  std::vector<std::string> with_video = run;
  with_video.push_back((disk.path() / "out").string());
  with_video.emplace_back("--video");
  const int code = test::run_wmr(with_video, tmp / "log.txt");
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_EQ(code, 1) << log;
  EXPECT_EQ(
      log.rfind("wmr: " + (disk.path() / "out/kinematic/video.mp4").string() + ": ffmpeg ", 0), 0u)
      << log;
  EXPECT_TRUE(log.ends_with(": the disk holding it has no room left\n")) << log;
  EXPECT_EQ(listing(disk.path()), std::vector<std::string>{}) << log;
}

// Frames are written by the frames plugin, which links its own copy of the output code and knew
// none of the program's staging folders: a full disk named `o.wmr-tmp-<pid>-0/kinematic/
// frame_00003.png.partial`. The message names the frame as the user gave the output.
TEST(RenderFrames, AFullDiskNamesTheFrameAsTheUserWillFindIt) {
  WMR_NEEDS_FRAMES();
  const test::SmallFileSystem disk("300k");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const fs::path log = disk.path().parent_path() / "log.txt";
  const int code = test::run_wmr(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "kinematic",
       "--no-plots", "-q", "--render", "--set", "render.fps=2", "--out", "mnt/o"},
      log, disk.path().parent_path());
  const std::string text = test::read_file(log);
  EXPECT_EQ(code, 1) << text;
  const std::string start = "wmr: mnt/o/kinematic/frame_";
  const std::string end = ".png: cannot write the file: No space left on device\n";
  EXPECT_EQ(text.rfind(start, 0), 0u) << text;
  EXPECT_TRUE(text.ends_with(end)) << text;
  EXPECT_EQ(text.size(), start.size() + 5 + end.size()) << text;
  EXPECT_EQ(listing(disk.path()), std::vector<std::string>{}) << text;
}

// With no inode left for ffmpeg's log, the run ended in "internal error: ffmpeg: cannot start
// it". A program that the system does not let start is an external failure, exit 1, saying why.
TEST(RenderFrames, AVideoOntoADiskWithoutInodesSaysWhyFfmpegCannotStart) {
  WMR_NEEDS_FRAMES();
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  test::TempDir tmp;
  const test::ScopedMount disk("tmpfs", tmp / "disk", "tmpfs", 0, "size=50m,nr_inodes=7");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs: " << disk.error();
  const int code = test::run_wmr(
      {"run", (test::source_dir() / "scenarios/mixed.yaml").string(), "--plant", "kinematic",
       "--no-plots", "-q", "--video", "--out", (tmp / "disk/o").string()},
      tmp / "log.txt");
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_EQ(code, 1) << log;
  EXPECT_EQ(log, "wmr: " + (tmp / "disk/o/kinematic/video.mp4").string() +
                     ": ffmpeg: cannot start it: cannot make its log file ffmpeg.log: No space "
                     "left on device; the disk holding it has no room left for another file (no "
                     "free inodes)\n");
  EXPECT_EQ(listing(tmp / "disk"), std::vector<std::string>{}) << log;
}

// PATH set for the test's life (for the programs the real binary starts), restored after.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& path) : previous_(std::getenv("PATH")) {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() { ::setenv("PATH", previous_.c_str(), 1); }
  ScopedPath(const ScopedPath&) = delete;
  ScopedPath& operator=(const ScopedPath&) = delete;

 private:
  std::string previous_;
};

// A render whose PNGs no longer fit on the disk, beside an ffmpeg that never reads: the frames'
// failure once left the video's writer waiting in the full pipe until that ffmpeg ended. The
// failure stops the writer too, so the run ends at once with the disk's error.
TEST(RenderFrames, AFailedRenderEndsTheVideoWriteIntoAStuckFfmpeg) {
  WMR_NEEDS_FRAMES();
  const std::vector<std::string> run{
      "run",        (test::source_dir() / "scenarios/mixed.yaml").string(),
      "--plant",    "kinematic",
      "--set",      "duration=10",
      "--no-plots", "-q",
      "--out"};
  test::TempDir tmp;
  std::vector<std::string> without_frames = run;
  without_frames.push_back((tmp / "measure").string());
  ASSERT_EQ(test::run_wmr(without_frames, tmp / "log.txt"), 0) << test::read_file(tmp / "log.txt");
  std::uintmax_t pages = 4;  // room for the run's files, in pages of 4 KiB, and a frame or so
  for (const auto& e : fs::recursive_directory_iterator(tmp / "measure")) {
    if (e.is_regular_file()) pages += (e.file_size() + 4095) / 4096;
  }
  const test::SmallFileSystem disk(std::to_string(4 * pages) + "k");
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  fs::create_directory(tmp / "bin");
  test::write_text(tmp / "bin/ffmpeg", "#!/bin/sh\nexec sleep 30\n");
  fs::permissions(tmp / "bin/ffmpeg", fs::perms::owner_all);
  const ScopedPath path((tmp / "bin").string() + ":" + std::getenv("PATH"));
  std::vector<std::string> with_frames = run;
  with_frames.push_back((disk.path() / "out").string());
  with_frames.insert(with_frames.end(), {"--render", "--video"});
  const auto start = std::chrono::steady_clock::now();
  const int code = test::run_wmr(with_frames, tmp / "log.txt");
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5)) << log;
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("No space left on device"), std::string::npos) << log;
  EXPECT_EQ(listing(disk.path()), std::vector<std::string>{}) << log;
}

// The arguments of `wmr run` on the mixed path's kinematic plant, streaming a video into `out`
// with nothing else (no plots, no PNGs, no console output).
std::vector<std::string> video_run_args(const fs::path& out) {
  return {"run",       (test::source_dir() / "scenarios/mixed.yaml").string(),
          "--plant",   "kinematic",
          "--video",   "--no-plots",
          "-q",        "--out",
          out.string()};
}

// Whether the staging folder of a run in `dir` holds the start of its video: ffmpeg writes its
// first boxes once it has the first frame.
bool streaming_a_video(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    std::error_code ec;
    const auto size = fs::file_size(e.path() / "kinematic/video.mp4.partial", ec);
    if (!ec && size > 0) return true;
  }
  return false;
}

// The pid of the child of `parent` whose command is `name`, or -1.
pid_t child_named(pid_t parent, const std::string& name) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::ifstream stat(e.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    // "pid (command) state ppid ...": the command may hold spaces and parentheses.
    const std::size_t open = line.find('(');
    const std::size_t close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 1));
    char state = 0;
    pid_t ppid = -1;
    rest >> state >> ppid;
    if (ppid == parent && line.substr(open + 1, close - open - 1) == name) {
      return static_cast<pid_t>(std::stol(line));
    }
  }
  return -1;
}

// A signal that ends ffmpeg is wmr's interrupt only if it reached wmr too: a terminal's, to the
// whole job, which wmr may see a moment after ffmpeg ended. Any exit 255 of ffmpeg's was taken
// for a Ctrl-C of wmr's, even when someone had signalled ffmpeg alone.
TEST(VideoStream, FfmpegSignalledAloneFailsAndSignalledWithWmrIsTheInterrupt) {
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  for (const bool wmr_too : {false, true}) {
    test::TempDir dir;
    StopSource source;
    std::string failure;
    int interrupted = 0;
    try {
      VideoStream video(dir.path(), VideoPlan{1, kClipFrames, 20.0}, 160, 120,
                        VideoContainer::kMp4);
      for (std::size_t k = 0; k < 3; ++k) video.write(clip_frame(k), source.token());
      const pid_t ffmpeg = child_named(::getpid(), "ffmpeg");
      ASSERT_GT(ffmpeg, 0);
      ::kill(ffmpeg, SIGINT);
      std::jthread late;
      if (wmr_too) {
        late = std::jthread([&] {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          source.request(SIGINT);
        });
      }
      video.finish(source.token());
    } catch (const Interrupted& e) {
      interrupted = e.signal();
    } catch (const ExternalFailure& e) {
      failure = e.what();
    }
    if (wmr_too) {
      EXPECT_EQ(interrupted, SIGINT) << failure;
    } else {
      EXPECT_EQ(interrupted, 0);
      EXPECT_NE(failure.find("ffmpeg was stopped by a signal that did not reach wmr"),
                std::string::npos)
          << failure;
    }
    EXPECT_FALSE(fs::exists(dir / "video.mp4"));
    EXPECT_FALSE(fs::exists(dir / "video.mp4.partial"));
  }
}

// The same through the real binary: SIGINT to ffmpeg alone (not a terminal's Ctrl-C, which
// reaches the whole job) exits with 1, not 130, says what happened, and commits nothing.
TEST(RenderFrames, FfmpegInterruptedAloneFailsTheRunWithExit1) {
  WMR_NEEDS_FRAMES();
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  test::TempDir tmp;
  test::WmrProcess wmr(video_run_args(tmp / "out"), tmp / "log.txt");
  ASSERT_TRUE(wmr.wait_until([&] { return streaming_a_video(tmp.path()); }))
      << test::read_file(tmp / "log.txt");
  const pid_t ffmpeg = child_named(wmr.pid(), "ffmpeg");
  ASSERT_GT(ffmpeg, 0);
  ::kill(ffmpeg, SIGINT);
  const int code = wmr.wait(std::chrono::seconds(60));
  const std::string log = test::read_file(tmp / "log.txt");
  EXPECT_EQ(code, 1) << log;
  EXPECT_NE(log.find("ffmpeg was stopped by a signal that did not reach wmr"), std::string::npos)
      << log;
  EXPECT_EQ(log.find("interrupted"), std::string::npos) << log;
  EXPECT_EQ(listing(tmp.path()), std::vector<std::string>{"log.txt"});
}

// An ffmpeg that stops reading (here stopped by SIGSTOP) held wmr for ever, SIGTERM included:
// the frames' writer waited in the full pipe without looking at the stop. SIGTERM must end the
// run within 2 s, with 143 and nothing left, and ffmpeg with it.
TEST(RenderFrames, SigtermEndsARunWhoseFfmpegIsStopped) {
  WMR_NEEDS_FRAMES();
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  test::TempDir tmp;
  test::WmrProcess wmr(video_run_args(tmp / "out"), tmp / "log.txt");
  ASSERT_TRUE(wmr.wait_until([&] { return streaming_a_video(tmp.path()); }))
      << test::read_file(tmp / "log.txt");
  const pid_t ffmpeg = child_named(wmr.pid(), "ffmpeg");
  ASSERT_GT(ffmpeg, 0);
  ::kill(ffmpeg, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the pipe fills
  const auto signalled = std::chrono::steady_clock::now();
  wmr.signal(SIGTERM, false);
  const int code = wmr.wait(std::chrono::seconds(10));
  EXPECT_LT(std::chrono::steady_clock::now() - signalled, std::chrono::seconds(2));
  EXPECT_EQ(code, 143) << test::read_file(tmp / "log.txt");
  EXPECT_EQ(listing(tmp.path()), std::vector<std::string>{"log.txt"});
  EXPECT_NE(::kill(ffmpeg, 0), 0) << "ffmpeg was left";
}

// A terminal's Ctrl-C reaches ffmpeg too, which then ends first: its broken pipe was taken for
// a failure of ffmpeg (exit 1), not for the interrupt it was. Five runs, as the two ends race.
TEST(RenderFrames, CtrlCWhileAVideoIsStreamedExitsWith130AndLeavesNothing) {
  WMR_NEEDS_FRAMES();
  if (!find_program("ffmpeg")) GTEST_SKIP() << "no ffmpeg";
  for (int attempt = 0; attempt < 5; ++attempt) {
    test::TempDir tmp;
    const fs::path out = tmp / "out";
    test::WmrProcess wmr(video_run_args(out), tmp / "log.txt");
    ASSERT_TRUE(wmr.wait_until([&] { return streaming_a_video(tmp.path()); }))
        << test::read_file(tmp / "log.txt");
    const auto signalled = std::chrono::steady_clock::now();
    wmr.signal(SIGINT, true);
    const int code = wmr.wait(std::chrono::seconds(60));
    EXPECT_LT(std::chrono::steady_clock::now() - signalled, std::chrono::seconds(2));
    const std::string log = test::read_file(tmp / "log.txt");
    EXPECT_EQ(code, 130) << log;
    EXPECT_NE(log.find("wmr: interrupted by SIGINT (Ctrl-C); the unfinished output was removed"),
              std::string::npos)
        << log;
    EXPECT_EQ(listing(tmp.path()), std::vector<std::string>{"log.txt"});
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

namespace wmr {
namespace {

// The circle scenario's whole path, as the frames draw it.
SceneBackdrop circle_backdrop(const Scenario& circle_scenario) {
  SceneBackdrop backdrop;
  const auto circle = make_trajectory(circle_scenario.trajectory);
  backdrop.reference = Polyline::sample(*circle, 2 * std::numbers::pi / 0.15, 0.05).vertices();
  return backdrop;
}

// The circle scenario's robot at one pose, from the top camera fitted to its path: where the
// tests of robots drawn on one another look.
struct RobotOnTheCircle {
  Scenario scenario = load_scenario(test::source_dir() / "scenarios/circle.yaml");
  SceneBackdrop backdrop = circle_backdrop(scenario);
  Camera camera = top_camera(backdrop.reference, 640, 480, 0.5);
  Pose2 pose{1.0, -1.2, 0.3};

  RobotSnapshot snapshot() const {
    KinematicPlant plant(scenario.robot, scenario.model.get());
    plant.reset(pose);
    return plant.snapshot();
  }
  // The chassis' middle in the image [px].
  Eigen::Vector2d centre() const {
    return camera.project(
        {pose.x - 0.1 * std::cos(pose.theta), pose.y - 0.1 * std::sin(pose.theta), 0.2});
  }
  // A metre's length in the image [px].
  double metre_px() const { return (camera.project({1, 0, 0}) - camera.project({0, 0, 0})).norm(); }
};

// Engines that agree within millimetres put their robots on one another: the plant drawn last
// hid the others' bodies and trails (the MuJoCo robot was in the legend, never in the scene).
// Two plants at one pose: both plants' colours show on the robots, and on the trail.
TEST(RenderFrames, TwoPlantsAtOnePoseBothShowOnTheRobotsAndTheTrail) {
  const RobotOnTheCircle scene;
  const Camera& camera = scene.camera;
  FrameContent frame;
  const std::vector<Vec2> trail{{-1.0, -1.8}, {0.0, -1.5}, {1.0, -1.2}};
  for (const char* name : {"mujoco", "bullet"}) {
    const Eigen::Vector3f shade = scene_colour::of_plant(name);
    frame.robots.push_back({scene.scenario.model.get(), scene.snapshot(), false, shade});
    frame.trails.push_back({trail, shade, false});
  }
  SceneRenderer renderer(640, 480, 2);
  const Decoded image = decode(encode_png(renderer.render(scene.backdrop, frame, camera)));
  const Eigen::Vector2d centre = scene.centre();
  const double metre_px = scene.metre_px();
  std::vector<Eigen::Vector2d> trail_px;
  for (const Vec2& p : trail) trail_px.push_back(camera.project({p.x(), p.y(), 0.0}));
  for (const char* name : {"mujoco", "bullet"}) {
    const Eigen::Vector3i target = to_bytes(scene_colour::of_plant(name));
    int on_robot = 0;
    int on_trail = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (!near_colour(image.at(x, y), target, 30)) continue;
        const Eigen::Vector2d at{x + 0.5, y + 0.5};
        if ((at - centre).norm() < 0.3 * metre_px) {
          ++on_robot;
        } else if (distance_to_polyline(at, trail_px) < 5.0) {
          ++on_trail;
        }
      }
    }
    // The chassis' outline is 1.28 m round: a band of a pixel along half of it, at least.
    EXPECT_GT(on_robot, 0.6 * metre_px) << name;
    EXPECT_GT(on_trail, 0.5 * (trail_px.back() - trail_px.front()).norm()) << name;
  }
}

// Engines a millimetre apart tilt their robots a little apart too: where two chassis' faces
// crossed, their colours mixed in patches. The robot drawn last covers the chassis it lies on.
TEST(RenderFrames, TwoSolidRobotsTiltedApartDoNotMixTheirColours) {
  const RobotOnTheCircle scene;
  // The first robot rolled half a degree about its x axis: its top face 1.3 mm above the
  // second's on one side of the chassis and below it on the other.
  RobotInScene tilted{scene.scenario.model.get(), scene.snapshot(), false,
                      scene_colour::of_plant("mujoco")};
  tilted.state.root.rotate(
      Eigen::AngleAxisd(0.5 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()));
  const RobotInScene flat{scene.scenario.model.get(), scene.snapshot(), false,
                          scene_colour::of_plant("bullet")};
  SceneRenderer renderer(640, 480, 2);
  const auto draw = [&](std::vector<RobotInScene> robots) {
    FrameContent frame;
    frame.robots = std::move(robots);
    return decode(encode_png(renderer.render(scene.backdrop, frame, scene.camera)));
  };
  const Decoded first_alone = draw({tilted});
  const Decoded last_alone = draw({flat});
  const Decoded both = draw({tilted, flat});
  // The chassis' middle, inside the outlines drawn around it.
  const Eigen::Vector2d centre = scene.centre();
  const double metre_px = scene.metre_px();
  int compared = 0;
  int first_shows = 0;
  for (int y = 0; y < both.height; ++y) {
    for (int x = 0; x < both.width; ++x) {
      if ((Eigen::Vector2d(x + 0.5, y + 0.5) - centre).norm() > 0.06 * metre_px) continue;
      const Eigen::Vector3i a = first_alone.at(x, y), b = last_alone.at(x, y), c = both.at(x, y);
      if ((a - b).cwiseAbs().maxCoeff() < 40) continue;  // the two robots look alike here
      ++compared;
      first_shows += (c - a).squaredNorm() < (c - b).squaredNorm();
    }
  }
  EXPECT_GT(compared, 20);
  EXPECT_EQ(first_shows, 0) << "of " << compared;
}

// The world's axes in RViz's colours, x red and y green, each named at its tip.
TEST(RenderFrames, TheAxesAreRedAndGreenAndNamed) {
  const SceneBackdrop backdrop =
      circle_backdrop(load_scenario(test::source_dir() / "scenarios/circle.yaml"));
  FrameContent frame;
  frame.time_text = "t = 0.00 s";
  const PanelLayout layout = panel_layout(frame, 480);
  const Camera camera = top_camera(backdrop.reference, 640, layout.scene_height, 0.5);
  SceneRenderer renderer(640, 480, 2);
  const Decoded image = decode(encode_png(renderer.render(backdrop, frame, camera)));
  for (const auto& [tip, label, shade] :
       {std::tuple{Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(1.15, 0, 0), scene_colour::kAxisX},
        std::tuple{Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d(0, 1.15, 0),
                   scene_colour::kAxisY}}) {
    const Eigen::Vector2d mid = camera.project(tip);
    EXPECT_TRUE(near_colour(image.at(static_cast<int>(mid.x()), static_cast<int>(mid.y())),
                            to_bytes(shade), 40));
    // The name's glyph: pixels of the axis' colour about its tip, off the axis line.
    const Eigen::Vector2d at = camera.project(label);
    int glyph = 0;
    for (int y = static_cast<int>(at.y()) - layout.font_px; y <= at.y() + layout.font_px; ++y) {
      for (int x = static_cast<int>(at.x()) - layout.font_px; x <= at.x() + layout.font_px; ++x) {
        glyph += near_colour(image.at(x, y), to_bytes(shade), 60);
      }
    }
    EXPECT_GT(glyph, 4);
  }
}

}  // namespace
}  // namespace wmr

namespace wmr {
namespace {

// From above, fitted to a 5 m path, a 0.42 m robot was about 25 px long in a 640 px frame. The
// follow camera keeps it at view_width's scale (2.5 m across: about 100 px), and the overview
// in the top-right corner shows the whole path with the view marked on it.
TEST(RenderFrames, TheFollowCameraKeepsTheRobotReadableWithAnOverview) {
  ThreePlants three;
  three.job.params.camera = FrameCamera::kFollow;
  test::TempDir dir;
  const PanelLayout layout = three.render_into(dir.path());
  const Decoded image = decode(test::read_file(dir / "frame_00010.png"));  // t = 20 s
  const int inset_left = image.width - image.width / 3 - 6;
  const int inset_bottom = 6 + layout.scene_height / 3;
  // The lead plant's chassis (MuJoCo's, drawn first; shifted 0.5 m from the others) outside
  // the overview: its outline is as long as the chassis, 0.42 m of 2.5 m across 640 px.
  const Eigen::Vector3i mujoco = to_bytes(scene_colour::of_plant("mujoco"));
  int left = image.width, right = -1;
  for (int y = inset_bottom + 1; y < layout.scene_height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!near_colour(image.at(x, y), mujoco, 20)) continue;
      left = std::min(left, x);
      right = std::max(right, x);
    }
  }
  EXPECT_GT(right - left, 0.8 * 0.42 / 2.5 * image.width);
  // The overview: the reference's red and the mark of the view, dark, inside its border.
  int red = 0, dark = 0;
  for (int y = 7; y < inset_bottom - 1; ++y) {
    for (int x = inset_left + 1; x < image.width - 7; ++x) {
      const Eigen::Vector3i c = image.at(x, y);
      red += c.x() > 150 && c.y() < 90 && c.z() < 90;
      dark += near_colour(c, to_bytes(scene_colour::kText), 40);
    }
  }
  EXPECT_GT(red, 20);
  EXPECT_GT(dark, 40);
}

}  // namespace
}  // namespace wmr
