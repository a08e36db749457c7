// Natural: the C2 cubic spline through all keys, zero second derivative at both ends, checked
// against a dense solve of the full system for the coefficients of every piece.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

#include "animation/channel.hpp"

namespace articula::animation {
namespace {

// Piece i: a + b u + c u^2 + d u^3 with u = t - t[i]; unknowns (a, b, c, d) of every piece.
struct DenseNatural {
  std::vector<double> t;
  Eigen::VectorXd coeffs;

  DenseNatural(const std::vector<double>& times, const std::vector<double>& v) : t(times) {
    const Eigen::Index pieces = static_cast<Eigen::Index>(t.size()) - 1;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4 * pieces, 4 * pieces);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(4 * pieces);
    Eigen::Index row = 0;
    for (Eigen::Index i = 0; i < pieces; ++i) {
      const double h = t[static_cast<std::size_t>(i + 1)] - t[static_cast<std::size_t>(i)];
      const Eigen::Index c = 4 * i;
      a(row, c) = 1;  // p_i(0) = v_i
      rhs(row++) = v[static_cast<std::size_t>(i)];
      a.row(row).segment(c, 4) << 1, h, h * h, h * h * h;  // p_i(h) = v_{i+1}
      rhs(row++) = v[static_cast<std::size_t>(i + 1)];
      if (i + 1 < pieces) {  // p_i'(h) = p_{i+1}'(0), p_i''(h) = p_{i+1}''(0)
        a.row(row).segment(c, 4) << 0, 1, 2 * h, 3 * h * h;
        a(row++, c + 5) = -1;
        a.row(row).segment(c, 4) << 0, 0, 2, 6 * h;
        a(row++, c + 6) = -2;
      } else {  // natural end: p''(t_last) = 0
        a.row(row++).segment(c, 4) << 0, 0, 2, 6 * h;
      }
    }
    a(row++, 2) = 2;  // natural start: p_0''(0) = 0
    coeffs = a.fullPivLu().solve(rhs);
  }

  double operator()(double x) const {
    std::size_t i = 0;
    while (i + 2 < t.size() && x >= t[i + 1]) ++i;
    const double u = x - t[i];
    const Eigen::Vector4d c = coeffs.segment<4>(static_cast<Eigen::Index>(4 * i));
    return c(0) + c(1) * u + c(2) * u * u + c(3) * u * u * u;
  }
};

const std::vector<double> kTimes = {0.0, 0.3, 1.0, 1.1, 2.5, 3.0, 4.2};
const std::vector<double> kValues = {0.0, 1.0, -0.5, 0.0, 2.0, 2.0, -1.0};

ChannelSpec spec(Interpolation kind) {
  ChannelSpec s{.interpolation = kind};
  for (std::size_t k = 0; k < kTimes.size(); ++k)
    s.keys.push_back({.t = kTimes[k], .v = kValues[k]});
  return s;
}

TEST(Natural, MatchesDenseSolve) {
  const Channel channel(spec(Interpolation::Natural));
  const DenseNatural reference(kTimes, kValues);
  for (int i = 0; i <= 420; ++i) {
    const double x = 0.01 * i;
    EXPECT_NEAR(channel.sample(x), reference(x), 1e-11) << "t = " << x;
  }
}

TEST(Natural, SecondDerivativeIsZeroAtTheEnds) {
  const Channel channel(spec(Interpolation::Natural));
  // Centred second differences just inside each end; the third derivative there is about 20,
  // so the second derivative d inside the end is about 20 d.
  const double d = 1e-5;
  for (double end : {kTimes.front() + d, kTimes.back() - d}) {
    const double second =
        (channel.sample(end + d) - 2 * channel.sample(end) + channel.sample(end - d)) / (d * d);
    EXPECT_NEAR(second, 0.0, 2e-3) << "t = " << end;
  }
}

TEST(Natural, MixedChannelUsesTheSplineThroughAllKeys) {
  // Only segment 2 is natural: it must be the piece of the spline through all seven keys.
  ChannelSpec s = spec(Interpolation::Linear);
  s.keys[2].interpolation = Interpolation::Natural;
  const Channel channel(s);
  const DenseNatural reference(kTimes, kValues);
  for (int i = 0; i <= 10; ++i) {
    const double x = kTimes[2] + (kTimes[3] - kTimes[2]) * i / 10.0;
    EXPECT_NEAR(channel.sample(x), reference(x), 1e-11) << "t = " << x;
  }
  EXPECT_DOUBLE_EQ(channel.sample(0.15), 0.5);  // a linear segment stays linear
}

TEST(Natural, TwoKeysAreAStraightLine) {
  const Channel channel(
      {.keys = {{.t = 1, .v = 2}, {.t = 3, .v = 6}}, .interpolation = Interpolation::Natural});
  EXPECT_DOUBLE_EQ(channel.sample(1.5), 3.0);
  EXPECT_DOUBLE_EQ(channel.sample(2.5), 5.0);
}

}  // namespace
}  // namespace articula::animation
