// The forward kinematics loop over a figure's compiled program (kinematics/detail/fk_program.hpp).
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "kinematics/figure.hpp"
#include "kinematics/sin_cos.hpp"

namespace articula::kinematics {
namespace {

using detail::Double2;
using detail::FkStep;

[[gnu::always_inline]] inline Double2 load2(const double* p) {
  Double2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// From 16-byte aligned memory: g++ can then use it as an SSE2 memory operand directly.
[[gnu::always_inline]] inline Double2 load2(const detail::FkPacket& p) {
  Double2 v;
  std::memcpy(&v, __builtin_assume_aligned(p.lanes.data(), 16), sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store2(double* p, Double2 v) {
  std::memcpy(p, &v, sizeof v);
}

// The loop's working pose, the top three rows of [R | p; 0 0 0 1]: col[c] holds rows 0 and 1 of
// column c as a packet, row2 row 2 as four doubles. Twelve doubles in eight SSE registers, no lane
// wasted on the constant bottom row, and few enough registers that the pose can stay in them from
// one link to the next. (Row 2 is kept as scalars because g++ keeps a vector whose lanes are
// written one at a time in memory, and reading it back whole then stalls on the two stores.)
struct Pose {
  Double2 col[4];
  double row2[4];
};

// Reads rows 0..2 only: the bottom row of an Isometry3d is not trusted (nor even read).
[[gnu::always_inline]] inline Pose loadPose(const Eigen::Isometry3d& X) {
  const double* m = X.data();  // column-major 4x4
  Pose P;
  for (int c = 0; c < 4; ++c) {
    P.col[c] = load2(m + 4 * c);
    P.row2[c] = m[4 * c + 2];
  }
  return P;
}

[[gnu::always_inline]] inline void storePose(Eigen::Isometry3d& X, const Pose& P) {
  double* m = X.data();
  for (int c = 0; c < 4; ++c) {
    store2(m + 4 * c, P.col[c]);
    m[4 * c + 2] = P.row2[c];
    m[4 * c + 3] = c == 3 ? 1.0 : 0.0;
  }
}

// One revolute joint's (or AboutK placement's) cosine and sine, each in both lanes.
struct Rotation {
  Double2 cc;
  Double2 ss;
};

// A = A * M for the rotation about axis K: it mixes only the other two columns a, b (for z:
// x' = c x + s y, y' = c y - s x; the same cyclically for x and y). K is a template parameter so
// that the columns are fixed at compile time and A stays in registers.
template <int K>
[[gnu::always_inline]] inline void rotate(Pose& A, const Rotation& R) {
  constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
  const Double2 col_a = A.col[a];
  A.col[a] = R.cc * col_a + R.ss * A.col[b];
  A.col[b] = R.cc * A.col[b] - R.ss * col_a;
  const double c = R.cc[0], s = R.ss[0];
  const double row2_a = A.row2[a];
  A.row2[a] = c * row2_a + s * A.row2[b];
  A.row2[b] = c * A.row2[b] - s * row2_a;
}

// A = A * X for a fixed placement X (packed by packPlacement at x), doing only the work its shape
// needs: [R_A | p_A] [R_X | p_X] = [R_A R_X | R_A p_X + p_A]. Rows 0 and 1 column by column, each
// column of the product a sum of A's columns scaled by broadcast entries of X.

// Translation: p_A += R_A p_X.
[[gnu::always_inline]] inline void multiplyTranslation(Pose& A, const detail::FkPacket* x) {
  const Double2 t0 = load2(x[0]), t1 = load2(x[1]), t2 = load2(x[2]);
  A.col[3] = (A.col[0] * t0 + A.col[1] * t1) + (A.col[2] * t2 + A.col[3]);
  A.row2[3] = (A.row2[0] * t0[0] + A.row2[1] * t1[0]) + (A.row2[2] * t2[0] + A.row2[3]);
}

// AboutK: the translation, then, since [R | p] = [I | p] [R | 0], the rotation about axis K.
template <int K>
[[gnu::always_inline]] inline void multiplyAbout(Pose& A, const detail::FkPacket* x) {
  multiplyTranslation(A, x);
  rotate<K>(A, Rotation{load2(x[3]), load2(x[4])});
}

// General; row 2 as (a0, a1, a2) times X's rows, two columns at a time. Row 2 first, so that its
// inputs die before the columns' outputs are live (fewer registers in use at once).
[[gnu::always_inline]] inline void multiplyGeneral(Pose& A, const detail::FkPacket* x) {
  const Double2 a0{A.row2[0], A.row2[0]};
  const Double2 a1{A.row2[1], A.row2[1]};
  const Double2 a2{A.row2[2], A.row2[2]};
  const Double2 row2_01 = (a0 * load2(x[12]) + a1 * load2(x[14])) + a2 * load2(x[16]);
  const Double2 row2_23 = (a0 * load2(x[13]) + a1 * load2(x[15])) +
                          (a2 * load2(x[17]) + Double2{0.0, A.row2[3]});
  A.row2[0] = row2_01[0];
  A.row2[1] = row2_01[1];
  A.row2[2] = row2_23[0];
  A.row2[3] = row2_23[1];
  const Double2 col3 = (A.col[0] * load2(x[9]) + A.col[1] * load2(x[10])) +
                       (A.col[2] * load2(x[11]) + A.col[3]);
  Double2 col[3];
  for (int c = 0; c < 3; ++c) {
    col[c] = (A.col[0] * load2(x[3 * c]) + A.col[1] * load2(x[3 * c + 1])) +
             A.col[2] * load2(x[3 * c + 2]);
  }
  for (int c = 0; c < 3; ++c) A.col[c] = col[c];
  A.col[3] = col3;
}

[[gnu::always_inline]] inline void multiply(Pose& A, const detail::FkPacket* x,
                                            FkStep::Shape shape) {
  switch (shape) {
    case FkStep::Shape::Identity:
      break;
    case FkStep::Shape::Translation:
      multiplyTranslation(A, x);
      break;
    case FkStep::Shape::AboutX:
      multiplyAbout<0>(A, x);
      break;
    case FkStep::Shape::AboutY:
      multiplyAbout<1>(A, x);
      break;
    case FkStep::Shape::AboutZ:
      multiplyAbout<2>(A, x);
      break;
    case FkStep::Shape::General:
      multiplyGeneral(A, x);
      break;
  }
}

// A = A * M for the translation along axis K by d.
template <int K>
[[gnu::always_inline]] inline void translate(Pose& A, double d) {
  A.col[3] += Double2{d, d} * A.col[K];
  A.row2[3] += d * A.row2[K];
}

// rotate<K> and translate<K> for the axis K (0, 1, 2) that a step holds at run time.
[[gnu::always_inline]] inline void rotateAbout(Pose& A, std::uint8_t axis, const Rotation& R) {
  switch (axis) {
    case 0:
      rotate<0>(A, R);
      break;
    case 1:
      rotate<1>(A, R);
      break;
    default:
      rotate<2>(A, R);
      break;
  }
}

[[gnu::always_inline]] inline void translateAlong(Pose& A, std::uint8_t axis, double d) {
  switch (axis) {
    case 0:
      translate<0>(A, d);
      break;
    case 1:
      translate<1>(A, d);
      break;
    default:
      translate<2>(A, d);
      break;
  }
}

// The sines and cosines of the revolute and helical joints' angles, evaluated two at a time
// (detail::sinCos2) a block ahead of the links that use them: the evaluations are independent of
// each other and of the chain of poses, so they overlap freely.
class Rotations {
 public:
  Rotations(const detail::FkAnglePair* pairs, size_t pairCount, const double* q)
      : pairs_(pairs), pairsLeft_(pairCount), q_(q) {}

  // Evaluates the next block of (up to) 2 * kPairs joints, in link order, into values(); returns
  // the end of the block. The caller keeps its place in the block in locals, not in this object,
  // whose address this out-of-line call takes.
  [[gnu::noinline]] const Rotation* refill() {
    const size_t n = std::min(kPairs, pairsLeft_);
    for (size_t p = 0; p < n; ++p) {
      const detail::FkAnglePair& pair = pairs_[p];
      const Double2 q{q_[pair.joint[0]], q_[pair.joint[1]]};
      const detail::SinCos2 sc =
          detail::sinCos2(load2(pair.sign) * (q + load2(pair.offset)));
      values_[2 * p] = {Double2{sc.cos[0], sc.cos[0]}, Double2{sc.sin[0], sc.sin[0]}};
      values_[2 * p + 1] = {Double2{sc.cos[1], sc.cos[1]}, Double2{sc.sin[1], sc.sin[1]}};
    }
    pairs_ += n;
    pairsLeft_ -= n;
    return values_ + 2 * n;
  }

  const Rotation* values() const { return values_; }

 private:
  static constexpr size_t kPairs = 16;

  const detail::FkAnglePair* pairs_;
  size_t pairsLeft_;
  const double* q_;
  Rotation values_[2 * kPairs];
};

}  // namespace

void forwardKinematics(const Figure& figure, const Eigen::Isometry3d& X_WR,
                       std::span<const double> q, std::span<Eigen::Isometry3d> X_WL) {
  const detail::FkProgram& program = figure.program_;
  const std::vector<FkStep>& steps = program.steps;
  if (q.size() != static_cast<size_t>(figure.dof())) {
    throw std::invalid_argument("forwardKinematics: " + std::to_string(q.size()) +
                                " joint values for " + std::to_string(figure.dof()) + " joints");
  }
  if (X_WL.size() != steps.size()) {
    throw std::invalid_argument("forwardKinematics: room for " + std::to_string(X_WL.size()) +
                                " poses, the figure has " + std::to_string(steps.size()) +
                                " links");
  }
  // Plain pointers and a local count: stores into X_WL could, as far as the compiler knows,
  // change the vector's size or the span, which would then be reloaded on every iteration.
  const FkStep* const step0 = steps.data();
  const size_t count = steps.size();
  const double* const q0 = q.data();
  const detail::FkPacket* const packets = program.packets.data();
  Eigen::Isometry3d* const X_WL0 = X_WL.data();
  // The parent's pose: read before X_WL[0] is written (X_WR may alias it), and afterwards carried
  // over in registers from one link to the next whenever the parent is the previous link.
  // Carried over as separate scalars and packets rather than as a Pose: g++ keeps a loop-carried
  // struct of this size in memory (a store and a reload on the chain of poses every link).
  Double2 c0, c1, c2, c3;
  double r0, r1, r2, r3;
  {
    const Pose root = loadPose(X_WR);
    c0 = root.col[0], c1 = root.col[1], c2 = root.col[2], c3 = root.col[3];
    r0 = root.row2[0], r1 = root.row2[1], r2 = root.row2[2], r3 = root.row2[3];
  }
  Rotations rotations(program.anglePairs.data(), program.anglePairs.size(), q0);
  const Rotation* rotation = rotations.values();
  const Rotation* rotationsEnd = rotations.refill();
  const auto nextRotation = [&]() -> const Rotation& {
    if (rotation == rotationsEnd) [[unlikely]] {
      rotationsEnd = rotations.refill();
      rotation = rotations.values();
    }
    return *rotation++;
  };
  for (size_t i = 0; i < count; ++i) {
    const FkStep& step = step0[i];
    Pose P = static_cast<size_t>(step.parent + 1) == i
                 ? Pose{{c0, c1, c2, c3}, {r0, r1, r2, r3}}
                 : loadPose(X_WL0[step.parent]);
    const detail::FkPacket* const X_PJ = packets + step.firstPacketPJ;
    const detail::FkPacket* const X_JL = packets + step.firstPacketJL;
    // The common links have their own straight-line code (see FkStep::Kind); the rest go through
    // the general path one stage at a time.
    switch (step.kind) {
      case FkStep::Kind::RotateZ_Translation:
        rotate<2>(P, nextRotation());
        multiplyTranslation(P, X_JL);
        break;
      case FkStep::Kind::RotateZ_AboutX:
        rotate<2>(P, nextRotation());
        multiplyAbout<0>(P, X_JL);
        break;
      case FkStep::Kind::AboutX_RotateZ:
        multiplyAbout<0>(P, X_PJ);
        rotate<2>(P, nextRotation());
        break;
      case FkStep::Kind::Translation_RotateX_Translation:
        multiplyTranslation(P, X_PJ);
        rotate<0>(P, nextRotation());
        multiplyTranslation(P, X_JL);
        break;
      case FkStep::Kind::Translation_RotateY_Translation:
        multiplyTranslation(P, X_PJ);
        rotate<1>(P, nextRotation());
        multiplyTranslation(P, X_JL);
        break;
      case FkStep::Kind::Translation_RotateZ_Translation:
        multiplyTranslation(P, X_PJ);
        rotate<2>(P, nextRotation());
        multiplyTranslation(P, X_JL);
        break;
      case FkStep::Kind::Other:
        multiply(P, X_PJ, step.shapePJ);
        switch (step.motion) {
          case FkStep::Motion::None:
            break;
          case FkStep::Motion::Rotate:
            rotateAbout(P, step.axis, nextRotation());
            break;
          case FkStep::Motion::Translate:
            translateAlong(P, step.axis, step.travel * (q0[step.q] + step.offset));
            break;
          case FkStep::Motion::Screw:
            // The rotation about the axis leaves the axis' column as it was, so the translation
            // along it may follow (the two commute).
            rotateAbout(P, step.axis, nextRotation());
            translateAlong(P, step.axis, step.travel * (q0[step.q] + step.offset));
            break;
        }
        multiply(P, X_JL, step.shapeJL);
        break;
    }
    storePose(X_WL0[i], P);
    c0 = P.col[0], c1 = P.col[1], c2 = P.col[2], c3 = P.col[3];
    r0 = P.row2[0], r1 = P.row2[1], r2 = P.row2[2], r3 = P.row2[3];
  }
}

}  // namespace articula::kinematics
