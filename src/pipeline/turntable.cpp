#include "pipeline/turntable.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "geometry/camera.hpp"

namespace articula::pipeline {

Turntable placeOnTurntable(const geometry::Mesh& mesh) {
  Turntable turntable;
  const geometry::Bounds b = geometry::bounds(mesh);
  turntable.triangles = mesh.triangleCount();
  if (b.empty()) {
    turntable.bounds.extend(Eigen::Vector3d(-0.5, -0.5, 0));
    turntable.bounds.extend(Eigen::Vector3d(0.5, 0.5, 1));
    return turntable;
  }
  turntable.size = b.size();
  const double largest = turntable.size.maxCoeff();
  const double scale = largest > 0 ? 1.0 / largest : 1.0;
  const Eigen::Vector3d c = b.center();
  turntable.X_LM = Eigen::Scaling(scale) * Eigen::Translation3d(-c.x(), -c.y(), -b.min.z());
  const double r = 0.5 * scale * std::hypot(turntable.size.x(), turntable.size.y());
  turntable.bounds.extend(Eigen::Vector3d(-r, -r, 0));
  turntable.bounds.extend(Eigen::Vector3d(r, r, std::max(scale * turntable.size.z(), 1e-3)));
  return turntable;
}

void drawTurntableView(render::Renderer& renderer, int mesh, const Turntable& turntable, int view, int views,
                       image::Image& image) {
  // The mesh stands on link 0, which the turntable turns.
  renderer.setInstances({{.mesh = mesh, .attachment = {.link = 0, .X_LM = turntable.X_LM, .color = std::nullopt, .defaultColor = std::nullopt}}});
  renderer.setStageBounds(turntable.bounds);
  const geometry::Camera camera = geometry::frameBounds(turntable.bounds, 1.0);
  const double angle = 2 * std::numbers::pi * view / views;
  const Eigen::Isometry3d X_WL(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
  renderer.draw(std::span<const Eigen::Isometry3d>(&X_WL, 1), camera, image);
}

}  // namespace articula::pipeline
