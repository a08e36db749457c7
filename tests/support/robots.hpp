#pragma once
// Three real robots' published DH tables, shared by the tests and the benchmarks, built through
// the Figure API (reading scene files is the scene module's job), and an independent DH
// reference: each convention's 4x4 matrix written out entry by entry from its formula, multiplied
// as plain Eigen::Matrix4d. Lengths in metres, angles in radians.
#include <Eigen/Geometry>
#include <array>
#include <numbers>
#include <string>
#include <vector>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"

namespace articula::test {

constexpr double deg(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

// One row of a published table, angles already in radians. For a revolute joint the joint variable
// is added to theta, for a prismatic one to d.
struct TableRow {
  double a;
  double alpha;
  double d;
  double theta;
  kinematics::JointType type;
};

// Craig's (i-1)T_i = Rx(alpha) Tx(a) Tz(d) Rz(theta), the matrix on the lecture's slide.
inline Eigen::Matrix4d modifiedDhMatrix(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d T;
  T << ct, -st, 0.0, a,                //
      st * ca, ct * ca, -sa, -sa * d,  //
      st * sa, ct * sa, ca, ca * d,    //
      0.0, 0.0, 0.0, 1.0;
  return T;
}

// The standard T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
inline Eigen::Matrix4d standardDhMatrix(double a, double alpha, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d T;
  T << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0.0, sa, ca, d,                  //
      0.0, 0.0, 0.0, 1.0;
  return T;
}

enum class Convention { Modified, Standard };

// 0T_N as the plain product of the table's matrices at joint values q (one per row).
inline Eigen::Matrix4d referenceEndPose(const std::vector<TableRow>& table, Convention convention,
                                        const std::vector<double>& q) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (size_t i = 0; i < table.size(); ++i) {
    const TableRow& r = table[i];
    const double d = r.type == kinematics::JointType::Prismatic ? r.d + q[i] : r.d;
    const double theta = r.type == kinematics::JointType::Revolute ? r.theta + q[i] : r.theta;
    T = T * (convention == Convention::Modified ? modifiedDhMatrix(r.a, r.alpha, d, theta)
                                                : standardDhMatrix(r.a, r.alpha, d, theta));
  }
  return T;
}

// A serial figure: a fixed base link "base" (frame 0) and one link per row ("link1".."linkN",
// frame i of the convention).
inline kinematics::Figure figureFromTable(const std::vector<TableRow>& table,
                                          Convention convention) {
  std::vector<kinematics::LinkSpec> specs;
  specs.push_back(kinematics::LinkSpec{"base", -1, kinematics::Joint{}, std::nullopt});
  for (size_t i = 0; i < table.size(); ++i) {
    const TableRow& r = table[i];
    const kinematics::DhRow row{r.a, r.alpha, r.d, r.theta};
    kinematics::LinkSpec spec;
    spec.name = "link" + std::to_string(i + 1);
    spec.parent = static_cast<int>(i);
    spec.joint = convention == Convention::Modified ? kinematics::modifiedDh(row, r.type)
                                                    : kinematics::standardDh(row, r.type);
    specs.push_back(std::move(spec));
  }
  return kinematics::Figure(std::move(specs));
}

// Unimation PUMA 560, the modified table of J. J. Craig, "Introduction to Robotics: Mechanics and
// Control": row i = (a_{i-1}, alpha_{i-1}, d_i, theta_i). The joint ranges are Unimation's, as
// Corke's Robotics Toolbox uses them (its zero pose differs from Craig's): sampling ranges, not
// exact stops.
constexpr double kPumaA2 = 0.4318, kPumaA3 = 0.02032, kPumaD3 = 0.14909, kPumaD4 = 0.43307;
inline std::vector<TableRow> puma560() {
  const kinematics::JointType R = kinematics::JointType::Revolute;
  return {{0.0, deg(0), 0.0, 0.0, R},         {0.0, deg(-90), 0.0, 0.0, R},
          {kPumaA2, deg(0), kPumaD3, 0.0, R}, {kPumaA3, deg(-90), kPumaD4, 0.0, R},
          {0.0, deg(90), 0.0, 0.0, R},        {0.0, deg(-90), 0.0, 0.0, R}};
}
inline const std::array<std::array<double, 2>, 6> kPumaRangesDeg{
    {{-160, 160}, {-45, 225}, {-225, 45}, {-110, 170}, {-100, 100}, {-266, 266}}};

// Universal Robots UR5 (CB3), the standard table of Universal Robots' "DH Parameters for
// calculations of kinematics and dynamics" (the same numbers as ros-industrial's ur_kinematics):
// row i = (a_i, alpha_i, d_i, theta_i).
constexpr double kUr5D1 = 0.089159, kUr5A2 = -0.425, kUr5A3 = -0.39225, kUr5D4 = 0.10915,
                 kUr5D5 = 0.09465, kUr5D6 = 0.0823;
inline std::vector<TableRow> ur5() {
  const kinematics::JointType R = kinematics::JointType::Revolute;
  return {{0.0, deg(90), kUr5D1, 0.0, R},  {kUr5A2, 0.0, 0.0, 0.0, R},
          {kUr5A3, 0.0, 0.0, 0.0, R},      {0.0, deg(90), kUr5D4, 0.0, R},
          {0.0, deg(-90), kUr5D5, 0.0, R}, {0.0, 0.0, kUr5D6, 0.0, R}};
}

// Stanford arm (RRPRRR), the standard table of R. Paul, Stanford AIM-177 (1972), Fig. 2.3, as
// Corke's Robotics Toolbox models it; joint 3 is prismatic with theta_3 = -90 deg constant.
inline std::vector<TableRow> stanfordArm() {
  const kinematics::JointType R = kinematics::JointType::Revolute;
  return {{0.0, deg(-90), 0.412, 0.0, R},
          {0.0, deg(90), 0.154, 0.0, R},
          {0.0203, 0.0, 0.0, deg(-90), kinematics::JointType::Prismatic},
          {0.0, deg(-90), 0.0, 0.0, R},
          {0.0, deg(90), 0.0, 0.0, R},
          {0.0, 0.0, 0.263, 0.0, R}};
}

}  // namespace articula::test
