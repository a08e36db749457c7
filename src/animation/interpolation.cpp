#include "animation/interpolation.hpp"

namespace articula::animation {

std::string_view name(Interpolation kind) {
  switch (kind) {
    case Interpolation::Step:
      return "step";
    case Interpolation::Linear:
      return "linear";
    case Interpolation::CatmullRom:
      return "catmull-rom";
    case Interpolation::Natural:
      return "natural";
    case Interpolation::Monotone:
      return "monotone";
    case Interpolation::Bezier:
      return "bezier";
    case Interpolation::Tcb:
      return "tcb";
  }
  return "?";  // only reachable through a cast of an out-of-range integer
}

std::string_view name(Extrapolation kind) {
  switch (kind) {
    case Extrapolation::Hold:
      return "hold";
    case Extrapolation::Linear:
      return "linear";
    case Extrapolation::Cycle:
      return "cycle";
    case Extrapolation::CycleOffset:
      return "cycle-offset";
    case Extrapolation::PingPong:
      return "ping-pong";
  }
  return "?";
}

std::optional<Interpolation> parseInterpolation(std::string_view text) {
  for (Interpolation kind : allInterpolations) {
    if (name(kind) == text) return kind;
  }
  return std::nullopt;
}

std::optional<Extrapolation> parseExtrapolation(std::string_view text) {
  for (Extrapolation kind : allExtrapolations) {
    if (name(kind) == text) return kind;
  }
  return std::nullopt;
}

}  // namespace articula::animation
