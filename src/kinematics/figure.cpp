#include "kinematics/figure.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>
#include <utility>

namespace articula::kinematics {
namespace {

using detail::FkStep;
using Matrix34 = Eigen::Matrix<double, 3, 4>;

[[noreturn]] void reject(size_t link, const std::string& name, const std::string& what) {
  throw std::invalid_argument("figure: link " + std::to_string(link) + " ('" + name +
                              "'): " + what);
}

const std::string& ownJointName(const LinkSpec& spec) {
  return spec.jointName.empty() ? spec.name : spec.jointName;
}

void validateMimic(const std::vector<LinkSpec>& specs, size_t i) {
  const LinkSpec& spec = specs[i];
  const Mimic& mimic = *spec.mimic;
  const JointVariable variable = jointTraits(spec.joint.type).variable;
  if (variable == JointVariable::None) reject(i, spec.name, "a fixed joint cannot be a mimic");
  if (mimic.link < 0 || static_cast<size_t>(mimic.link) >= specs.size() ||
      static_cast<size_t>(mimic.link) == i) {
    reject(i, spec.name, "mimic link index " + std::to_string(mimic.link) + " is not another link");
  }
  const LinkSpec& source = specs[static_cast<size_t>(mimic.link)];
  if (source.mimic) reject(i, spec.name, "mimics '" + source.name + "', which is a mimic itself");
  if (jointTraits(source.joint.type).variable != variable) {
    reject(i, spec.name, "mimics '" + source.name + "', whose joint variable is of another kind");
  }
  if (!std::isfinite(mimic.multiplier) || !std::isfinite(mimic.offset)) {
    reject(i, spec.name, "mimic multiplier or offset is not finite");
  }
}

void validate(const std::vector<LinkSpec>& specs) {
  if (specs.empty()) throw std::invalid_argument("figure: no links");
  std::unordered_set<std::string_view> seen, seenJoints;
  seen.reserve(specs.size());
  seenJoints.reserve(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    const LinkSpec& spec = specs[i];
    const Joint& joint = spec.joint;
    const JointTraits traits = jointTraits(joint.type);
    const bool moves = traits.variable != JointVariable::None;
    if (i == 0) {
      if (spec.parent != -1) reject(i, spec.name, "the root (first link) must have parent -1");
      if (moves) {
        reject(i, spec.name,
               "the root's joint must be fixed (a moving root is animated through X_WR)");
      }
    } else if (spec.parent < 0 || static_cast<size_t>(spec.parent) >= i) {
      reject(i, spec.name,
             "parent index " + std::to_string(spec.parent) + " is not an earlier link (0.." +
                 std::to_string(i - 1) + ")");
    }
    if (!seen.insert(spec.name).second) reject(i, spec.name, "duplicate link name");
    if (moves && !seenJoints.insert(ownJointName(spec)).second) {
      reject(i, spec.name, "duplicate joint name '" + ownJointName(spec) + "'");
    }
    if (spec.mimic) validateMimic(specs, i);
    if (!joint.X_PJ.matrix().allFinite() || !joint.X_JL.matrix().allFinite() ||
        !joint.axis.allFinite() || !std::isfinite(joint.offset)) {
      reject(i, spec.name, "joint placement, axis or offset is not finite");
    }
    if (!std::isfinite(joint.pitch)) reject(i, spec.name, "joint pitch is not finite");
    // Only a screw has a pitch: on any other joint it would be silently ignored.
    const bool screw = traits.rotates && traits.translates;
    if (joint.pitch != 0.0 && !screw) {
      reject(i, spec.name, "joint pitch is not 0 on a joint that is not helical");
    }
    // Written so that a NaN norm fails too.
    if (moves && !(std::abs(joint.axis.norm() - 1.0) <= kAxisUnitTolerance)) {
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

// Exact comparisons on purpose: only a placement whose zeros and ones are exact may skip the work
// they stand for, or the shortcut would change the pose. (A product term skipped is a term times
// an exact 0 or 1, so the result is the same up to the sign of a zero.)
FkStep::Shape shapeOf(const Matrix34& X) {
  const Eigen::Matrix3d R = X.leftCols<3>();
  if (R == Eigen::Matrix3d::Identity()) {
    return X.col(3).isZero(0.0) ? FkStep::Shape::Identity : FkStep::Shape::Translation;
  }
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    if (R.row(k) == Eigen::RowVector3d::Unit(k) && R.col(k) == Eigen::Vector3d::Unit(k) &&
        R(a, a) == R(b, b) && R(a, b) == -R(b, a)) {
      return static_cast<FkStep::Shape>(static_cast<int>(FkStep::Shape::AboutX) + k);
    }
  }
  return FkStep::Shape::General;
}

// Appends the fixed placement X of the given shape to the packet pool, in the layout multiply()
// reads, and returns where it starts. With X = [R | p], two doubles per packet:
//   Translation: p0 p0 | p1 p1 | p2 p2
//   AboutK:      the same, then c c | s s for R's columns (c, s) and (-s, c) after K
//   General:     X(k, c) X(k, c) for c = 0..3, k = 0..2 (12 packets, column by column), then
//                X(k, 0) X(k, 1) | X(k, 2) X(k, 3) for k = 0..2 (rows of X in pairs)
std::uint32_t packPlacement(const Matrix34& X, FkStep::Shape shape,
                            std::vector<detail::FkPacket>& pool) {
  const auto start = static_cast<std::uint32_t>(pool.size());
  const auto add = [&pool](double a, double b) { pool.push_back({{a, b}}); };
  if (shape == FkStep::Shape::General) {
    for (Eigen::Index c = 0; c < 4; ++c) {
      for (Eigen::Index k = 0; k < 3; ++k) add(X(k, c), X(k, c));
    }
    for (Eigen::Index k = 0; k < 3; ++k) {
      add(X(k, 0), X(k, 1));
      add(X(k, 2), X(k, 3));
    }
  } else if (shape != FkStep::Shape::Identity) {
    for (Eigen::Index k = 0; k < 3; ++k) add(X(k, 3), X(k, 3));
    if (shape != FkStep::Shape::Translation) {
      // About axis k: the rotation's c and s as rotate() multiplies by them.
      const int k = static_cast<int>(shape) - static_cast<int>(FkStep::Shape::AboutX);
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      add(X(a, a), X(a, a));
      add(X(b, a), X(b, a));
    }
  }
  return start;
}

FkStep::Kind kindOf(const FkStep& step) {
  using Kind = FkStep::Kind;
  using Shape = FkStep::Shape;
  switch (step.motion) {
    case FkStep::Motion::Rotate:
      break;
    case FkStep::Motion::None:
    case FkStep::Motion::Translate:
    case FkStep::Motion::Screw:
      return Kind::Other;
  }
  const Shape pj = step.shapePJ, jl = step.shapeJL;
  if (pj == Shape::Identity && step.axis == 2) {
    if (jl == Shape::Translation) return Kind::RotateZ_Translation;
    if (jl == Shape::AboutX) return Kind::RotateZ_AboutX;
  }
  if (pj == Shape::AboutX && step.axis == 2 && jl == Shape::Identity) return Kind::AboutX_RotateZ;
  if (pj == Shape::Translation && jl == Shape::Translation) {
    return static_cast<Kind>(static_cast<int>(Kind::Translation_RotateX_Translation) + step.axis);
  }
  return Kind::Other;
}

FkStep::Motion motionOf(JointType type) {
  switch (type) {
    case JointType::Fixed: return FkStep::Motion::None;
    case JointType::Revolute: return FkStep::Motion::Rotate;
    case JointType::Prismatic: return FkStep::Motion::Translate;
    case JointType::Helical: return FkStep::Motion::Screw;
  }
  return FkStep::Motion::None;  // unreachable: every type is listed above
}

// How far the step's link moves along the axis per unit of q + offset, given the axis' sign.
double travelOf(const Joint& joint, double sign) {
  switch (joint.type) {
    case JointType::Fixed:
    case JointType::Revolute: return 0.0;
    case JointType::Prismatic: return sign;
    case JointType::Helical: return sign * joint.pitch;
  }
  return 0.0;  // unreachable: every type is listed above
}

// One link's step, and the sign (+-1) of its motion along the step's axis (for the angle pairs).
struct CompiledLink {
  FkStep step;
  double sign = 1.0;
};

CompiledLink compile(const LinkSpec& spec, int q, std::vector<detail::FkPacket>& pool) {
  const Joint& joint = spec.joint;
  FkStep step;
  double sign = 1.0;
  Matrix34 X_PJ = Matrix34::Identity();
  Matrix34 X_JL = Matrix34::Identity();
  step.parent = spec.parent;
  step.offset = joint.offset;
  step.q = q;
  step.motion = motionOf(joint.type);
  if (step.motion == FkStep::Motion::None) {
    X_PJ = topRows(joint.X_PJ * joint.X_JL);
  } else {
    const Eigen::Vector3d& u = joint.axis;
    Eigen::Index k = 0;
    // Exactly on a coordinate axis: one non-zero component, and it is +-1.
    const bool axisAligned = (u.array() != 0.0).count() == 1 && u.cwiseAbs().maxCoeff(&k) == 1.0;
    if (axisAligned) {
      step.axis = static_cast<std::uint8_t>(k);
      sign = u[k];
      X_PJ = topRows(joint.X_PJ);
      X_JL = topRows(joint.X_JL);
    } else {
      // X_PJ * M_u(q) * X_JL == (X_PJ * R_u) * M_z(q) * (R_u^T * X_JL), since R_u M_z R_u^T = M_u.
      Eigen::Isometry3d R_u = Eigen::Isometry3d::Identity();
      R_u.linear() = rotationTakingZTo(u);
      step.axis = 2;
      X_PJ = topRows(joint.X_PJ * R_u);
      X_JL = topRows(R_u.inverse(Eigen::Isometry) * joint.X_JL);
    }
  }
  step.travel = travelOf(joint, sign);
  step.shapePJ = shapeOf(X_PJ);
  step.shapeJL = shapeOf(X_JL);
  step.firstPacketPJ = packPlacement(X_PJ, step.shapePJ, pool);
  step.firstPacketJL = packPlacement(X_JL, step.shapeJL, pool);
  step.kind = kindOf(step);
  return {step, sign};
}

// Appends one rotating joint's angle to the pairs: the second lane of the last pair when that is
// free, else the first lane of a new pair.
void addAngle(std::vector<detail::FkAnglePair>& pairs, size_t& angleCount, double sign,
              double offset, int q) {
  if (angleCount % 2 == 0) pairs.emplace_back();
  detail::FkAnglePair& pair = pairs.back();
  const size_t lane = angleCount % 2;
  pair.sign.lanes[lane] = sign;
  pair.offset.lanes[lane] = offset;
  pair.joint[lane] = q;
  ++angleCount;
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
  program_.steps.reserve(n);
  size_t angleCount = 0;
  for (size_t i = 0; i < n; ++i) {
    LinkSpec& spec = specs[i];
    if (jointTraits(spec.joint.type).variable == JointVariable::None) {
      jointIndex_.push_back(-1);
    } else {
      // Only when not unit already, so that an axis written out as Figure stored it (articula
      // import) reads back bit for bit: normalize() need not return a unit vector unchanged.
      if (std::abs(spec.joint.axis.squaredNorm() - 1.0) > 4 * std::numeric_limits<double>::epsilon())
        spec.joint.axis.normalize();
      jointIndex_.push_back(dof_);
      jointLink_.push_back(static_cast<int>(i));
      ++dof_;
    }
    if (jointIndex_.back() >= 0) {
      jointNames_.push_back(ownJointName(spec));
      mimics_.push_back(spec.mimic);
      if (!spec.mimic) independent_.push_back(jointIndex_.back());
    }
    const CompiledLink compiled = compile(spec, jointIndex_.back(), program_.packets);
    const FkStep& step = program_.steps.emplace_back(compiled.step);
    if (jointTraits(spec.joint.type).rotates) {
      addAngle(program_.anglePairs, angleCount, compiled.sign, step.offset, step.q);
    }
    names_.push_back(std::move(spec.name));
    parents_.push_back(spec.parent);
    joints_.push_back(spec.joint);
    limits_.push_back(spec.limits);
  }
  // A mimic follows a joint variable, which may come after it in the specs.
  for (std::optional<Mimic>& mimic : mimics_) {
    if (mimic) mimic->link = jointIndex_[static_cast<size_t>(mimic->link)];
  }
}

int Figure::findJoint(std::string_view name) const {
  for (size_t j = 0; j < jointNames_.size(); ++j) {
    if (jointNames_[j] == name) return static_cast<int>(j);
  }
  return -1;
}

void applyMimics(const Figure& figure, std::span<double> q) {
  if (q.size() != static_cast<size_t>(figure.dof())) {
    throw std::invalid_argument("applyMimics: q has " + std::to_string(q.size()) +
                                " values for a figure of " + std::to_string(figure.dof()));
  }
  for (int j = 0; j < figure.dof(); ++j) {
    if (const auto& mimic = figure.mimic(j)) {
      q[static_cast<size_t>(j)] =
          mimic->multiplier * q[static_cast<size_t>(mimic->link)] + mimic->offset;
    }
  }
}

int Figure::findLink(std::string_view name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Isometry3d jointMotion(const Joint& joint, double q) {
  const double amount = q + joint.offset;
  switch (joint.type) {
    case JointType::Revolute:
      return Eigen::Isometry3d(Eigen::AngleAxisd(amount, joint.axis));
    case JointType::Prismatic:
      return Eigen::Isometry3d(Eigen::Translation3d(amount * joint.axis));
    case JointType::Helical: {
      Eigen::Isometry3d M(Eigen::AngleAxisd(amount, joint.axis));
      M.translation() = (joint.pitch * amount) * joint.axis;
      return M;
    }
    case JointType::Fixed:
      break;
  }
  return Eigen::Isometry3d::Identity();
}

Eigen::Isometry3d linkPlacement(const Joint& joint, double q) {
  return joint.X_PJ * jointMotion(joint, q) * joint.X_JL;
}

}  // namespace articula::kinematics
