#pragma once

#include <vector>

#include "model/robot_description.hpp"

namespace wmr {

/// The shapes the frames draw for a link: its visual primitives and the meshes that were read;
/// and where a visual's mesh was not found or not read, the link's collision shapes in that
/// visual's colour, so that a robot described by meshes (TurtleBot3) is seen all the same, in
/// the shape its physics has.
inline std::vector<ShapeDescription> drawn_shapes(const LinkDescription& link) {
  std::vector<ShapeDescription> shapes;
  const ShapeDescription* mesh = nullptr;
  for (const ShapeDescription& shape : link.visuals) {
    if (shape.kind == ShapeDescription::Kind::kMesh && !shape.mesh) {
      if (!mesh) mesh = &shape;
    } else {
      shapes.push_back(shape);
    }
  }
  if (mesh) {
    for (ShapeDescription shape : link.collisions) {
      shape.rgba = mesh->rgba;
      shapes.push_back(std::move(shape));
    }
  }
  return shapes;
}

}  // namespace wmr
