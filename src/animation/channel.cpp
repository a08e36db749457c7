#include "animation/channel.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "animation/key_times.hpp"

namespace articula::animation {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("animation::Channel: " + what);
}

std::string str(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

bool finite(double x) {
  return std::isfinite(x);
}

// Key values and times as flat arrays, so the tangent rules below read like their formulas.
struct Keys {
  std::vector<double> t, v;
  std::size_t size() const { return t.size(); }
  double h(std::size_t k) const { return t[k + 1] - t[k]; }
  double secant(std::size_t k) const { return (v[k + 1] - v[k]) / h(k); }
};

double catmullRomTangent(const Keys& keys, std::size_t k) {
  const std::size_t n = keys.size();
  if (k == 0) return keys.secant(0);
  if (k == n - 1) return keys.secant(n - 2);
  return (keys.v[k + 1] - keys.v[k - 1]) / (keys.t[k + 1] - keys.t[k - 1]);
}

struct TcbTangents {
  double incoming = 0.0, outgoing = 0.0;
};

TcbTangents tcbTangents(const Keys& keys, const Key& key, std::size_t k) {
  const std::size_t n = keys.size();
  double d0 = 0.0, d1 = 0.0, span = 0.0;
  if (k == 0) {  // phantom key before: continues the first secant
    d1 = keys.v[1] - keys.v[0];
    d0 = d1;
    span = 2.0 * keys.h(0);
  } else if (k == n - 1) {
    d0 = keys.v[k] - keys.v[k - 1];
    d1 = d0;
    span = 2.0 * keys.h(k - 1);
  } else {
    d0 = keys.v[k] - keys.v[k - 1];
    d1 = keys.v[k + 1] - keys.v[k];
    span = keys.t[k + 1] - keys.t[k - 1];
  }
  const double oneMinusT = 1.0 - key.tension;
  const double c = key.continuity, b = key.bias;
  return {oneMinusT * ((1.0 - c) * (1.0 + b) * d0 + (1.0 + c) * (1.0 - b) * d1) / span,
          oneMinusT * ((1.0 + c) * (1.0 + b) * d0 + (1.0 - c) * (1.0 - b) * d1) / span};
}

// Second derivatives of the natural cubic spline through all keys (Thomas algorithm on the
// symmetric, strictly diagonally dominant system, so no pivoting is needed).
std::vector<double> naturalSecondDerivatives(const Keys& keys) {
  const std::size_t n = keys.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  std::vector<double> diag(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    diag[i] = 2.0 * (keys.h(i - 1) + keys.h(i));
    rhs[i] = 6.0 * (keys.secant(i) - keys.secant(i - 1));
  }
  for (std::size_t i = 2; i + 1 < n; ++i) {  // eliminate the sub-diagonal h(i-1)
    const double w = keys.h(i - 1) / diag[i - 1];
    diag[i] -= w * keys.h(i - 1);
    rhs[i] -= w * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = (rhs[i] - keys.h(i) * m[i + 1]) / diag[i];
  }
  return m;
}

std::vector<double> fritschCarlsonTangents(const Keys& keys) {
  const std::size_t n = keys.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;  // the caller never asks; this also tells the optimizer m is not empty
  m[0] = keys.secant(0);
  m[n - 1] = keys.secant(n - 2);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double s0 = keys.secant(k - 1), s1 = keys.secant(k);
    m[k] = (s0 > 0.0 && s1 > 0.0) || (s0 < 0.0 && s1 < 0.0) ? 0.5 * (s0 + s1) : 0.0;
  }
  // Shrinking a tangent only moves the neighbouring segment's (a, b) towards the origin, which
  // keeps it inside the monotonicity circle, so one forward pass suffices.
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double s = keys.secant(k);
    if (s == 0.0) {
      m[k] = m[k + 1] = 0.0;
      continue;
    }
    const double a = m[k] / s, b = m[k + 1] / s;
    const double r2 = a * a + b * b;
    if (r2 > 9.0) {
      const double tau = 3.0 / std::sqrt(r2);
      m[k] = tau * a * s;
      m[k + 1] = tau * b * s;
    }
  }
  return m;
}

Handle clampOut(Handle hd, double h) {
  if (hd.dt < 0.0) return {};
  if (hd.dt > h) return {h, hd.dv * (h / hd.dt)};
  return hd;
}

Handle clampIn(Handle hd, double h) {
  if (hd.dt > 0.0) return {};
  if (hd.dt < -h) return {-h, hd.dv * (h / -hd.dt)};
  return hd;
}

// The slope at an end of a Bezier segment: the direction (dt, dv) from the end point to the first
// control point that differs from it, nearest first; 0 when that direction is vertical.
double bezierEndSlope(std::initializer_list<Handle> towards) {
  for (const Handle& d : towards) {
    if (d.dt > 0.0) return d.dv / d.dt;
    if (d.dv != 0.0) return 0.0;
  }
  return 0.0;
}

}  // namespace

Channel::Channel(ChannelSpec spec) : spec_(std::move(spec)) {
  const std::vector<Key>& keys = spec_.keys;
  if (keys.empty()) fail("a channel needs at least one key");
  Keys kv;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const Key& key = keys[k];
    const std::string where = "key " + std::to_string(k);
    if (!finite(key.t)) fail(where + ": time is not finite");
    if (!finite(key.v)) fail(where + ": value is not finite");
    if (k > 0 && !(key.t > keys[k - 1].t)) {
      fail(where + ": time " + str(key.t) + " is not after the previous key's time " +
           str(keys[k - 1].t));
    }
    if (!finite(key.tension) || !finite(key.continuity) || !finite(key.bias)) {
      fail(where + ": tension, continuity and bias must be finite");
    }
    for (const std::optional<Handle>& hd : {key.in, key.out}) {
      if (hd && (!finite(hd->dt) || !finite(hd->dv))) fail(where + ": a handle is not finite");
    }
    kv.t.push_back(key.t);
    kv.v.push_back(key.v);
  }
  lower_ = -std::numeric_limits<double>::infinity();
  upper_ = std::numeric_limits<double>::infinity();
  if (spec_.clamp) {
    const auto [lo, hi] = *spec_.clamp;
    if (std::isnan(lo) || std::isnan(hi) || !(lo <= hi)) {
      fail("clamp range [" + str(lo) + ", " + str(hi) + "] is empty or not a number");
    }
    lower_ = lo;
    upper_ = hi;
  }

  times_ = kv.t;
  firstValue_ = kv.v.front();
  lastValue_ = kv.v.back();
  const std::size_t n = kv.size();
  if (n == 1) return;

  auto kindOf = [&](std::size_t k) { return keys[k].interpolation.value_or(spec_.interpolation); };
  bool anyNatural = false, anyMonotone = false;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    anyNatural = anyNatural || kindOf(k) == Interpolation::Natural;
    anyMonotone = anyMonotone || kindOf(k) == Interpolation::Monotone;
  }
  const std::vector<double> natural =
      anyNatural ? naturalSecondDerivatives(kv) : std::vector<double>{};
  const std::vector<double> monotone =
      anyMonotone ? fritschCarlsonTangents(kv) : std::vector<double>{};

  segments_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    Segment& seg = segments_[k];
    const double h = kv.h(k), v0 = kv.v[k], v1 = kv.v[k + 1];
    const double secant = kv.secant(k);
    seg.c0 = v0;
    double startSlope = 0.0, endSlope = 0.0;
    auto hermite = [&](double m0, double m1) {
      seg.c1 = m0;
      seg.c2 = (3.0 * secant - 2.0 * m0 - m1) / h;
      seg.c3 = (m0 + m1 - 2.0 * secant) / (h * h);
      startSlope = m0;
      endSlope = m1;
    };
    switch (kindOf(k)) {
      case Interpolation::Step:
        break;
      case Interpolation::Linear:
        seg.c1 = startSlope = endSlope = secant;
        break;
      case Interpolation::CatmullRom:
        hermite(catmullRomTangent(kv, k), catmullRomTangent(kv, k + 1));
        break;
      case Interpolation::Natural: {
        const double m0 = natural[k], m1 = natural[k + 1];
        seg.c1 = secant - h * (2.0 * m0 + m1) / 6.0;
        seg.c2 = 0.5 * m0;
        seg.c3 = (m1 - m0) / (6.0 * h);
        startSlope = seg.c1;
        endSlope = secant + h * (m0 + 2.0 * m1) / 6.0;
        break;
      }
      case Interpolation::Monotone:
        hermite(monotone[k], monotone[k + 1]);
        break;
      case Interpolation::Tcb:
        hermite(tcbTangents(kv, keys[k], k).outgoing, tcbTangents(kv, keys[k + 1], k + 1).incoming);
        break;
      case Interpolation::Bezier: {
        const double third = h / 3.0;
        const Handle out = keys[k].out ? clampOut(*keys[k].out, h)
                                       : Handle{third, catmullRomTangent(kv, k) * third};
        const Handle in = keys[k + 1].in ? clampIn(*keys[k + 1].in, h)
                                         : Handle{-third, -catmullRomTangent(kv, k + 1) * third};
        // Control points relative to P0: (x1, a), (x2, b), (h, c).
        const double x1 = out.dt, x2 = h + in.dt;
        const double a = out.dv, b = (v1 - v0) + in.dv, c = v1 - v0;
        const double ya = c + 3.0 * (a - b), yb = 3.0 * (b - 2.0 * a), yc = 3.0 * a;
        if (out.dt == third && in.dt == -third) {
          // Control times at the thirds make t linear in s (s = u / h): a plain cubic in u.
          seg.c1 = yc / h;
          seg.c2 = yb / (h * h);
          seg.c3 = ya / (h * h * h);
        } else {
          seg.bezier = static_cast<std::int32_t>(beziers_.size());
          beziers_.push_back({h + 3.0 * (x1 - x2), 3.0 * (x2 - 2.0 * x1), 3.0 * x1, ya, yb, yc, h});
        }
        startSlope = bezierEndSlope({{x1, a}, {x2, b}, {h, c}});
        endSlope = bezierEndSlope({{h - x2, c - b}, {h - x1, c - a}, {h, c}});
        break;
      }
    }
    if (k == 0) firstSlope_ = startSlope;
    if (k + 2 == n) lastSlope_ = endSlope;
    bool ok = finite(seg.c1) && finite(seg.c2) && finite(seg.c3) && finite(startSlope) &&
              finite(endSlope);
    if (seg.bezier >= 0) {
      const Bezier& bz = beziers_.back();
      ok = ok && finite(bz.xa) && finite(bz.xb) && finite(bz.xc) && finite(bz.ya) &&
           finite(bz.yb) && finite(bz.yc);
    }
    if (!ok) {
      fail("the curve between key " + std::to_string(k) + " and key " + std::to_string(k + 1) +
           " is not finite (keys too close in time or values too large)");
    }
  }
}

double Channel::evaluate(std::size_t segment, double u) const {
  const Segment& seg = segments_[segment];
  if (seg.bezier < 0) [[likely]] {
    return seg.c0 + u * (seg.c1 + u * (seg.c2 + u * seg.c3));
  }
  const Bezier& bz = beziers_[static_cast<std::size_t>(seg.bezier)];
  // Solve t(s) = u. t(s) is non-decreasing (handles are clamped), so [lo, hi] always brackets the
  // root; Newton converges in a few steps, bisection covers flat spots where t'(s) = 0.
  const double tolerance = 4.0 * std::numeric_limits<double>::epsilon() * bz.h;
  double s = u / bz.h, lo = 0.0, hi = 1.0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = ((bz.xa * s + bz.xb) * s + bz.xc) * s - u;
    if (std::abs(f) <= tolerance) break;
    if (f < 0.0) {
      lo = s;
    } else {
      hi = s;
    }
    const double slope = (3.0 * bz.xa * s + 2.0 * bz.xb) * s + bz.xc;
    double next = s - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // also catches slope == 0 (inf, NaN)
    if (next == s) break;
    s = next;
  }
  return seg.c0 + ((bz.ya * s + bz.yb) * s + bz.yc) * s;
}

double Channel::sampleInside(double t, std::size_t& segmentHint) const {
  // Precondition: times_.front() <= t < times_.back().
  const std::size_t k = findSegment(times_, t, segmentHint);
  return evaluate(k, t - times_[k]);
}

double Channel::sample(double t) const {
  std::size_t hint = std::numeric_limits<std::size_t>::max();
  return sample(t, hint);
}

double Channel::sample(double t, std::size_t& segmentHint) const {
  const double first = times_.front(), last = times_.back();
  double v = 0.0;
  if (t >= first && t < last) [[likely]] {
    v = sampleInside(t, segmentHint);
  } else if (segments_.empty() || t == last) {
    v = t < first ? firstValue_ : lastValue_;
  } else {
    switch (spec_.extrapolation) {
      case Extrapolation::Hold:
        v = t < first ? firstValue_ : lastValue_;
        break;
      case Extrapolation::Linear:
        v = t < first ? firstValue_ + firstSlope_ * (t - first)
                      : lastValue_ + lastSlope_ * (t - last);
        break;
      case Extrapolation::Cycle:
      case Extrapolation::CycleOffset:
      case Extrapolation::PingPong: {
        const WrappedTime w = wrapTime(t, first, last, spec_.extrapolation);
        v = w.t >= last ? lastValue_ : sampleInside(w.t, segmentHint);
        if (spec_.extrapolation == Extrapolation::CycleOffset)
          v += w.cycle * (lastValue_ - firstValue_);
        break;
      }
    }
  }
  return std::min(std::max(v, lower_), upper_);
}

}  // namespace articula::animation
