#pragma once
// Matrix comparison for GoogleTest: on failure it prints both matrices, the worst entry and the
// tolerance, so a failing test says where and by how much a matrix or pose is off.
//   EXPECT_TRUE(matricesNear(actual, expected, 1e-12));
//   EXPECT_TRUE(posesNear(X_WL[6], X_WE_expected, 1e-12));
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace articula::test {

template <typename A, typename B>
::testing::AssertionResult matricesNear(const Eigen::MatrixBase<A>& actual,
                                        const Eigen::MatrixBase<B>& expected, double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure()
           << "size mismatch: actual is " << actual.rows() << "x" << actual.cols() << ", expected "
           << expected.rows() << "x" << expected.cols();
  }
  Eigen::Index worstRow = 0;
  Eigen::Index worstCol = 0;
  double worst = 0.0;
  for (Eigen::Index c = 0; c < actual.cols(); ++c) {
    for (Eigen::Index r = 0; r < actual.rows(); ++r) {
      const double difference = std::abs(double(actual(r, c)) - double(expected(r, c)));
      // NaN compares false with everything: treat it as the worst possible entry.
      if (!(difference <= worst)) {
        worst = std::isnan(difference) ? HUGE_VAL : difference;
        worstRow = r;
        worstCol = c;
      }
    }
  }
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  const Eigen::IOFormat full(17, 0, ", ", "\n", "  [", "]");
  std::ostringstream message;
  message << "matrices differ by more than the tolerance " << tolerance << "\nactual:\n"
          << actual.format(full) << "\nexpected:\n"
          << expected.format(full) << std::setprecision(17) << "\nworst entry (" << worstRow << ", "
          << worstCol << "): actual " << actual(worstRow, worstCol) << ", expected "
          << expected(worstRow, worstCol) << ", |difference| " << worst;
  return ::testing::AssertionFailure() << message.str();
}

inline ::testing::AssertionResult posesNear(const Eigen::Isometry3d& actual,
                                            const Eigen::Isometry3d& expected, double tolerance) {
  return matricesNear(actual.matrix(), expected.matrix(), tolerance);
}

}  // namespace articula::test
