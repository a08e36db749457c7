#pragma once
// What the render loop needs from a scene: its meshes loaded (files through io, built-in shapes
// generated), one renderer instance per mesh entry, and the world bounds of the figure over the
// whole clip (for the automatic camera, the ground and the shadow, so neither jitters between
// frames nor depends on which frames are rendered).
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// What a mesh file holds that is not drawn, for one warning (or, with --strict, an error).
struct Ignored {
  std::filesystem::path file;
  std::vector<std::string> features;  // geometry::Mesh::ignored: "textures (2 materials; ...)"
  std::string what() const;           // "not drawn: 1 camera, 1 light"
  std::string warning() const { return file.string() + ": warning: " + what(); }
};

struct Stage {
  std::vector<geometry::Mesh> meshes;
  std::vector<render::Instance> instances;
  // World, over every frame of the clip (the ground, shadow and lights), or over kBoundsFrames
  // frames evenly spread over a longer clip, both ends included, and the framing frames.
  geometry::Bounds bounds;
  // What the automatic camera frames (world, metres): each instance's geometry::supportPoints
  // posed at every frame of the clip, or at kFramingFrames frames evenly spread over a longer
  // one, both ends included (and each shot's first frame); the link origins instead for a figure without meshes. An instance
  // (a link) that has not moved, with a root that has not either, since the last of those frames
  // is not repeated. In frame order.
  std::vector<Eigen::Vector3d> framingPoints;
  // The same points, in the same order, less the root link's world position (X_WL[0]) at their
  // frame: a figure that travels, as seen by a camera that moves with its root.
  std::vector<Eigen::Vector3d> rootRelativeFramingPoints;
  // The clip's shots (Scene::shotStarts), at least one: from `start` (seconds) the automatic
  // camera frames the points from `firstPoint` to the next shot's. Each shot's first frame is
  // framed whole, whatever the sampling and whether or not the figure moved.
  struct Shot {
    double start = 0;
    std::size_t firstPoint = 0;
  };
  std::vector<Shot> shots{Shot{}};
  // The framing points of shot i (and the same, root-relative).
  std::span<const Eigen::Vector3d> shotPoints(std::size_t i) const { return shotSpan(framingPoints, i); }
  std::span<const Eigen::Vector3d> shotRootRelativePoints(std::size_t i) const {
    return shotSpan(rootRelativeFramingPoints, i);
  }
  // The mesh files that hold features that are not drawn, once each.
  std::vector<Ignored> ignored;

 private:
  std::span<const Eigen::Vector3d> shotSpan(const std::vector<Eigen::Vector3d>& points, std::size_t i) const {
    const std::size_t end = i + 1 < shots.size() ? shots[i + 1].firstPoint : points.size();
    return std::span(points).subspan(shots[i].firstPoint, end - shots[i].firstPoint);
  }
};

// The most frames of a clip that Stage::framingPoints samples.
inline constexpr int kFramingFrames = 300;
// The most frames of a clip that Stage::bounds (and a follow camera's mean root height) sample:
// every frame of a clip up to 55 minutes at 30 fps, so that the bounds of a long clip (up to the
// loader's 10 million frames) cost at most this many poses. A pose reached only between two of
// these frames (at most frames / kBoundsFrames apart) may reach outside the bounds.
inline constexpr int kBoundsFrames = 100000;

// The i-th (0 to count - 1) of count frames spread evenly over frames 0 to frames - 1, both ends
// included: round(i (frames - 1) / (count - 1)), 0 when count is 1; i itself when count == frames.
int spreadFrame(int i, int count, int frames);

// Throws scene::SceneError, located at the mesh entry, when a mesh file fails to load.
Stage buildStage(const scene::Scene& scene);

// A still (`render --time`/`--joints`) frames its own pose, not the clip's: the stage's framing
// points become those of the links posed at X_WL (bounds, ground and shadow stay the clip's).
void frameOnePose(Stage& stage, std::span<const Eigen::Isometry3d> X_WL);

// The link poses at time t (the scene's animation sampled, then forward kinematics). q receives
// the joint variables (radians, metres); both vectors are resized.
void poseAt(const scene::Scene& scene, double t, std::vector<double>& q, std::vector<Eigen::Isometry3d>& X_WL);

// The link poses for the joint variables q (one per joint, radians, metres; a mimic joint's entry
// is ignored: it follows its source) instead of the animation's, with the root where the
// animation has it at time t. X_WL is resized.
void poseWithJoints(const scene::Scene& scene, double t, std::span<const double> q,
                    std::vector<Eigen::Isometry3d>& X_WL);


}  // namespace articula::pipeline
