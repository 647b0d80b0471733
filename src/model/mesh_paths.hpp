#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wmr {

/// Where the mesh a URDF names as `uri` lies, or an empty path where it is nowhere to be found:
/// - `package://NAME/REST`: REST in the package NAME, which is a folder NAME in one of
///   `package_path`'s folders, or one of them called NAME, or else a folder NAME that holds
///   the URDF (`NAME/urdf/robot.urdf` beside `NAME/meshes/`, a description package's layout);
/// - `file://PATH`: PATH;
/// - a path: as it is if absolute, else from `base_dir`, the URDF's folder.
std::filesystem::path find_mesh(const std::string& uri, const std::filesystem::path& base_dir,
                                const std::vector<std::filesystem::path>& package_path);

/// Folders in a colon-separated list (ROS_PACKAGE_PATH's form), empty entries left out.
std::vector<std::filesystem::path> split_search_path(const std::string& folders);

}  // namespace wmr
