#include "canvas/chart.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "common/error.hpp"

namespace articula::canvas {
namespace {

// A curve sampled every quarter frame at 30 fps from keys, smoothstep between them.
Series curve(std::string name, std::string unit, std::vector<double> keyT, std::vector<double> keyV,
             double t1) {
  Series s{std::move(name), std::move(unit), {}, {}, std::move(keyT), std::move(keyV)};
  for (int i = 0; i <= static_cast<int>(std::lround(t1 * 120)); ++i) {
    const double t = i / 120.0;
    std::size_t k = 0;
    while (k + 2 < s.keyT.size() && s.keyT[k + 1] < t) ++k;
    double u = std::clamp((t - s.keyT[k]) / (s.keyT[k + 1] - s.keyT[k]), 0.0, 1.0);
    u = u * u * (3 - 2 * u);
    s.t.push_back(t);
    s.v.push_back(s.keyV[k] + (s.keyV[k + 1] - s.keyV[k]) * u);
  }
  return s;
}

std::vector<Series> armSeries() {
  return {curve("shoulder", "deg", {0, 0.5, 1.2, 2.0}, {0, 45, 90, 30}, 2.0),
          curve("elbow", "deg", {0, 0.8, 2.0}, {10, -60, 10}, 2.0),
          curve("root.x", "m", {0, 1.0, 2.0}, {0, 0.4, 0.8}, 2.0)};
}

ChartOptions options() {
  ChartOptions o;
  o.title = "arm.yaml";
  o.t0 = 0;
  o.t1 = 2.0;
  o.fps = 30;
  return o;
}

bool near(Color c, const std::uint8_t* p, int tolerance) {
  return std::abs(c.r - p[0]) <= tolerance && std::abs(c.g - p[1]) <= tolerance &&
         std::abs(c.b - p[2]) <= tolerance;
}

// Whether a pixel of (nearly) colour c lies within radius r of point q.
bool colourNear(const image::Image& im, Point q, Color c, int r) {
  const int cx = static_cast<int>(std::floor(q.x)), cy = static_cast<int>(std::floor(q.y));
  for (int y = cy - r; y <= cy + r; ++y) {
    for (int x = cx - r; x <= cx + r; ++x) {
      if (x >= 0 && y >= 0 && x < im.width && y < im.height && near(c, im.pixel(x, y), 8))
        return true;
    }
  }
  return false;
}

TEST(Chart, HasTheRequestedSizeAndIsOpaque) {
  const std::vector<Series> s = armSeries();
  ChartOptions o = options();
  o.width = 1000;
  o.height = 600;
  const image::Image im = drawChart(s, o);
  EXPECT_EQ(im.width, 1000);
  EXPECT_EQ(im.height, 600);
  for (std::size_t i = 3; i < im.rgba.size(); i += 4) ASSERT_EQ(im.rgba[i], 255);
  const image::Image def = drawChart(s, options());
  EXPECT_EQ(def.width, 1600);
  EXPECT_EQ(def.height, 900);
}

TEST(Chart, OnePanelPerUnitSharingTheTimeAxis) {
  const std::vector<Series> s = armSeries();
  const ChartLayout L = layoutChart(s, options());
  ASSERT_EQ(L.panels.size(), 2u);
  const Panel& deg = L.panels[0];
  const Panel& m = L.panels[1];
  EXPECT_EQ(deg.unit, "deg");
  EXPECT_EQ(m.unit, "m");
  EXPECT_EQ(deg.axisLabel, "angle (deg)");
  ASSERT_EQ(deg.series.size(), 2u);
  ASSERT_EQ(m.series.size(), 1u);
  EXPECT_EQ(deg.series[0].index, 0u);
  EXPECT_EQ(deg.series[1].index, 1u);
  EXPECT_EQ(m.series[0].index, 2u);
  EXPECT_NE(deg.series[0].color, deg.series[1].color);
  // Stacked, not overlapping, the same time mapping.
  EXPECT_LT(deg.frame.y1, m.frame.y0);
  EXPECT_EQ(deg.plot.x0, m.plot.x0);
  EXPECT_EQ(deg.plot.x1, m.plot.x1);
  EXPECT_DOUBLE_EQ(deg.xAt(1.3), m.xAt(1.3));
  // The value ranges hold the data.
  EXPECT_LE(deg.v0, -60);
  EXPECT_GE(deg.v1, 90);
  EXPECT_LE(m.v0, 0);
  EXPECT_GE(m.v1, 0.8);
  // Everything inside the image; legends right of the panels.
  for (const Panel& p : L.panels) {
    EXPECT_GE(p.frame.x0, 0);
    EXPECT_LE(p.legend.x1, L.width);
    EXPECT_GT(p.legend.x0, p.frame.x1);
    EXPECT_LE(p.frame.y1, L.height);
  }
}

TEST(Chart, TicksAreNiceAndInsideTheRange) {
  const ChartLayout L = layoutChart(armSeries(), options());
  for (const Panel& p : L.panels) {
    ASSERT_GE(p.vTicks.size(), 3u) << p.unit;
    const double step = p.vTicks[1] - p.vTicks[0];
    const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double mantissa = step / magnitude;
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << step;
    for (std::size_t i = 0; i < p.vTicks.size(); ++i) {
      EXPECT_GE(p.vTicks[i], p.v0 - 1e-9);
      EXPECT_LE(p.vTicks[i], p.v1 + 1e-9);
      EXPECT_NEAR(std::remainder(p.vTicks[i], step), 0, 1e-9 * step);
      if (i > 0) {
        EXPECT_NEAR(p.vTicks[i] - p.vTicks[i - 1], step, 1e-9 * step);
      }
    }
  }
  ASSERT_FALSE(L.tTicks.empty());
  EXPECT_DOUBLE_EQ(L.tTicks.front(), 0);
  EXPECT_DOUBLE_EQ(L.tTicks.back(), 2.0);
  // 2 s at 30 fps across ~1300 px: a frame is ~20 px, so every frame gets a tick.
  EXPECT_EQ(L.frameStep, 1);
  ChartOptions longClip = options();
  longClip.t1 = 60;
  EXPECT_GT(layoutChart(armSeries(), longClip).frameStep, 1);
}

TEST(Chart, CurvesAndKeyMarkersSitWhereTheLayoutSays) {
  const std::vector<Series> s = armSeries();
  const ChartOptions o = options();
  const ChartLayout L = layoutChart(s, o);
  const image::Image im = drawChart(s, o);
  for (const Panel& p : L.panels) {
    for (const PanelSeries& ps : p.series) {
      const Series& series = s[ps.index];
      // Each key marker's centre has the series' colour (no two keys here are close).
      for (std::size_t k = 0; k < series.keyT.size(); ++k) {
        const Point c = p.toPixel(series.keyT[k], series.keyV[k]);
        const std::uint8_t* centre = im.pixel(static_cast<int>(c.x), static_cast<int>(c.y));
        EXPECT_TRUE(near(ps.color, centre, 2)) << series.name << " key " << k;
      }
      // Every 10th sample: the curve's colour within 2 px (curves may cross, so most, not all).
      int found = 0, checked = 0;
      for (std::size_t i = 0; i < series.t.size(); i += 10) {
        ++checked;
        if (colourNear(im, p.toPixel(series.t[i], series.v[i]), ps.color, 2)) ++found;
      }
      EXPECT_GE(found, checked * 9 / 10) << series.name;
    }
  }
}

TEST(Chart, KeyMarkerHasAWhiteOutline) {
  const std::vector<Series> s = {curve("solo", "deg", {0, 1, 2}, {0, 50, 0}, 2.0)};
  const ChartLayout L = layoutChart(s, options());
  const image::Image im = drawChart(s, options());
  const Point c = L.panels[0].toPixel(1, 50);
  // Above the marker (the curve is flat there, going through it horizontally): inner colour at
  // 3 px, white outline at 5 px, panel background at 9 px.
  const auto x = static_cast<int>(c.x);
  const auto y = static_cast<int>(c.y);
  EXPECT_TRUE(near(L.panels[0].series[0].color, im.pixel(x, y - 3), 10));
  EXPECT_TRUE(near(rgb(0xFFFFFF), im.pixel(x, y - 5), 10));
  EXPECT_FALSE(near(rgb(0xFFFFFF), im.pixel(x, y - 9), 5));
}

TEST(Chart, NoSeriesStillDrawsAMessage) {
  const image::Image im = drawChart({}, options());
  EXPECT_EQ(im.width, 1600);
  EXPECT_EQ(layoutChart({}, options()).panels.size(), 0u);
  // Some dark text near the middle of the image.
  int dark = 0;
  for (int y = 400; y < 500; ++y) {
    for (int x = 600; x < 1000; ++x) dark += im.pixel(x, y)[0] < 160 ? 1 : 0;
  }
  EXPECT_GT(dark, 100);
}

TEST(Chart, ManyChannelsAndTinyImagesDoNotBreak) {
  std::vector<Series> s;
  for (int i = 0; i < 20; ++i) {
    s.push_back(curve("a_channel_with_a_long_name_" + std::to_string(i), i % 3 == 0 ? "m" : "deg",
                      {0, 1, 2}, {0.0 + i, 10.0 * i, -i * 1.0}, 2.0));
  }
  s.push_back(curve("flat", "rad", {0, 2}, {0.5, 0.5}, 2.0));
  for (auto [w, h] : {std::pair{1600, 900}, {320, 200}, {40, 30}, {1, 1}}) {
    ChartOptions o = options();
    o.width = w;
    o.height = h;
    const image::Image im = drawChart(s, o);
    EXPECT_EQ(im.width, w);
    EXPECT_EQ(im.height, h);
  }
  const ChartLayout L = layoutChart(s, options());
  ASSERT_EQ(L.panels.size(), 3u);
  EXPECT_EQ(L.panels[2].unit, "rad");
  EXPECT_LT(L.panels[2].v0, 0.5);
  EXPECT_GT(L.panels[2].v1, 0.5);
  // Colours repeat after the palette, with the other marker shape.
  const Panel& deg = L.panels[1];
  ASSERT_GT(deg.series.size(), chartPalette().size());
  EXPECT_EQ(deg.series[chartPalette().size()].color, deg.series[0].color);
  EXPECT_EQ(deg.series[chartPalette().size()].marker, Marker::diamond);
}

TEST(Chart, TheHeaderGivesTheClipsFrames) {
  ChartOptions o = options();  // 0-2 s at 30 fps
  EXPECT_EQ(layoutChart(armSeries(), o).header, "0\u20132 s  \u00b7  30 fps  \u00b7  frames 0\u201360");
  o.frames = 60;  // a looping clip: its last frame is one before the loop point
  EXPECT_EQ(layoutChart(armSeries(), o).header, "0\u20132 s  \u00b7  30 fps  \u00b7  frames 0\u201359");
}

TEST(Chart, MissingFontThrows) {
  ChartOptions o = options();
  o.font = "/nonexistent/font.ttf";
  EXPECT_THROW(drawChart(armSeries(), o), EnvironmentError);
}

}  // namespace
}  // namespace articula::canvas
