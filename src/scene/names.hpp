#pragma once
// The closed sets of names a scene file chooses from, one table each: the reader, its "unknown
// ... (use ...)" messages and the check that docs/scene-format.md documents every name all read
// these tables. Sets whose type lives elsewhere keep their names there and are listed here from
// it: joint types (kinematics/joint_type.hpp), interpolations and extrapolations
// (animation/interpolation.hpp); shapes and root components sit next to their types in scene.hpp.
#include <array>
#include <cstddef>
#include <numbers>
#include <string_view>

#include "animation/interpolation.hpp"
#include "geometry/camera.hpp"
#include "kinematics/joint_type.hpp"
#include "scene/scene.hpp"

namespace articula::scene {

struct LengthUnit {
  std::string_view name;
  double metres;  // per unit
};
inline constexpr std::array kLengthUnits = {LengthUnit{"m", 1.0}, LengthUnit{"cm", 0.01},
                                            LengthUnit{"mm", 0.001}};

struct AngleUnit {
  std::string_view name;
  double radians;  // per unit
};
inline constexpr std::array kAngleUnits = {AngleUnit{"deg", std::numbers::pi / 180.0},
                                           AngleUnit{"rad", 1.0}};

// The two DH conventions of kinematics/dh.hpp, as 'figure.dh_convention' names them.
enum class DhConvention { Modified, Standard };
struct DhConventionName {
  std::string_view name;
  DhConvention convention;
};
inline constexpr std::array kDhConventions = {DhConventionName{"modified", DhConvention::Modified},
                                              DhConventionName{"standard", DhConvention::Standard}};

struct ProjectionName {
  std::string_view name;
  geometry::Camera::Projection projection;
};
inline constexpr std::array kProjections = {
    ProjectionName{"perspective", geometry::Camera::Projection::Perspective},
    ProjectionName{"orthographic", geometry::Camera::Projection::Orthographic}};

// The names of a table of {name, ...} entries, in its order.
template <class Entry, std::size_t N>
constexpr std::array<std::string_view, N> namesOf(const std::array<Entry, N>& table) {
  std::array<std::string_view, N> names{};
  for (std::size_t i = 0; i < N; ++i) names[i] = table[i].name;
  return names;
}

// 'joint.type' takes the kinematics core's types and, last, URDF's 'continuous': a revolute joint
// that turns without limits.
inline constexpr std::string_view kContinuousJointName = "continuous";
inline constexpr std::array kJointTypeNames = [] {
  std::array<std::string_view, kinematics::kAllJointTypes.size() + 1> names{};
  for (std::size_t i = 0; i < kinematics::kAllJointTypes.size(); ++i)
    names[i] = kinematics::jointTraits(kinematics::kAllJointTypes[i]).name;
  names.back() = kContinuousJointName;
  return names;
}();

// The animation's names, in allInterpolations' and allExtrapolations' order.
std::array<std::string_view, animation::allInterpolations.size()> interpolationNames();
std::array<std::string_view, animation::allExtrapolations.size()> extrapolationNames();

}  // namespace articula::scene
