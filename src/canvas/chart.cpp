#include "canvas/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <utility>

namespace articula::canvas {
namespace {

// Okabe & Ito (2008), "Color Universal Design": distinguishable with every common colour-vision
// deficiency. Ordered so that the first colours are the most distinct from each other; black is
// softened to the text colour and yellow darkened so that it shows on a light background.
constexpr Color kPalette[] = {rgb(0x0072B2), rgb(0xD55E00), rgb(0x009E73), rgb(0xCC79A7),
                              rgb(0xE69F00), rgb(0x56B4E9), rgb(0x333333), rgb(0xBFA900)};

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr Color kBackground = rgb(0xFFFFFF);
constexpr Color kPanel = rgb(0xF3F4F6);
constexpr Color kGrid = rgb(0xDADDE2);
constexpr Color kZero = rgb(0xAEB4BC);
constexpr Color kTick = rgb(0x8A9099);
constexpr Color kTitle = rgb(0x1B1E23);
constexpr Color kText = rgb(0x30343B);
constexpr Color kMuted = rgb(0x6B717B);
constexpr Color kWhite = rgb(0xFFFFFF);

// Every size in pixels, from the 1600x900 design scaled by the image's area.
struct Style {
  double s = 1;
  int titlePx = 22, infoPx = 14, labelPx = 15, tickPx = 14, framePx = 12, legendPx = 15,
      messagePx = 20;
  double margin = 18, panelGap = 22, pad = 10, curveWidth = 2.25, keyRadius = 4.5,
         keyOutline = 1.75, tickLen = 6, frameTickLen = 3.5, labelGap = 8, legendGap = 18,
         swatch = 30;
};

Style styleFor(const ChartOptions& o) {
  const double area = std::max(1.0, static_cast<double>(o.width)) * std::max(1, o.height);
  const double s = std::clamp(std::sqrt(area / (1600.0 * 900.0)), 0.7, 3.0);
  // Text shrinks less than the rest: below ~10 px DejaVu stops being readable.
  auto px = [s](int v, int smallest) {
    return std::max(smallest, static_cast<int>(std::lround(v * s)));
  };
  Style st;
  st.s = s;
  st.titlePx = px(st.titlePx, 16);
  st.infoPx = px(st.infoPx, 11);
  st.labelPx = px(st.labelPx, 12);
  st.tickPx = px(st.tickPx, 11);
  st.framePx = px(st.framePx, 10);
  st.legendPx = px(st.legendPx, 12);
  st.messagePx = px(st.messagePx, 14);
  for (double* v :
       {&st.margin, &st.panelGap, &st.pad, &st.curveWidth, &st.keyRadius, &st.keyOutline,
        &st.tickLen, &st.frameTickLen, &st.labelGap, &st.legendGap, &st.swatch}) {
    *v *= s;
  }
  return st;
}

// Formats with a fixed number of decimals, a true minus sign and never "-0".
std::string formatNumber(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 12), std::abs(v));
  std::string digits = buffer;
  const bool negative = v < 0 && digits.find_first_not_of("0.") != std::string::npos;
  return negative ? "\u2212" + digits : digits;
}

// The shortest of up to 3 decimals that shows v, for the header ("2.5 s", not "2.500 s").
std::string formatShort(double v) {
  std::string out = formatNumber(v, 3);
  if (out.find('.') != std::string::npos) {
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
  }
  return out;
}

struct Ticks {
  double step = 1;
  int decimals = 0;
  std::vector<double> values;
};

// The 1-2-5 step nearest above range / maxCount.
double niceStep(double range, int maxCount) {
  const double raw = range / std::max(1, maxCount);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double nice = norm <= 1 ? 1 : norm <= 2 ? 2 : norm <= 5 ? 5 : 10;
  return nice * magnitude;
}

double nextNiceStep(double step) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double norm = step / magnitude;
  return (norm < 1.5 ? 2 : norm < 3.5 ? 5 : 10) * magnitude;
}

// Enough decimals to write every multiple of step exactly (0.25 needs two).
int decimalsFor(double step) {
  int d = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  while (d < 12) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
    ++d;
  }
  return d;
}

// The step after this one in the 1-2-2.5-5 series, which adds quarter seconds (6 frames at 24 fps)
// to the 1-2-5 steps.
double nextFrameFriendlyStep(double step) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double norm = step / magnitude;
  return (norm < 1.5 ? 2 : norm < 2.25 ? 2.5 : norm < 3.5 ? 5 : 10) * magnitude;
}

// Tick values k * step inside [lo, hi] (with a little slack for rounding).
Ticks ticksIn(double lo, double hi, double step) {
  Ticks t;
  t.step = step;
  t.decimals = decimalsFor(step);
  const double eps = step * 1e-6;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    const double v = k * step;
    t.values.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return t;
}

std::string axisLabelFor(const std::string& unit) {
  if (unit == "deg" || unit == "rad") return "angle (" + unit + ")";
  if (unit == "m" || unit == "cm" || unit == "mm") return "length (" + unit + ")";
  return unit;
}

// Layout plus what only drawing needs.
struct Plan {
  ChartLayout layout;
  Style style;
  std::string title;
  std::vector<std::vector<std::string>> legendNames;  // per panel, fitted to the legend
  std::vector<int> legendColumns;
  double legendRow = 0, legendColumnWidth = 0;
  double frameX0 = 0, frameX1 = 0;
  double infoLeft = 0;  // where the header's key-frame sample may start
};

std::pair<double, double> valueRange(const Series& s, double t0, double t1) {
  double lo = kInf, hi = -kInf;
  auto take = [&](const std::vector<double>& ts, const std::vector<double>& vs, bool inRangeOnly) {
    const std::size_t n = std::min(ts.size(), vs.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (inRangeOnly && (ts[i] < t0 || ts[i] > t1)) continue;
      lo = std::min(lo, vs[i]);
      hi = std::max(hi, vs[i]);
    }
  };
  take(s.t, s.v, true);
  take(s.keyT, s.keyV, true);
  if (lo > hi) {  // nothing inside the time range: show the whole curve's values
    take(s.t, s.v, false);
    take(s.keyT, s.keyV, false);
  }
  return {lo, hi};
}

Plan plan(Font& font, std::span<const Series> series, const ChartOptions& o) {
  Plan p;
  Style& st = p.style;
  st = styleFor(o);
  ChartLayout& L = p.layout;
  L.width = std::max(1, o.width);
  L.height = std::max(1, o.height);
  const double W = L.width, H = L.height;
  const double t0 = o.t0;
  const double t1 = o.t1 > o.t0 ? o.t1 : o.t0 + 1;
  const double fps = o.fps > 0 ? o.fps : 30;

  // Header: title on the left, the time range on the right.
  const long lastFrame = o.frames > 0 ? o.frames - 1L : std::lround(std::floor((t1 - t0) * fps + 1e-6));
  L.header = formatShort(t0) + "\u2013" + formatShort(t1) + " s  \u00b7  " + formatShort(fps) +
           " fps  \u00b7  frames 0\u2013" + std::to_string(lastFrame);
  const double infoWidth = font.measure(L.header, st.infoPx).width;
  p.infoLeft = W - st.margin - infoWidth;
  const double keySampleWidth =
      st.swatch + font.measure("key-frame", st.infoPx).width + 3 * st.labelGap;
  p.title =
      fitText(font, o.title, st.titlePx, p.infoLeft - keySampleWidth - 3 * st.labelGap - st.margin);

  // Panels, one per unit in order of first appearance.
  std::map<std::string, std::size_t> panelOfUnit;
  for (std::size_t i = 0; i < series.size(); ++i) {
    auto [it, inserted] = panelOfUnit.try_emplace(series[i].unit, L.panels.size());
    if (inserted) {
      Panel panel;
      panel.unit = series[i].unit;
      panel.axisLabel = axisLabelFor(panel.unit);
      L.panels.push_back(std::move(panel));
    }
    Panel& panel = L.panels[it->second];
    const std::size_t k = panel.series.size();
    const std::size_t n = std::size(kPalette);
    panel.series.push_back(
        {i, kPalette[k % n], (k / n) % 2 == 0 ? Marker::circle : Marker::diamond});
  }

  // Vertical layout: header, panels, time axis.
  const TextMetrics tickM = font.measure("0", st.tickPx);
  const TextMetrics labelM = font.measure("time", st.labelPx);
  const double top = st.margin + font.measure("X", st.titlePx).height() + st.panelGap;
  const TextMetrics frameM = font.measure("0", st.framePx);
  const double bottom = H - st.margin - labelM.height() - st.labelGap - frameM.height() -
                        tickM.height() - st.tickLen - st.labelGap / 2;
  const std::size_t nPanels = std::max<std::size_t>(1, L.panels.size());
  const double panelH =
      std::max(1.0, (bottom - top - st.panelGap * static_cast<double>(nPanels - 1)) /
                        static_cast<double>(nPanels));

  // Legends: one column per panel, more when the entries do not fit its height.
  p.legendRow = std::round(st.legendPx * 1.5);
  const double maxNameWidth = std::max(40.0, 0.22 * W);
  double nameWidth = 0;
  for (const Panel& panel : L.panels) {
    std::vector<std::string> names;
    for (const PanelSeries& ps : panel.series) {
      names.push_back(fitText(font, series[ps.index].name, st.legendPx, maxNameWidth));
      nameWidth =
          std::max(nameWidth, static_cast<double>(font.measure(names.back(), st.legendPx).width));
    }
    const auto rows =
        std::max<std::size_t>(1, static_cast<std::size_t>((panelH - st.pad) / p.legendRow));
    p.legendColumns.push_back(static_cast<int>((names.size() + rows - 1) / rows));
    p.legendNames.push_back(std::move(names));
  }
  p.legendColumnWidth = st.swatch + st.labelGap + nameWidth + st.legendGap;
  int columns = 0;
  for (int c : p.legendColumns) columns = std::max(columns, c);
  const double legendWidth = columns * p.legendColumnWidth;

  // Value ticks per panel, then the widest label decides the left margin for all panels.
  double tickLabelWidth = 0;
  for (std::size_t i = 0; i < L.panels.size(); ++i) {
    Panel& panel = L.panels[i];
    panel.frame.y0 = std::round(top + static_cast<double>(i) * (panelH + st.panelGap));
    panel.frame.y1 = std::round(panel.frame.y0 + panelH);
    panel.plot.y0 = panel.frame.y0 + st.pad;
    panel.plot.y1 = std::max(panel.plot.y0 + 1, panel.frame.y1 - st.pad);
    double lo = kInf, hi = -kInf;
    for (const PanelSeries& ps : panel.series) {
      const auto [a, b] = valueRange(series[ps.index], t0, t1);
      lo = std::min(lo, a);
      hi = std::max(hi, b);
    }
    if (!(lo <= hi)) lo = hi = 0;  // no samples at all
    if (hi - lo <= 1e-9 * std::max(1.0, std::abs(hi))) {
      const double half = std::abs(lo) > 0 ? 0.1 * std::abs(lo) : 1.0;
      lo -= half;
      hi += half;
    } else {
      const double margin = 0.04 * (hi - lo);
      lo -= margin;
      hi += margin;
    }
    // Ticks at least ~2.2 label heights apart, and no more than 10 (a denser grid is noise). The
    // range extends to the next tick only when that costs little, so curves keep most of the
    // panel's height.
    const int maxTicks =
        std::clamp(static_cast<int>(panel.plot.height() / (2.2 * tickM.height())), 2, 10);
    const double step = niceStep(hi - lo, maxTicks);
    const double below = std::floor(lo / step + 1e-9) * step;
    const double above = std::ceil(hi / step - 1e-9) * step;
    panel.v0 = lo - below <= 0.35 * step ? below : lo;
    panel.v1 = above - hi <= 0.35 * step ? above : hi;
    const Ticks ticks = ticksIn(panel.v0, panel.v1, step);
    panel.vTicks = ticks.values;
    panel.vDecimals = ticks.decimals;
    for (double v : panel.vTicks) {
      tickLabelWidth = std::max(
          tickLabelWidth,
          static_cast<double>(font.measure(formatNumber(v, panel.vDecimals), st.tickPx).width));
    }
  }

  // Horizontal layout: axis label, tick labels, frame, legend.
  const double axisLabelThickness = font.measure("angle", st.labelPx).height();
  p.frameX0 =
      std::round(st.margin + axisLabelThickness + st.labelGap + tickLabelWidth + st.labelGap);
  // Room for the time axis' row names ("frame") left of the first label, which overhangs t0.
  const double rowNames = st.margin + font.measure("frame", st.framePx).width + st.labelGap +
                          0.5 * font.measure("0.00", st.tickPx).width - st.pad;
  p.frameX0 = std::max(p.frameX0, std::round(rowNames));
  p.frameX1 = std::round(std::max(p.frameX0 + 2 * st.pad + 1, W - st.margin - legendWidth));
  for (std::size_t i = 0; i < L.panels.size(); ++i) {
    Panel& panel = L.panels[i];
    panel.frame.x0 = p.frameX0;
    panel.frame.x1 = p.frameX1;
    panel.plot.x0 = p.frameX0 + st.pad;
    panel.plot.x1 = p.frameX1 - st.pad;
    panel.t0 = t0;
    panel.t1 = t1;
    panel.legend = {
        p.frameX1 + st.legendGap, panel.frame.y0,
        p.frameX1 + st.legendGap + p.legendColumns[i] * p.legendColumnWidth - st.legendGap,
        panel.frame.y1};
  }

  // Seconds: 1-2-5 steps, widened until the labels keep clear of each other.
  const double plotW = (p.frameX1 - st.pad) - (p.frameX0 + st.pad);
  double step = niceStep(t1 - t0, std::max(1, static_cast<int>(plotW / (7.0 * st.tickPx))));
  for (int guard = 0; guard < 60; ++guard) {
    const Ticks ticks = ticksIn(t0, t1, step);
    double widest = 0;
    for (double t : ticks.values) {
      widest = std::max(
          widest,
          static_cast<double>(font.measure(formatNumber(t, ticks.decimals), st.tickPx).width));
    }
    if (step / (t1 - t0) * plotW >= widest + 3 * st.labelGap) break;
    step = nextNiceStep(step);
  }
  // Prefer a step that falls on whole frames (at 24 fps, 0.25 s rather than 0.2 s), so that the
  // frame numbers under the seconds are whole too.
  auto onFrames = [&](double candidate) {
    for (double t : ticksIn(t0, t1, candidate).values) {
      const double f = (t - t0) * fps;
      if (std::abs(f - std::round(f)) > 1e-6) return false;
    }
    return true;
  };
  for (double candidate = step, k = 0; k < 4; ++k, candidate = nextFrameFriendlyStep(candidate)) {
    if (onFrames(candidate)) {
      step = candidate;
      break;
    }
  }
  const Ticks tTicks = ticksIn(t0, t1, step);
  L.tTicks = tTicks.values;
  L.tDecimals = tTicks.decimals;

  // Frame ticks: every frame if they are 4 px apart, else every 5th, 10th, 50th, ...
  const double pxPerFrame = plotW / ((t1 - t0) * fps);
  L.frameStep = 0;
  int frameStep = 1;
  for (int i = 0; i < 14; ++i, frameStep *= i % 2 == 1 ? 5 : 2) {
    if (pxPerFrame * frameStep >= 4 * st.s) {
      L.frameStep = frameStep;
      break;
    }
  }
  return p;
}

void drawMarker(image::Image& im, Point c, Marker marker, Color colour, const Style& st) {
  if (marker == Marker::circle) {
    fillCircle(im, c, st.keyRadius + st.keyOutline, kWhite);
    fillCircle(im, c, st.keyRadius, colour);
  } else {
    // A diamond of the same area reads as the same size as the circle.
    const double r = st.keyRadius * 1.25;
    fillDiamond(im, c, r + st.keyOutline * 1.41, kWhite);
    fillDiamond(im, c, r, colour);
  }
}

// A crisp 1 px line along a pixel row or column.
void hline(image::Image& im, double x0, double x1, double y, Color c) {
  const double row = std::floor(y);
  fillRect(im, {x0, row, x1, row + 1}, c);
}
void vline(image::Image& im, double x, double y0, double y1, Color c) {
  const double col = std::floor(x);
  fillRect(im, {col, y0, col + 1, y1}, c);
}

void drawPanel(image::Image& im, Font& font, const Plan& p, const Panel& panel,
               std::span<const Series> series, std::size_t panelIndex) {
  const Style& st = p.style;
  const ChartLayout& L = p.layout;
  fillRect(im, panel.frame, kPanel);

  // Grid: values, then seconds; zero drawn last and darker as the reference line.
  for (double v : panel.vTicks) hline(im, panel.frame.x0, panel.frame.x1, panel.yAt(v), kGrid);
  for (double t : L.tTicks) vline(im, panel.xAt(t), panel.frame.y0, panel.frame.y1, kGrid);
  if (panel.v0 < 0 && panel.v1 > 0) hline(im, panel.frame.x0, panel.frame.x1, panel.yAt(0), kZero);

  // Value labels, centred on their grid lines, and the axis label turned upwards.
  for (double v : panel.vTicks) {
    font.draw(im, formatNumber(v, panel.vDecimals), {panel.frame.x0 - st.labelGap, panel.yAt(v)},
              {.pixelSize = st.tickPx,
               .color = kMuted,
               .align = Align::right,
               .baseline = Baseline::middle});
  }
  const double midY = 0.5 * (panel.frame.y0 + panel.frame.y1);
  const std::string axisLabel = fitText(font, panel.axisLabel, st.labelPx, panel.frame.height());
  font.draw(im, axisLabel, {st.margin, midY},
            {.pixelSize = st.labelPx,
             .color = kText,
             .align = Align::centre,
             .baseline = Baseline::top,
             .direction = Direction::up});

  // Curves, clipped to the panel; the first series is drawn last, on top.
  const Clip clip = clipOf(panel.frame);
  std::vector<Point> points;
  for (auto it = panel.series.rbegin(); it != panel.series.rend(); ++it) {
    const Series& s = series[it->index];
    points.clear();
    const std::size_t n = std::min(s.t.size(), s.v.size());
    for (std::size_t i = 0; i < n; ++i) points.push_back(panel.toPixel(s.t[i], s.v[i]));
    drawPolyline(im, points, st.curveWidth, it->color, clip);
  }
  for (auto it = panel.series.rbegin(); it != panel.series.rend(); ++it) {
    const Series& s = series[it->index];
    const std::size_t n = std::min(s.keyT.size(), s.keyV.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (s.keyT[i] < panel.t0 || s.keyT[i] > panel.t1) continue;
      drawMarker(im, panel.toPixel(s.keyT[i], s.keyV[i]), it->marker, it->color, st);
    }
  }

  // Legend: a stroke with a key marker, then the name; rows first, then columns.
  const std::vector<std::string>& names = p.legendNames[panelIndex];
  const int columns = std::max(1, p.legendColumns[panelIndex]);
  const std::size_t rows =
      (names.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double x = panel.legend.x0 + static_cast<double>(k / rows) * p.legendColumnWidth;
    const double y = panel.legend.y0 + st.pad + (static_cast<double>(k % rows) + 0.5) * p.legendRow;
    const PanelSeries& ps = panel.series[k];
    drawLine(im, {x + 1, y}, {x + st.swatch - 1, y}, st.curveWidth, ps.color);
    drawMarker(im, {x + st.swatch / 2, y}, ps.marker, ps.color, st);
    font.draw(im, names[k], {x + st.swatch + st.labelGap, y},
              {.pixelSize = st.legendPx, .color = kText, .baseline = Baseline::middle});
  }
}

// Frame f (from t0) as a label: whole frames as integers, others with one decimal.
std::string frameLabel(double f) {
  const double whole = std::round(f);
  return std::abs(f - whole) < 1e-6 ? formatNumber(whole, 0) : formatNumber(f, 1);
}

void drawTimeAxis(image::Image& im, Font& font, const Plan& p, const Panel& last, double fps) {
  const Style& st = p.style;
  const ChartLayout& L = p.layout;
  const double y = last.frame.y1;
  if (L.frameStep > 0) {
    // Uniform small ticks: longer ones every 5 frames would not line up with the labelled
    // seconds (0.2 s is 6 frames at 30 fps) and read as a second, conflicting scale.
    const double span = (last.t1 - last.t0) * fps;
    for (long f = 0; static_cast<double>(f) <= span + 1e-6; f += L.frameStep) {
      const double x = last.xAt(last.t0 + static_cast<double>(f) / fps);
      vline(im, x, y, y + st.frameTickLen, kTick);
    }
  }
  // Two rows of labels under the seconds ticks: the time, and the frame number it is.
  const double secondsTop = y + st.tickLen + st.labelGap / 2;
  const double framesTop = secondsTop + font.measure("0", st.tickPx).height();
  for (double t : L.tTicks) {
    const double x = last.xAt(t);
    vline(im, x, y, y + st.tickLen, kText);
    font.draw(im, formatNumber(t, L.tDecimals), {x, secondsTop},
              {.pixelSize = st.tickPx,
               .color = kMuted,
               .align = Align::centre,
               .baseline = Baseline::top});
    font.draw(im, frameLabel((t - last.t0) * fps), {x, framesTop},
              {.pixelSize = st.framePx,
               .color = kTick,
               .align = Align::centre,
               .baseline = Baseline::top});
  }
  // Row names in the left margin, clear of the first label (centred on t0, it overhangs the panel).
  double rowLabelX = last.frame.x0 - st.labelGap;
  if (!L.tTicks.empty()) {
    const std::string first = formatNumber(L.tTicks.front(), L.tDecimals);
    const double firstLeft =
        last.xAt(L.tTicks.front()) - 0.5 * font.measure(first, st.tickPx).width;
    rowLabelX = std::min(rowLabelX, firstLeft - st.labelGap);
  }
  const Clip leftMargin{static_cast<int>(st.margin), 0, static_cast<int>(rowLabelX), L.height};
  font.draw(
      im, "s", {rowLabelX, secondsTop},
      {.pixelSize = st.tickPx, .color = kMuted, .align = Align::right, .baseline = Baseline::top},
      leftMargin);
  font.draw(
      im, "frame", {rowLabelX, framesTop},
      {.pixelSize = st.framePx, .color = kTick, .align = Align::right, .baseline = Baseline::top},
      leftMargin);

  std::string label = "time (s)";
  if (L.frameStep == 1) label += "   \u00b7   small ticks: every frame";
  if (L.frameStep > 1)
    label += "   \u00b7   small ticks: every " + std::to_string(L.frameStep) + " frames";
  const double centre = 0.5 * (last.plot.x0 + last.plot.x1);
  font.draw(im, label, {centre, L.height - st.margin},
            {.pixelSize = st.labelPx,
             .color = kText,
             .align = Align::centre,
             .baseline = Baseline::bottom});
}

void drawHeader(image::Image& im, Font& font, const Plan& p) {
  const Style& st = p.style;
  const double baseline = st.margin + font.measure("X", st.titlePx).ascent;
  if (!p.title.empty()) {
    font.draw(im, p.title, {st.margin, baseline}, {.pixelSize = st.titlePx, .color = kTitle});
  }
  font.draw(im, p.layout.header, {p.layout.width - st.margin, baseline},
            {.pixelSize = st.infoPx, .color = kMuted, .align = Align::right});
  if (p.layout.panels.empty()) return;
  // What a marker means, once, next to the time range.
  const TextMetrics m = font.measure("key-frame", st.infoPx);
  const double textX = p.infoLeft - 3 * st.labelGap - m.width;
  const double midY = baseline - 0.5 * m.capHeight;
  drawLine(im, {textX - st.labelGap - st.swatch + 1, midY}, {textX - st.labelGap - 1, midY},
           st.curveWidth, kMuted);
  drawMarker(im, {textX - st.labelGap - st.swatch / 2, midY}, Marker::circle, kMuted, st);
  font.draw(im, "key-frame", {textX, baseline}, {.pixelSize = st.infoPx, .color = kMuted});
}

}  // namespace

std::span<const Color> chartPalette() {
  return kPalette;
}

ChartLayout layoutChart(std::span<const Series> series, const ChartOptions& options) {
  Font font(options.font);
  return plan(font, series, options).layout;
}

image::Image drawChart(std::span<const Series> series, const ChartOptions& options) {
  Font font(options.font);
  const Plan p = plan(font, series, options);
  image::Image im(p.layout.width, p.layout.height);
  fill(im, kBackground);
  drawHeader(im, font, p);
  if (p.layout.panels.empty()) {
    const Style& st = p.style;
    const Rect area{st.margin, st.margin + 2.0 * st.titlePx, p.layout.width - st.margin,
                    p.layout.height - st.margin};
    fillRect(im, area, kPanel);
    font.draw(im, "no animated channels", {0.5 * (area.x0 + area.x1), 0.5 * (area.y0 + area.y1)},
              {.pixelSize = st.messagePx,
               .color = kMuted,
               .align = Align::centre,
               .baseline = Baseline::middle});
    return im;
  }
  for (std::size_t i = 0; i < p.layout.panels.size(); ++i) {
    drawPanel(im, font, p, p.layout.panels[i], series, i);
  }
  drawTimeAxis(im, font, p, p.layout.panels.back(), options.fps > 0 ? options.fps : 30);
  return im;
}

}  // namespace articula::canvas
