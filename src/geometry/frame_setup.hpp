#pragma once
// The per-frame framing math that needs no GL: near and far planes around the stage, the key
// light's shadow frustum, where the shadow can fall on the ground, the ground's size, grid and
// colours. The renderer uploads the result; tests check it without a context.
#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "geometry/camera.hpp"
#include "geometry/mesh.hpp"

namespace articula::geometry {

// The eight corners of the box b; bit 0 of the index picks max.x, bit 1 max.y, bit 2 max.z.
std::array<Eigen::Vector3d, 8> corners(const Bounds& b);

// The world bounds of the box b_M (in a mesh's frame M) placed by X_WM: the box around its eight
// transformed corners (conservative for a rotated box). Empty bounds stay empty.
Bounds transformedBounds(const Bounds& b_M, const Eigen::Affine3d& X_WM);

// What lights the bare ground (linear RGB): the radiances of the key and fill lights and of the
// sky, and the albedos of the ground and its grid lines.
struct GroundLighting {
  Eigen::Vector3f keyRadiance = Eigen::Vector3f::Ones();
  Eigen::Vector3f fillRadiance = Eigen::Vector3f::Zero();
  Eigen::Vector3f skyAmbient = Eigen::Vector3f::Zero();
  Eigen::Vector3f groundAlbedo = Eigen::Vector3f::Constant(0.5f);
  Eigen::Vector3f gridLineAlbedo = Eigen::Vector3f::Constant(0.25f);
};

struct FrameOptions {
  double aspect = 1;      // width / height of the image
  bool ground = true;     // a ground is drawn, so near and far must enclose it too
  int shadowMapSize = 1;  // texels along a side of the key light's square shadow map
  GroundLighting lighting;
  // What casts the shadow this frame (the posed figure's box), if it is known: the shadow's
  // footprint on the ground, where the ground looks up the shadow map, is then that box's rather
  // than the whole stage's. The shadow map itself stays fitted to the stage, so that its texels
  // do not move from frame to frame.
  std::optional<Bounds> casters;
};

// Everything per frame that does not depend on the instances: camera, lights, shadow frustum,
// ground. World frame, metres.
struct FrameSetup {
  Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();  // world -> camera clip space
  double nearDistance = 0, farDistance = 1;  // of the near and far planes from the camera
  Eigen::Vector3d cameraPosition = Eigen::Vector3d::Zero(),
                  viewDirection = -Eigen::Vector3d::UnitZ();
  bool orthographic = false;
  // Unit vectors from the scene towards the lights.
  Eigen::Vector3d keyDirection = Eigen::Vector3d::UnitZ(), fillDirection = Eigen::Vector3d::UnitZ();
  Eigen::Matrix4d shadowTexture = Eigen::Matrix4d::Identity();  // world -> [0,1]^3
  Eigen::Matrix4d shadowClip = Eigen::Matrix4d::Identity();     // world -> light clip space
  double shadowNormalOffset = 0;                                // metres, 1.5 shadow-map texels
  // Final sRGB colours of the ground (see ground.frag).
  Eigen::Vector3f groundLit = Eigen::Vector3f::Zero(), groundShadowed = Eigen::Vector3f::Zero(),
                  lineLit = Eigen::Vector3f::Zero(), lineShadowed = Eigen::Vector3f::Zero();
  Eigen::Vector3d ground = Eigen::Vector3d::Zero();  // centre x, y and height z
  double groundHalfSize = 1, gridStep = 0.1;
  // Where on the ground the shadow can fall: corner + [0,1] edgeA + [0,1] edgeB.
  Eigen::Vector3d footprintCorner = Eigen::Vector3d::Zero(), footprintA = Eigen::Vector3d::Zero(),
                  footprintB = Eigen::Vector3d::Zero();
  // Distances from the ground's centre over which the grid and the ground fade out (start, end).
  Eigen::Vector2d gridFade = Eigen::Vector2d(1, 2), groundFade = Eigen::Vector2d(1, 2);
  double stageRadius = 1;  // half the stage's diagonal; sizes the axis triads
};

// The frame setup for a stage (the world bounds to frame and to light; empty bounds stand for a
// one-metre box on the floor at the origin) seen by `camera`. The ground lies at
// z = min(0, stage.min.z), fades out at four times the stage's radius, and has a grid of a "nice"
// step (1, 2 or 5 times a power of ten). Near and far enclose the stage (and the ground, if drawn);
// the key light's orthographic frustum encloses the stage and the ground under it.
FrameSetup setUpFrame(const Bounds& stage, const Camera& camera, const FrameOptions& options);

}  // namespace articula::geometry
