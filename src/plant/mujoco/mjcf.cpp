#include "plant/mujoco/mjcf.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <vector>

#include "core/format.hpp"

namespace wmr {

std::string xml_attribute_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          // A raw tab or newline in an attribute would be normalised to a space on reading.
          out += "&#" + std::to_string(static_cast<int>(c)) + ";";
        } else {
          out += c;
        }
    }
  }
  return out;
}

namespace {

// Writes MJCF elements into one text; numbers in their shortest exact form, so that the
// model holds exactly the URDF's values and the same robot gives the same bytes.
class MjcfWriter {
 public:
  std::string& text() { return text_; }

  void numbers(std::initializer_list<double> values) {
    bool first = true;
    for (const double v : values) {
      if (!first) text_ += ' ';
      append_number(text_, v);
      first = false;
    }
  }

  // ` name="v1 v2 ..."`
  void attribute(std::string_view name, std::initializer_list<double> values) {
    text_ += ' ';
    text_ += name;
    text_ += "=\"";
    numbers(values);
    text_ += '"';
  }

  // ` name="text"`, escaped
  void attribute(std::string_view name, std::string_view value) {
    text_ += ' ';
    text_ += name;
    text_ += "=\"";
    text_ += xml_attribute_escape(value);
    text_ += '"';
  }

  void placement(const Eigen::Isometry3d& pose) {
    const Eigen::Vector3d p = pose.translation();
    const Eigen::Quaterniond q(pose.linear());
    attribute("pos", {p.x(), p.y(), p.z()});
    attribute("quat", {q.w(), q.x(), q.y(), q.z()});
  }

 private:
  std::string text_;
};

// Which collision rows a contact has: sliding only, unless the torsional or rolling friction
// the physics settings ask for needs the extra rows (MuJoCo's condim 4 and 6).
int contact_dimension(const PhysicsParams& physics) {
  if (physics.rolling_friction > 0.0) return 6;
  if (physics.spinning_friction > 0.0) return 4;
  return 3;
}

void write_inertial(MjcfWriter& w, const LinkDescription& link) {
  // The URDF's inertia is about the COM in the inertial frame; MuJoCo takes it in the body's.
  const Eigen::Matrix3d rotation = link.inertial_origin.linear();
  const Eigen::Matrix3d inertia = rotation * link.inertia * rotation.transpose();
  const Eigen::Vector3d com = link.inertial_origin.translation();
  w.text() += "<inertial";
  w.attribute("pos", {com.x(), com.y(), com.z()});
  w.attribute("mass", {link.mass});
  w.attribute("fullinertia", {inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1),
                              inertia(0, 2), inertia(1, 2)});
  w.text() += "/>\n";
}

// How a robot geom touches the ground.
enum class GeomContact {
  kFrictional,  // MuJoCo's own friction, with the rows the physics settings ask for
  kGliding,     // normal force only: MujocoEngine applies the Coulomb drag (kGlidingCondim)
};

void write_geom(MjcfWriter& w, const ShapeDescription& shape, double sliding, GeomContact contact,
                const PhysicsParams& physics) {
  w.text() += "<geom";
  switch (shape.kind) {
    case ShapeDescription::Kind::kBox:
      w.attribute("type", "box");
      w.attribute("size",
                  {0.5 * shape.box_size.x(), 0.5 * shape.box_size.y(), 0.5 * shape.box_size.z()});
      break;
    case ShapeDescription::Kind::kCylinder:
      w.attribute("type", "cylinder");
      w.attribute("size", {shape.radius, 0.5 * shape.length});
      break;
    case ShapeDescription::Kind::kSphere:
      w.attribute("type", "sphere");
      w.attribute("size", {shape.radius});
      break;
    case ShapeDescription::Kind::kMesh:  // visuals only: the loader keeps no collision mesh
      throw std::logic_error("a collision mesh reached the MJCF writer");
  }
  w.placement(shape.origin);
  // A gliding geom keeps its coefficient, which MuJoCo ignores at condim 1, for the engine's
  // drag to read.
  w.attribute("friction", {sliding, physics.spinning_friction, physics.rolling_friction});
  if (contact == GeomContact::kGliding) w.attribute("condim", {double(kGlidingCondim)});
  w.text() += "/>\n";
}

struct BodyContext {
  const RobotDescription& robot;
  const PhysicsParams& physics;
  std::array<MotorLaw, 2> laws;                    // of the left and the right drive wheel
  std::vector<std::vector<std::size_t>> children;  // link indices, per link
  std::size_t left_link = 0;
  std::size_t right_link = 0;
  std::vector<bool> welded;  // per link: joined to the chassis by fixed joints only
};

// A drive wheel's URDF damping and friction are left to its motor's speed loop, as the
// Bullet plant leaves them (docs/your-robot.md): a real drive's speed loop makes up for them.
// Its dry friction is the motor law's rolling resistance (`law`), as in the Bullet plant.
void write_joint(MjcfWriter& w, const JointDescription& joint, const MotorLaw* law) {
  if (joint.type == JointDescription::Type::kFixed) return;  // a body without joints is welded
  w.text() += "<joint";
  w.attribute("name", joint.name);
  w.attribute("type", "hinge");
  w.attribute("axis", {joint.axis.x(), joint.axis.y(), joint.axis.z()});
  w.attribute("damping", {law ? 0.0 : joint.damping});
  w.attribute("frictionloss", {law ? law->friction_torque : joint.friction});
  // The motor's rotor, reflected through its gear (MotorParams::reflected_inertia).
  w.attribute("armature", {law ? law->reflected_inertia : 0.0});
  w.text() += "/>\n";
}

void write_body(MjcfWriter& w, const BodyContext& context, std::size_t link_index) {
  const LinkDescription& link = context.robot.links[link_index];
  w.text() += "<body";
  w.attribute("name", link.name);
  if (link_index == 0) {
    // The root stands at the origin; MujocoPlant::reset places the free joint.
    w.text() += ">\n<freejoint/>\n";
  } else {
    w.placement(context.robot.joints[link_index - 1].origin);
    w.text() += ">\n";
    const MotorLaw* law = link_index == context.left_link    ? &context.laws[0]
                          : link_index == context.right_link ? &context.laws[1]
                                                             : nullptr;
    write_joint(w, context.robot.joints[link_index - 1], law);
  }
  write_inertial(w, link);
  // The drive wheels and the chassis take the wheel friction, every other link the caster's,
  // as in the Bullet plant.
  const bool drive_or_chassis =
      link_index == 0 || link_index == context.left_link || link_index == context.right_link;
  const double sliding =
      drive_or_chassis ? context.physics.friction : context.physics.caster_friction;
  // A link welded to the chassis (a fixed caster, a skid) can only slide. MuJoCo's convex
  // contact model lifts a contact that slides for good: the dual cone asks for a separating
  // acceleration of about friction x the tangential reference acceleration, and ros2_control's
  // diffbot hopped on its fixed casters (in contact 60 % of its steps, 3.9 N each instead of
  // the 1.8 N they bear at rest), so that its wheels slid. Such a contact keeps MuJoCo's normal
  // force and takes Coulomb's drag from the engine instead (docs/physics-mujoco.md).
  const GeomContact contact = !drive_or_chassis && context.welded[link_index]
                                  ? GeomContact::kGliding
                                  : GeomContact::kFrictional;
  for (const ShapeDescription& shape : link.collisions) {
    write_geom(w, shape, sliding, contact, context.physics);
  }
  for (const std::size_t child : context.children[link_index]) write_body(w, context, child);
  w.text() += "</body>\n";
}

void write_options(MjcfWriter& w, const PhysicsParams& physics, const MujocoParams& mujoco) {
  // Angles in radians, and only the URDF's inertials: never inertia guessed from the geoms.
  w.text() += "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n<option";
  w.attribute("timestep", {mujoco.timestep});
  w.attribute("gravity", {0.0, 0.0, -physics.gravity});
  w.attribute("integrator", mujoco.integrator == MujocoIntegrator::kEuler ? "Euler" : "implicit");
  w.attribute("cone", mujoco.cone == MujocoCone::kPyramidal ? "pyramidal" : "elliptic");
  w.attribute("impratio", {mujoco.impratio});
  w.attribute("noslip_iterations", {static_cast<double>(mujoco.noslip_iterations)});
  w.text() += "/>\n<default>\n<geom";
  // Robot geoms touch the ground (conaffinity 1) but never each other (conaffinity 0).
  w.attribute("contype", {1.0});
  w.attribute("conaffinity", {0.0});
  w.attribute("condim", {static_cast<double>(contact_dimension(physics))});
  w.attribute("solref", {mujoco.contact_time_constant(), mujoco.contact_dampratio});
  // The same impedance at every depth: MuJoCo's width and shape then do not matter.
  w.attribute("solimp", {mujoco.contact_impedance, mujoco.contact_impedance, 0.001});
  w.text() += "/>\n</default>\n";
}

// The left wheel's motor first. The force range is the law's at rest; the plant moves it with
// the wheel's speed where the law has a torque-speed line.
void write_actuators(MjcfWriter& w, const RobotDescription& robot,
                     const std::array<MotorLaw, 2>& laws) {
  w.text() += "<actuator>\n";
  for (const std::size_t wheel : {0U, 1U}) {
    const JointDescription& joint =
        robot.joints[wheel == 0 ? robot.drive.left_joint : robot.drive.right_joint];
    const TorqueRange range = laws[wheel].range(0.0);  // [N m]
    w.text() += "<velocity";
    w.attribute("name", joint.name);
    w.attribute("joint", joint.name);
    w.attribute("kv", {laws[wheel].servo_gain});
    w.attribute("ctrllimited", "false");
    w.attribute("forcelimited", "true");
    w.attribute("forcerange", {range.lower, range.upper});
    w.text() += "/>\n";
  }
  w.text() += "</actuator>\n";
}

}  // namespace

std::string robot_mjcf(const RobotDescription& robot, const PhysicsParams& physics,
                       const MujocoParams& mujoco) {
  BodyContext context{robot,
                      physics,
                      motor_laws(robot, physics),
                      std::vector<std::vector<std::size_t>>(robot.links.size()),
                      0,
                      0,
                      std::vector<bool>(robot.links.size(), true)};
  for (std::size_t i = 1; i < robot.links.size(); ++i) {
    context.children[robot.parent_of(i)].push_back(i);
  }
  context.left_link = *robot.link_index(robot.joints[robot.drive.left_joint].child);
  context.right_link = *robot.link_index(robot.joints[robot.drive.right_joint].child);
  // Parents come before their children in robot.links.
  for (std::size_t i = 1; i < robot.links.size(); ++i) {
    context.welded[i] = robot.joints[i - 1].type == JointDescription::Type::kFixed &&
                        context.welded[robot.parent_of(i)];
  }

  MjcfWriter w;
  w.text() += "<mujoco";
  w.attribute("model", robot.name);
  w.text() += ">\n";
  write_options(w, physics, mujoco);
  w.text() += "<worldbody>\n<geom";
  // The ground: its friction is 0 and its condim the least, so that each contact takes the
  // robot geom's (MuJoCo uses the larger of the two geoms' values).
  w.attribute("type", "plane");
  w.attribute("size", {0.0, 0.0, 1.0});
  w.attribute("condim", {double(kGlidingCondim)});
  w.attribute("contype", {0.0});
  w.attribute("conaffinity", {1.0});
  w.attribute("friction", {0.0, 0.0, 0.0});
  w.text() += "/>\n";
  write_body(w, context, 0);
  w.text() += "</worldbody>\n";
  write_actuators(w, robot, context.laws);
  w.text() += "</mujoco>\n";
  return std::move(w.text());
}

}  // namespace wmr
