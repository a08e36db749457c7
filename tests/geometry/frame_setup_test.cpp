// The per-frame framing math (no GL): near and far around the stage, the key light's frustum
// around every posed corner, the shadow's footprint on the ground, the ground's placement, grid
// and colours, for perspective and orthographic cameras.
#include "geometry/frame_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/framing.hpp"

namespace articula::geometry {
namespace {

constexpr double kAspect = 4.0 / 3.0;

// A stage that is not centred on the origin and reaches 0.1 m below the floor.
Bounds offsetStage() {
  Bounds b;
  b.extend(Eigen::Vector3d(-0.3, -1.2, -0.1));
  b.extend(Eigen::Vector3d(1.5, 0.4, 1.1));
  return b;
}

FrameOptions options(bool ground = true) {
  FrameOptions o;
  o.aspect = kAspect;
  o.ground = ground;
  o.shadowMapSize = 1024;
  return o;
}

// The automatic camera's view of the stage's corners.
Camera framed(const Bounds& stage, Camera::Projection projection = Camera::Projection::Perspective) {
  Camera lens;
  lens.projection = projection;
  return frameView(corners(stage), lens, kAutomaticAzimuthDegrees, kAutomaticElevationDegrees, kAspect);
}

// The four corners of the ground square.
std::array<Eigen::Vector3d, 4> groundCorners(const FrameSetup& f) {
  std::array<Eigen::Vector3d, 4> c;
  for (int i = 0; i < 4; ++i)
    c[static_cast<std::size_t>(i)] =
        f.ground + f.groundHalfSize * Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, 0);
  return c;
}

// p_W in normalised device coordinates (x, y, z each in [-1, 1] when inside the view volume).
Eigen::Vector3d toDevice(const Eigen::Matrix4d& projection, const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip = projection * p_W.homogeneous();
  EXPECT_GT(clip.w(), 0) << "in front of the camera: " << p_W.transpose();
  return clip.head<3>() / clip.w();
}

// Between the near and far planes: in eye space and after the projection.
void expectDepthInside(const FrameSetup& f, const Camera& camera, const Eigen::Vector3d& p_W) {
  const double depth = -(viewMatrix(camera) * p_W.homogeneous()).z();
  EXPECT_GE(depth, f.nearDistance) << p_W.transpose();
  EXPECT_LE(depth, f.farDistance) << p_W.transpose();
  const double z = toDevice(f.viewProjection, p_W).z();
  EXPECT_GE(z, -1) << "beyond the near plane: " << p_W.transpose();
  EXPECT_LE(z, 1) << "beyond the far plane: " << p_W.transpose();
}

TEST(FrameSetup, CornersNumberTheirAxesByBits) {
  const std::array<Eigen::Vector3d, 8> c = corners(offsetStage());
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3d(-0.3, -1.2, -0.1)));
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector3d(1.5, -1.2, -0.1)));
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector3d(-0.3, 0.4, -0.1)));
  EXPECT_TRUE(c[4].isApprox(Eigen::Vector3d(-0.3, -1.2, 1.1)));
  EXPECT_TRUE(c[7].isApprox(Eigen::Vector3d(1.5, 0.4, 1.1)));
}

TEST(FrameSetup, TransformedBoundsFollowAPlacementThatRotatesAndMoves) {
  Bounds box;
  box.extend(Eigen::Vector3d(-0.1, -0.2, -0.3));
  box.extend(Eigen::Vector3d(0.1, 0.2, 0.3));
  Eigen::Affine3d X_WM = Eigen::Affine3d::Identity();
  X_WM.translate(Eigen::Vector3d(1, 2, 3));
  X_WM.rotate(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()));
  const Bounds b_W = transformedBounds(box, X_WM);
  EXPECT_TRUE(b_W.min.isApprox(Eigen::Vector3d(0.8, 1.9, 2.7), 1e-12)) << b_W.min.transpose();
  EXPECT_TRUE(b_W.max.isApprox(Eigen::Vector3d(1.2, 2.1, 3.3), 1e-12)) << b_W.max.transpose();
  EXPECT_TRUE(transformedBounds(Bounds{}, X_WM).empty());
}

TEST(FrameSetup, NearAndFarEncloseTheStageAndTheGround) {
  const Bounds stage = offsetStage();
  const Camera camera = framed(stage);
  for (const bool ground : {true, false}) {
    const FrameSetup f = setUpFrame(stage, camera, options(ground));
    EXPECT_FALSE(f.orthographic);
    EXPECT_GT(f.nearDistance, 0);
    EXPECT_LT(f.nearDistance, f.farDistance);
    for (const Eigen::Vector3d& c : corners(stage)) expectDepthInside(f, camera, c);
    // Perspective: the near ground may be clipped (near stays close to the stage for depth
    // precision), but far reaches the farthest ground corner.
    if (ground) {
      for (const Eigen::Vector3d& c : groundCorners(f)) {
        EXPECT_LE(-(viewMatrix(camera) * c.homogeneous()).z(), f.farDistance) << c.transpose();
      }
    }
  }
}

TEST(FrameSetup, OrthographicCameraEnclosesTheStageAndTheGround) {
  const Bounds stage = offsetStage();
  const Camera camera = framed(stage, Camera::Projection::Orthographic);
  const FrameSetup f = setUpFrame(stage, camera, options());
  EXPECT_TRUE(f.orthographic);
  EXPECT_LT(f.nearDistance, f.farDistance);
  for (const Eigen::Vector3d& c : corners(stage)) expectDepthInside(f, camera, c);
  for (const Eigen::Vector3d& c : groundCorners(f)) expectDepthInside(f, camera, c);
  // An orthographic view has one direction for every pixel: the camera's.
  EXPECT_TRUE(f.viewDirection.isApprox((camera.target - camera.position).normalized(), 1e-12));
  EXPECT_TRUE(f.cameraPosition.isApprox(camera.position));
}

TEST(FrameSetup, LightSpaceFrustumContainsEveryPosedCorner) {
  // Two boxes on two posed links; the stage is their posed bounds, as the renderer computes it.
  Bounds box;
  box.extend(Eigen::Vector3d(-0.2, -0.2, 0));
  box.extend(Eigen::Vector3d(0.2, 0.2, 0.9));
  Eigen::Affine3d X_WA = Eigen::Affine3d::Identity(), X_WB = Eigen::Affine3d::Identity();
  X_WB.translate(Eigen::Vector3d(0.4, 0.1, 0.9));
  X_WB.rotate(Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 0.5).normalized()));
  Bounds stage = transformedBounds(box, X_WA);
  stage.extend(transformedBounds(box, X_WB));
  for (const Camera& camera :
       {framed(stage), framed(stage, Camera::Projection::Orthographic)}) {
    const FrameSetup f = setUpFrame(stage, camera, options());
    for (const Eigen::Affine3d& X_WM : {X_WA, X_WB}) {
      for (const Eigen::Vector3d& c_M : corners(box)) {
        const Eigen::Vector3d c_W = X_WM * c_M;
        const Eigen::Vector4d t = f.shadowTexture * c_W.homogeneous();
        const Eigen::Vector4d clip = f.shadowClip * c_W.homogeneous();
        for (int i = 0; i < 3; ++i) {
          EXPECT_GE(t[i], 0) << "axis " << i << " of " << c_W.transpose();
          EXPECT_LE(t[i], 1) << "axis " << i << " of " << c_W.transpose();
          EXPECT_NEAR(clip[i], 2 * t[i] - 1, 1e-12);
        }
        EXPECT_DOUBLE_EQ(t.w(), 1);
      }
    }
    // The ground under the stage lies inside the light's depth range too.
    for (const Eigen::Vector3d& c : corners(stage)) {
      const Eigen::Vector4d t =
          f.shadowTexture * Eigen::Vector3d(c.x(), c.y(), f.ground.z()).homogeneous();
      EXPECT_LE(t.z(), 1);
    }
  }
}

// Every corner of `box` pushed along the key light onto the ground falls inside f's footprint.
void expectShadowInsideFootprint(const FrameSetup& f, const Bounds& box) {
  const Eigen::Vector3d& l = f.keyDirection;
  for (const Eigen::Vector3d& c : corners(box)) {
    const Eigen::Vector3d shadow = c - l * ((c.z() - f.ground.z()) / l.z());
    const Eigen::Vector3d d = shadow - f.footprintCorner;
    const double a = d.dot(f.footprintA) / f.footprintA.squaredNorm();
    const double b = d.dot(f.footprintB) / f.footprintB.squaredNorm();
    EXPECT_GT(a, 0) << shadow.transpose();
    EXPECT_LT(a, 1) << shadow.transpose();
    EXPECT_GT(b, 0) << shadow.transpose();
    EXPECT_LT(b, 1) << shadow.transpose();
  }
}

TEST(FrameSetup, ShadowFootprintCoversTheStagePushedAlongTheLight) {
  const Bounds stage = offsetStage();
  const FrameSetup f = setUpFrame(stage, framed(stage), options());
  const Eigen::Vector3d& l = f.keyDirection;
  ASSERT_GT(l.z(), 0.05);
  EXPECT_NEAR(f.footprintA.dot(f.footprintB), 0, 1e-12) << "a rectangle";
  EXPECT_DOUBLE_EQ(f.footprintCorner.z(), f.ground.z());
  expectShadowInsideFootprint(f, stage);
}

TEST(FrameSetup, WithCastersTheFootprintIsTheirsAndTheShadowFrustumStaysTheStages) {
  const Bounds stage = offsetStage();
  Bounds casters;  // a tenth of the stage, in one corner of it
  casters.extend(stage.min);
  casters.extend(stage.min + 0.1 * stage.size());
  FrameOptions withCasters = options();
  withCasters.casters = casters;
  const FrameSetup whole = setUpFrame(stage, framed(stage), options());
  const FrameSetup f = setUpFrame(stage, framed(stage), withCasters);
  EXPECT_TRUE(f.shadowTexture.isApprox(whole.shadowTexture)) << "the shadow map's texels do not move";
  EXPECT_LT(f.footprintA.norm() * f.footprintB.norm(), 0.5 * whole.footprintA.norm() * whole.footprintB.norm());
  expectShadowInsideFootprint(f, casters);
}

TEST(FrameSetup, GroundLiesOnTheFloorUnlessTheStageReachesBelowIt) {
  Bounds standing;
  standing.extend(Eigen::Vector3d(-1, -1, 0.2));
  standing.extend(Eigen::Vector3d(1, 1, 2));
  const FrameSetup f = setUpFrame(standing, Camera{}, options());
  EXPECT_LT(f.ground.z(), 0);
  EXPECT_GT(f.ground.z(), -1e-3) << "a hair under the floor";
  EXPECT_DOUBLE_EQ(f.ground.x(), 0);
  EXPECT_DOUBLE_EQ(f.ground.y(), 0);
  EXPECT_DOUBLE_EQ(f.stageRadius, 0.5 * standing.size().norm());
  EXPECT_DOUBLE_EQ(f.groundHalfSize, 4 * f.stageRadius);
  EXPECT_DOUBLE_EQ(f.groundFade.y(), f.groundHalfSize);
  EXPECT_LT(f.gridFade.y(), f.groundFade.y());

  const FrameSetup below = setUpFrame(offsetStage(), Camera{}, options());
  EXPECT_LT(below.ground.z(), -0.1);
  EXPECT_GT(below.ground.z(), -0.101);
}

TEST(FrameSetup, GridStepIsOneTwoOrFiveTimesAPowerOfTen) {
  for (const double size : {0.07, 0.4, 1.0, 2.5, 9.0, 60.0}) {
    Bounds b;
    b.extend(Eigen::Vector3d::Zero());
    b.extend(Eigen::Vector3d::Constant(size));
    const FrameSetup f = setUpFrame(b, Camera{}, options());
    const double mantissa = f.gridStep / std::pow(10.0, std::floor(std::log10(f.gridStep) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << f.gridStep;
    EXPECT_GT(f.gridStep, f.stageRadius / 3 / 2.5);
    EXPECT_LT(f.gridStep, f.stageRadius / 3 * 2.5);
  }
}

TEST(FrameSetup, EmptyStageStandsForAOneMetreBoxOnTheFloor) {
  const FrameSetup f = setUpFrame(Bounds{}, Camera{}, options());
  EXPECT_NEAR(f.stageRadius, 0.5 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(f.ground.z(), 0, 1e-3);
  EXPECT_TRUE(f.viewProjection.allFinite());
  EXPECT_TRUE(f.shadowTexture.allFinite());
}

TEST(FrameSetup, ShadowNormalOffsetIsOneAndAHalfTexels) {
  const Bounds stage = offsetStage();
  FrameOptions small = options(), large = options();
  small.shadowMapSize = 1024;
  large.shadowMapSize = 2048;
  const FrameSetup a = setUpFrame(stage, Camera{}, small), b = setUpFrame(stage, Camera{}, large);
  EXPECT_GT(a.shadowNormalOffset, 0);
  EXPECT_NEAR(b.shadowNormalOffset, 0.5 * a.shadowNormalOffset, 1e-15);
}

TEST(FrameSetup, GroundColoursAreDarkerInShadowAndOnGridLines) {
  FrameOptions o = options();
  o.lighting.keyRadiance = Eigen::Vector3f(1.4f, 1.3f, 1.2f);
  o.lighting.fillRadiance = Eigen::Vector3f::Constant(0.3f);
  o.lighting.skyAmbient = Eigen::Vector3f::Constant(0.4f);
  o.lighting.groundAlbedo = Eigen::Vector3f::Constant(0.45f);
  o.lighting.gridLineAlbedo = Eigen::Vector3f::Constant(0.3f);
  const FrameSetup f = setUpFrame(offsetStage(), Camera{}, o);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(f.groundLit[i], f.groundShadowed[i]) << "channel " << i;
    EXPECT_GT(f.lineLit[i], f.lineShadowed[i]) << "channel " << i;
    EXPECT_GT(f.groundLit[i], f.lineLit[i]) << "channel " << i;
    EXPECT_GT(f.lineShadowed[i], 0) << "channel " << i;
    EXPECT_LE(f.groundLit[i], 1) << "channel " << i;
  }
  // Unlit, the ground shows only the sky: ambient times albedo, then sRGB.
  o.lighting.keyRadiance.setZero();
  o.lighting.fillRadiance.setZero();
  const FrameSetup sky = setUpFrame(offsetStage(), Camera{}, o);
  EXPECT_TRUE(sky.groundLit.isApprox(sky.groundShadowed));
  const float linear = 0.4f * 0.45f;
  const float srgb = 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  EXPECT_NEAR(sky.groundLit.x(), srgb, 1e-6);
}

}  // namespace
}  // namespace articula::geometry
