#include "canvas/font.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "canvas/draw.hpp"
#include "common/error.hpp"
#include "support/paths.hpp"

namespace articula::canvas {
namespace {

image::Image white(int w, int h) {
  image::Image im(w, h);
  fill(im, rgb(0xFFFFFF));
  return im;
}

struct Ink {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // [x0, x1) x [y0, y1)
  int pixels = 0;
  int solid = 0;   // pixels exactly the text colour
  int offHue = 0;  // pixels that are not a blend of the text colour and white
};

// Everything that is not white, assuming red text on white.
Ink inkOf(const image::Image& im) {
  Ink ink;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
      ++ink.pixels;
      ink.x0 = std::min(ink.x0, x);
      ink.y0 = std::min(ink.y0, y);
      ink.x1 = std::max(ink.x1, x + 1);
      ink.y1 = std::max(ink.y1, y + 1);
      if (p[0] == 200 && p[1] == 0 && p[2] == 0) ++ink.solid;
      // A blend of (200, 0, 0) over white has g == b and r >= g.
      if (p[1] != p[2] || p[0] < p[1] || p[3] != 255) ++ink.offHue;
    }
  }
  return ink;
}

constexpr Color kRed{200, 0, 0, 255};

TEST(Font, LoadsTheDefaultFont) {
  Font font;
  EXPECT_EQ(font.path(), defaultFontPath());
  const TextMetrics m = font.measure("Hg", 32);
  EXPECT_GT(m.width, 30);
  EXPECT_GT(m.ascent, m.capHeight);
  EXPECT_GT(m.capHeight, 16);
  EXPECT_GT(m.descent, 0);
  EXPECT_EQ(font.measure("", 32).width, 0);
}

TEST(Font, MissingFileThrowsEnvironmentErrorNamingIt) {
  const std::string path = "/nonexistent/articula/NoSuchFont.ttf";
  try {
    Font font(path);
    FAIL() << "no exception";
  } catch (const EnvironmentError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("font: cannot load '" + path + "': ", 0), 0u) << what;
  }
}

TEST(Font, NotAFontThrows) {
  // This very source file is no font.
  EXPECT_THROW(Font(test::sourcePath("tests/canvas/font_test.cpp").string()),
               EnvironmentError);
}

TEST(Font, TextRendersInItsColourInsideTheMeasuredBox) {
  Font font;
  image::Image im = white(200, 80);
  const TextMetrics m = font.measure("Hello", 32);
  const Rect box = font.draw(im, "Hello", {20, 50}, {.pixelSize = 32, .color = kRed});
  EXPECT_EQ(box.x0, 20);
  EXPECT_EQ(box.x1, 20 + m.width);
  EXPECT_EQ(box.y0, 50 - m.ascent);
  EXPECT_EQ(box.y1, 50 + m.descent);

  const Ink ink = inkOf(im);
  EXPECT_GT(ink.solid, 50) << "stems of 32 px glyphs are fully covered";
  EXPECT_EQ(ink.offHue, 0);
  // Inside the box; and the drawn extent fills it horizontally (within the side bearings) and
  // reaches the cap height ("Hello" has no descender).
  EXPECT_GE(ink.x0, box.x0);
  EXPECT_LE(ink.x1, box.x1);
  EXPECT_GE(ink.y0, box.y0);
  EXPECT_LE(ink.y1, 50 + 1);
  EXPECT_LE(ink.x0 - box.x0, 5);
  EXPECT_LE(box.x1 - ink.x1, 5);
  EXPECT_NEAR(50 - ink.y0, m.capHeight, 2);
}

TEST(Font, DescendersGoBelowTheBaselineWithinDescent) {
  Font font;
  image::Image im = white(120, 80);
  const TextMetrics m = font.measure("gjpq", 32);
  font.draw(im, "gjpq", {10, 40}, {.pixelSize = 32, .color = kRed});
  const Ink ink = inkOf(im);
  EXPECT_GT(ink.y1, 40 + m.descent / 2);
  EXPECT_LE(ink.y1, 40 + m.descent);
}

TEST(Font, AlignmentMovesTheBox) {
  Font font;
  image::Image im = white(300, 100);
  const Rect right =
      font.draw(im, "12.5", {150, 50},
                {.pixelSize = 20, .color = kRed, .align = Align::right, .baseline = Baseline::top});
  EXPECT_EQ(right.x1, 150);
  EXPECT_EQ(right.y0, 50);
  const Rect centre =
      font.draw(im, "12.5", {150, 50},
                {.pixelSize = 20, .align = Align::centre, .baseline = Baseline::bottom});
  EXPECT_NEAR(0.5 * (centre.x0 + centre.x1), 150, 1);
  EXPECT_EQ(centre.y1, 50);
  // Baseline::middle centres the digits on the anchor.
  image::Image one = white(100, 100);
  font.draw(one, "1234", {10, 50}, {.pixelSize = 30, .color = kRed, .baseline = Baseline::middle});
  const Ink ink = inkOf(one);
  EXPECT_NEAR(0.5 * (ink.y0 + ink.y1), 50, 1.5);
  EXPECT_EQ(ink.offHue, 0);
}

TEST(Font, RotatedTextReadsUpwards) {
  Font font;
  image::Image im = white(80, 200);
  const TextMetrics m = font.measure("Hello", 24);
  const Rect box = font.draw(im, "Hello", {40, 150},
                             {.pixelSize = 24, .color = kRed, .direction = Direction::up});
  // The baseline runs up from the anchor; the glyphs stand to its left.
  EXPECT_EQ(box.x0, 40 - m.ascent);
  EXPECT_EQ(box.x1, 40 + m.descent);
  EXPECT_EQ(box.y0, 150 - m.width);
  EXPECT_EQ(box.y1, 150);
  const Ink ink = inkOf(im);
  EXPECT_GE(ink.x0, box.x0);
  EXPECT_LE(ink.x1, 40 + 1);
  EXPECT_GE(ink.y0, box.y0);
  EXPECT_LE(ink.y1, box.y1);
  EXPECT_GT(ink.y1 - ink.y0, ink.x1 - ink.x0) << "taller than wide";
  // 'H' comes first, at the bottom, lying on its side: row 145 (4 px up) crosses its left stem.
  int runs = 0;
  bool inRun = false;
  for (int x = 0; x < im.width; ++x) {
    const bool solid = im.pixel(x, 145)[1] < 64;
    if (solid && !inRun) ++runs;
    inRun = solid;
  }
  EXPECT_EQ(runs, 1) << "the bottom row crosses one stem of H lying on its side";
}

TEST(Font, KerningTightensPairs) {
  Font font;
  EXPECT_LT(font.measure("AV", 40).width,
            font.measure("A", 40).width + font.measure("V", 40).width);
}

TEST(Font, InvalidUtf8AndClippingAreSafe) {
  Font font;
  image::Image scratch = white(20, 20);
  font.draw(scratch, std::string("\xff\xc3(\xe2\x82", 5), {-5, 10}, {.pixelSize = 16});
  font.draw(scratch, "far away", {-500, 900}, {.pixelSize = 16});
  image::Image im = white(20, 20);
  font.draw(im, "clipped", {5, 15}, {.pixelSize = 16, .color = kRed}, Clip{0, 0, 10, 10});
  for (int y = 10; y < 20; ++y) {
    for (int x = 10; x < 20; ++x) EXPECT_EQ(im.pixel(x, y)[1], 255) << x << "," << y;
  }
  EXPECT_GT(font.measure("\xe2\x82", 16).width, 0) << "U+FFFD takes space";
}

TEST(Font, MovedFontStillDraws) {
  Font a;
  Font b = std::move(a);
  image::Image im = white(60, 30);
  b.draw(im, "ok", {5, 20}, {.pixelSize = 16, .color = kRed});
  EXPECT_GT(inkOf(im).pixels, 0);
}

TEST(FitText, KeepsTextThatFitsAndCutsWholeCharactersWhereAsked) {
  Font font;
  const std::string name = "ur5_wrist_link3.stl";
  const int px = 15;
  const int whole = font.measure(name, px).width;
  EXPECT_EQ(fitText(font, name, px, whole), name);
  EXPECT_EQ(fitText(font, name, px, whole, Ellipsis::middle), name);
  for (const int width : {whole - 1, whole / 2, whole / 4}) {
    SCOPED_TRACE(width);
    const std::string end = fitText(font, name, px, width);
    const std::string middle = fitText(font, name, px, width, Ellipsis::middle);
    EXPECT_LE(font.measure(end, px).width, width);
    EXPECT_LE(font.measure(middle, px).width, width);
    // The end cut keeps the name's start; the middle cut keeps its start and, from its larger
    // half, its end: "ur5_wri…link3.stl".
    const std::size_t cut = middle.find("\u2026");
    ASSERT_NE(cut, std::string::npos) << middle;
    const std::string head = middle.substr(0, cut), tail = middle.substr(cut + 3);
    EXPECT_EQ(name.rfind(head, 0), 0u) << middle;
    EXPECT_EQ(name.substr(name.size() - tail.size()), tail) << middle;
    EXPECT_TRUE(tail.size() == head.size() || tail.size() == head.size() + 1) << middle;
    EXPECT_EQ(end.substr(end.size() - 3), "\u2026") << end;
    EXPECT_EQ(name.rfind(end.substr(0, end.size() - 3), 0), 0u) << end;
    // As many characters as fit: one more would not.
    EXPECT_GT(font.measure(name.substr(0, end.size() - 3 + 1) + "\u2026", px).width, width) << end;
  }
  EXPECT_EQ(fitText(font, name, px, 1, Ellipsis::middle), "\u2026");
}

TEST(FitText, NeverCutsInsideAUtf8Sequence) {
  Font font;
  const std::string text = "\u00e9l\u00e9ment_tr\u00e8s_long_\u00e0_droite.stl";  // élément_très_long_à_droite.stl
  for (int width = 1; width < font.measure(text, 15).width; width += 3) {
    for (const Ellipsis where : {Ellipsis::end, Ellipsis::middle}) {
      const std::string fitted = fitText(font, text, 15, width, where);
      // Every multi-byte sequence is whole: a lead byte is followed by its continuation bytes.
      for (std::size_t i = 0; i < fitted.size();) {
        const auto lead = static_cast<unsigned char>(fitted[i]);
        const std::size_t length = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
        ASSERT_NE(lead & 0xC0, 0x80) << "a continuation byte at " << i << " of " << fitted;
        for (std::size_t k = 1; k < length; ++k)
          ASSERT_EQ(static_cast<unsigned char>(fitted.at(i + k)) & 0xC0, 0x80) << fitted;
        i += length;
      }
    }
  }
}

}  // namespace
}  // namespace articula::canvas
