#include "model/mesh_paths.hpp"

#include <cstdlib>

#include "model/robot_description.hpp"

namespace wmr {

namespace {

bool is_file(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::filesystem::path in_package(const std::string& package, const std::filesystem::path& rest,
                                 const std::filesystem::path& base_dir,
                                 const std::vector<std::filesystem::path>& package_path) {
  for (const std::filesystem::path& folder : package_path) {
    if (is_file(folder / package / rest)) return folder / package / rest;
    if (folder.filename() == package && is_file(folder / rest)) return folder / rest;
  }
  std::error_code ec;
  const std::filesystem::path start = std::filesystem::absolute(base_dir, ec);
  for (std::filesystem::path folder = ec ? base_dir : start; !folder.empty();
       folder = folder.parent_path()) {
    if (folder.filename() == package && is_file(folder / rest)) return folder / rest;
    if (folder == folder.parent_path()) break;
  }
  return {};
}

}  // namespace

std::filesystem::path find_mesh(const std::string& uri, const std::filesystem::path& base_dir,
                                const std::vector<std::filesystem::path>& package_path) {
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (uri.starts_with(kPackage)) {
    const std::string path = uri.substr(kPackage.size());
    const std::size_t slash = path.find('/');
    if (slash == std::string::npos || slash == 0) return {};
    return in_package(path.substr(0, slash), path.substr(slash + 1), base_dir, package_path);
  }
  std::filesystem::path path = uri.starts_with(kFile) ? uri.substr(kFile.size()) : uri;
  if (path.is_relative()) path = base_dir / path;
  return is_file(path) ? path : std::filesystem::path{};
}

std::vector<std::filesystem::path> split_search_path(const std::string& folders) {
  std::vector<std::filesystem::path> out;
  std::size_t start = 0;
  while (start <= folders.size()) {
    const std::size_t end = std::min(folders.find(':', start), folders.size());
    if (end > start) out.emplace_back(folders.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::vector<std::filesystem::path> ros_package_path() {
  const char* value = std::getenv("ROS_PACKAGE_PATH");
  return value ? split_search_path(value) : std::vector<std::filesystem::path>{};
}

}  // namespace wmr
