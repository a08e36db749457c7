#include "image/passes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace articula::image {
namespace {

void requireChannels(int channels, int want, const char* what) {
  if (channels != want)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(want) + " channel(s), got " +
                                std::to_string(channels));
}

std::uint8_t byte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// HSV (each in [0, 1]) to 8-bit RGB.
void hsv(double h, double s, double v, std::uint8_t* rgb) {
  const double sector = 6 * (h - std::floor(h));
  const int i = static_cast<int>(sector) % 6;
  const double f = sector - std::floor(sector);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = 0, g = 0, b = 0;
  switch (i) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  rgb[0] = byte(255 * r);
  rgb[1] = byte(255 * g);
  rgb[2] = byte(255 * b);
}

}  // namespace

DepthQuantization quantizeDepth(const DepthImage& depth, double metresPerUnit, Image16& out) {
  requireChannels(depth.channels, 1, "quantizeDepth");
  if (!(metresPerUnit > 0) || !std::isfinite(metresPerUnit))
    throw std::invalid_argument("quantizeDepth: the scale must be a positive number of metres");
  out.resize(depth.width, depth.height, 1);
  DepthQuantization q;
  const double unitsPerMetre = 1 / metresPerUnit;
  for (std::size_t i = 0; i < depth.samples.size(); ++i) {
    const double d = depth.samples[i];
    if (d == 0) {
      out.samples[i] = 0;
      continue;
    }
    q.maxDepth = std::max(q.maxDepth, d);
    const double units = std::floor(d * unitsPerMetre + 0.5);
    if (units > kMax16) ++q.saturated;
    out.samples[i] = static_cast<std::uint16_t>(std::clamp(units, 1.0, static_cast<double>(kMax16)));
  }
  return q;
}

std::vector<std::optional<PixelBox>> idBoxes(const Image16& ids, int count) {
  requireChannels(ids.channels, 1, "idBoxes");
  std::vector<std::optional<PixelBox>> boxes(static_cast<std::size_t>(std::max(count, 0)));
  for (int y = 0; y < ids.height; ++y) {
    const std::uint16_t* row = ids.pixel(0, y);
    for (int x = 0; x < ids.width; ++x) {
      const int id = row[x];
      if (id == 0 || id > count) continue;
      std::optional<PixelBox>& box = boxes[static_cast<std::size_t>(id - 1)];
      if (!box) {
        box = PixelBox{x, y, x, y};
        continue;
      }
      box->x0 = std::min(box->x0, x);
      box->x1 = std::max(box->x1, x);
      box->y1 = y;  // rows come in order
    }
  }
  return boxes;
}

Image visualizeDepth(const Raster<float>& depth) {
  requireChannels(depth.channels, 1, "visualizeDepth");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const float d : depth.samples)
    if (d != 0 && std::isfinite(d)) {
      lo = std::min(lo, static_cast<double>(d));
      hi = std::max(hi, static_cast<double>(d));
    }
  Image out(depth.width, depth.height);
  const double span = hi > lo ? hi - lo : 1;
  for (std::size_t i = 0; i < depth.samples.size(); ++i) {
    const float d = depth.samples[i];
    std::uint8_t* p = out.rgba.data() + 4 * i;
    const std::uint8_t grey = d != 0 && std::isfinite(d) ? byte(255 - (255 - 40) * (static_cast<double>(d) - lo) / span) : 0;
    p[0] = p[1] = p[2] = grey;
    p[3] = 255;
  }
  return out;
}

Image visualizeDepth(const Image16& depth) {
  requireChannels(depth.channels, 1, "visualizeDepth");
  Raster<float> values(depth.width, depth.height, 1);
  std::transform(depth.samples.begin(), depth.samples.end(), values.samples.begin(),
                 [](std::uint16_t v) { return static_cast<float>(v); });
  return visualizeDepth(values);
}

Image visualizeIds(const Image16& ids) {
  requireChannels(ids.channels, 1, "visualizeIds");
  Image out(ids.width, ids.height);
  constexpr double kGoldenRatio = 0.6180339887498949;
  for (std::size_t i = 0; i < ids.samples.size(); ++i) {
    const int id = ids.samples[i];
    std::uint8_t* p = out.rgba.data() + 4 * i;
    if (id == 0) {
      p[0] = p[1] = p[2] = 0;
    } else {
      hsv(0.1 + id * kGoldenRatio, 0.7, 0.95, p);
    }
    p[3] = 255;
  }
  return out;
}

Image visualizeNormals(const Image16& normals) {
  requireChannels(normals.channels, 3, "visualizeNormals");
  Image out(normals.width, normals.height);
  for (std::size_t i = 0, n = out.rgba.size() / 4; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c)
      out.rgba[4 * i + c] = static_cast<std::uint8_t>(normals.samples[3 * i + c] >> 8);
    out.rgba[4 * i + 3] = 255;
  }
  return out;
}

}  // namespace articula::image
