#pragma once
// sin and cos of one angle together, for the forward kinematics loop, where the library's sincos
// was half of the time per joint. Not a general replacement: it is accurate to about one ulp
// (tests/kinematics/sin_cos_test.cpp checks 4e-16 against std::sin/std::cos) for |x| <= 1e5 rad
// and hands anything larger, infinite or NaN to the library.
#include <cmath>
#include <cstdint>

namespace articula::kinematics::detail {

struct SinCos {
  double sin;
  double cos;
};

// 1/n!, correctly rounded: n! itself is exact in a double up to n = 18 (below 2^53).
constexpr double inverseFactorial(int n) {
  double factorial = 1.0;
  for (int i = 2; i <= n; ++i) factorial *= i;
  return 1.0 / factorial;
}

inline SinCos sinCos(double x) {
  // Cody-Waite reduction x = k pi/2 + r, |r| <= pi/4, with pi/2 split into three parts whose first
  // two have 33 significant bits, so that k * part is exact for |k| < 2^20 (|x| < 1.6e6).
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kPiOver2Hi = 0x1.921fb544p+0;
  constexpr double kPiOver2Mid = 0x1.0b4611a6p-34;
  constexpr double kPiOver2Lo = 0x1.3198a2e037073p-69;
  // Adding and subtracting 1.5 * 2^52 rounds to the nearest integer (ties to even) in two
  // additions; std::nearbyint would be a library call without SSE4.1.
  constexpr double kRoundingShift = 0x1.8p52;
  if (!(std::abs(x) <= 1e5)) return {std::sin(x), std::cos(x)};
  const double k = (x * kTwoOverPi + kRoundingShift) - kRoundingShift;
  const double r = ((x - k * kPiOver2Hi) - k * kPiOver2Mid) - k * kPiOver2Lo;

  // Taylor series on |r| <= pi/4; the first omitted terms, r^19/19! and r^18/18!, are below 3e-18.
  // Pairs of terms are grouped (Estrin's scheme) to shorten the chain of dependent operations.
  constexpr double f2 = inverseFactorial(2), f3 = inverseFactorial(3), f4 = inverseFactorial(4);
  constexpr double f5 = inverseFactorial(5), f6 = inverseFactorial(6), f7 = inverseFactorial(7);
  constexpr double f8 = inverseFactorial(8), f9 = inverseFactorial(9), f10 = inverseFactorial(10);
  constexpr double f11 = inverseFactorial(11), f12 = inverseFactorial(12);
  constexpr double f13 = inverseFactorial(13), f14 = inverseFactorial(14);
  constexpr double f15 = inverseFactorial(15), f16 = inverseFactorial(16);
  constexpr double f17 = inverseFactorial(17), f18 = inverseFactorial(18);
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double r8 = r4 * r4;
  // sin r = r + r^3 (-1/3! + r^2/5! - ... + r^14/17!)
  const double sinTail =
      ((-f3 + r2 * f5) + r4 * (-f7 + r2 * f9)) + r8 * ((-f11 + r2 * f13) + r4 * (-f15 + r2 * f17));
  // cos r = 1 - r^2/2 + r^4 (1/4! - r^2/6! + ... - r^14/18!)
  const double cosTail =
      ((f4 - r2 * f6) + r4 * (f8 - r2 * f10)) + r8 * ((f12 - r2 * f14) + r4 * (f16 - r2 * f18));
  const double s = r + (r * r2) * sinTail;
  const double c = (1.0 - f2 * r2) + r4 * cosTail;

  // The quadrant k mod 4 (two's complement & 3 is the non-negative residue).
  switch (static_cast<std::int64_t>(k) & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace articula::kinematics::detail
