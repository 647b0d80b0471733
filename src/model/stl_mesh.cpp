#include "model/stl_mesh.hpp"

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"

namespace wmr {

namespace {

constexpr std::size_t kBinaryHeader = 84;    // 80 bytes of text, then the triangle count
constexpr std::size_t kBinaryTriangle = 50;  // normal, three corners (float32 x 3 each), 2 bytes
// Far beyond any part in any unit (1e9 mm is 1000 km), and far from float's overflow.
constexpr float kLargestStlCoordinate = 1e9f;

[[noreturn]] void refuse(const std::string& name, const std::string& problem) {
  throw InputError(shown(name, 200) + ": " + problem);
}

// Adds a triangle, its normal worked out from its corners (files' normals are often zero).
void add_triangle(TriangleMesh& mesh, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                  const Eigen::Vector3f& c, const std::string& name) {
  for (const Eigen::Vector3f* corner : {&a, &b, &c}) {
    if (!corner->allFinite()) refuse(name, "a corner that is not a finite number");
    if (corner->cwiseAbs().maxCoeff() > kLargestStlCoordinate) {
      refuse(name, "a corner farther than 1e9 units from the origin");
    }
  }
  if (mesh.normals.size() >= kMaxStlTriangles) {
    refuse(name, "more than " + std::to_string(kMaxStlTriangles) + " triangles");
  }
  const Eigen::Vector3f cross = (b - a).cross(c - a);
  const float length = cross.norm();
  mesh.normals.push_back(length > 0.0f ? Eigen::Vector3f(cross / length)
                                       : Eigen::Vector3f::UnitZ());
  mesh.corners.insert(mesh.corners.end(), {a, b, c});
}

float float_at(std::string_view bytes, std::size_t offset) {
  float value = 0.0f;
  std::memcpy(&value, bytes.data() + offset, sizeof value);  // STL is little-endian, as x86
  return value;
}

TriangleMesh parse_binary(std::string_view bytes, std::size_t count, const std::string& name) {
  TriangleMesh mesh;
  mesh.corners.reserve(3 * count);
  mesh.normals.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t at = kBinaryHeader + i * kBinaryTriangle + 12;  // past the file's normal
    const auto corner = [&](std::size_t k) {
      return Eigen::Vector3f(float_at(bytes, at + 12 * k), float_at(bytes, at + 12 * k + 4),
                             float_at(bytes, at + 12 * k + 8));
    };
    add_triangle(mesh, corner(0), corner(1), corner(2), name);
  }
  return mesh;
}

// "vertex x y z" lines, three to a facet; every other line is structure wmr does not need.
TriangleMesh parse_ascii(std::string_view text, const std::string& name) {
  TriangleMesh mesh;
  std::vector<Eigen::Vector3f> pending;
  std::size_t line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = std::min(text.find('\n'), text.size());
    std::string_view line = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) continue;
    line.remove_prefix(first);
    if (!line.starts_with("vertex")) continue;
    line.remove_prefix(6);
    Eigen::Vector3f corner;
    for (int axis = 0; axis < 3; ++axis) {
      const std::size_t start = line.find_first_not_of(" \t");
      if (start == std::string_view::npos) {
        refuse(name + ":" + std::to_string(line_number), "a vertex needs three numbers");
      }
      line.remove_prefix(start);
      double value = 0.0;
      const auto [past, error] = std::from_chars(line.data(), line.data() + line.size(), value);
      if (error != std::errc() || !std::isfinite(value)) {
        refuse(name + ":" + std::to_string(line_number), "a vertex needs three finite numbers");
      }
      corner[axis] = static_cast<float>(value);
      line.remove_prefix(static_cast<std::size_t>(past - line.data()));
    }
    pending.push_back(corner);
    if (pending.size() == 3) {
      add_triangle(mesh, pending[0], pending[1], pending[2], name);
      pending.clear();
    }
  }
  if (!pending.empty()) refuse(name, "a facet with fewer than three vertices");
  if (mesh.normals.empty()) refuse(name, "no triangles: not an STL file");
  return mesh;
}

}  // namespace

TriangleMesh parse_stl(std::string_view bytes, const std::string& name) {
  if (bytes.size() >= kBinaryHeader) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    if (bytes.size() == kBinaryHeader + kBinaryTriangle * std::size_t{count}) {
      if (count > kMaxStlTriangles) {
        refuse(name, "more than " + std::to_string(kMaxStlTriangles) + " triangles");
      }
      return parse_binary(bytes, count, name);
    }
  }
  if (!bytes.starts_with("solid")) {
    refuse(name,
           "neither a binary STL (its size does not match its triangle count) nor an "
           "ASCII one (it does not start with \"solid\")");
  }
  return parse_ascii(bytes, name);
}

TriangleMesh read_stl(const std::filesystem::path& file) {
  return parse_stl(read_text_file(file, kMaxStlBytes), file.string());
}

}  // namespace wmr
