// Scene-file names of the interpolation and extrapolation kinds round-trip exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "animation/interpolation.hpp"

namespace articula::animation {
namespace {

TEST(Names, InterpolationNamesAreTheSceneSpellings) {
  EXPECT_EQ(name(Interpolation::Step), "step");
  EXPECT_EQ(name(Interpolation::Linear), "linear");
  EXPECT_EQ(name(Interpolation::CatmullRom), "catmull-rom");
  EXPECT_EQ(name(Interpolation::Natural), "natural");
  EXPECT_EQ(name(Interpolation::Monotone), "monotone");
  EXPECT_EQ(name(Interpolation::Bezier), "bezier");
  EXPECT_EQ(name(Interpolation::Tcb), "tcb");
}

TEST(Names, ExtrapolationNamesAreTheSceneSpellings) {
  EXPECT_EQ(name(Extrapolation::Hold), "hold");
  EXPECT_EQ(name(Extrapolation::Linear), "linear");
  EXPECT_EQ(name(Extrapolation::Cycle), "cycle");
  EXPECT_EQ(name(Extrapolation::CycleOffset), "cycle-offset");
  EXPECT_EQ(name(Extrapolation::PingPong), "ping-pong");
}

TEST(Names, ParseIsTheInverseOfName) {
  for (Interpolation kind : allInterpolations) EXPECT_EQ(parseInterpolation(name(kind)), kind);
  for (Extrapolation kind : allExtrapolations) EXPECT_EQ(parseExtrapolation(name(kind)), kind);
}

// A kind added to the enum but not to allInterpolations / allExtrapolations could not be parsed
// from a scene file: every value name() knows (it returns "?" for the rest) must be in the list.
TEST(Names, TheListsHoldEveryKind) {
  for (int value = 0; value < 64; ++value) {
    const auto interpolation = static_cast<Interpolation>(value);
    if (name(interpolation) != "?") {
      EXPECT_NE(std::find(allInterpolations.begin(), allInterpolations.end(), interpolation), allInterpolations.end())
          << name(interpolation) << " is missing from allInterpolations";
    }
    const auto extrapolation = static_cast<Extrapolation>(value);
    if (name(extrapolation) != "?") {
      EXPECT_NE(std::find(allExtrapolations.begin(), allExtrapolations.end(), extrapolation), allExtrapolations.end())
          << name(extrapolation) << " is missing from allExtrapolations";
    }
  }
}

TEST(Names, ParseRejectsOtherSpellings) {
  for (std::string text : {"", "Linear", "catmull_rom", "catmullrom", "cubic", "step ", "hold"}) {
    EXPECT_FALSE(parseInterpolation(text).has_value()) << text;
  }
  for (std::string text : {"", "Hold", "loop", "cycle_offset", "pingpong", "constant", "step"}) {
    EXPECT_FALSE(parseExtrapolation(text).has_value()) << text;
  }
}

}  // namespace
}  // namespace articula::animation
