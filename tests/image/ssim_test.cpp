// image::ssim against a direct evaluation of Wang et al.'s formula written here independently: the
// 2-D Gaussian window built as one 11x11 table, each window's means, variances and covariance
// summed directly (two-pass, around the means) rather than by the separable running moments of
// ssim.cpp, on small image pairs.
#include "image/ssim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "image/metric.hpp"
#include "support/paths.hpp"

namespace articula::image {
namespace {

// A seeded linear congruential generator: the same images on every run.
struct Lcg {
  std::uint32_t state;
  std::uint8_t next() {
    state = state * 1664525u + 1013904223u;
    return static_cast<std::uint8_t>(state >> 24);
  }
};

Image noise(int w, int h, std::uint32_t seed, bool opaque = true) {
  Image im(w, h);
  Lcg r{seed};
  for (std::size_t i = 0; i < im.rgba.size(); ++i) im.rgba[i] = (opaque && i % 4 == 3) ? 255 : r.next();
  return im;
}

Image gradient(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = im.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 9 + y);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>(x * y);
      p[3] = 255;
    }
  return im;
}

// b with every channel moved by up to +-amount, seeded.
Image perturbed(const Image& b, int amount, std::uint32_t seed) {
  Image out = b;
  Lcg r{seed};
  for (std::size_t i = 0; i < out.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const int v = out.rgba[i] + r.next() % (2 * amount + 1) - amount;
    out.rgba[i] = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
  }
  return out;
}

// The direct formula, plane by plane.
double directMean(const std::vector<double>& a, const std::vector<double>& b, int w, int h) {
  double window[11][11];
  double sum = 0;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 11; ++j) {
      window[i][j] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / (2.0 * 1.5 * 1.5));
      sum += window[i][j];
    }
  const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  double total = 0;
  int count = 0;
  for (int y0 = 0; y0 + 11 <= h; ++y0)
    for (int x0 = 0; x0 + 11 <= w; ++x0) {
      auto at = [&](const std::vector<double>& p, int i, int j) { return p[static_cast<std::size_t>((y0 + i) * w + x0 + j)]; };
      double muA = 0, muB = 0;
      for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
          muA += window[i][j] / sum * at(a, i, j);
          muB += window[i][j] / sum * at(b, i, j);
        }
      double varA = 0, varB = 0, cov = 0;
      for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
          const double da = at(a, i, j) - muA, db = at(b, i, j) - muB;
          varA += window[i][j] / sum * da * da;
          varB += window[i][j] / sum * db * db;
          cov += window[i][j] / sum * da * db;
        }
      total += (2 * muA * muB + c1) * (2 * cov + c2) / ((muA * muA + muB * muB + c1) * (varA + varB + c2));
      ++count;
    }
  return total / count;
}

// What ssim.hpp says is compared: the luma of the colour over black, and alpha when not opaque.
double direct(const Image& a, const Image& b) {
  std::vector<double> ya, yb, aa, ab;
  bool opaque = true;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    const auto y = [](const std::uint8_t* p) {
      return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) * p[3] / 255.0;
    };
    ya.push_back(y(&a.rgba[i]));
    yb.push_back(y(&b.rgba[i]));
    aa.push_back(a.rgba[i + 3]);
    ab.push_back(b.rgba[i + 3]);
    opaque = opaque && a.rgba[i + 3] == 255 && b.rgba[i + 3] == 255;
  }
  const double luma = directMean(ya, yb, a.width, a.height);
  return opaque ? luma : std::min(luma, directMean(aa, ab, a.width, a.height));
}

TEST(Ssim, EqualsTheDirectFormulaOnSmallImagePairs) {
  const Image g = gradient(16, 16);
  const Image n = noise(23, 17, 7);
  struct Pair {
    const char* what;
    Image a, b;
  };
  const std::vector<Pair> pairs = {
      {"gradient, slightly perturbed", g, perturbed(g, 4, 1)},
      {"gradient, strongly perturbed", g, perturbed(g, 60, 2)},
      {"gradient against noise", g, noise(16, 16, 3)},
      {"two noises, 23x17", n, noise(23, 17, 8)},
      {"noise, perturbed, 23x17", n, perturbed(n, 10, 4)},
      {"one window, 11x11", noise(11, 11, 5), noise(11, 11, 6)},
      {"one row of windows, 30x11", gradient(30, 11), perturbed(gradient(30, 11), 20, 9)},
      {"translucent noise pair", noise(14, 12, 10, false), noise(14, 12, 11, false)},
      {"translucent noise, perturbed", noise(14, 12, 12, false), perturbed(noise(14, 12, 12, false), 8, 13)},
  };
  for (const Pair& p : pairs) {
    const double expected = direct(p.a, p.b);
    EXPECT_NEAR(ssim(p.a, p.b), expected, 1e-6) << p.what;
    EXPECT_LT(expected, 1.0) << p.what;  // each pair does differ
  }
}

TEST(Ssim, IdenticalImagesGiveExactlyOne) {
  for (const Image& im : {gradient(16, 16), noise(23, 17, 1), noise(11, 11, 2), noise(40, 13, 3, false), Image(12, 12)})
    EXPECT_EQ(ssim(im, im), 1.0);
}

TEST(Ssim, FlatImagesFollowTheLuminanceTerm) {
  // No variance: SSIM is (2ab + C1) / (a^2 + b^2 + C1) for the two levels.
  Image a(12, 12), b(12, 12);
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    a.rgba[i] = i % 4 == 3 ? 255 : 100;
    b.rgba[i] = i % 4 == 3 ? 255 : 120;
  }
  const double c1 = std::pow(0.01 * 255, 2);
  EXPECT_NEAR(ssim(a, b), (2 * 100.0 * 120 + c1) / (100.0 * 100 + 120.0 * 120 + c1), 1e-12);
}

TEST(Ssim, AlphaIsComparedAsItShows) {
  // The same colours, one image half transparent: alpha differs, so the score drops.
  const Image a = gradient(16, 16);
  Image b = a;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 8; ++x) b.pixel(x, y)[3] = 0;
  EXPECT_LT(ssim(a, b), 0.9);
  EXPECT_NEAR(ssim(a, b), direct(a, b), 1e-6);

  // Colour where alpha is 0 is not seen: two fully transparent images with other colours are alike.
  Image c = noise(16, 16, 4), d = noise(16, 16, 5);
  for (std::size_t i = 3; i < c.rgba.size(); i += 4) c.rgba[i] = d.rgba[i] = 0;
  EXPECT_EQ(ssim(c, d), 1.0);
}

TEST(Ssim, OtherSizesAndImagesSmallerThanTheWindowThrow) {
  EXPECT_THROW(ssim(Image(16, 16), Image(16, 15)), std::invalid_argument);
  EXPECT_THROW(ssim(Image(10, 16), Image(10, 16)), std::invalid_argument);
  EXPECT_THROW(ssim(Image(16, 10), Image(16, 10)), std::invalid_argument);
}

TEST(Metric, JudgeGivesTheScoreAndTheLineOfEachMetric) {
  const Image a = gradient(16, 16), b = perturbed(a, 30, 1);
  MetricOptions ssimOptions;
  ssimOptions.metric = Metric::Ssim;
  const Verdict s = judge(a, b, ssimOptions);
  EXPECT_DOUBLE_EQ(s.score, ssim(a, b));
  EXPECT_FALSE(s.alike);
  EXPECT_EQ(s.line.rfind("differ: SSIM 0.", 0), 0u) << s.line;
  ssimOptions.minSsim = s.score;  // the limit itself passes
  EXPECT_TRUE(judge(a, b, ssimOptions).alike);

  const Verdict p = judge(a, b, MetricOptions{});
  EXPECT_EQ(p.line, summary(compare(a, b), {}));
  EXPECT_FALSE(p.alike);
  EXPECT_EQ(judge(a, a, ssimOptions).line, "alike: identical (SSIM 1)");

  const Verdict sizes = judge(a, gradient(16, 15), ssimOptions);
  EXPECT_FALSE(sizes.sameSize);
  EXPECT_FALSE(sizes.alike);
  EXPECT_EQ(sizes.line, "differ: sizes 16x16 and 16x15");
}

TEST(Metric, EveryMetricHasItsNameAndIsDocumented) {
  std::ifstream file(test::sourcePath("docs/cli.md"));
  ASSERT_TRUE(file) << "cannot read docs/cli.md";
  std::stringstream text;
  text << file.rdbuf();
  for (const Metric m : kAllMetrics) {
    EXPECT_EQ(metricNamed(name(m)), m);
    EXPECT_NE(text.str().find("- `" + std::string(name(m)) + "`"), std::string::npos)
        << "docs/cli.md does not describe --metric " << name(m);
  }
  EXPECT_FALSE(metricNamed("flip"));
}

}  // namespace
}  // namespace articula::image
