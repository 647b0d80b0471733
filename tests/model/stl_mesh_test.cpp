// STL meshes, binary and ASCII, as the frames read them for a URDF's visuals.
#include "model/stl_mesh.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "test_support.hpp"

namespace wmr {
namespace {

// The twelve triangles of the cube [-h, h]^3, each counter-clockwise seen from outside.
std::vector<std::array<Eigen::Vector3f, 3>> cube(float h) {
  std::vector<std::array<Eigen::Vector3f, 3>> triangles;
  for (int axis = 0; axis < 3; ++axis) {
    for (const float side : {-1.0f, 1.0f}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto corner = [&](float a, float b) {
        Eigen::Vector3f p;
        p[axis] = side * h;
        p[u] = a * h;
        p[v] = b * h;
        return p;
      };
      // (u, v, axis) is right-handed, so u then v turns counter-clockwise about +axis.
      std::array<Eigen::Vector3f, 4> quad{corner(-1, -1), corner(1, -1), corner(1, 1),
                                          corner(-1, 1)};
      if (side < 0) std::swap(quad[1], quad[3]);
      triangles.push_back({quad[0], quad[1], quad[2]});
      triangles.push_back({quad[0], quad[2], quad[3]});
    }
  }
  return triangles;
}

std::string binary_stl(const std::vector<std::array<Eigen::Vector3f, 3>>& triangles) {
  std::string bytes(80, ' ');
  const auto count = static_cast<std::uint32_t>(triangles.size());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    const std::array<float, 12> values{0,        0,        0,        t[0].x(), t[0].y(), t[0].z(),
                                       t[1].x(), t[1].y(), t[1].z(), t[2].x(), t[2].y(), t[2].z()};
    bytes.append(reinterpret_cast<const char*>(values.data()), sizeof values);
    bytes.append(2, '\0');
  }
  return bytes;
}

std::string ascii_stl(const std::vector<std::array<Eigen::Vector3f, 3>>& triangles) {
  std::string text = "solid cube\n";
  for (const auto& t : triangles) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (const Eigen::Vector3f& p : t) {
      text += "      vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
              std::to_string(p.z()) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid cube\n";
}

// Both forms give the cube back: 12 triangles within [-h, h], every normal unit and pointing
// away from the centre (worked out from the corners: the files' normals are zero here).
TEST(StlMesh, ReadsACubeInBothForms) {
  for (const bool binary : {true, false}) {
    const TriangleMesh mesh = binary ? parse_stl(binary_stl(cube(0.5f)), "cube.stl")
                                     : parse_stl(ascii_stl(cube(0.5f)), "cube.stl");
    ASSERT_EQ(mesh.normals.size(), 12u) << binary;
    ASSERT_EQ(mesh.corners.size(), 36u);
    for (std::size_t i = 0; i < 12; ++i) {
      const Eigen::Vector3f centroid =
          (mesh.corners[3 * i] + mesh.corners[3 * i + 1] + mesh.corners[3 * i + 2]) / 3.0f;
      EXPECT_NEAR(mesh.normals[i].norm(), 1.0f, 1e-6f);
      EXPECT_NEAR(mesh.normals[i].dot(centroid.normalized()),
                  centroid.cwiseAbs().maxCoeff() / centroid.norm(), 1e-5f)
          << i;
    }
    for (const Eigen::Vector3f& p : mesh.corners) EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 0.5f, 1e-6f);
  }
}

std::string error_of_stl(const std::string& bytes) {
  try {
    parse_stl(bytes, "m.stl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StlMesh, RefusesWhatIsNotAnStl) {
  EXPECT_EQ(error_of_stl("hello"),
            "m.stl: neither a binary STL (its size does not match its triangle count) nor an "
            "ASCII one (it does not start with \"solid\")");
  EXPECT_EQ(error_of_stl("solid x\nendsolid x\n"), "m.stl: no triangles: not an STL file");
  EXPECT_EQ(error_of_stl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 1 2\n"),
            "m.stl:4: a vertex needs three numbers");
  EXPECT_EQ(error_of_stl("solid x\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\n"),
            "m.stl:3: a vertex needs three finite numbers");
  EXPECT_EQ(error_of_stl("solid x\nvertex 0 0 0\nvertex 1 0 0\n"),
            "m.stl: a facet with fewer than three vertices");
  std::string infinite = binary_stl(cube(1.0f));
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(&infinite[84 + 12], &inf, sizeof inf);
  EXPECT_EQ(error_of_stl(infinite), "m.stl: a corner that is not a finite number");
}

}  // namespace
}  // namespace wmr
