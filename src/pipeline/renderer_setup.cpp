#include "pipeline/renderer_setup.hpp"

#include <algorithm>

#include "geometry/frame_setup.hpp"

namespace articula::pipeline {

render::Renderer makeRenderer(const scene::Scene& scene, const Stage& stage, const render::Settings& settings) {
  render::Renderer renderer(settings);
  setUpForStage(renderer, scene, stage);
  return renderer;
}

void setUpForStage(render::Renderer& renderer, const scene::Scene& scene, const Stage& stage) {
  for (const geometry::Mesh& m : stage.meshes) renderer.addMesh(m);
  renderer.setInstances(stage.instances);
  renderer.setStageBounds(stage.bounds);
  if (renderer.settings().showFrames) {
    renderer.setJointAxes(jointAxes(scene.figure));
    renderer.setFrameLengths(frameLengths(scene.figure, stage));
  }
}

std::vector<render::JointAxis> jointAxes(const kinematics::Figure& figure) {
  std::vector<render::JointAxis> axes;
  for (int l = 0; l < figure.linkCount(); ++l) {
    if (figure.jointIndex(l) < 0) continue;
    const auto& joint = figure.joint(l);
    const Eigen::Isometry3d X_LJ = joint.X_JL.inverse();
    axes.push_back({l, X_LJ.translation(), X_LJ.linear() * joint.axis});
  }
  return axes;
}

std::vector<double> frameLengths(const kinematics::Figure& figure, const Stage& stage) {
  const auto links = static_cast<std::size_t>(figure.linkCount());
  std::vector<double> size(links, 0.0);
  for (int l = 1; l < figure.linkCount(); ++l) {
    const double toChild = kinematics::linkPlacement(figure.joint(l), 0.0).translation().norm();
    double& parent = size[static_cast<std::size_t>(figure.parent(l))];
    parent = std::max(parent, toChild);
  }
  for (const render::Instance& instance : stage.instances) {
    const geometry::Bounds b_L = geometry::transformedBounds(
        geometry::bounds(stage.meshes[static_cast<std::size_t>(instance.mesh)]), instance.attachment.X_LM);
    if (b_L.empty()) continue;
    double& link = size[static_cast<std::size_t>(instance.attachment.link)];
    link = std::max(link, b_L.size().maxCoeff());
  }
  const double longest = stage.bounds.empty() ? 0.0 : 0.2 * 0.5 * stage.bounds.size().norm();
  std::vector<double> lengths(links, 0.0);
  for (std::size_t l = 0; l < links; ++l) {
    double length = kFrameFraction * size[l];
    if (longest > 0) length = std::min(length, longest);
    if (length == 0 && l > 0) length = lengths[static_cast<std::size_t>(figure.parent(static_cast<int>(l)))];
    lengths[l] = length;
  }
  return lengths;
}

}  // namespace articula::pipeline
