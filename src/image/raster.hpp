#pragma once
// Images that are not colour: one or more channels of one sample type per pixel (a depth map in
// float metres, a 16-bit id mask, 16-bit normals), rows top-down as in image::Image.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace articula::image {

template <typename T>
struct Raster {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> samples;  // width * height * channels, pixel by pixel, the top row first

  Raster() = default;
  Raster(int w, int h, int c = 1)
      : width(w), height(h), channels(c), samples(sampleCount(w, h, c), T{}) {}

  static std::size_t sampleCount(int w, int h, int c) {
    return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c);
  }
  // Makes this a w x h image of c channels, reusing the storage when it already has that size
  // (the samples are then left as they were).
  void resize(int w, int h, int c) {
    width = w;
    height = h;
    channels = c;
    samples.resize(sampleCount(w, h, c));
  }
  bool empty() const { return samples.empty(); }

  T* pixel(int x, int y) { return samples.data() + index(x, y); }
  const T* pixel(int x, int y) const { return samples.data() + index(x, y); }
  T at(int x, int y, int channel = 0) const { return samples[index(x, y) + static_cast<std::size_t>(channel)]; }
  bool operator==(const Raster&) const = default;

 private:
  std::size_t index(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
           static_cast<std::size_t>(channels);
  }
};

// Planar depth in metres per pixel, 0 where nothing was drawn (render::Pass::Depth).
using DepthImage = Raster<float>;
// 16-bit samples: an id mask (1 channel) or encoded normals (3 channels).
using Image16 = Raster<std::uint16_t>;

}  // namespace articula::image
