#pragma once
// The cubic Hermite segment written out from its four basis polynomials: the independent
// reference the spline tests (Catmull-Rom, monotone, TCB) compare the channels' samples with.

namespace articula::test {

// v(t) on [t0, t1] for values v0, v1 and tangents m0, m1 (per unit of t) at the segment's ends,
// from the four Hermite basis polynomials in the unit parameter s = (t - t0) / (t1 - t0).
inline double hermiteBasis(double t0, double t1, double v0, double v1, double m0, double m1,
                           double t) {
  const double h = t1 - t0, s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  return h00 * v0 + h10 * h * m0 + h01 * v1 + h11 * h * m1;
}

}  // namespace articula::test
