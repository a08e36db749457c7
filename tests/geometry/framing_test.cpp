// The automatic camera's framing (no GL): support points, frameView and distanceToFit against
// cases worked by hand, and against the projection they must agree with.
#include "geometry/framing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace articula::geometry {
namespace {

constexpr double kFill = 1 - 2 * kFramingMargin;  // of the image, in the tighter dimension

// A lens whose field of view less the margins is exactly 90 degrees (k = tan(half) * kFill = 1),
// so that the closed forms below come out in round numbers.
Camera squareLens(Camera::Projection projection = Camera::Projection::Perspective) {
  Camera lens;
  lens.projection = projection;
  lens.fovYDegrees = 2 * std::atan(1 / kFill) * 180 / std::numbers::pi;
  return lens;
}

// Looking from azimuth 0, elevation 0: the camera stands on +x and looks along -x, so the image's
// right is world +y, its up world +z, and depth grows towards -x.
constexpr double kFromPlusX = 0, kLevel = 0;

TEST(Framing, SupportPointsOfABoxAreItsEightCorners) {
  const Mesh box = makeBox(Eigen::Vector3d(0.2, 0.4, 1.0));
  const std::vector<Eigen::Vector3d> points = supportPoints(box);
  ASSERT_EQ(points.size(), 8u);
  for (const Eigen::Vector3d& p : points)
    EXPECT_TRUE(p.cwiseAbs().isApprox(Eigen::Vector3d(0.1, 0.2, 0.5), 1e-6)) << p.transpose();
  EXPECT_TRUE(supportPoints(Mesh{}).empty());
}

TEST(Framing, SupportPointsOfASphereReachWithinSixPercentInEveryDirection) {
  const Mesh sphere = makeSphere(1.0, 96, 48);
  const std::vector<Eigen::Vector3d> points = supportPoints(sphere);
  EXPECT_GE(points.size(), 40u);
  EXPECT_LE(points.size(), 64u);
  std::mt19937 random(16);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
    double reach = -1;
    for (const Eigen::Vector3d& p : points) reach = std::max(reach, d.dot(p));
    EXPECT_GT(reach, 0.94) << d.transpose();
  }
}

TEST(Framing, PerspectiveFitsTheWiderPairAtTheMarginAndCentresIt) {
  // Two points 2 m apart across the view at depth 0, and a short one up the view: the width binds.
  // |x| <= k (z + s) with k = 1 gives s = 1; the camera stands 1 m out on +x.
  const std::vector<Eigen::Vector3d> points = {{0, -1, 0}, {0, 1, 0}, {0, 0, 0.3}, {0, 0, -0.3}};
  const Camera c = frameView(points, squareLens(), kFromPlusX, kLevel, 1.0);
  EXPECT_TRUE(c.position.isApprox(Eigen::Vector3d(1, 0, 0), 1e-9)) << c.position.transpose();
  EXPECT_LT(c.target.norm(), 1e-9) << c.target.transpose();
  EXPECT_TRUE(c.up.isApprox(Eigen::Vector3d::UnitZ()));
  // In pixels: the pair sits kFramingMargin of the width in from either edge.
  const int w = 200, h = 200;
  EXPECT_NEAR(projectToImage(c, w, h, points[0]).x(), kFramingMargin * w, 1e-6);
  EXPECT_NEAR(projectToImage(c, w, h, points[1]).x(), (1 - kFramingMargin) * w, 1e-6);
  EXPECT_NEAR(projectToImage(c, w, h, points[2]).y(), 0.5 * h * (1 - 0.3 * kFill), 1e-6);
}

TEST(Framing, AnOffCentreSetIsFramedTheSameWayShifted) {
  const std::vector<Eigen::Vector3d> points = {{0, 2, 5}, {0, 4, 5}, {0, 3, 5.3}, {0, 3, 4.7}};
  const Camera c = frameView(points, squareLens(), kFromPlusX, kLevel, 1.0);
  EXPECT_TRUE(c.position.isApprox(Eigen::Vector3d(1, 3, 5), 1e-9)) << c.position.transpose();
  EXPECT_TRUE(c.target.isApprox(Eigen::Vector3d(0, 3, 5), 1e-9)) << c.target.transpose();
}

TEST(Framing, TheLooserDimensionIsCentredOnTheProjectionsNotTheMidpoint) {
  // Up the view, (0, 0, +-2) at depth 0 bind: s = 2. Across it, (0, -1, 0) at depth 0 and
  // (-1, 1, 0) at depth 1 are centred when (1 - a) / (1 + 2) = (1 + a) / (0 + 2): a = -0.2, both
  // then 0.4 (of k) from the middle. Middle depth 0.5.
  const std::vector<Eigen::Vector3d> points = {{0, 0, 2}, {0, 0, -2}, {0, -1, 0}, {-1, 1, 0}};
  const Camera c = frameView(points, squareLens(), kFromPlusX, kLevel, 1.0);
  EXPECT_TRUE(c.position.isApprox(Eigen::Vector3d(2, -0.2, 0), 1e-9)) << c.position.transpose();
  EXPECT_TRUE(c.target.isApprox(Eigen::Vector3d(-0.5, -0.2, 0), 1e-9)) << c.target.transpose();
  const int w = 300, h = 300;
  const double left = projectToImage(c, w, h, points[2]).x(), right = projectToImage(c, w, h, points[3]).x();
  EXPECT_NEAR(left, w - right, 1e-6);
  EXPECT_NEAR(right - 0.5 * w, 0.4 * kFill * 0.5 * w, 1e-6);
  EXPECT_NEAR(projectToImage(c, w, h, points[0]).y(), kFramingMargin * h, 1e-6);
}

TEST(Framing, OrthographicFitsTheProjectedExtentsAndCentresThem) {
  // Across the view 1..3 (2 m), up it 0..0.5; at aspect 2 the width binds: height 2 / 2 / kFill.
  const std::vector<Eigen::Vector3d> points = {{0, 1, 0}, {0, 3, 0}, {-0.4, 2, 0.5}};
  const Camera c = frameView(points, squareLens(Camera::Projection::Orthographic), kFromPlusX, kLevel, 2.0);
  EXPECT_EQ(c.projection, Camera::Projection::Orthographic);
  EXPECT_NEAR(c.orthoHeight, 1 / kFill, 1e-12);
  EXPECT_TRUE(c.target.isApprox(Eigen::Vector3d(-0.2, 2, 0.25), 1e-12)) << c.target.transpose();
  EXPECT_NEAR(c.position.y(), 2, 1e-12);
  EXPECT_NEAR(c.position.z(), 0.25, 1e-12);
  EXPECT_GT(c.position.x(), 0) << "in front of every point";
  const int w = 400, h = 200;
  EXPECT_NEAR(projectToImage(c, w, h, points[0]).x(), kFramingMargin * w, 1e-6);
  EXPECT_NEAR(projectToImage(c, w, h, points[1]).x(), (1 - kFramingMargin) * w, 1e-6);
}

// Over seeded random sets, views and aspects: every point inside the margin, one on it in the
// tighter dimension, the other dimension balanced, looking from the asked direction.
TEST(Framing, EveryPointIsInsideTheMarginAndTheTighterDimensionTouchesIt) {
  std::mt19937 random(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Eigen::Vector3d> points;
    const Eigen::Vector3d offset(3 * u(random), 3 * u(random), u(random));
    for (int i = 0; i < 30; ++i)
      points.push_back(offset + Eigen::Vector3d(u(random), 0.3 * u(random), 0.5 + 0.5 * u(random)));
    const double aspect = trial % 3 == 0 ? 16.0 / 9.0 : trial % 3 == 1 ? 1.0 : 0.5;
    const double azimuth = -180 + 9 * trial, elevation = -30 + 2 * trial;
    for (const auto projection : {Camera::Projection::Perspective, Camera::Projection::Orthographic}) {
      Camera lens;
      lens.projection = projection;
      const Camera c = frameView(points, lens, azimuth, elevation, aspect);
      const Eigen::Vector3d back = (c.position - c.target).normalized();
      EXPECT_NEAR(std::asin(back.z()) * 180 / std::numbers::pi, elevation, 1e-9);
      EXPECT_NEAR(std::remainder(std::atan2(back.y(), back.x()) * 180 / std::numbers::pi - azimuth, 360), 0, 1e-9);
      const int w = 400, h = static_cast<int>(std::lround(400 / aspect));
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
      for (const Eigen::Vector3d& p : points) {
        EXPECT_GT((p - c.position).dot(-back), 0) << "in front of the camera";
        const Eigen::Vector2d q = projectToImage(c, w, h, p);
        lo = lo.cwiseMin(Eigen::Vector2d(q.x() / w, q.y() / h));
        hi = hi.cwiseMax(Eigen::Vector2d(q.x() / w, q.y() / h));
      }
      const double tol = 1e-9;
      EXPECT_GE(lo.minCoeff(), kFramingMargin - tol) << "trial " << trial;
      EXPECT_LE(hi.maxCoeff(), 1 - kFramingMargin + tol) << "trial " << trial;
      EXPECT_NEAR(std::max(hi.x() - lo.x(), hi.y() - lo.y()), kFill, 1e-6) << "trial " << trial;
      EXPECT_NEAR(lo.x(), 1 - hi.x(), 1e-6) << "centred across, trial " << trial;
      EXPECT_NEAR(lo.y(), 1 - hi.y(), 1e-6) << "centred up, trial " << trial;
    }
  }
}

TEST(Framing, NoPointsGiveTheDefaultCameraWithTheLens) {
  Camera lens;
  lens.projection = Camera::Projection::Orthographic;
  lens.fovYDegrees = 30;
  const Camera c = frameView({}, lens, -50, 25, 1.5);
  EXPECT_TRUE(c.position.isApprox(Camera{}.position));
  EXPECT_TRUE(c.target.isApprox(Camera{}.target));
  EXPECT_EQ(c.projection, Camera::Projection::Orthographic);
  EXPECT_EQ(c.fovYDegrees, 30);
  EXPECT_NEAR(distanceToFit({}, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX(), lens, 1.5),
              (Camera{}.position - Camera{}.target).norm(), 1e-12);
}

TEST(Framing, ASinglePointIsSeenFromInFrontOfIt) {
  const std::vector<Eigen::Vector3d> point = {{1, 2, 3}};
  const Camera c = frameView(point, Camera{}, -50, 25, 1.0);
  EXPECT_NEAR((c.position - point[0]).norm(), 1e-3, 1e-12);
  EXPECT_TRUE(c.target.isApprox(point[0], 1e-12));
}

TEST(Framing, DistanceToFitKeepsTheTargetAndBacksOffUntilEveryPointIsIn) {
  // Target at the origin, camera on +x: (0, +-1, 0) need 1 m; (1, 0, 0.5) is 1 m nearer the camera
  // (depth -1) and 0.5 up, so it needs 0.5 + 1 = 1.5 m.
  const std::vector<Eigen::Vector3d> points = {{0, -1, 0}, {0, 1, 0}, {1, 0, 0.5}};
  const Eigen::Vector3d forward = -Eigen::Vector3d::UnitX();
  EXPECT_NEAR(distanceToFit(points, Eigen::Vector3d::Zero(), forward, squareLens(), 1.0), 1.5, 1e-12);
  // Twice as wide an image: the width no longer binds, the height does as before.
  EXPECT_NEAR(distanceToFit(points, Eigen::Vector3d::Zero(), forward, squareLens(), 2.0), 1.5, 1e-12);
  // Off the set's centre, the target stays put: the far side decides. (0, 3, 0) needs 3 m.
  const std::vector<Eigen::Vector3d> aside = {{0, 1, 0}, {0, 3, 0}};
  EXPECT_NEAR(distanceToFit(aside, Eigen::Vector3d::Zero(), forward, squareLens(), 1.0), 3, 1e-12);
  // Orthographic: the size is the lens's, the distance only keeps every point in front, by a
  // tenth of the set's extent: (1, 0, 0.5) is 1 m in front of the target, extent |(1, 2, 0.5)|.
  const double extent = Eigen::Vector3d(1, 2, 0.5).norm();
  EXPECT_NEAR(distanceToFit(points, Eigen::Vector3d::Zero(), forward,
                            squareLens(Camera::Projection::Orthographic), 1.0),
              1 + 0.1 * extent, 1e-12);
}

TEST(Framing, DistanceToFitAgreesWithFrameViewOnItsOwnTarget) {
  // frameView's camera is the nearest of all; from its target along its view, distanceToFit finds
  // the same distance (any nearer one would fit with that target, so frameView would have found it).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 50; ++i) points.push_back(Eigen::Vector3d(u(random), u(random), 1 + u(random)));
  const Camera c = frameView(points, Camera{}, -50, 25, 16.0 / 9.0);
  const Eigen::Vector3d forward = (c.target - c.position).normalized();
  const double d = distanceToFit(points, c.target, forward, c, 16.0 / 9.0);
  EXPECT_NEAR(d, (c.target - c.position).norm(), 1e-6);
}

}  // namespace
}  // namespace articula::geometry
