#include "pipeline/stage.hpp"

#include "common/error.hpp"
#include "geometry/frame_setup.hpp"
#include "io/mesh_loader.hpp"
#include "kinematics/figure.hpp"

namespace articula::pipeline {

void poseAt(const scene::Scene& scene, double t, std::vector<double>& q, std::vector<Eigen::Isometry3d>& X_WL) {
  q.resize(static_cast<std::size_t>(scene.figure.dof()));
  X_WL.resize(static_cast<std::size_t>(scene.figure.linkCount()), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  scene.sample(t, q, X_WR);
  kinematics::forwardKinematics(scene.figure, X_WR, q, X_WL);
}

void poseWithJoints(const scene::Scene& scene, double t, std::span<const double> q,
                    std::vector<Eigen::Isometry3d>& X_WL) {
  std::vector<double> animated(static_cast<std::size_t>(scene.figure.dof()));
  X_WL.resize(static_cast<std::size_t>(scene.figure.linkCount()), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  scene.sample(t, animated, X_WR);
  std::vector<double> given(q.begin(), q.end());
  kinematics::applyMimics(scene.figure, given);
  kinematics::forwardKinematics(scene.figure, X_WR, given, X_WL);
}

std::string Ignored::what() const {
  std::string text = "not drawn: ";
  for (std::size_t i = 0; i < features.size(); ++i) text += (i > 0 ? ", " : "") + features[i];
  return text;
}

Stage buildStage(const scene::Scene& scene) {
  Stage stage;
  io::MeshCache cache(io::MeshOptions{.textureFolders = scene.readableFolders});
  std::map<std::filesystem::path, int> fileMesh;
  for (const scene::MeshSpec& spec : scene.meshes) {
    int index = -1;
    switch (spec.kind) {
      case scene::MeshSpec::Kind::File: {
        const auto it = fileMesh.find(spec.file);
        if (it != fileMesh.end()) {
          index = it->second;
          break;
        }
        try {
          stage.meshes.push_back(cache.load(spec.file));
        } catch (const InputError& e) {
          std::vector<scene::Diagnostic> d{{spec.where, std::string("cannot load mesh: ") + e.what(), {}}};
          throw scene::SceneError(std::move(d));
        }
        index = static_cast<int>(stage.meshes.size()) - 1;
        fileMesh.emplace(spec.file, index);
        if (!stage.meshes.back().ignored.empty()) stage.ignored.push_back({spec.file, stage.meshes.back().ignored});
        break;
      }
      case scene::MeshSpec::Kind::Box: stage.meshes.push_back(geometry::makeBox(spec.size)); break;
      case scene::MeshSpec::Kind::Cylinder: stage.meshes.push_back(geometry::makeCylinder(spec.radius, spec.length)); break;
      case scene::MeshSpec::Kind::Sphere: stage.meshes.push_back(geometry::makeSphere(spec.radius)); break;
      case scene::MeshSpec::Kind::Capsule: stage.meshes.push_back(geometry::makeCapsule(spec.radius, spec.length)); break;
    }
    if (index < 0) index = static_cast<int>(stage.meshes.size()) - 1;
    stage.instances.push_back({.mesh = index, .attachment = spec.attachment});
  }

  // Bounds over every frame of the clip: the corners of each mesh's box, posed.
  std::vector<geometry::Bounds> local;
  for (const geometry::Mesh& m : stage.meshes) local.push_back(geometry::bounds(m));
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  const int frames = scene.frameCount();
  for (int f = 0; f < frames; ++f) {
    poseAt(scene, scene.frameTime(f), q, X_WL);
    for (const render::Instance& instance : stage.instances) {
      const geometry::MeshAttachment& attachment = instance.attachment;
      const Eigen::Affine3d X_WM = X_WL[static_cast<std::size_t>(attachment.link)] * attachment.X_LM;
      stage.bounds.extend(geometry::transformedBounds(local[static_cast<std::size_t>(instance.mesh)], X_WM));
    }
    if (stage.instances.empty())  // a figure without meshes: frame its link origins
      for (const Eigen::Isometry3d& X : X_WL) stage.bounds.extend(X.translation());
  }
  if (stage.bounds.empty()) stage.bounds.extend(Eigen::Vector3d::Zero());
  return stage;
}


}  // namespace articula::pipeline
