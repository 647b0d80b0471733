#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

namespace wmr {

/// Triangles of a visual mesh, in the mesh file's units, for the frames to draw.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> corners;  // three per triangle, counter-clockwise from outside
  std::vector<Eigen::Vector3f> normals;  // one per triangle, unit (from the corners)
};

/// The most bytes and triangles of a mesh wmr reads: a detailed robot part is a few hundred
/// thousand triangles (TurtleBot3's base: about 100,000).
inline constexpr std::uintmax_t kMaxStlBytes = std::uintmax_t{128} << 20;
inline constexpr std::size_t kMaxStlTriangles = 2'000'000;

/// Reads an STL file, binary or ASCII (binary when its size is 84 + 50 n bytes for the n its
/// header gives). Throws InputError naming the file for a malformed one, a coordinate that is
/// not finite, or more than kMaxStlTriangles triangles.
TriangleMesh read_stl(const std::filesystem::path& file);

/// The same for the bytes of an STL file; `name` names it in messages.
TriangleMesh parse_stl(std::string_view bytes, const std::string& name);

}  // namespace wmr
