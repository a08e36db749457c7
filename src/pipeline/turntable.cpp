#include "pipeline/turntable.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "geometry/camera.hpp"
#include "geometry/frame_setup.hpp"
#include "geometry/framing.hpp"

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
  for (const Eigen::Vector3d& p_M : geometry::supportPoints(mesh)) turntable.support.push_back(turntable.X_LM * p_M);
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
  const auto turn = [&](int v) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(2 * std::numbers::pi * v / views, Eigen::Vector3d::UnitZ()));
  };
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < views; ++v)
    for (const Eigen::Vector3d& p : turntable.support) points.push_back(turn(v) * p);
  if (points.empty())  // nothing to draw: frame the unit cube the ground is sized for
    for (const Eigen::Vector3d& c : geometry::corners(turntable.bounds)) points.push_back(c);
  const geometry::Camera camera = geometry::frameView(points, geometry::Camera{}, geometry::kAutomaticAzimuthDegrees,
                                                      geometry::kAutomaticElevationDegrees, 1.0);
  const Eigen::Isometry3d X_WL = turn(view);
  renderer.draw(std::span<const Eigen::Isometry3d>(&X_WL, 1), camera, image);
}

}  // namespace articula::pipeline
