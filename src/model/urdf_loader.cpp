#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"
#include "core/utf8.hpp"
#include "model/deep_stack.hpp"
#include "model/drive_joints.hpp"
#include "model/fixed_links.hpp"
#include "model/mesh_paths.hpp"
#include "model/robot_description.hpp"
#include "model/urdf_parse.hpp"
#include "model/urdf_xml.hpp"
#include "model/xml_depth.hpp"

namespace wmr {

namespace {

// A mesh's scale turns its units into metres: 1e-3 for millimetres, 1 for metres.
constexpr double kSmallestMeshScale = 1e-6;
constexpr double kLargestMeshScale = 1e3;
// All the triangles the frames hold for one robot's meshes (each file read once).
constexpr std::size_t kMaxRobotTriangles = 4'000'000;

// URDF files of real robots are small; a larger one is a mistake.
constexpr std::uintmax_t kMaxUrdfBytes = 8u << 20;

// urdfdom reports its errors through console_bridge's global handler. While a file is parsed
// the handler is swapped for one that keeps the first error, so the message can be reported
// on one line instead of being printed; the lock keeps concurrent loads apart.
class ConsoleCapture final : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) {
      first_error_ = text;
    }
  }
  const std::string& first_error() const { return first_error_; }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::string first_error_;
};

class Checker {
 public:
  Checker(const std::string& file, const ElementLines& lines)
      : file_(shown(file, 200)), lines_(lines) {}

  [[noreturn]] void fail(const std::string& kind, const std::string& name,
                         const std::string& problem) const {
    std::string message = file_;
    if (const int line = lines_.line(kind, name)) message += ":" + std::to_string(line);
    throw InputError(message + ": " + kind + " \"" + shown(name) + "\": " + problem);
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file_ + ": " + problem);
  }
  int line(const std::string& kind, const std::string& name) const {
    return lines_.line(kind, name);
  }

 private:
  std::string file_;
  const ElementLines& lines_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

ShapeDescription to_shape(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                          const std::string& link, const char* role, const Checker& check) {
  if (!geometry) check.fail("link", link, std::string(role) + " has no geometry");
  ShapeDescription shape;
  shape.origin = to_isometry(origin);
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      shape.kind = ShapeDescription::Kind::kBox;
      shape.box_size = {box.dim.x, box.dim.y, box.dim.z};
      if (!(shape.box_size.minCoeff() > 0.0)) {
        check.fail("link", link, std::string(role) + " box sizes must be positive");
      }
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      shape.kind = ShapeDescription::Kind::kCylinder;
      shape.radius = cylinder.radius;
      shape.length = cylinder.length;
      if (!(shape.radius > 0.0 && shape.length > 0.0)) {
        check.fail("link", link,
                   std::string(role) + " cylinder radius and length must be positive");
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      shape.kind = ShapeDescription::Kind::kSphere;
      shape.radius = static_cast<const urdf::Sphere&>(*geometry).radius;
      if (!(shape.radius > 0.0)) {
        check.fail("link", link, std::string(role) + " sphere radius must be positive");
      }
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
      shape.kind = ShapeDescription::Kind::kMesh;
      shape.mesh_uri = mesh.filename;
      shape.mesh_scale = {mesh.scale.x, mesh.scale.y, mesh.scale.z};
      // A negative scale mirrors the mesh (published left and right wheels share one file).
      const Eigen::Vector3d size = shape.mesh_scale.cwiseAbs();
      if (!(size.minCoeff() >= kSmallestMeshScale && size.maxCoeff() <= kLargestMeshScale)) {
        check.fail("link", link,
                   std::string(role) + " mesh scale must be between 1e-6 and 1e3 in size");
      }
      break;
    }
    default:
      check.fail("link", link, std::string(role) + " geometry of an unknown kind");
  }
  return shape;
}

void check_inertia(const LinkDescription& link, const Checker& check) {
  if (!(link.mass > 0.0) || !std::isfinite(link.mass)) {
    check.fail("link", link.name, "mass must be positive, got " + format_number(link.mass));
  }
  if (!link.inertia.allFinite()) {
    check.fail("link", link.name, "inertia must be finite numbers");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(link.inertia);
  const Eigen::Vector3d& moments = solver.eigenvalues();  // ascending
  // Principal moments of a real body are positive and obey the triangle inequality.
  const double tolerance = 1e-9 * moments.cwiseAbs().maxCoeff();
  if (!(moments.minCoeff() > 0.0) || moments(0) + moments(1) < moments(2) - tolerance) {
    check.fail("link", link.name,
               "inertia is not that of a real body (principal moments " +
                   format_number(moments(0)) + ", " + format_number(moments(1)) + ", " +
                   format_number(moments(2)) + ")");
  }
}

// add_subtree() recurses once per level of the tree: refuse a tree deeper than the limit
// first, walking it without recursion.
void check_tree_depth(const urdf::LinkConstSharedPtr& root, const Checker& check) {
  std::vector<std::pair<urdf::LinkConstSharedPtr, std::size_t>> stack{{root, 1}};
  while (!stack.empty()) {
    const auto [link, depth] = stack.back();
    stack.pop_back();
    if (depth > kMaxUrdfTreeDepth) {
      check.fail(
          "link", link->name,
          "the tree of links is deeper than " + std::to_string(kMaxUrdfTreeDepth) + " levels");
    }
    for (const auto& child : link->child_links) stack.emplace_back(child, depth + 1);
  }
}

// A revolute joint whose limits span this much [rad] or more reads as one without limits.
constexpr double kUnlimitedRevoluteRange = 1e6;

// What a joint may say that the plants do not simulate: refused rather than ignored, so that
// no run moves a joint as its description says it cannot move.
void refuse_unsimulated(const urdf::Joint& joint, const Checker& check) {
  if (joint.mimic) {
    check.fail("joint", joint.name,
               "<mimic> is not simulated: the joint would move on its own instead of following \"" +
                   shown(joint.mimic->joint_name) + "\"; remove it, or fix the joint");
  }
  if (joint.type == urdf::Joint::REVOLUTE && joint.limits &&
      !(joint.limits->upper - joint.limits->lower >= kUnlimitedRevoluteRange)) {
    check.fail("joint", joint.name,
               "a revolute joint stops at its limits (" + format_number(joint.limits->lower) +
                   " to " + format_number(joint.limits->upper) +
                   " rad), which the plants do not simulate; make it continuous, or fixed");
  }
}

// urdfdom takes a link that is the child of two joints and keeps one of them as its parent;
// Bullet then builds a robot the file does not describe, and MuJoCo refuses the repeated body.
void refuse_second_parents(const urdf::ModelInterface& model, const Checker& check) {
  std::map<std::string, std::string> parent_joint;  // child link -> the joint it hangs from
  for (const auto& [name, joint] : model.joints_) {
    const auto [first, fresh] = parent_joint.emplace(joint->child_link_name, name);
    if (!fresh) {
      check.fail("joint", name,
                 "its child link \"" + shown(joint->child_link_name) +
                     "\" already hangs from joint \"" + shown(first->second) +
                     "\"; a link has one parent");
    }
  }
}

// Appends `link` and, depth first, everything below it.
void add_subtree(const urdf::LinkConstSharedPtr& link, RobotDescription& robot,
                 const Checker& check) {
  LinkDescription out;
  out.name = link->name;
  out.line = check.line("link", link->name);
  if (link->inertial) {
    out.mass = link->inertial->mass;
    out.inertial_origin = to_isometry(link->inertial->origin);
    const urdf::Inertial& i = *link->inertial;
    out.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    // A link without <inertial>, or with a zero one, is a frame, merged away if it is fixed
    // (merge_fixed_links); one with a mass must be a real body whatever becomes of it.
    if (out.mass != 0.0 || !out.inertia.isZero(0.0)) check_inertia(out, check);
  }
  for (const auto& visual : link->visual_array) {
    ShapeDescription shape =
        to_shape(visual->geometry, visual->origin, link->name, "visual", check);
    if (visual->material) {
      const urdf::Color& c = visual->material->color;
      shape.rgba = {c.r, c.g, c.b, c.a};
    }
    out.visuals.push_back(shape);
  }
  for (const auto& collision : link->collision_array) {
    if (collision->geometry && collision->geometry->type == urdf::Geometry::MESH) {
      robot.notes.push_back("link \"" + shown(link->name) +
                            "\": its collision mesh is not used (the plants collide boxes, "
                            "cylinders and spheres)");
      continue;
    }
    out.collisions.push_back(
        to_shape(collision->geometry, collision->origin, link->name, "collision", check));
  }
  robot.links.push_back(std::move(out));

  for (const auto& joint : link->child_joints) {
    refuse_unsimulated(*joint, check);
    JointDescription j;
    j.name = joint->name;
    j.line = check.line("joint", joint->name);
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
        j.type = JointDescription::Type::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointDescription::Type::kContinuous;
        break;
      case urdf::Joint::FIXED:
        j.type = JointDescription::Type::kFixed;
        break;
      default:
        check.fail("joint", joint->name, "type not supported; use revolute, continuous or fixed");
    }
    j.parent = joint->parent_link_name;
    j.child = joint->child_link_name;
    j.origin = to_isometry(joint->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (j.type != JointDescription::Type::kFixed) {
      if (!(j.axis.norm() > 0.0)) check.fail("joint", j.name, "axis must not be zero");
      j.axis.normalize();
    }
    if (joint->limits) {
      j.effort = joint->limits->effort;
      j.max_velocity = joint->limits->velocity;
    }
    if (joint->dynamics) {
      j.damping = joint->dynamics->damping;
      j.friction = joint->dynamics->friction;
    }
    if (j.effort < 0.0 || j.max_velocity < 0.0 || j.damping < 0.0 || j.friction < 0.0) {
      check.fail("joint", j.name, "limits and dynamics must not be negative");
    }
    robot.joints.push_back(j);
    const auto child =
        std::find_if(link->child_links.begin(), link->child_links.end(),
                     [&](const auto& l) { return l->name == joint->child_link_name; });
    add_subtree(*child, robot, check);
  }
}

// Every link that moves must be a body: a frame link (no <inertial>) can only be merged.
void check_bodies(const RobotDescription& robot, const Checker& check) {
  for (const LinkDescription& link : robot.links) check_inertia(link, check);
}

bool is_stl(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".stl";
}

// Each visual mesh found and read, or noted as missing or unreadable: the frames then draw the
// link's collision shapes instead. A visual is only drawn, so no mesh stops a run.
void find_meshes(RobotDescription& robot, const UrdfOptions& options) {
  std::size_t missing = 0;
  std::string first_missing;
  std::map<std::filesystem::path, std::shared_ptr<const TriangleMesh>> read;
  std::size_t triangles = 0;
  for (LinkDescription& link : robot.links) {
    for (ShapeDescription& shape : link.visuals) {
      if (shape.kind != ShapeDescription::Kind::kMesh) continue;
      shape.mesh_file = find_mesh(shape.mesh_uri, options.base_dir, options.package_path);
      if (shape.mesh_file.empty()) {
        if (missing++ == 0) first_missing = shape.mesh_uri;
      } else if (!is_stl(shape.mesh_file)) {
        robot.drawing_notes.push_back(
            "link \"" + shown(link.name) + "\": its mesh " + shown(shape.mesh_uri) +
            " is not STL, which is all the frames draw; they draw the link's "
            "collision shapes instead");
      } else {
        // Each file is read once, and one that failed is not tried (or noted) again.
        std::error_code ec;
        const std::filesystem::path canonical =
            std::filesystem::weakly_canonical(shape.mesh_file, ec);
        const auto [known, fresh] = read.try_emplace(ec ? shape.mesh_file : canonical);
        if (fresh) {
          try {
            auto mesh = std::make_shared<const TriangleMesh>(read_stl(shape.mesh_file));
            if (triangles + mesh->normals.size() > kMaxRobotTriangles) {
              throw InputError(shown(shape.mesh_file.string(), 200) +
                               ": the robot's meshes hold more than " +
                               std::to_string(kMaxRobotTriangles) + " triangles");
            }
            triangles += mesh->normals.size();
            known->second = std::move(mesh);
          } catch (const InputError& e) {
            robot.drawing_notes.push_back(std::string("a visual mesh could not be read (") +
                                          e.what() +
                                          "); frames draw the link's collision shapes instead");
          }
        }
        shape.mesh = known->second;
      }
    }
  }
  if (missing > 0) {
    robot.drawing_notes.push_back(
        std::to_string(missing) + " visual mesh" + (missing == 1 ? "" : "es") +
        " not found (the first: " + shown(first_missing) +
        "); frames draw those links' collision shapes (robot.mesh_path or ROS_PACKAGE_PATH "
        "says where packages are)");
  }
}

}  // namespace

std::size_t urdf_parse_stack_bytes(std::string_view urdf_text) {
  const auto tags = static_cast<std::size_t>(std::count(urdf_text.begin(), urdf_text.end(), '<'));
  const std::size_t levels = std::min(tags, urdf_text.size() / 3 + 1);
  return kUrdfStackBase + levels * kUrdfStackPerLevel;
}

RobotDescription parse_urdf_on_this_thread(const std::string& urdf_text,
                                           const std::string& display_name,
                                           const UrdfOptions& options) {
  const ElementLines lines = checked_xml(urdf_text, display_name);
  const Checker check(display_name, lines);
  if (lines.links() > kMaxUrdfLinks) {
    check.fail("more than " + std::to_string(kMaxUrdfLinks) + " links (" +
               std::to_string(lines.links()) + ")");
  }

  urdf::ModelInterfaceSharedPtr model;
  {
    ConsoleCapture capture;
    model = urdf::parseURDF(urdf_text);
    if (!model) {
      check.fail("URDF error: " + (capture.first_error().empty() ? std::string("not a valid URDF")
                                                                 : capture.first_error()));
    }
  }
  if (!model->getRoot()) check.fail("URDF error: no root link");
  refuse_second_parents(*model, check);

  check_tree_depth(model->getRoot(), check);
  RobotDescription robot;
  robot.name = model->getName();
  robot.source = display_name;
  add_subtree(model->getRoot(), robot, check);
  merge_fixed_links(robot);
  check_bodies(robot, check);
  describe_drive(robot, options.drive);
  find_meshes(robot, options);
  return robot;
}

RobotDescription parse_urdf_on_deep_stack(const std::string& urdf_text,
                                          const std::string& display_name,
                                          const UrdfOptions& options) {
  std::optional<RobotDescription> robot;
  try {
    run_with_stack(urdf_parse_stack_bytes(urdf_text),
                   [&] { robot = parse_urdf_on_this_thread(urdf_text, display_name, options); });
  } catch (const StackUnavailable& e) {
    throw InputError(shown(display_name, 200) +
                     ": no room for the stack its parse may need: " + e.what());
  }
  return std::move(*robot);
}

RobotDescription parse_robot_description(const std::string& urdf_text,
                                         const std::string& display_name,
                                         const UrdfOptions& options) {
  const std::string name = shown(display_name, 200);
  const auto line_at = [&](std::size_t offset) {
    return std::to_string(line_of(urdf_text, offset));
  };
  // TinyXML 2.6 trusts UTF-8 lead bytes and skips the bytes they announce, so a truncated
  // sequence at the end makes it read past the text (found by fuzzing). Check the text first.
  if (const auto bad = first_invalid_utf8(urdf_text)) {
    throw InputError(name + ":" + line_at(*bad) + ": " + not_utf8_text(urdf_text, *bad));
  }
  if (urdf_text.find('\0') != std::string::npos) {
    throw InputError(name + ": binary data (a NUL byte), not a URDF");
  }
  // TinyXML skips U+FEFF, U+FFFE and U+FFFF where it skips white space, and reads them as
  // letters elsewhere; no URDF needs them past a byte-order mark at the start, and without
  // them the nesting scan reads the text as TinyXML does, whatever encoding it declares.
  const std::size_t start = urdf_text.starts_with("\xef\xbb\xbf") ? 3 : 0;
  for (const auto& [bytes, character] :
       {std::pair{"\xef\xbb\xbf", "U+FEFF"}, std::pair{"\xef\xbf\xbe", "U+FFFE"},
        std::pair{"\xef\xbf\xbf", "U+FFFF"}}) {
    if (const std::size_t at = urdf_text.find(bytes, start); at != std::string::npos) {
      throw InputError(name + ":" + line_at(at) + ": " + character +
                       " past the start of the text (TinyXML misreads it)");
    }
  }
  if (const auto line = line_nested_deeper_than(urdf_text, kMaxXmlDepth)) {
    throw nested_too_deep(name, static_cast<long>(*line));
  }
  return parse_urdf_on_deep_stack(urdf_text, display_name, options);
}

RobotDescription load_robot_description(const std::filesystem::path& urdf_file,
                                        UrdfOptions options) {
  if (options.base_dir.empty()) options.base_dir = urdf_file.parent_path();
  return parse_robot_description(read_text_file(urdf_file, kMaxUrdfBytes), urdf_file.string(),
                                 options);
}

}  // namespace wmr
