#include "pipeline/stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "geometry/frame_setup.hpp"
#include "geometry/framing.hpp"
#include "io/mesh_loader.hpp"
#include "kinematics/figure.hpp"

namespace articula::pipeline {
namespace {

// A frame whose time is this close below a cut (seconds) already belongs to the new shot: frame
// times are computed, cut times given.
constexpr double kShotTimeTolerance = 1e-9;

}  // namespace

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

int spreadFrame(int i, int count, int frames) {
  if (count <= 1) return 0;
  return static_cast<int>(std::lround(static_cast<double>(i) * (frames - 1) / (count - 1)));
}

std::string Ignored::what() const {
  std::string text = "not drawn: ";
  for (std::size_t i = 0; i < features.size(); ++i) text += (i > 0 ? ", " : "") + features[i];
  return text;
}

Stage buildStage(const scene::Scene& scene) {
  Stage stage;
  io::MeshCache cache(io::MeshOptions{.folders = scene.readableFolders});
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

  // Bounds over every frame of the clip: the corners of each mesh's box, posed. The framing
  // points over at most kFramingFrames of them: each mesh's support points, posed, unless neither
  // the mesh nor the root has moved since the last framed frame (a sweep moves one joint at a
  // time: this halves the points of an arm's, and their memory).
  std::vector<geometry::Bounds> local;
  std::vector<std::vector<Eigen::Vector3d>> support;
  for (const geometry::Mesh& m : stage.meshes) {
    local.push_back(geometry::bounds(m));
    support.push_back(geometry::supportPoints(m));
  }
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  const int frames = scene.frameCount();
  const int framed = std::min(frames, kFramingFrames);
  const int bounded = std::min(frames, kBoundsFrames);
  int nextFramed = 0;   // the index among the framed frames of the next one to reach
  int nextBounded = 0;  // the same among the bounded frames
  std::size_t perFrame = stage.instances.empty() ? static_cast<std::size_t>(scene.figure.linkCount()) : 0;
  for (const render::Instance& instance : stage.instances) perFrame += support[static_cast<std::size_t>(instance.mesh)].size();
  stage.framingPoints.reserve(perFrame * static_cast<std::size_t>(framed));
  stage.rootRelativeFramingPoints.reserve(perFrame * static_cast<std::size_t>(framed));
  // Where each instance (or, without meshes, each link) and the root were last framed.
  std::vector<Eigen::Matrix4d> lastFramed(std::max(stage.instances.size(), static_cast<std::size_t>(scene.figure.linkCount())),
                                          Eigen::Matrix4d::Zero());
  Eigen::Vector3d lastRoot = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::size_t nextShot = 0;  // the index in scene.shotStarts of the next cut
  stage.shots = {Stage::Shot{scene.timing.start, 0}};
  constexpr int kNone = std::numeric_limits<int>::max();
  while (nextBounded < bounded || nextFramed < framed) {
    // The next frame that is bounded or framed, in frame order (every frame of a clip up to
    // kBoundsFrames long).
    const int boundedFrame = nextBounded < bounded ? spreadFrame(nextBounded, bounded, frames) : kNone;
    const int framedFrame = nextFramed < framed ? spreadFrame(nextFramed, framed, frames) : kNone;
    const int f = std::min(boundedFrame, framedFrame);
    if (boundedFrame == f) ++nextBounded;
    bool framing = framedFrame == f;
    if (framing) ++nextFramed;
    const double t = scene.frameTime(f);
    poseAt(scene, t, q, X_WL);
    bool cut = false;  // this is the first frame of a new shot that is reached: framed whole
    while (nextShot < scene.shotStarts.size() && t >= scene.shotStarts[nextShot] - kShotTimeTolerance) {
      if (!cut) stage.shots.push_back({scene.shotStarts[nextShot], stage.framingPoints.size()});
      cut = true;
      ++nextShot;
    }
    if (cut) {
      framing = true;
      std::fill(lastFramed.begin(), lastFramed.end(), Eigen::Matrix4d::Zero());
      lastRoot = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    const Eigen::Vector3d p_WR = X_WL.front().translation();
    const bool rootMoved = p_WR != lastRoot;
    // Whether the i-th instance or link, now at X_WM, is framed on this frame.
    const auto framedNow = [&](std::size_t i, const Eigen::Matrix4d& X_WM) {
      if (!framing || (!rootMoved && X_WM == lastFramed[i])) return false;
      lastFramed[i] = X_WM;
      return true;
    };
    const auto frame = [&](const Eigen::Vector3d& p_W) {
      stage.framingPoints.push_back(p_W);
      stage.rootRelativeFramingPoints.push_back(p_W - p_WR);
    };
    for (std::size_t i = 0; i < stage.instances.size(); ++i) {
      const geometry::MeshAttachment& attachment = stage.instances[i].attachment;
      const Eigen::Affine3d X_WM = X_WL[static_cast<std::size_t>(attachment.link)] * attachment.X_LM;
      const auto mesh = static_cast<std::size_t>(stage.instances[i].mesh);
      stage.bounds.extend(geometry::transformedBounds(local[mesh], X_WM));
      if (framedNow(i, X_WM.matrix()))
        for (const Eigen::Vector3d& p_M : support[mesh]) frame(X_WM * p_M);
    }
    if (stage.instances.empty()) {  // a figure without meshes: frame its link origins
      for (std::size_t l = 0; l < X_WL.size(); ++l) {
        stage.bounds.extend(X_WL[l].translation());
        if (framedNow(l, X_WL[l].matrix())) frame(X_WL[l].translation());
      }
    }
    if (framing) lastRoot = p_WR;
  }
  if (stage.bounds.empty()) stage.bounds.extend(Eigen::Vector3d::Zero());
  return stage;
}


void frameOnePose(Stage& stage, std::span<const Eigen::Isometry3d> X_WL) {
  stage.framingPoints.clear();
  stage.rootRelativeFramingPoints.clear();
  stage.shots = {Stage::Shot{}};
  const Eigen::Vector3d p_WR = X_WL.front().translation();
  const auto frame = [&](const Eigen::Vector3d& p_W) {
    stage.framingPoints.push_back(p_W);
    stage.rootRelativeFramingPoints.push_back(p_W - p_WR);
  };
  std::vector<std::vector<Eigen::Vector3d>> support;
  for (const geometry::Mesh& m : stage.meshes) support.push_back(geometry::supportPoints(m));
  for (const render::Instance& instance : stage.instances) {
    const Eigen::Affine3d X_WM = X_WL[static_cast<std::size_t>(instance.attachment.link)] * instance.attachment.X_LM;
    for (const Eigen::Vector3d& p_M : support[static_cast<std::size_t>(instance.mesh)]) frame(X_WM * p_M);
  }
  if (stage.instances.empty())
    for (const Eigen::Isometry3d& X : X_WL) frame(X.translation());
}

}  // namespace articula::pipeline
