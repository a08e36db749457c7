#include "canvas/draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace articula::canvas {
namespace {

// The pixels [x0, x1) x [y0, y1) a shape may touch, already inside the image and the clip.
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

int floorToInt(double v) {
  constexpr double kLimit = 1e9;  // far outside any image; keeps the conversion defined
  return static_cast<int>(std::floor(std::clamp(v, -kLimit, kLimit)));
}

int ceilToInt(double v) {
  constexpr double kLimit = 1e9;
  return static_cast<int>(std::ceil(std::clamp(v, -kLimit, kLimit)));
}

Box boxOf(const image::Image& im, const Clip& clip, double x0, double y0, double x1, double y1) {
  Box b{floorToInt(x0), floorToInt(y0), ceilToInt(x1), ceilToInt(y1)};
  b.x0 = std::max({b.x0, clip.x0, 0});
  b.y0 = std::max({b.y0, clip.y0, 0});
  b.x1 = std::min({b.x1, clip.x1, im.width});
  b.y1 = std::min({b.y1, clip.y1, im.height});
  return b;
}

// Coverage of a round-capped segment (a capsule) of half width hw at a pixel centre p: one pixel's
// worth of linear ramp across the boundary, which is what box filtering a straight edge gives.
double capsuleCoverage(Point p, Point a, Point b, double hw) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double s = 0;
  if (len2 > 0) s = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
  const double ex = p.x - (a.x + s * dx), ey = p.y - (a.y + s * dy);
  return std::clamp(hw + 0.5 - std::sqrt(ex * ex + ey * ey), 0.0, 1.0);
}

// Lines thinner than a pixel are drawn 1 px wide and faded in proportion, which keeps them from
// breaking up into dots.
struct Stroke {
  double halfWidth;
  double fade;
};
Stroke strokeOf(double width) {
  if (!(width > 0)) return {0, 0};
  if (width < 1) return {0.5, width};
  return {0.5 * width, 1};
}

// A per-pixel coverage buffer over a box; shapes combine by maximum, then blend once.
class Mask {
 public:
  explicit Mask(const Box& box)
      : box_(box),
        coverage_(box.empty() ? 0
                              : static_cast<std::size_t>(box.x1 - box.x0) *
                                    static_cast<std::size_t>(box.y1 - box.y0),
                  0.0F) {}

  void addCapsule(Point a, Point b, const Stroke& stroke) {
    const double r = stroke.halfWidth + 1;
    const Box sub = intersect(std::min(a.x, b.x) - r, std::min(a.y, b.y) - r,
                              std::max(a.x, b.x) + r, std::max(a.y, b.y) + r);
    for (int y = sub.y0; y < sub.y1; ++y) {
      for (int x = sub.x0; x < sub.x1; ++x) {
        const double c = capsuleCoverage({x + 0.5, y + 0.5}, a, b, stroke.halfWidth) * stroke.fade;
        float& m = at(x, y);
        m = std::max(m, static_cast<float>(c));
      }
    }
  }

  void blendOnto(image::Image& im, Color colour) const {
    for (int y = box_.y0; y < box_.y1; ++y) {
      for (int x = box_.x0; x < box_.x1; ++x) {
        const float c = coverage_[index(x, y)];
        if (c > 0) blendPixel(im, x, y, colour, double{c});
      }
    }
  }

 private:
  Box intersect(double x0, double y0, double x1, double y1) const {
    Box b{floorToInt(x0), floorToInt(y0), ceilToInt(x1), ceilToInt(y1)};
    b.x0 = std::max(b.x0, box_.x0);
    b.y0 = std::max(b.y0, box_.y0);
    b.x1 = std::min(b.x1, box_.x1);
    b.y1 = std::min(b.y1, box_.y1);
    return b;
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - box_.y0) * static_cast<std::size_t>(box_.x1 - box_.x0) +
           static_cast<std::size_t>(x - box_.x0);
  }
  float& at(int x, int y) { return coverage_[index(x, y)]; }

  Box box_;
  std::vector<float> coverage_;
};

std::uint8_t toByte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

// Length of the overlap of [a0, a1) with the unit interval [i, i + 1).
double overlap(double a0, double a1, int i) {
  return std::max(0.0, std::min(a1, i + 1.0) - std::max(a0, static_cast<double>(i)));
}

}  // namespace

Clip clipOf(const Rect& r) {
  return {floorToInt(r.x0), floorToInt(r.y0), ceilToInt(r.x1), ceilToInt(r.y1)};
}

void blendPixel(image::Image& im, int x, int y, Color colour, double coverage) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  const double sa = std::clamp(coverage, 0.0, 1.0) * (colour.a / 255.0);
  if (sa <= 0) return;
  std::uint8_t* p = im.pixel(x, y);
  const double da = p[3] / 255.0;
  const double oa = sa + da * (1 - sa);  // "over" with straight alpha
  const double wd = da * (1 - sa) / oa;
  const double ws = sa / oa;
  p[0] = toByte(colour.r * ws + p[0] * wd);
  p[1] = toByte(colour.g * ws + p[1] * wd);
  p[2] = toByte(colour.b * ws + p[2] * wd);
  p[3] = toByte(255.0 * oa);
}

void fill(image::Image& im, Color colour) {
  for (std::size_t i = 0; i + 3 < im.rgba.size(); i += 4) {
    im.rgba[i] = colour.r;
    im.rgba[i + 1] = colour.g;
    im.rgba[i + 2] = colour.b;
    im.rgba[i + 3] = colour.a;
  }
}

void fillRect(image::Image& im, const Rect& r, Color colour, const Clip& clip) {
  const Box b = boxOf(im, clip, r.x0, r.y0, r.x1, r.y1);
  for (int y = b.y0; y < b.y1; ++y) {
    const double cy = overlap(r.y0, r.y1, y);
    for (int x = b.x0; x < b.x1; ++x) blendPixel(im, x, y, colour, cy * overlap(r.x0, r.x1, x));
  }
}

void drawLine(image::Image& im, Point a, Point b, double width, Color colour, const Clip& clip) {
  const Point points[] = {a, b};
  drawPolyline(im, points, width, colour, clip);
}

void drawPolyline(image::Image& im, std::span<const Point> points, double width, Color colour,
                  const Clip& clip) {
  const Stroke stroke = strokeOf(width);
  if (points.empty() || stroke.fade <= 0) return;
  double x0 = points[0].x, y0 = points[0].y, x1 = x0, y1 = y0;
  for (const Point& p : points) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double r = stroke.halfWidth + 1;
  Mask mask(boxOf(im, clip, x0 - r, y0 - r, x1 + r, y1 + r));
  if (points.size() == 1) mask.addCapsule(points[0], points[0], stroke);
  for (std::size_t i = 1; i < points.size(); ++i) mask.addCapsule(points[i - 1], points[i], stroke);
  mask.blendOnto(im, colour);
}

void fillCircle(image::Image& im, Point c, double radius, Color colour, const Clip& clip) {
  if (!(radius > 0)) return;
  const Box b =
      boxOf(im, clip, c.x - radius - 1, c.y - radius - 1, c.x + radius + 1, c.y + radius + 1);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const double d = std::hypot(x + 0.5 - c.x, y + 0.5 - c.y);
      // Discs smaller than a pixel fade by area instead of vanishing.
      const double cov = std::clamp(radius + 0.5 - d, 0.0, 1.0) * std::min(1.0, radius * 2);
      if (cov > 0) blendPixel(im, x, y, colour, cov);
    }
  }
}

void fillDiamond(image::Image& im, Point c, double radius, Color colour, const Clip& clip) {
  if (!(radius > 0)) return;
  const Box b =
      boxOf(im, clip, c.x - radius - 1, c.y - radius - 1, c.x + radius + 1, c.y + radius + 1);
  const double invSqrt2 = 1 / std::sqrt(2.0);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      // Signed distance to the nearest edge: the L1 norm's excess over the radius, scaled.
      const double sd = (std::abs(x + 0.5 - c.x) + std::abs(y + 0.5 - c.y) - radius) * invSqrt2;
      const double cov = std::clamp(0.5 - sd, 0.0, 1.0) * std::min(1.0, radius * 2);
      if (cov > 0) blendPixel(im, x, y, colour, cov);
    }
  }
}

}  // namespace articula::canvas
