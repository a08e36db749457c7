#include "kinematics/figure.hpp"

#include <cmath>
#include <stdexcept>
#include <unordered_set>
#include <utility>

#include "kinematics/sin_cos.hpp"

namespace articula::kinematics {
namespace {

using detail::FkStep;
using Matrix34 = Eigen::Matrix<double, 3, 4>;

[[noreturn]] void reject(size_t link, const std::string& name, const std::string& what) {
  throw std::invalid_argument("figure: link " + std::to_string(link) + " ('" + name +
                              "'): " + what);
}

void validate(const std::vector<LinkSpec>& specs) {
  if (specs.empty()) throw std::invalid_argument("figure: no links");
  std::unordered_set<std::string_view> seen;
  seen.reserve(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    const LinkSpec& spec = specs[i];
    const JointPlacement& joint = spec.joint;
    if (i == 0) {
      if (spec.parent != -1) reject(i, spec.name, "the root (first link) must have parent -1");
      if (joint.type != JointType::Fixed) {
        reject(i, spec.name,
               "the root's joint must be fixed (a moving root is animated through X_WR)");
      }
    } else if (spec.parent < 0 || static_cast<size_t>(spec.parent) >= i) {
      reject(i, spec.name,
             "parent index " + std::to_string(spec.parent) + " is not an earlier link (0.." +
                 std::to_string(i - 1) + ")");
    }
    if (!seen.insert(spec.name).second) reject(i, spec.name, "duplicate link name");
    if (!joint.X_PJ.matrix().allFinite() || !joint.X_JL.matrix().allFinite() ||
        !joint.axis.allFinite() || !std::isfinite(joint.offset)) {
      reject(i, spec.name, "joint placement, axis or offset is not finite");
    }
    // Written so that a NaN norm fails too.
    if (joint.type != JointType::Fixed &&
        !(std::abs(joint.axis.norm() - 1.0) <= kAxisUnitTolerance)) {
      reject(i, spec.name, "joint axis is not a unit vector");
    }
    if (spec.limits && !(spec.limits->lower <= spec.limits->upper)) {
      reject(i, spec.name, "joint limits have lower > upper");
    }
  }
}

// A rotation whose z column is the unit vector u. Built from the world axis least aligned with u,
// so that axis-aligned u give exact 0 and 1 entries rather than a quaternion's rounding.
Eigen::Matrix3d rotationTakingZTo(const Eigen::Vector3d& u) {
  Eigen::Index least = 0;
  u.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d x = Eigen::Vector3d::Unit(least).cross(u).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = u.cross(x);
  R.col(2) = u;
  return R;
}

Matrix34 topRows(const Eigen::Isometry3d& X) {
  return X.matrix().topRows<3>();
}

// Exact comparisons on purpose: only a placement that really is the identity (or has no rotation)
// may skip work, or the shortcut would change the pose.
FkStep::Shape shapeOf(const Matrix34& X) {
  if (X.leftCols<3>() != Eigen::Matrix3d::Identity()) return FkStep::Shape::General;
  return X.col(3).isZero(0.0) ? FkStep::Shape::Identity : FkStep::Shape::Translation;
}

FkStep compile(const LinkSpec& spec, int q) {
  const JointPlacement& joint = spec.joint;
  FkStep step;
  step.parent = spec.parent;
  step.offset = joint.offset;
  step.q = q;
  if (joint.type == JointType::Fixed) {
    step.X_PJ = topRows(joint.X_PJ * joint.X_JL);
  } else {
    step.motion =
        joint.type == JointType::Revolute ? FkStep::Motion::Rotate : FkStep::Motion::Translate;
    const Eigen::Vector3d& u = joint.axis;
    Eigen::Index k = 0;
    // Exactly on a coordinate axis: one non-zero component, and it is +-1.
    const bool axisAligned = (u.array() != 0.0).count() == 1 && u.cwiseAbs().maxCoeff(&k) == 1.0;
    if (axisAligned) {
      step.axis = static_cast<std::uint8_t>(k);
      step.sign = u[k];
      step.X_PJ = topRows(joint.X_PJ);
      step.X_JL = topRows(joint.X_JL);
    } else {
      // X_PJ * M_u(q) * X_JL == (X_PJ * R_u) * M_z(q) * (R_u^T * X_JL), since R_u M_z R_u^T = M_u.
      Eigen::Isometry3d R_u = Eigen::Isometry3d::Identity();
      R_u.linear() = rotationTakingZTo(u);
      step.axis = 2;
      step.X_PJ = topRows(joint.X_PJ * R_u);
      step.X_JL = topRows(R_u.inverse(Eigen::Isometry) * joint.X_JL);
    }
  }
  step.shapePJ = shapeOf(step.X_PJ);
  step.shapeJL = shapeOf(step.X_JL);
  return step;
}

}  // namespace

Figure::Figure(std::vector<LinkSpec> specs) {
  validate(specs);
  const size_t n = specs.size();
  names_.reserve(n);
  parents_.reserve(n);
  jointIndex_.reserve(n);
  joints_.reserve(n);
  limits_.reserve(n);
  steps_.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    LinkSpec& spec = specs[i];
    if (spec.joint.type == JointType::Fixed) {
      jointIndex_.push_back(-1);
    } else {
      spec.joint.axis.normalize();
      jointIndex_.push_back(dof_);
      jointLink_.push_back(static_cast<int>(i));
      ++dof_;
    }
    steps_.push_back(compile(spec, jointIndex_.back()));
    names_.push_back(std::move(spec.name));
    parents_.push_back(spec.parent);
    joints_.push_back(spec.joint);
    limits_.push_back(spec.limits);
  }
}

int Figure::findLink(std::string_view name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Isometry3d jointMotion(const JointPlacement& joint, double q) {
  const double amount = q + joint.offset;
  switch (joint.type) {
    case JointType::Revolute:
      return Eigen::Isometry3d(Eigen::AngleAxisd(amount, joint.axis));
    case JointType::Prismatic:
      return Eigen::Isometry3d(Eigen::Translation3d(amount * joint.axis));
    case JointType::Fixed:
      break;
  }
  return Eigen::Isometry3d::Identity();
}

Eigen::Isometry3d linkPlacement(const JointPlacement& joint, double q) {
  return joint.X_PJ * jointMotion(joint, q) * joint.X_JL;
}

namespace {

// X_AC = X_AB * X_BC on 3x4 [R | p] blocks, doing only the work the shape of X_BC needs:
// [R_AB | p_AB] [R_BC | p_BC] = [R_AB R_BC | R_AB p_BC + p_AB]. X_AC must not alias X_AB.
template <typename Out, typename In>
inline void compose(Out&& X_AC, const In& X_AB, const Matrix34& X_BC, FkStep::Shape shape) {
  // An if chain rather than a switch: every path writes X_AC, which g++ can then see.
  if (shape == FkStep::Shape::Identity) {
    X_AC = X_AB;
  } else if (shape == FkStep::Shape::Translation) {
    X_AC.template leftCols<3>() = X_AB.template leftCols<3>();
    X_AC.col(3).noalias() = X_AB.template leftCols<3>() * X_BC.col(3) + X_AB.col(3);
  } else {
    X_AC.noalias() = X_AB.template leftCols<3>() * X_BC;
    X_AC.col(3) += X_AB.col(3);
  }
}

// X_WJ * M for a motion about or along axis K of J by `amount` (rad or m). A rotation mixes only
// the other two columns a, b (for z: x' = c x + s y, y' = c y - s x; the same cyclically for x and
// y); a translation moves only p. K is a template parameter so that the columns are fixed at
// compile time and X_WJ can stay in registers.
template <int K>
void applyMotion(Matrix34& X_WJ, FkStep::Motion motion, double amount) {
  constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
  if (motion == FkStep::Motion::Rotate) {
    const auto [s, c] = detail::sinCos(amount);
    const Eigen::Vector3d column_a = X_WJ.col(a);
    X_WJ.col(a) = c * column_a + s * X_WJ.col(b);
    X_WJ.col(b) = c * X_WJ.col(b) - s * column_a;
  } else if (motion == FkStep::Motion::Translate) {
    X_WJ.col(3) += amount * X_WJ.col(K);
  }
}

}  // namespace

void forwardKinematics(const Figure& figure, const Eigen::Isometry3d& X_WR,
                       std::span<const double> q, std::span<Eigen::Isometry3d> X_WL) {
  const std::vector<FkStep>& steps = figure.steps_;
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
  Eigen::Isometry3d* const X_WL0 = X_WL.data();
  for (size_t i = 0; i < count; ++i) {
    const FkStep& step = step0[i];
    const Eigen::Matrix4d& X_WP = step.parent < 0 ? X_WR.matrix() : X_WL0[step.parent].matrix();

    Matrix34 X_WJ;
    compose(X_WJ, X_WP.topRows<3>(), step.X_PJ, step.shapePJ);
    if (step.motion != FkStep::Motion::None) {
      const double amount = step.sign * (q0[step.q] + step.offset);
      switch (step.axis) {
        case 0:
          applyMotion<0>(X_WJ, step.motion, amount);
          break;
        case 1:
          applyMotion<1>(X_WJ, step.motion, amount);
          break;
        default:
          applyMotion<2>(X_WJ, step.motion, amount);
          break;
      }
    }
    Eigen::Matrix4d& X_WLi = X_WL0[i].matrix();
    compose(X_WLi.topRows<3>(), X_WJ, step.X_JL, step.shapeJL);
    X_WLi.row(3) = Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0);
  }
}

}  // namespace articula::kinematics
