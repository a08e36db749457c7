#pragma once
// The curves chart of `articula curves`: every animated channel against time, key-frames marked.
//
// One panel per distinct unit, in the order the units first appear, stacked top to bottom and
// sharing the time axis (angles and lengths never share a y axis). Each panel has a light
// background, grid lines at "nice" ticks (1-2-5 steps, the range rounded out to a tick when that
// costs little), a y axis labelled with the quantity and unit ("angle (deg)"), one curve per
// channel in the Okabe-Ito colour-blind-safe palette (the first channel drawn on top), key-frames
// as filled markers with a white outline, and a legend to its right. Under the last panel, the
// time axis has labelled seconds (1-2-2.5-5 steps, preferring steps that fall on whole frames),
// the frame number under each label, and a small tick per frame (or per 5, 10, 50, ... frames when
// frames are closer than 4 px). The header has the title, the time range, frame rate and the
// clip's frames, and what a key marker looks like. Text sizes are for the default 1600x900 and scale with
// the image's area.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "canvas/draw.hpp"
#include "canvas/font.hpp"
#include "image/image.hpp"

namespace articula::canvas {

struct Series {
  std::string name;                // channel name, e.g. "shoulder"
  std::string unit;                // "deg", "m", ...: series with the same unit share a panel
  std::vector<double> t, v;        // the densely sampled curve (e.g. every 1/4 frame), t in s
  std::vector<double> keyT, keyV;  // key-frames, marked
};

struct ChartOptions {
  int width = 1600, height = 900;  // pixels; text scales gently with the area
  std::string title;               // e.g. the scene file's name; may be empty
  double t0 = 0, t1 = 1;           // time range (s); frame f is at t0 + f / fps
  double fps = 30;                 // for the frame ticks along the time axis
  // The clip's frame count, which the header gives as "frames 0-(frames - 1)"; 0: every frame
  // from t0 to t1, both ends included. (A looping clip of 4 s at 30 fps has frames 0-119.)
  int frames = 0;
  std::string font = defaultFontPath();
};

enum class Marker { circle, diamond };

// A series' place in its panel: which input it is and how it is drawn.
struct PanelSeries {
  std::size_t index = 0;  // into the span given to layoutChart / drawChart
  Color color;
  Marker marker = Marker::circle;
};

struct Panel {
  std::string unit;
  std::string axisLabel;  // what the y axis says, e.g. "angle (deg)"
  std::vector<PanelSeries> series;
  Rect frame;  // the light background; curves are clipped to it
  Rect plot;   // where data maps: t0 at plot.x0, t1 at plot.x1, v0 at plot.y1, v1 at plot.y0
  double t0 = 0, t1 = 1;
  double v0 = 0, v1 = 1;       // value range, rounded out to whole ticks
  std::vector<double> vTicks;  // grid lines and labels, v0 <= tick <= v1
  int vDecimals = 0;           // decimals of the tick labels
  Rect legend;                 // the legend's box, right of the frame

  double xAt(double t) const { return plot.x0 + (t - t0) / (t1 - t0) * plot.width(); }
  double yAt(double v) const { return plot.y1 - (v - v0) / (v1 - v0) * plot.height(); }
  Point toPixel(double t, double v) const { return {xAt(t), yAt(v)}; }
};

struct ChartLayout {
  int width = 0, height = 0;
  std::vector<Panel> panels;   // empty when there are no series
  std::vector<double> tTicks;  // labelled seconds
  int tDecimals = 0;
  int frameStep = 1;  // frame ticks every frameStep frames (1, 5, 10, 50, ...); 0: none fit
  std::string header;  // the header's right-hand text: "0–4 s  ·  30 fps  ·  frames 0–119"
};

// The Okabe-Ito palette in the order the chart uses it (yellow darkened for a light background);
// a panel's n-th series takes colour n modulo its size, with diamonds from the second round on.
std::span<const Color> chartPalette();

// Where drawChart puts everything, for callers and tests that need to find a curve on the image.
// Throws EnvironmentError if the font cannot be loaded.
ChartLayout layoutChart(std::span<const Series>, const ChartOptions&);

// Draws the chart. With no series it still draws the title and says "no animated channels".
// Samples and keys outside [t0, t1] are clipped. Throws EnvironmentError if the font cannot be
// loaded.
image::Image drawChart(std::span<const Series>, const ChartOptions&);

}  // namespace articula::canvas
