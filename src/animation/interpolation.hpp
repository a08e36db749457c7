#pragma once
// The kinds of key-frame interpolation and extrapolation, and their names in scene files.
//
// Interpolation says how a channel moves between two keys, extrapolation what it does before the
// first and after the last key. Channel (channel.hpp) defines each kind exactly; RotationTrack
// (rotation_track.hpp) says how the kinds apply to rotations.
#include <array>
#include <optional>
#include <string_view>

namespace articula::animation {

enum class Interpolation { Step, Linear, CatmullRom, Natural, Monotone, Bezier, Tcb };
enum class Extrapolation { Hold, Linear, Cycle, CycleOffset, PingPong };

// Every kind once, in declaration order (for "did you mean" lists and exhaustive tests).
inline constexpr std::array<Interpolation, 7> allInterpolations{
    Interpolation::Step,    Interpolation::Linear,   Interpolation::CatmullRom,
    Interpolation::Natural, Interpolation::Monotone, Interpolation::Bezier,
    Interpolation::Tcb};
inline constexpr std::array<Extrapolation, 5> allExtrapolations{
    Extrapolation::Hold, Extrapolation::Linear, Extrapolation::Cycle, Extrapolation::CycleOffset,
    Extrapolation::PingPong};

// The scene-file spelling: "step", "linear", "catmull-rom", "natural", "monotone", "bezier", "tcb".
std::string_view name(Interpolation kind);
// The scene-file spelling: "hold", "linear", "cycle", "cycle-offset", "ping-pong".
std::string_view name(Extrapolation kind);

// The inverse of name(): exact, case-sensitive match; std::nullopt for anything else.
std::optional<Interpolation> parseInterpolation(std::string_view text);
std::optional<Extrapolation> parseExtrapolation(std::string_view text);

}  // namespace articula::animation
