#pragma once
// One animated scalar (a joint variable, a root coordinate, ...) as key-frames and the curve
// through them.
//
// Units: times in seconds, values in whatever the caller animates (radians, metres); handle and
// tangent slopes are value units per second. Nothing here knows what the value drives.
//
// The curve, segment by segment. Segment k runs from key k to key k+1 (h = t[k+1] - t[k]) and uses
// keys[k].interpolation, else the channel's default. Every kind passes through its keys; sampling
// at a key's time returns that key's value exactly (before clamping). Tangents m are slopes dv/dt.
//   Step        v[k] on [t[k], t[k+1]); the next key's value from t[k+1] on.
//   Linear      the straight line between the two keys.
//   CatmullRom  cubic Hermite with m[k] = (v[k+1] - v[k-1]) / (t[k+1] - t[k-1]) at inner keys and
//               the one-sided secant slope at the first and the last key.
//   Natural     the C2 cubic spline through ALL keys of the channel with zero second derivative at
//               both ends (also when only some segments are natural: those segments are pieces of
//               that one spline).
//   Monotone    cubic Hermite with Fritsch-Carlson tangents, computed over all keys: start from the
//               mean of the two neighbouring secants (0 where they differ in sign or one is 0, the
//               secant itself at the ends), then scale both tangents of a segment by 3/sqrt(a²+b²)
//               when a² + b² > 9 (a, b the tangents over the segment's secant). A segment never
//               leaves the range of its two key values, so there is no overshoot.
//   Bezier      the cubic Bezier in the (t, v) plane with P0 = (t[k], v[k]), P1 = P0 + out[k],
//               P2 = P3 + in[k+1], P3 = (t[k+1], v[k+1]); the curve parameter for a time is found
//               by safeguarded Newton iteration (bisection whenever a step would leave the
//               bracket). Handle clamping, so that time stays monotone along the curve: an out
//               handle with dt > h is scaled by h/dt (dt and dv alike, so its direction is kept);
//               one with dt < 0 points backwards in time, has no direction that could be kept, and
//               collapses to (0, 0). The in handle likewise with dt in [-h, 0]. With both control
//               times inside the segment, t(s) is non-decreasing. A missing handle is automatic:
//               dt = ±h/3 and the Catmull-Rom tangent at its key, so a segment without handles IS
//               CatmullRom.
//   Tcb         Kochanek-Bartels: cubic Hermite whose tangents at key k, with tension T, continuity
//               C, bias B of key k, d0 = v[k] - v[k-1], d1 = v[k+1] - v[k], S = t[k+1] - t[k-1]:
//                 outgoing (starts segment k): ((1-T)(1+C)(1+B) d0 + (1-T)(1-C)(1-B) d1) / S
//                 incoming (ends segment k-1): ((1-T)(1-C)(1+B) d0 + (1-T)(1+C)(1-B) d1) / S
//               This is the textbook formula for unit spacing (tangents per segment parameter)
//               with Kochanek and Bartels' timing adjustment: the outgoing tangent scaled by
//               2 h[k] / (h[k-1] + h[k]), the incoming one by 2 h[k-1] / (h[k-1] + h[k]), then
//               converted to slopes per second. With T = C = B = 0 both are the Catmull-Rom tangent
//               above for any spacing; T = 1 gives zero tangents. At the first and last key the
//               missing neighbour is a phantom key that continues the end secant (d0 = d1 and
//               h[-1] = h[0]), so all-zero TCB again gives the one-sided secant there.
//
// Extrapolation (for t < first key and t > last key):
//   Hold         the end key's value.
//   Linear       the end value plus the curve's slope at that end times the distance. The slope is
//                that of the end segment (0 for Step; for Bezier the direction of the end handle,
//                or of the next distinct control point if the handle is (0, 0); a vertical end
//                handle, dt = 0 and dv != 0, gives slope 0).
//   Cycle        periodic with period last - first (the curve on [first, last) repeats; a time just
//                before a period boundary gives the last key's value).
//   CycleOffset  like Cycle, and every period adds v[last] - v[first], so the curve continues from
//                the last value without a jump.
//   PingPong     forward, then backward, then forward again (period 2 (last - first)).
// A channel with a single key is constant. Clamping, if any, is applied last, to every sample.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "animation/interpolation.hpp"

namespace articula::animation {

// A Bezier handle, relative to its key: time offset (s) and value offset.
struct Handle {
  double dt = 0.0;
  double dv = 0.0;
};

struct Key {
  double t = 0.0;  // seconds
  double v = 0.0;
  // The empty braces let designated initializers leave these out without a g++ 12
  // -Wmissing-field-initializers warning.
  std::optional<Interpolation> interpolation{};        // for the segment that STARTS at this key
  std::optional<Handle> in{}, out{};                   // Bezier handles; automatic when absent
  double tension = 0.0, continuity = 0.0, bias = 0.0;  // TCB, usually in [-1, 1]
};

struct ChannelSpec {
  std::vector<Key> keys{};
  Interpolation interpolation = Interpolation::CatmullRom;  // for segments whose key has none
  Extrapolation extrapolation = Extrapolation::Hold;  // before the first and after the last key
  std::optional<std::pair<double, double>> clamp{};   // (lower, upper), e.g. joint limits
};

// An immutable, validated channel. The constructor turns every segment into a cubic polynomial in
// the time since its first key (or, for Bezier segments with free handles, the curve's power
// coefficients), so sampling is a segment search plus a Horner evaluation. Sampling is const,
// allocates nothing and may run concurrently from several threads.
class Channel {
 public:
  // Preconditions, checked (std::invalid_argument; the scene loader validates first with file
  // locations): at least one key; times finite and strictly increasing; values, handles and TCB
  // parameters finite; clamp bounds not NaN and lower <= upper (infinite bounds are allowed);
  // the keys not so close in time, or so large in value, that a segment's curve is not finite.
  explicit Channel(ChannelSpec spec);

  // The curve's value at time t (seconds; finite). Before/after the keys: the extrapolation.
  double sample(double t) const;
  // The same value, bit for bit, found faster when successive calls move forward a little (frame
  // after frame): segmentHint is where the last search ended. Any value is accepted (start with
  // 0); it is updated for the next call. One hint per channel and sampling thread.
  double sample(double t, std::size_t& segmentHint) const;

  double firstTime() const { return times_.front(); }
  double lastTime() const { return times_.back(); }
  const ChannelSpec& spec() const { return spec_; }

 private:
  struct Segment {
    // v(u) = c0 + c1 u + c2 u² + c3 u³, u = t - t[k] in seconds; unused for a free Bezier.
    double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0;
    std::int32_t bezier = -1;  // index into beziers_, or -1 for a polynomial segment
  };
  // A Bezier segment whose time is not linear in the curve parameter s in [0, 1]:
  // t(s) - t[k] = ((xa s + xb) s + xc) s,  v(s) = v[k] + ((ya s + yb) s + yc) s.
  struct Bezier {
    double xa = 0.0, xb = 0.0, xc = 0.0;
    double ya = 0.0, yb = 0.0, yc = 0.0;
    double h = 0.0;
  };

  double sampleInside(double t, std::size_t& segmentHint) const;
  double evaluate(std::size_t segment, double u) const;

  ChannelSpec spec_;
  std::vector<double> times_;  // key times, contiguous for the search
  std::vector<Segment> segments_;
  std::vector<Bezier> beziers_;
  double firstValue_ = 0.0, lastValue_ = 0.0;
  double firstSlope_ = 0.0, lastSlope_ = 0.0;  // for Extrapolation::Linear
  double lower_ = 0.0, upper_ = 0.0;           // the clamp, ±infinity when there is none
};

}  // namespace articula::animation
