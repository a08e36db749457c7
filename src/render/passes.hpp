#pragma once
// The render passes, a closed set in one table: what a frame can be drawn as besides (or instead
// of) its colour. Colour is the lit picture with its anti-aliasing; depth, ids and normals are
// drawn together in one more single-sample pass (render::Renderer), so that every pixel of them
// comes from one surface, never a blend.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string_view>

namespace articula::render {

enum class Pass {
  Color,    // RGBA8, sRGB, anti-aliased
  Depth,    // planar depth (along the camera's axis), metres, float; 0 = nothing drawn
  Ids,      // link i as i + 1, 16-bit; 0 = nothing drawn
  Normals,  // camera-space unit normals (OpenCV axes), 16-bit n * 0.5 + 0.5; 0 = nothing drawn
};

// Every pass, in the order the docs, messages and file lists give them.
inline constexpr std::array kAllPasses = {Pass::Color, Pass::Depth, Pass::Ids, Pass::Normals};

// As `--pass` spells it: "color", "depth", "ids", "normals".
constexpr std::string_view name(Pass pass) {
  switch (pass) {
    case Pass::Color: return "color";
    case Pass::Depth: return "depth";
    case Pass::Ids: return "ids";
    case Pass::Normals: return "normals";
  }
  return "";  // unreachable: every pass is listed above
}

constexpr std::optional<Pass> passNamed(std::string_view text) {
  for (const Pass pass : kAllPasses)
    if (name(pass) == text) return pass;
  return std::nullopt;
}

// A set of passes; default-constructed, none.
class PassSet {
 public:
  constexpr PassSet() = default;
  constexpr PassSet(std::initializer_list<Pass> passes) {
    for (const Pass pass : passes) add(pass);
  }
  constexpr void add(Pass pass) { bits_ = static_cast<std::uint8_t>(bits_ | bit(pass)); }
  constexpr bool has(Pass pass) const { return (bits_ & bit(pass)) != 0; }
  constexpr bool empty() const { return bits_ == 0; }
  // Depth, ids or normals: the passes drawn by the one extra single-sample pass.
  constexpr bool anyBesidesColor() const { return has(Pass::Depth) || has(Pass::Ids) || has(Pass::Normals); }
  constexpr std::uint8_t bits() const { return bits_; }  // for fingerprints
  constexpr bool operator==(const PassSet&) const = default;

 private:
  static constexpr std::uint8_t bit(Pass pass) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(pass)); }
  std::uint8_t bits_ = 0;
};

}  // namespace articula::render
