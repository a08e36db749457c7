// The forward kinematics loop's own sin/cos (kinematics/sin_cos.hpp) against the library's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "kinematics/sin_cos.hpp"

namespace articula::kinematics::test {
namespace {

using detail::sinCos;

// About two ulps of a result near 1: one for each implementation's rounding.
constexpr double kTolerance = 4.5e-16;

void expectMatchesLibrary(double x) {
  const detail::SinCos sc = sinCos(x);
  EXPECT_NEAR(sc.sin, std::sin(x), kTolerance) << "x = " << x;
  EXPECT_NEAR(sc.cos, std::cos(x), kTolerance) << "x = " << x;
}

TEST(SinCos, ZeroIsExact) {
  // A joint at zero must give an exact identity rotation, so that zero poses stay exact.
  EXPECT_EQ(sinCos(0.0).sin, 0.0);
  EXPECT_EQ(sinCos(0.0).cos, 1.0);
  EXPECT_EQ(sinCos(-0.0).cos, 1.0);
}

TEST(SinCos, QuadrantBoundariesAndCommonAngles) {
  constexpr double pi = std::numbers::pi;
  for (int k = -16; k <= 16; ++k) {
    for (const double nudge : {-1e-12, 0.0, 1e-12}) {
      expectMatchesLibrary(k * pi / 4 + nudge);
      expectMatchesLibrary(k * pi / 6 + nudge);
    }
  }
}

TEST(SinCos, SeededRandomAnglesOverJointRanges) {
  std::mt19937_64 random(271828);
  for (const double range : {1.0, 7.0, 100.0, 1e4, 1e5}) {
    std::uniform_real_distribution<double> angle(-range, range);
    for (int i = 0; i < 20000; ++i) {
      const double x = angle(random);
      const detail::SinCos sc = sinCos(x);
      if (!(std::abs(sc.sin - std::sin(x)) <= kTolerance &&
            std::abs(sc.cos - std::cos(x)) <= kTolerance)) {
        expectMatchesLibrary(x);  // report the first failure in full, then stop
        return;
      }
    }
  }
}

TEST(SinCos, LargeAndNonFiniteGoToTheLibrary) {
  for (const double x : {1e5 + 1.0, -3e7, 1e300}) {
    const detail::SinCos sc = sinCos(x);
    EXPECT_EQ(sc.sin, std::sin(x));
    EXPECT_EQ(sc.cos, std::cos(x));
  }
  for (const double x :
       {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_TRUE(std::isnan(sinCos(x).sin)) << x;
    EXPECT_TRUE(std::isnan(sinCos(x).cos)) << x;
  }
}

}  // namespace
}  // namespace articula::kinematics::test
