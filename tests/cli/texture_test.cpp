// Textures and vertex colours end to end: the real executable, real assimp, real GL, on the
// cubes of tests/data/meshes made for these tests (make-test-meshes, "Textures").
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "image/color.hpp"
#include "io/png.hpp"
#include "io/read_file.hpp"
#include "io/texture_image.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace fs = std::filesystem;

namespace {

fs::path meshes() { return articula::test::sourcePath("tests/data/meshes"); }

// The cube (edge 1 m, centred on the origin) on one link, seen head-on through its -Y face from
// 3 m: the face spans about 95 pixels of the 128 x 128 image, +X to the right, +Z up.
fs::path writeScene(const fs::path& dir, const fs::path& mesh, const std::string& color) {
  const fs::path file = dir / ("scene" + std::to_string(std::hash<std::string>{}(mesh.string() + color)) + ".yaml");
  std::ofstream(file) << "articula: 1\nunits: {angle: deg}\nfigure:\n  links:\n    - name: cube\n      meshes: [{file: " << mesh.string()
                      << (color.empty() ? "" : ", color: " + color) << "}]\n"
                      << "camera: {position: [0, -3, 0], target: [0, 0, 0], up: [0, 0, 1], fov: 30}\n";
  return file;
}

articula::image::Image render(const fs::path& scene, const fs::path& out, const std::string& extra = "") {
  const articula::test::ShellResult r =
      articula::test::capture(articula::test::articulaExe() + " render " + scene.string() + " --allow-path " +
                              meshes().string() + " --size 128x128 --frames 0 -q " + extra + " -o " + out.string() + " 2>&1");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return articula::io::readPng(out);
}

// The checker's four squares as the image shows them: top-left, top-right, bottom-left,
// bottom-right; where their centres are on the rendered face, and on the 64 x 64 texture.
constexpr std::array<std::array<int, 2>, 4> kSquarePixel = {{{40, 40}, {88, 40}, {40, 88}, {88, 88}}};
constexpr std::array<std::array<int, 2>, 4> kSquareTexel = {{{16, 16}, {48, 16}, {16, 48}, {48, 48}}};

std::string yamlColor(const Eigen::Vector3f& srgb) {
  std::ostringstream s;
  s.precision(9);
  s << "[" << srgb.x() << ", " << srgb.y() << ", " << srgb.z() << "]";
  return s.str();
}

// The largest channel difference, over a 5 x 5 block around (x, y), between two renders.
int worstDifference(const articula::image::Image& a, const articula::image::Image& b, int x, int y) {
  int worst = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(int{a.pixel(x + dx, y + dy)[c]} - int{b.pixel(x + dx, y + dy)[c]}));
  return worst;
}

std::string describe(const articula::image::Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
}

class TexturedCube : public testing::TestWithParam<std::array<const char*, 2>> {};

// Each square's centre is lit as the untextured cube is in that square's colour (the scene's
// colour override, which draws the plain way): the texture's colour is decoded from sRGB and
// lit in linear light like any material colour. Within 3 of 255 (texture filtering and sRGB
// decoding in GL against the scene's in float).
TEST_P(TexturedCube, EachSquareHasTheTexturesColour) {
  const auto [file, textureFile] = GetParam();
  const fs::path dir = articula::test::freshDir("texture_test", file);
  const articula::image::Image texture =
      articula::io::decodeTextureImage(articula::io::readFileBytes(meshes() / textureFile, "texture"), textureFile);
  ASSERT_EQ(texture.width, 64);
  // --strict: exit 2 if anything of the file were not drawn.
  const articula::image::Image textured = render(writeScene(dir, meshes() / file, ""), dir / "textured.png", "--strict");
  for (std::size_t s = 0; s < 4; ++s) {
    const std::uint8_t* texel = texture.pixel(kSquareTexel[s][0], kSquareTexel[s][1]);
    const Eigen::Vector3f srgb = Eigen::Vector3f(texel[0], texel[1], texel[2]) / 255.0f;
    const articula::image::Image plain = render(writeScene(dir, meshes() / file, yamlColor(srgb)),
                                                dir / ("plain_" + std::to_string(s) + ".png"));
    const auto [x, y] = kSquarePixel[s];
    EXPECT_LE(worstDifference(textured, plain, x, y), 3)
        << "square " << s << " at " << x << "," << y << ": textured " << describe(textured, x, y)
        << ", untextured in the texel's colour " << describe(plain, x, y);
  }
}

std::string formatName(const testing::TestParamInfo<std::array<const char*, 2>>& p) {
  std::string name = p.param[0];
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Formats, TexturedCube,
                         testing::Values(std::array{"textured_cube_embedded.gltf", "checker_2x2.png"},
                                         std::array{"textured_cube_external.gltf", "checker_2x2.png"},
                                         std::array{"textured_cube.obj", "checker_2x2.png"},
                                         std::array{"textured_cube_jpeg.dae", "checker_2x2.jpg"}),
                         formatName);

// glTF's COLOR_0 multiplies the base colour factor: the -Y face's (0.6, 0.8, 0.2) times
// (1, 0.5, 1) is lit as the plain cube in (0.6, 0.4, 0.2), linear.
TEST(VertexColours, MultiplyTheMaterialColour) {
  const fs::path dir = articula::test::freshDir("texture_test", "vertex_colours");
  const fs::path mesh = meshes() / "vertex_colours.gltf";
  const articula::image::Image coloured = render(writeScene(dir, mesh, ""), dir / "coloured.png", "--strict");
  using articula::image::linearToSrgb;
  const articula::image::Image plain =
      render(writeScene(dir, mesh, yamlColor({linearToSrgb(0.6f), linearToSrgb(0.4f), linearToSrgb(0.2f)})),
             dir / "plain.png");
  EXPECT_LE(worstDifference(coloured, plain, 64, 64), 2)
      << "vertex-coloured " << describe(coloured, 64, 64) << ", plain " << describe(plain, 64, 64);
  // Another face, another colour: they are per vertex, not one for the mesh.
  const articula::image::Image top = render(writeScene(dir, mesh, ""), dir / "top.png",
                                            "--camera-position 3,0,0 --camera-target 0,0,0");
  EXPECT_GT(worstDifference(coloured, top, 64, 64), 40);
}

// A texture that is not drawn is one warning line naming the mesh file and the texture, and an
// error with --strict; the rest of the mesh is drawn in its colour factor.
struct NotDrawn {
  const char* mesh;  // under tests/data/meshes
  const char* allow;  // the --allow-path instead of tests/data/meshes, or ""
  std::string reason;
};

class TextureNotDrawn : public testing::TestWithParam<int> {};

NotDrawn notDrawnCase(int i) {
  const std::string root = fs::weakly_canonical(meshes()).string();
  switch (i) {
    case 0:
      return {"confined/texture_outside.obj", "confined",
              "texture '../checker_2x2.png' (" + root + "/checker_2x2.png is outside the folders the scene may read; "
              "--allow-path " + root + " would allow it)"};
    case 1:
      return {"ignored_texture.obj", "",
              "texture 'checker.png' (cannot read " + root + "/checker.png: No such file or directory)"};
    default:  // libpng's words for this damage (Debian 12's libpng 1.6.39 and zlib 1.2.13)
      return {"corrupt_texture.obj", "",
              "texture 'corrupt_texture.png' (not a valid PNG: IDAT: invalid code -- missing end-of-block)"};
  }
}

TEST_P(TextureNotDrawn, IsAWarningAndWithStrictAnError) {
  const NotDrawn c = notDrawnCase(GetParam());
  const fs::path dir = articula::test::freshDir("texture_test", "not_drawn_" + std::to_string(GetParam()));
  const fs::path mesh = meshes() / c.mesh;
  const fs::path allow = *c.allow != '\0' ? meshes() / c.allow : meshes();
  const fs::path scene = writeScene(dir, mesh, "");
  const std::string command = articula::test::articulaExe() + " render " + scene.string() + " --allow-path " +
                              allow.string() + " --size 64x64 --frames 0";
  articula::test::ShellResult r = articula::test::capture(command + " -o " + (dir / "f.png").string() + " 2>&1 >/dev/null");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string warning = mesh.string() + ": warning: not drawn: " + c.reason + "\n";
  EXPECT_EQ(r.output.substr(0, r.output.find('\n') + 1), warning) << "first, before the frames:\n" << r.output;
  EXPECT_EQ(r.output.find(warning, 1), std::string::npos) << "once:\n" << r.output;
  EXPECT_TRUE(fs::exists(dir / "f.png"));
  r = articula::test::capture(command + " --strict -o " + (dir / "strict.png").string() + " 2>&1 >/dev/null");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.output, mesh.string() + ": error: not drawn: " + c.reason + " (an error with --strict)\n");
  EXPECT_FALSE(fs::exists(dir / "strict.png")) << "nothing written";
}

std::string caseName(const testing::TestParamInfo<int>& p) {
  const std::array<const char*, 3> names = {"OutsideTheAllowedFolders", "Missing", "Corrupt"};
  return names[static_cast<std::size_t>(p.param)];
}

INSTANTIATE_TEST_SUITE_P(Cases, TextureNotDrawn, testing::Values(0, 1, 2), caseName);

}  // namespace
