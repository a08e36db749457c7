#pragma once
// The closed set of joint types and what each one is, in one table. Readers (names, units),
// forward kinematics and the commands (a curve's unit) read these traits; code that must treat
// each type differently switches over JointType without a `default`, so that a new type is a
// compile error (-Wswitch, -Werror) everywhere it matters.
#include <array>
#include <optional>
#include <string_view>

namespace articula::kinematics {

// Helical: a screw, turning about the axis and moving along it by the joint's pitch per radian.
enum class JointType { Fixed, Revolute, Prismatic, Helical };

// What a joint's variable measures: nothing (fixed), an angle (radians) or a length (metres).
enum class JointVariable { None, Angle, Length };

struct JointTraits {
  std::string_view name;  // as scene files spell it
  JointVariable variable;
  bool rotates;     // the motion turns the link about the axis
  bool translates;  // the motion moves the link along the axis
};

constexpr JointTraits jointTraits(JointType type) {
  switch (type) {
    case JointType::Fixed: return {"fixed", JointVariable::None, false, false};
    case JointType::Revolute: return {"revolute", JointVariable::Angle, true, false};
    case JointType::Prismatic: return {"prismatic", JointVariable::Length, false, true};
    case JointType::Helical: return {"helical", JointVariable::Angle, true, true};
  }
  return {"", JointVariable::None, false, false};  // unreachable: every type is listed above
}

// Every joint type, in the order the docs and "use ..." messages list them.
inline constexpr std::array kAllJointTypes = {JointType::Revolute, JointType::Prismatic,
                                              JointType::Helical, JointType::Fixed};

constexpr std::optional<JointType> jointTypeNamed(std::string_view name) {
  for (const JointType type : kAllJointTypes)
    if (jointTraits(type).name == name) return type;
  return std::nullopt;
}

}  // namespace articula::kinematics
