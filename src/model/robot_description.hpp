#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/stl_mesh.hpp"

namespace wmr {

/// A shape of a link, placed in the link's frame: a primitive, or (visuals only) a mesh file.
struct ShapeDescription {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // link frame to shape frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();        // [m], full edge lengths
  double radius = 0.0;                                       // [m], cylinder and sphere
  double length = 0.0;                                       // [m], cylinder, along its z
  Eigen::Vector4d rgba{0.6, 0.6, 0.6, 1.0};                  // visual colour
  std::string mesh_uri;                                  // the mesh's filename as the URDF has it
  std::filesystem::path mesh_file;                       // where it was found; empty if nowhere
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  // per axis, mesh units to metres
  std::shared_ptr<const TriangleMesh> mesh;              // its triangles, where they were read
};

/// One rigid link: mass properties and shapes, all in the link frame.
struct LinkDescription {
  std::string name;
  int line = 0;       // of its <link> element in the URDF, 0 where unknown
  double mass = 0.0;  // [kg]
  Eigen::Isometry3d inertial_origin = Eigen::Isometry3d::Identity();  // link frame to COM frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();                  // [kg m^2], about the COM
  std::vector<ShapeDescription> visuals;
  std::vector<ShapeDescription> collisions;
};

/// One joint between two links.
struct JointDescription {
  enum class Type { kRevolute, kContinuous, kFixed };
  std::string name;
  Type type = Type::kFixed;
  std::string parent;
  std::string child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent frame to joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  double effort = 0.0;                                       // [N m], 0 when not given
  double max_velocity = 0.0;                                 // [rad/s], 0 when not given
  double damping = 0.0;                                      // [N m s/rad]
  double friction = 0.0;                                     // [N m]
  int line = 0;  // of its <joint> element in the URDF, 0 where unknown
};

/// A link the loader merged into another across a fixed joint: a frame (base_footprint,
/// imu_link) or a part welded to its parent, as Gazebo and MuJoCo merge them.
struct MergedLink {
  std::string name;
  std::string into;   // the link that now carries its mass and shapes
  double mass = 0.0;  // [kg], what it brought
};

/// The two motorised wheels and what the controller needs of them.
struct DriveDescription {
  std::size_t left_joint = 0;  // index into RobotDescription::joints
  std::size_t right_joint = 0;
  double wheel_radius = 0.0;  // r [m], of the wheels' collision shapes
  double track_width = 0.0;   // b [m], distance between the wheel centres
  // R, the midpoint of the wheel axle, in the root link's frame [m].
  Eigen::Vector3d axle_midpoint = Eigen::Vector3d::Zero();
};

/// A robot read from a URDF, with no dependency on a physics engine. Links are ordered so
/// that every parent comes before its children; links[0] is the root (the chassis).
struct RobotDescription {
  std::string name;
  std::filesystem::path source;
  std::vector<LinkDescription> links;
  std::vector<JointDescription> joints;  // joints[i] has links[i + 1] as its child
  DriveDescription drive;
  std::vector<MergedLink> merged;  // in the order of the file's tree
  // What the loader read but does not use, or took a default for, one sentence each; and apart,
  // what the frames cannot draw as described (meshes not found, not read, not STL).
  std::vector<std::string> notes;
  std::vector<std::string> drawing_notes;

  /// Index of the link called `name`, if there is one.
  std::optional<std::size_t> link_index(const std::string& name) const;
  /// Index of the parent link of links[i], for i > 0.
  std::size_t parent_of(std::size_t link) const;
  /// Pose of links[i] in the root frame with every joint at zero.
  Eigen::Isometry3d rest_pose(std::size_t link) const;
  /// Pose of every link in the world, for the root at `root` and the joints at `angles` [rad]
  /// (one per joint; empty means all zero).
  std::vector<Eigen::Isometry3d> link_poses(const Eigen::Isometry3d& root,
                                            const std::vector<double>& angles) const;
  double total_mass() const;
};

/// Limits of the URDF loader, far above any real robot's, so that a hostile file is refused
/// with a message instead of exhausting the stack: XML element nesting (TinyXML recurses per
/// level), links, and levels of the link tree (the loader recurses per level; and MuJoCo's
/// XML parser, which reads a level of the tree as a nested <body>, stops at 96 levels).
inline constexpr std::size_t kMaxXmlDepth = 64;
inline constexpr std::size_t kMaxUrdfLinks = 1000;
inline constexpr std::size_t kMaxUrdfTreeDepth = 90;

/// The names of the two driven wheel joints; where neither is given, the two wheels are
/// found by their place (find_drive_joints in model/drive_joints.hpp).
struct DriveJointNames {
  std::optional<std::string> left;
  std::optional<std::string> right;
};

/// How a URDF is read besides its text.
struct UrdfOptions {
  DriveJointNames drive;
  // Folders where `package://NAME/...` meshes are looked for, as ROS_PACKAGE_PATH's: a
  // package is the folder NAME in one of them, or one of them called NAME.
  std::vector<std::filesystem::path> package_path;
  // The folder relative mesh paths start from; load_robot_description takes the file's.
  std::filesystem::path base_dir;
};

/// Reads a URDF file into a RobotDescription and checks it can be driven as a differential
/// drive: a tree of revolute, continuous and fixed joints; every link joined by a fixed joint
/// merged into its parent, so that the root becomes the chassis; positive masses and
/// inertias; two wheel joints on the chassis turning about its y axis, with round collision
/// shapes of one radius. Throws InputError naming the file, the line and the element.
RobotDescription load_robot_description(const std::filesystem::path& urdf_file,
                                        UrdfOptions options = {});

/// The same for URDF text in memory; `display_name` names it in messages.
RobotDescription parse_robot_description(const std::string& urdf_text,
                                         const std::string& display_name,
                                         const UrdfOptions& options = {});

/// The package path of the environment: ROS_PACKAGE_PATH's folders, in order.
std::vector<std::filesystem::path> ros_package_path();

}  // namespace wmr
