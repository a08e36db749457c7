#pragma once
// What the render loop needs from a scene: its meshes loaded (files through io, built-in shapes
// generated), one renderer instance per mesh entry, and the world bounds of the figure over the
// whole clip (for the automatic camera, the ground and the shadow, so neither jitters between
// frames nor depends on which frames are rendered).
#include <vector>

#include "geometry/mesh.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::cli {

struct Stage {
  std::vector<geometry::Mesh> meshes;
  std::vector<render::Instance> instances;
  geometry::Bounds bounds;  // world, over every frame of the clip
};

// Throws scene::SceneError, located at the mesh entry, when a mesh file fails to load.
Stage buildStage(const scene::Scene& scene);

// The link poses at time t (the scene's animation sampled, then forward kinematics).
void poseAt(const scene::Scene& scene, double t, std::vector<double>& q, std::vector<Eigen::Isometry3d>& X_WL);

geometry::Camera cameraFor(const scene::Scene& scene, const Stage& stage, int width, int height);

}  // namespace articula::cli
