#include "render/scene_renderer.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "render/drawn_shapes.hpp"
#include "render/font.hpp"
#include "render/overlay.hpp"

namespace wmr {

namespace {

constexpr double kPi = std::numbers::pi;
// Line widths at the output's scale [px].
constexpr double kTrailPx = 2.0;        // the trail drawn last
constexpr double kTrailStepPx = 2.5;    // each trail drawn before it, this much wider
constexpr double kOutlineStepPx = 3.0;  // the robot outlined last; each before it this much wider
// [m] each solid robot drawn over the one before it (draw_robot_layer): more than the few
// millimetres that a small tilt moves a chassis' face.
constexpr double kSolidLiftM = 0.005;
constexpr double kAxisLabelAt = 1.15;  // [m] from the origin: where the x and y labels sit

void colour(const Eigen::Vector3f& c, float alpha = 1.0f) { glColor4f(c.x(), c.y(), c.z(), alpha); }

void load(GLenum mode, const Eigen::Matrix4d& m) {
  glMatrixMode(mode);
  glLoadMatrixd(m.data());  // both are column-major
}

void multiply(const Eigen::Isometry3d& t) { glMultMatrixd(t.matrix().data()); }

void draw_box(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = 0.5 * size;
  // Each face: its normal axis and sign.
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      glBegin(GL_QUADS);
      glNormal3d(n.x(), n.y(), n.z());
      for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        // Counter-clockwise seen from outside.
        p[u] = a * h[u];
        p[v] = (sign > 0 ? b : -b) * h[v];
        glVertex3d(p.x(), p.y(), p.z());
      }
      glEnd();
    }
  }
}

// A cylinder along z, with a light radial bar on both ends so that turning shows.
void draw_cylinder(double radius, double length, bool mark, float alpha) {
  constexpr int kSides = 32;
  const double half = 0.5 * length;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kSides; ++i) {
    const double a = 2.0 * kPi * i / kSides;
    glNormal3d(std::cos(a), std::sin(a), 0.0);
    glVertex3d(radius * std::cos(a), radius * std::sin(a), -half);
    glVertex3d(radius * std::cos(a), radius * std::sin(a), half);
  }
  glEnd();
  for (const double side : {-1.0, 1.0}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0.0, 0.0, side);
    glVertex3d(0.0, 0.0, side * half);
    for (int i = 0; i <= kSides; ++i) {
      const double a = side * 2.0 * kPi * i / kSides;
      glVertex3d(radius * std::cos(a), radius * std::sin(a), side * half);
    }
    glEnd();
  }
  if (!mark) return;
  GLfloat current[4];
  glGetFloatv(GL_CURRENT_COLOR, current);
  glColor4f(0.95f, 0.85f, 0.2f, alpha);
  const double bar = 0.12 * radius;
  for (const double side : {-1.0, 1.0}) {
    const double z = side * (half + 1e-3);
    glBegin(GL_QUADS);
    glNormal3d(0.0, 0.0, side);
    glVertex3d(0.0, -bar, z);
    glVertex3d(0.95 * radius, -bar, z);
    glVertex3d(0.95 * radius, bar, z);
    glVertex3d(0.0, bar, z);
    glEnd();
  }
  glColor4fv(current);
}

void draw_sphere(double radius) {
  constexpr int kRings = 12;
  constexpr int kSegments = 20;
  for (int r = 0; r < kRings; ++r) {
    const double lat0 = kPi * (-0.5 + static_cast<double>(r) / kRings);
    const double lat1 = kPi * (-0.5 + static_cast<double>(r + 1) / kRings);
    glBegin(GL_QUAD_STRIP);
    for (int s = 0; s <= kSegments; ++s) {
      const double lon = 2.0 * kPi * s / kSegments;
      for (const double lat : {lat0, lat1}) {
        const Eigen::Vector3d n{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                                std::sin(lat)};
        glNormal3d(n.x(), n.y(), n.z());
        glVertex3d(radius * n.x(), radius * n.y(), radius * n.z());
      }
    }
    glEnd();
  }
}

void draw_mesh(const TriangleMesh& mesh, const Eigen::Vector3d& scale) {
  // A mesh scaled unevenly turns its normals too; GL_NORMALIZE makes them unit again.
  glPushAttrib(GL_ENABLE_BIT | GL_POLYGON_BIT);
  glEnable(GL_NORMALIZE);
  if (scale.prod() < 0.0) glFrontFace(GL_CW);  // a mirrored mesh turns its triangles over
  glPushMatrix();
  glScaled(scale.x(), scale.y(), scale.z());
  glBegin(GL_TRIANGLES);
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    glNormal3fv(mesh.normals[i].data());
    for (std::size_t k = 0; k < 3; ++k) glVertex3fv(mesh.corners[3 * i + k].data());
  }
  glEnd();
  glPopMatrix();
  glPopAttrib();
}

void draw_polyline(const std::vector<Vec2>& points, double z) {
  glBegin(GL_LINE_STRIP);
  for (const Vec2& p : points) glVertex3d(p.x(), p.y(), z);
  glEnd();
}

void draw_disc(const Vec2& centre, double radius, double z) {
  constexpr int kSides = 24;
  glBegin(GL_TRIANGLE_FAN);
  glVertex3d(centre.x(), centre.y(), z);
  for (int i = 0; i <= kSides; ++i) {
    const double a = 2.0 * kPi * i / kSides;
    glVertex3d(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a), z);
  }
  glEnd();
}

void draw_robot(const RobotInScene& robot) {
  const float alpha = robot.ghost ? 0.35f : 1.0f;
  const std::vector<Eigen::Isometry3d> poses =
      robot.model->link_poses(robot.state.root, robot.state.joints);
  for (std::size_t i = 0; i < robot.model->links.size(); ++i) {
    for (const ShapeDescription& shape : drawn_shapes(robot.model->links[i])) {
      glPushMatrix();
      multiply(poses[i] * shape.origin);
      if (robot.body_colour && shape.kind == ShapeDescription::Kind::kBox) {
        colour(*robot.body_colour, alpha);
      } else {
        glColor4f(static_cast<float>(shape.rgba[0]), static_cast<float>(shape.rgba[1]),
                  static_cast<float>(shape.rgba[2]), alpha);
      }
      switch (shape.kind) {
        case ShapeDescription::Kind::kBox:
          draw_box(shape.box_size);
          break;
        case ShapeDescription::Kind::kCylinder:
          draw_cylinder(shape.radius, shape.length, true, alpha);
          break;
        case ShapeDescription::Kind::kSphere:
          draw_sphere(shape.radius);
          break;
        case ShapeDescription::Kind::kMesh:  // drawn_shapes() keeps only meshes that were read
          draw_mesh(*shape.mesh, shape.mesh_scale);
          break;
      }
      glPopMatrix();
    }
  }
}

// Grid lines every metre over the rectangle [low, high], or every 10^k m when a metre grid
// would need more than kMaxGridLines lines along an axis. The lines are counted, not stepped
// by adding the spacing, which would never end where x + 1 == x.
void draw_grid(const Vec2& low, const Vec2& high) {
  constexpr double kMaxGridLines = 400;
  const double extent = std::max(high.x() - low.x(), high.y() - low.y());
  if (!std::isfinite(extent)) return;
  double spacing = 1.0;  // [m]
  while (extent / spacing > kMaxGridLines) spacing *= 10.0;
  glBegin(GL_LINES);
  for (int axis = 0; axis < 2; ++axis) {
    const double first = std::floor(low[axis] / spacing) * spacing;
    const auto lines = static_cast<int>(std::floor((high[axis] - first) / spacing)) + 1;
    for (int i = 0; i < lines; ++i) {
      const double at = first + i * spacing;
      if (axis == 0) {
        glVertex3d(at, low.y(), 0.0);
        glVertex3d(at, high.y(), 0.0);
      } else {
        glVertex3d(low.x(), at, 0.0);
        glVertex3d(high.x(), at, 0.0);
      }
    }
  }
  glEnd();
}

// The ground and everything lying on it, in painter's order, without depth: the grid, the
// axes, the reference, the trails and the carrot with its links to the robots.
void draw_ground_layer(const SceneBackdrop& backdrop, const FrameContent& frame, bool from_above,
                       int ss) {
  const auto line = [ss](double px) { glLineWidth(static_cast<float>(px * ss)); };
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);  // only the ghosts and the text panel blend
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  Vec2 low = frame.carrot.value_or(Vec2::Zero());
  Vec2 high = low;
  for (const Vec2& p : backdrop.reference) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  low -= Vec2(30.0, 30.0);
  high += Vec2(30.0, 30.0);
  if (!from_above) {
    colour(scene_colour::kBackground);
    glBegin(GL_QUADS);
    glVertex3d(low.x(), low.y(), 0.0);
    glVertex3d(high.x(), low.y(), 0.0);
    glVertex3d(high.x(), high.y(), 0.0);
    glVertex3d(low.x(), high.y(), 0.0);
    glEnd();
  }
  colour(scene_colour::kGrid);
  line(1.0);
  draw_grid(low, high);
  line(2.5);
  // The world's axes, a metre long, in RViz's colours: x red, y green.
  colour(scene_colour::kAxisX);
  glBegin(GL_LINES);
  glVertex3d(0, 0, 0);
  glVertex3d(1, 0, 0);
  glEnd();
  colour(scene_colour::kAxisY);
  glBegin(GL_LINES);
  glVertex3d(0, 0, 0);
  glVertex3d(0, 1, 0);
  glEnd();
  colour(scene_colour::kReference);
  line(2.5);
  draw_polyline(backdrop.reference, 0.0);
  for (std::size_t i = 0; i < frame.trails.size(); ++i) {
    const TrailInScene& trail = frame.trails[i];
    colour(trail.colour);
    // Each trail wider than the ones drawn over it, so that where plants drive the same path
    // each one's colour still shows, as a band beside the next.
    line(kTrailPx + kTrailStepPx * static_cast<double>(frame.trails.size() - 1 - i));
    if (trail.dashed) {
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(3 * ss, 0x0F0F);
    }
    draw_polyline(trail.points, 0.0);
    glDisable(GL_LINE_STIPPLE);
  }
  if (frame.carrot) {
    colour(scene_colour::kCarrot);
    line(1.5);
    glBegin(GL_LINES);
    for (const Vec2& r : frame.carrot_from) {
      glVertex3d(r.x(), r.y(), 0.0);
      glVertex3d(frame.carrot->x(), frame.carrot->y(), 0.0);
    }
    glEnd();
    draw_disc(*frame.carrot, 0.035, 0.0);
  }
}

// The robots, lit, with depth; ghosts last, translucent and not hiding what is behind.
void draw_robot_layer(const FrameContent& frame) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat light_direction[] = {0.35f, 0.25f, 1.0f, 0.0f};  // in world coordinates
  const GLfloat ambient[] = {0.45f, 0.45f, 0.45f, 1.0f};
  const GLfloat diffuse[] = {0.6f, 0.6f, 0.6f, 1.0f};
  const GLfloat no_global_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};  // GL's default adds 0.2
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_global_ambient);
  glLightfv(GL_LIGHT0, GL_POSITION, light_direction);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  for (const bool ghosts : {false, true}) {
    glDepthMask(ghosts ? GL_FALSE : GL_TRUE);
    if (ghosts) glEnable(GL_BLEND);
    // Solid robots that nearly coincide (engines a millimetre apart, tilted a little apart)
    // would mix their colours in patches where their faces cross. Each solid robot is drawn
    // kSolidLiftM above the one before it, so that the one drawn last covers the others; from
    // above, the lift does not show.
    double lift = 0.0;  // [m]
    for (const RobotInScene& robot : frame.robots) {
      if (robot.ghost != ghosts) continue;
      glPushMatrix();
      glTranslated(0.0, 0.0, lift);
      draw_robot(robot);
      glPopMatrix();
      if (!ghosts) lift += kSolidLiftM;
    }
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
}

// Each plant's chassis (its box visuals) outlined in its colour over the robots, the first
// drawn widest: where the plants' robots coincide (engines that agree within millimetres), the
// one drawn last hides the others' bodies, but each colour still shows around it as a band.
// Drawn only where two or more plants' robots are solid.
void draw_robot_outlines(const FrameContent& frame, int ss) {
  std::vector<const RobotInScene*> solid;
  for (const RobotInScene& robot : frame.robots) {
    if (!robot.ghost && robot.body_colour) solid.push_back(&robot);
  }
  if (solid.size() < 2) return;
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  for (std::size_t k = 0; k < solid.size(); ++k) {
    const RobotInScene& robot = *solid[k];
    colour(*robot.body_colour);
    glLineWidth(static_cast<float>(kOutlineStepPx * static_cast<double>(solid.size() - k) * ss));
    const std::vector<Eigen::Isometry3d> poses =
        robot.model->link_poses(robot.state.root, robot.state.joints);
    for (std::size_t i = 0; i < robot.model->links.size(); ++i) {
      for (const ShapeDescription& shape : drawn_shapes(robot.model->links[i])) {
        if (shape.kind != ShapeDescription::Kind::kBox) continue;
        glPushMatrix();
        multiply(poses[i] * shape.origin);
        draw_box(shape.box_size);
        glPopMatrix();
      }
    }
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

// The world axes' names beside their tips, in their colours, where they fall in the scene.
void draw_axis_labels(Image& image, const Camera& camera, const PanelLayout& layout, Font& font) {
  const int px = layout.font_px;
  for (const auto& [name, tip, shade] :
       {std::tuple{"x", Eigen::Vector3d(kAxisLabelAt, 0.0, 0.0), scene_colour::kAxisX},
        std::tuple{"y", Eigen::Vector3d(0.0, kAxisLabelAt, 0.0), scene_colour::kAxisY}}) {
    const Eigen::Vector2d at = camera.project(tip);
    // Centred on the point, and only where the whole label is in the scene.
    const int x = static_cast<int>(std::lround(at.x())) - font.width(name, px) / 2;
    const int baseline = static_cast<int>(std::lround(at.y())) + px / 3;
    if (x < 0 || x + px > image.width || baseline - px < 0 || baseline > layout.scene_height) {
      continue;
    }
    font.draw(image, x, baseline, px, name, shade);
  }
}

// The overview in its corner of the scene (`scene`: x, y from the bottom of the frame, width and
// height [px at the output's scale]): cleared to the ground, the whole path and the robots,
// the ground the main view shows as a dark rectangle, and a dark border.
void draw_overview(const SceneBackdrop& backdrop, const FrameContent& frame,
                   const SceneOverview& overview, const std::pair<Vec2, Vec2>& shown,
                   const std::array<int, 4>& scene, int ss) {
  const int width = overview.camera.width;
  const int height = overview.camera.height;
  const int left = (scene[0] + overview.x) * ss;
  const int bottom = (scene[1] + scene[3] - overview.y - height) * ss;
  glEnable(GL_SCISSOR_TEST);
  glViewport(left, bottom, width * ss, height * ss);
  glScissor(left, bottom, width * ss, height * ss);
  const Eigen::Vector3f& ground = scene_colour::kBackground;
  glClearColor(ground.x(), ground.y(), ground.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load(GL_PROJECTION, overview.camera.projection);
  load(GL_MODELVIEW, overview.camera.view);
  draw_ground_layer(backdrop, frame, true, ss);
  draw_robot_layer(frame);
  colour(scene_colour::kText);
  glLineWidth(static_cast<float>(1.5 * ss));
  glBegin(GL_LINE_LOOP);
  glVertex3d(shown.first.x(), shown.first.y(), 0.0);
  glVertex3d(shown.second.x(), shown.first.y(), 0.0);
  glVertex3d(shown.second.x(), shown.second.y(), 0.0);
  glVertex3d(shown.first.x(), shown.second.y(), 0.0);
  glEnd();
  // The border, just inside the inset, in its own clip coordinates.
  load(GL_PROJECTION, Eigen::Matrix4d::Identity());
  load(GL_MODELVIEW, Eigen::Matrix4d::Identity());
  glLineWidth(static_cast<float>(2.0 * ss));
  constexpr double kEdge = 0.995;
  glBegin(GL_LINE_LOOP);
  glVertex3d(-kEdge, -kEdge, 0.0);
  glVertex3d(kEdge, -kEdge, 0.0);
  glVertex3d(kEdge, kEdge, 0.0);
  glVertex3d(-kEdge, kEdge, 0.0);
  glEnd();
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace

// The OSMesa context and the buffer it draws into.
class SceneRenderer::Context {
 public:
  Context(int width, int height)
      : width_(width), height_(height), buffer_(std::size_t{4} * width * height) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
    make_current();
  }
  ~Context() { OSMesaDestroyContext(context_); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  void make_current() {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw std::runtime_error("OSMesa: cannot make the off-screen GL context current");
    }
  }
  const std::vector<std::uint8_t>& buffer() const { return buffer_; }  // RGBA, rows bottom-up

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;
  OSMesaContext context_ = nullptr;
};

SceneRenderer::SceneRenderer(int width, int height, int supersample)
    : context_(std::make_unique<Context>(width * supersample, height * supersample)),
      width_(width),
      height_(height),
      supersample_(supersample) {}

SceneRenderer::~SceneRenderer() = default;

Image SceneRenderer::render(const SceneBackdrop& backdrop, const FrameContent& frame,
                            const Camera& camera, const SceneOverview* overview) {
  context_->make_current();
  const int ss = supersample_;
  // The scene above the text panel; GL counts rows from the bottom.
  const PanelLayout layout = panel_layout(frame, height_);
  const int panel_height = height_ - layout.scene_height;
  glViewport(0, panel_height * ss, width_ * ss, layout.scene_height * ss);
  // Looking straight down, the ground fills the view: clearing to its colour draws it. A
  // perspective view clears to the sky and draws the ground as a quad.
  const bool from_above = camera.projection(3, 3) == 1.0;  // orthographic
  const Eigen::Vector3f clear =
      from_above ? scene_colour::kBackground : Eigen::Vector3f(0.82f, 0.88f, 0.94f);
  glClearColor(clear.x(), clear.y(), clear.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load(GL_PROJECTION, camera.projection);
  load(GL_MODELVIEW, camera.view);
  draw_ground_layer(backdrop, frame, from_above, ss);
  draw_robot_layer(frame);
  draw_robot_outlines(frame, ss);
  if (overview) {
    draw_overview(backdrop, frame, *overview, ground_shown(camera),
                  {0, panel_height, width_, layout.scene_height}, ss);
  }
  glFinish();
  Image image = downsample();
  if (!frame.time_text.empty()) {
    if (!font_) font_ = std::make_unique<Font>(find_font());
    std::optional<double> pixels_per_metre;
    if (from_above) {
      pixels_per_metre = (camera.project({1.0, 0.0, 0.0}) - camera.project({0.0, 0.0, 0.0})).norm();
    }
    draw_panel(image, frame, layout, *font_, pixels_per_metre);
    if (from_above) draw_axis_labels(image, camera, layout, *font_);
  }
  return image;
}

Image SceneRenderer::downsample() const {
  const int ss = supersample_;
  // Average each ss x ss block, turning the bottom-up RGBA buffer into top-down RGB. Rows are
  // summed into one accumulator row, so every sample is read once, in memory order.
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgb.resize(std::size_t{3} * width_ * height_);
  const std::uint8_t* buffer = context_->buffer().data();
  const std::size_t full_width = static_cast<std::size_t>(width_) * ss;
  if (ss == 2) {
    // The default, on the drawing thread's critical path: each byte the rounded mean of its
    // four samples, (sum + 2) / 4 as in the general loop below, in a loop the compiler
    // vectorises (the general one took a third of a frame's time).
    for (int y = 0; y < height_; ++y) {
      const std::uint8_t* lower =
          buffer + std::size_t{8} * static_cast<std::size_t>(height_ - 1 - y) * full_width;
      const std::uint8_t* upper = lower + 4 * full_width;
      std::uint8_t* out = &image.rgb[std::size_t{3} * y * width_];
      for (int x = 0; x < width_; ++x, lower += 8, upper += 8, out += 3) {
        for (int c = 0; c < 3; ++c) {
          out[c] = static_cast<std::uint8_t>(
              (lower[c] + lower[4 + c] + upper[c] + upper[4 + c] + 2) >> 2);
        }
      }
    }
    return image;
  }
  const int samples = ss * ss;
  std::vector<int> sums(std::size_t{3} * width_);
  // The rounded average of every possible block sum, so the loop below does no division.
  static thread_local std::vector<std::uint8_t> average;
  if (average.size() != 255u * samples + 1) {
    average.resize(255u * samples + 1);
    for (std::size_t sum = 0; sum < average.size(); ++sum) {
      average[sum] = static_cast<std::uint8_t>((sum + samples / 2) / samples);
    }
  }
  const std::uint8_t* rounded_mean = average.data();  // not the thread-local in the loop
  for (int y = 0; y < height_; ++y) {
    std::fill(sums.begin(), sums.end(), 0);
    const std::size_t first_row = static_cast<std::size_t>(height_ - 1 - y) * ss;
    for (int dy = 0; dy < ss; ++dy) {
      const std::uint8_t* sample = buffer + 4 * (first_row + dy) * full_width;
      int* sum = sums.data();
      for (int x = 0; x < width_; ++x, sum += 3) {
        for (int dx = 0; dx < ss; ++dx, sample += 4) {
          sum[0] += sample[0];
          sum[1] += sample[1];
          sum[2] += sample[2];
        }
      }
    }
    std::uint8_t* out = &image.rgb[std::size_t{3} * y * width_];
    for (std::size_t i = 0; i < sums.size(); ++i) {
      out[i] = rounded_mean[static_cast<std::size_t>(sums[i])];
    }
  }
  return image;
}

}  // namespace wmr
