#pragma once
// One mesh file shown on its own, as `articula preview` does: scaled to about 1 m, standing on
// the ground at the turntable's axis (world z), and viewed while it turns about that axis.
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "geometry/mesh.hpp"
#include "image/image.hpp"
#include "render/renderer.hpp"

namespace articula::pipeline {

struct Turntable {
  std::size_t triangles = 0;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      // bounding box as loaded (metres), zero if empty
  Eigen::Affine3d X_LM = Eigen::Affine3d::Identity();  // centred on z, standing on z = 0, largest side 1
  geometry::Bounds bounds;  // of the placed mesh under any turn about z (a unit cube if empty)
  std::vector<Eigen::Vector3d> support;  // the placed mesh's geometry::supportPoints (X_LM applied)
};

// Where the mesh stands on the turntable.
Turntable placeOnTurntable(const geometry::Mesh& mesh);

// Draws the mesh (a Renderer::addMesh index) turned by view / views of a full turn about z, with
// the automatic camera's view (geometry::frameView) framing the mesh in all `views` turns, so every
// view is framed alike (square images: use a renderer with width == height).
void drawTurntableView(render::Renderer& renderer, int mesh, const Turntable& turntable, int view, int views,
                       image::Image& image);

}  // namespace articula::pipeline
