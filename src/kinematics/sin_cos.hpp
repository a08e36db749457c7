#pragma once
// sin and cos of one angle together (sinCos), or of two angles at once in the lanes of an SSE2
// register (sinCos2, equal to sinCos bit for bit), for the forward kinematics loop, where the
// library's sincos was half of the time per joint. Not a general replacement: it is accurate to
// about one ulp (tests/kinematics/sin_cos_test.cpp checks 4e-16 against std::sin/std::cos) for
// |x| <= 1e5 rad and hands anything larger, infinite or NaN to the library.
#include <bit>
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

// Two doubles side by side (GCC/Clang vector extension; SSE2 on x86-64, NEON on AArch64).
// Arithmetic is lane by lane and IEEE, exactly as on two scalars.
typedef double Double2 __attribute__((vector_size(16)));

namespace sin_cos_internal {
// Cody-Waite reduction x = k pi/2 + r, |r| <= pi/4, with pi/2 split into three parts whose first
// two have 33 significant bits, so that k * part is exact for |k| < 2^20 (|x| < 1.6e6).
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kPiOver2Hi = 0x1.921fb544p+0;
constexpr double kPiOver2Mid = 0x1.0b4611a6p-34;
constexpr double kPiOver2Lo = 0x1.3198a2e037073p-69;
// Adding and subtracting 1.5 * 2^52 rounds to the nearest integer (ties to even) in two
// additions; std::nearbyint would be a library call without SSE4.1.
constexpr double kRoundingShift = 0x1.8p52;
struct Reduced {
  double k;
  double r;
};
inline Reduced reduce(double x) {
  const double k = (x * kTwoOverPi + kRoundingShift) - kRoundingShift;
  return {k, ((x - k * kPiOver2Hi) - k * kPiOver2Mid) - k * kPiOver2Lo};
}

// Taylor series on |r| <= pi/4; the first omitted terms, r^19/19! and r^18/18!, are below 3e-18.
constexpr double f2 = inverseFactorial(2), f3 = inverseFactorial(3), f4 = inverseFactorial(4);
constexpr double f5 = inverseFactorial(5), f6 = inverseFactorial(6), f7 = inverseFactorial(7);
constexpr double f8 = inverseFactorial(8), f9 = inverseFactorial(9), f10 = inverseFactorial(10);
constexpr double f11 = inverseFactorial(11), f12 = inverseFactorial(12);
constexpr double f13 = inverseFactorial(13), f14 = inverseFactorial(14);
constexpr double f15 = inverseFactorial(15), f16 = inverseFactorial(16);
constexpr double f17 = inverseFactorial(17), f18 = inverseFactorial(18);
}  // namespace sin_cos_internal

inline SinCos sinCos(double x) {
  using namespace sin_cos_internal;
  if (!(std::abs(x) <= 1e5)) return {std::sin(x), std::cos(x)};
  const auto [k, r] = reduce(x);

  // Pairs of terms are grouped (Estrin's scheme) to shorten the chain of dependent operations.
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

// sinCos of two angles at once, lane by lane, equal to sinCos bit for bit (tests/kinematics/
// sin_cos_test.cpp checks): the same operations in the same order on both lanes, and the quadrant
// applied with bit operations instead of a switch. Either lane out of range (|x| > 1e5, infinite,
// NaN) sends both lanes to sinCos.
struct SinCos2 {
  Double2 sin;
  Double2 cos;
};

inline SinCos2 sinCos2(Double2 x) {
  using namespace sin_cos_internal;
  typedef std::uint64_t Int2 __attribute__((vector_size(16)));
  if (!(std::abs(x[0]) <= 1e5 && std::abs(x[1]) <= 1e5)) {
    const SinCos a = sinCos(x[0]), b = sinCos(x[1]);
    return {Double2{a.sin, b.sin}, Double2{a.cos, b.cos}};
  }
  // The constants of reduce() and sinCos, each twice. Given a constant packet with equal lanes,
  // g++ loads one double and duplicates it (SSE2 has no broadcast load), an extra instruction at
  // every use; the empty asm hides the table's contents, so that each is one 16-byte load.
  enum : int { iTwoOverPi, iPiOver2Hi, iPiOver2Mid, iPiOver2Lo, iRoundingShift, iOne, iF2 };
  alignas(16) static constexpr double kConstants[iF2 + 17][2] = {
      {kTwoOverPi, kTwoOverPi},
      {kPiOver2Hi, kPiOver2Hi},
      {kPiOver2Mid, kPiOver2Mid},
      {kPiOver2Lo, kPiOver2Lo},
      {kRoundingShift, kRoundingShift},
      {1.0, 1.0},
      {f2, f2}, {f3, f3}, {f4, f4}, {f5, f5}, {f6, f6}, {f7, f7}, {f8, f8}, {f9, f9},
      {f10, f10}, {f11, f11}, {f12, f12}, {f13, f13}, {f14, f14}, {f15, f15}, {f16, f16},
      {f17, f17}, {f18, f18}};
  const double(*table)[2] = kConstants;
  __asm__("" : "+r"(table));
  const auto constant = [table](int i) {
    Double2 v;
    __builtin_memcpy(&v, __builtin_assume_aligned(table[i], 16), sizeof v);
    return v;
  };
  const auto f = [&constant](int n) { return constant(iF2 + n - 2); };  // 1/n!

  // reduce(), lane by lane.
  const Double2 shifted = x * constant(iTwoOverPi) + constant(iRoundingShift);
  const Double2 k = shifted - constant(iRoundingShift);
  const Double2 r = ((x - k * constant(iPiOver2Hi)) - k * constant(iPiOver2Mid)) -
                    k * constant(iPiOver2Lo);
  // shifted is 1.5 * 2^52 + k with an ulp of 1: its mantissa field holds 2^51 + k, whose bits 0
  // and 1 are the quadrant k mod 4.
  const Int2 quadrant = std::bit_cast<Int2>(shifted);

  // sinCos' series, lane by lane (x - a is x + (-a) exactly, the same sum as -a + x).
  const Double2 r2 = r * r;
  const Double2 r4 = r2 * r2;
  const Double2 r8 = r4 * r4;
  const Double2 sinTail = ((r2 * f(5) - f(3)) + r4 * (r2 * f(9) - f(7))) +
                          r8 * ((r2 * f(13) - f(11)) + r4 * (r2 * f(17) - f(15)));
  const Double2 cosTail = ((f(4) - r2 * f(6)) + r4 * (f(8) - r2 * f(10))) +
                          r8 * ((f(12) - r2 * f(14)) + r4 * (f(16) - r2 * f(18)));
  const Int2 s = std::bit_cast<Int2>(r + (r * r2) * sinTail);
  const Int2 c = std::bit_cast<Int2>((constant(iOne) - f(2) * r2) + r4 * cosTail);

  // Quadrants 0..3 give (s, c), (c, -s), (-s, -c), (-c, s): swap s and c in odd quadrants, then
  // flip the sign bit of the sine in quadrants 2 and 3 (bit 1 set) and of the cosine in 1 and 2
  // (bits 0 and 1 differ).
  constexpr Int2 kSignBit{std::uint64_t{1} << 63, std::uint64_t{1} << 63};
  const Int2 odd = -(quadrant & 1);  // all ones or all zeros
  const Int2 swap = (s ^ c) & odd;
  const Int2 sinSign = (quadrant << 62) & kSignBit;
  const Int2 cosSign = sinSign ^ (quadrant << 63);
  return {std::bit_cast<Double2>(s ^ swap ^ sinSign), std::bit_cast<Double2>(c ^ swap ^ cosSign)};
}

}  // namespace articula::kinematics::detail
