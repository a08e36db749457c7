#pragma once
// forwardKinematics' compiled form of a figure, built once by the Figure constructor
// (figure.cpp) and run by the loop (forward_kinematics.cpp); not an interface.
//
// Every joint is rewritten to move about or along a coordinate axis of its joint frame: an axis
// +-x, +-y or +-z is kept (a minus sign flips the motion), any other axis u becomes z of the frame
// X_PJ * R_u, with R_u z = u and X_JL replaced by R_u^T * X_JL. Fixed joints are folded into X_PJ,
// and each fixed placement records its Shape (identity, pure translation, rotation about a
// coordinate axis) so that the loop can skip work.
#include <array>
#include <cstdint>
#include <vector>

namespace articula::kinematics::detail {

// The compiled form of one link.
struct FkStep {
  // Screw: a rotation and a translation about and along the same axis (a helical joint).
  enum class Motion : std::uint8_t { None, Rotate, Translate, Screw };
  // Of a fixed placement [R | p]: R = I and p = 0; R = I; R a rotation about x, y or z (exactly:
  // the axis' row and column of R are those of I, and the other two columns are (c, s) and
  // (-s, c)); anything else.
  enum class Shape : std::uint8_t { Identity, Translation, AboutX, AboutY, AboutZ, General };
  // Revolute links of these shapes have their own code in the loop (standard DH rows with and
  // without a twist, modified DH rows, paired joints about a coordinate axis); Other is the
  // general path, stage by stage.
  enum class Kind : std::uint8_t {
    Other,
    RotateZ_Translation,  // X_PJ Identity, about z, X_JL Translation
    RotateZ_AboutX,  // X_PJ Identity, about z, X_JL AboutX
    AboutX_RotateZ,  // X_PJ AboutX, about z, X_JL Identity
    Translation_RotateX_Translation,  // X_PJ and X_JL Translation, about x, y or z
    Translation_RotateY_Translation,
    Translation_RotateZ_Translation,
  };
  // The translation along the axis is travel * (q + offset): the axis' sign (+-1) for a prismatic
  // joint, sign * pitch for a helical one, 0 otherwise. (A rotation's sign is kept with its angle,
  // in FkAnglePair, which is all the loop reads of it.)
  double travel = 0.0;
  double offset = 0.0;
  int parent = -1;
  int q = -1;  // index into the joint variables, -1 for Motion::None
  // Indices of the first FkPacket of X_PJ and of X_JL in the figure's packet pool, in the layout
  // figure.cpp's packPlacement writes for their shape (nothing for the identity).
  std::uint32_t firstPacketPJ = 0;
  std::uint32_t firstPacketJL = 0;
  Motion motion = Motion::None;
  std::uint8_t axis = 2;  // 0, 1, 2: about / along x, y, z of J
  Shape shapePJ = Shape::Identity;
  Shape shapeJL = Shape::Identity;
  Kind kind = Kind::Other;
};

// Two doubles that the loop reads with one aligned 16-byte load.
struct FkPacket {
  alignas(16) std::array<double, 2> lanes{};
};

// Two rotating joints' angles, sign * (q[joint] + offset) lane by lane, whose sines and cosines
// forwardKinematics evaluates together, ahead of the links that use them. A figure's revolute and
// helical joints are paired in link order; an odd one out is paired with a dummy (sign 0,
// offset 0, joint 0).
struct FkAnglePair {
  FkPacket sign;
  FkPacket offset;
  std::array<int, 2> joint{};
};

// All that forwardKinematics runs, in link order.
struct FkProgram {
  std::vector<FkStep> steps;
  std::vector<FkPacket> packets;  // the steps' fixed placements
  std::vector<FkAnglePair> anglePairs;  // the angles it takes sin and cos of
};

}  // namespace articula::kinematics::detail
