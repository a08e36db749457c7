// The forward kinematics loop's own sin/cos (kinematics/sin_cos.hpp) against the library's.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>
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


// sinCos2 (two angles per call, what forwardKinematics uses) must equal sinCos bit for bit, in
// both lanes, whatever the other lane holds.
void expectSinCos2MatchesSinCos(double x0, double x1) {
  const detail::SinCos2 sc = detail::sinCos2(detail::Double2{x0, x1});
  const double xs[2] = {x0, x1};
  for (int lane = 0; lane < 2; ++lane) {
    const detail::SinCos expected = sinCos(xs[lane]);
    const double s = sc.sin[lane], c = sc.cos[lane];
    if (std::isnan(expected.sin)) {
      EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << "x = " << xs[lane];
      continue;
    }
    EXPECT_EQ(std::bit_cast<std::uint64_t>(s), std::bit_cast<std::uint64_t>(expected.sin))
        << "sin, x = " << xs[lane] << " (other lane " << xs[1 - lane] << ")";
    EXPECT_EQ(std::bit_cast<std::uint64_t>(c), std::bit_cast<std::uint64_t>(expected.cos))
        << "cos, x = " << xs[lane] << " (other lane " << xs[1 - lane] << ")";
  }
}

TEST(SinCos2, EqualsSinCosBitForBitAtQuadrantBoundaries) {
  constexpr double pi = std::numbers::pi;
  std::vector<double> xs{0.0, -0.0, 1e-300, -1e-300};
  for (int k = -40; k <= 40; ++k) {
    for (const double nudge : {-1e-12, 0.0, 1e-12}) {
      xs.push_back(k * pi / 4 + nudge);
      xs.push_back(k * pi / 6 + nudge);
    }
  }
  for (size_t i = 0; i < xs.size(); ++i) expectSinCos2MatchesSinCos(xs[i], xs[xs.size() - 1 - i]);
}

TEST(SinCos2, EqualsSinCosBitForBitOnSeededRandomAngles) {
  std::mt19937_64 random(314159);
  for (const double range : {1.0, 7.0, 100.0, 1e4, 1e5}) {
    std::uniform_real_distribution<double> angle(-range, range);
    for (int i = 0; i < 5000; ++i) {
      const double x0 = angle(random), x1 = angle(random);
      expectSinCos2MatchesSinCos(x0, x1);
      if (::testing::Test::HasFailure()) return;  // one report is enough
    }
  }
}

TEST(SinCos2, LargeAndNonFiniteInEitherLane) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double odd : {1e5 + 1.0, -3e7, 1e300, inf, -inf, nan}) {
    expectSinCos2MatchesSinCos(odd, 0.5);
    expectSinCos2MatchesSinCos(-2.0, odd);
    expectSinCos2MatchesSinCos(odd, odd);
  }
}

}  // namespace
}  // namespace articula::kinematics::test
