#pragma once

#include <vector>

#include "model/robot_description.hpp"

namespace wmr {

/// The shapes the frames draw for a link: its visual primitives; and where a visual is a mesh,
/// which the frames do not draw yet, the link's collision shapes in that visual's colour, so
/// that a robot described by meshes (TurtleBot3) is seen in the shape its physics has.
inline std::vector<ShapeDescription> drawn_shapes(const LinkDescription& link) {
  std::vector<ShapeDescription> shapes;
  const ShapeDescription* mesh = nullptr;
  for (const ShapeDescription& shape : link.visuals) {
    if (shape.kind == ShapeDescription::Kind::kMesh) {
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
