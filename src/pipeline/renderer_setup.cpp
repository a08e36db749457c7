#include "pipeline/renderer_setup.hpp"

namespace articula::pipeline {

render::Renderer makeRenderer(const scene::Scene& scene, const Stage& stage, const render::Settings& settings) {
  render::Renderer renderer(settings);
  for (const geometry::Mesh& m : stage.meshes) renderer.addMesh(m);
  renderer.setInstances(stage.instances);
  renderer.setStageBounds(stage.bounds);
  if (settings.showFrames) renderer.setJointAxes(jointAxes(scene.figure));
  return renderer;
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

}  // namespace articula::pipeline
