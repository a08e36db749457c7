#include "kinematics/dh.hpp"

#include <stdexcept>

namespace articula::kinematics {
namespace {

Eigen::Isometry3d rotX(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
}
Eigen::Isometry3d rotZ(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}
Eigen::Isometry3d transX(double a) {
  return Eigen::Isometry3d(Eigen::Translation3d(a, 0.0, 0.0));
}
Eigen::Isometry3d transZ(double d) {
  return Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, d));
}

// The joint of a DH row before its placements: about z of J.
Joint dhJoint(JointType type, double pitch) {
  Joint joint;
  joint.type = type;
  joint.axis = Eigen::Vector3d::UnitZ();
  joint.pitch = pitch;
  return joint;
}

[[noreturn]] void rejectFixed(const char* function) {
  throw std::invalid_argument(std::string(function) +
                              ": a DH row needs a revolute, prismatic or helical joint");
}

}  // namespace

// Tz and Rz commute, so the row's constant goes where it keeps the placements sparse: a revolute
// joint's theta joins the offset (Rz(theta + q + offset) is the motion) and its d goes into the
// fixed placement; a prismatic joint's d joins the offset and its theta goes into the placement.
// AngleAxisd(0) and Translation(0) give an exact identity, so zero entries stay skippable in FK.
// A helical joint is a revolute one whose screw, by theta + q + offset, also moves
// pitch * theta along z: its fixed d is d - pitch * theta (d itself for a revolute joint, whose
// pitch is 0: an exact d - 0).

Joint modifiedDh(const DhRow& row, JointType type, double offset, double pitch) {
  Joint joint = dhJoint(type, pitch);
  switch (type) {
    case JointType::Revolute:
    case JointType::Helical:
      joint.X_PJ = rotX(row.alpha) * transX(row.a) * transZ(row.d - pitch * row.theta);
      joint.offset = row.theta + offset;
      break;
    case JointType::Prismatic:
      joint.X_PJ = rotX(row.alpha) * transX(row.a) * rotZ(row.theta);
      joint.offset = row.d + offset;
      break;
    case JointType::Fixed:
      rejectFixed("modifiedDh");
  }
  return joint;
}

Joint standardDh(const DhRow& row, JointType type, double offset, double pitch) {
  Joint joint = dhJoint(type, pitch);
  switch (type) {
    case JointType::Revolute:
    case JointType::Helical:
      joint.X_JL = transZ(row.d - pitch * row.theta) * transX(row.a) * rotX(row.alpha);
      joint.offset = row.theta + offset;
      break;
    case JointType::Prismatic:
      joint.X_PJ = rotZ(row.theta);
      joint.X_JL = transX(row.a) * rotX(row.alpha);
      joint.offset = row.d + offset;
      break;
    case JointType::Fixed:
      rejectFixed("standardDh");
  }
  return joint;
}

Joint pairedJoint(const Eigen::Isometry3d& X_PO, const Eigen::Isometry3d& X_CI,
                  const Eigen::Vector3d& axis, JointType type, double offset, double pitch) {
  Joint joint;
  joint.type = type;
  joint.X_PJ = X_PO;
  joint.axis = axis;
  joint.offset = offset;
  joint.pitch = pitch;
  joint.X_JL = X_CI.inverse(Eigen::Isometry);
  return joint;
}

}  // namespace articula::kinematics
