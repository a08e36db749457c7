#pragma once
// Text drawing with FreeType: anti-aliased UTF-8 text at a pixel size, with kerning where the font
// has it, aligned on an anchor point, horizontal or rotated for a vertical axis label.
//
// FreeType stays inside font.cpp; this header exposes none of it.
#include <memory>
#include <string>
#include <string_view>

#include "canvas/draw.hpp"
#include "image/image.hpp"

namespace articula::canvas {

// The font compiled in as ARTICULA_FONT (Debian: fonts-dejavu-core's DejaVuSans.ttf).
std::string defaultFontPath();

// Where the anchor point sits along the text's direction of writing.
enum class Align { left, centre, right };
// Where the anchor point sits across it: on the baseline, at the top of the font's ascender, at
// the bottom of its descender, or in the middle of the capital letters and digits (which centres a
// number on a tick mark).
enum class Baseline { baseline, top, middle, bottom };
// Horizontal text, or text turned 90 degrees counter-clockwise so it reads bottom to top (a y-axis
// label). Alignment is in the text's own frame: Align::left puts the anchor at the text's bottom.
enum class Direction { horizontal, up };

struct TextStyle {
  int pixelSize = 14;  // the em size in pixels
  Color color{};
  Align align = Align::left;
  Baseline baseline = Baseline::baseline;
  Direction direction = Direction::horizontal;
};

// Line metrics of a text at one size, in whole pixels; the box [0, width) x [-ascent, descent)
// around the pen's start on the baseline contains every pixel the text draws (accents of tall
// capitals aside, as in every font).
struct TextMetrics {
  int width = 0;      // advance width, kerning included
  int ascent = 0;     // font ascender above the baseline
  int descent = 0;    // font descender below the baseline (positive)
  int capHeight = 0;  // height of the capital letters and digits above the baseline
  int height() const { return ascent + descent; }
};

// Not thread-safe: measuring and drawing fill a glyph cache (per pixel size), so use one Font per
// thread.
class Font {
 public:
  // Loads a font file (TrueType, OpenType, anything FreeType opens). Throws EnvironmentError
  // ("font: cannot load '<path>': <reason>") if it cannot.
  explicit Font(const std::string& path = defaultFontPath());
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  const std::string& path() const;

  // Measures UTF-8 text (invalid bytes count as U+FFFD). Characters the font lacks take the width
  // of its missing-glyph box.
  TextMetrics measure(std::string_view utf8, int pixelSize);

  // Draws UTF-8 text anchored at `anchor` and returns the box measure() describes, where it was
  // placed on the image (rotated for Direction::up). The pen starts on a whole pixel, which keeps
  // hinted glyphs sharp.
  Rect draw(image::Image&, std::string_view utf8, Point anchor, const TextStyle&, const Clip& = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // null only after a move
};

// Where fitText shortens a text that is too wide: its end ("ur5_wrist_li…"), or its middle
// ("ur5_wri…link3.stl"), which keeps a file name's end readable.
enum class Ellipsis { end, middle };

// The text itself when it is at most maxWidth pixels wide at pixelSize, else the text shortened
// by whole characters (never inside a UTF-8 sequence) and an ellipsis (U+2026) put where they were
// cut, keeping as many characters as fit: with Ellipsis::middle, half of them from the end (the
// larger half when they are odd). Just the ellipsis when not even one character fits beside it.
std::string fitText(Font& font, std::string_view text, int pixelSize, double maxWidth, Ellipsis where = Ellipsis::end);

}  // namespace articula::canvas
