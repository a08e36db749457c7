// What reading a robot from its URDF costs before the first frame (issue #13: under 50 ms for a
// robot of 30 links, beyond the meshes' own load time). A generated package of 30 links (a spine
// of 6 with 4 legs of 6, every link a package:// STL visual and collision, named materials, a
// mimic joint), written into a temporary folder, then:
//   BM_UrdfLoadScene       scene::loadScene of the URDF: XML, links, joints, package resolution,
//                          the path checks, the sweep clip;
//   BM_UrdfSceneAndStage   the same plus pipeline::buildStage (the meshes loaded, the world bounds
//                          over the whole clip): everything before the first frame but GL;
//   BM_MeshesAlone         io::loadMesh of the same 30 files, the meshes' own load time.
// The URDF's share of the first frame is BM_UrdfSceneAndStage - BM_MeshesAlone.
//   BM_Ur5SweepStage       pipeline::buildStage alone on the vendored UR5 (tests/data/robots,
//                          collision meshes) playing its joint sweep: meshes, bounds and the
//                          automatic camera's framing points over the clip;
//   BM_Ur5SweepCamera      pipeline::CameraRig on that stage: the automatic camera fitted to them.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "io/mesh_loader.hpp"
#include "pipeline/cameras.hpp"
#include "pipeline/stage.hpp"
#include "scene/scene.hpp"

namespace {

namespace fs = std::filesystem;
using namespace articula;

constexpr int kLinks = 30;

struct Package {
  fs::path root;  // the folder holding the package
  fs::path urdf;
  std::vector<fs::path> meshes;
};

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

// A small closed box as ASCII STL, a different size per link so that no two files are equal.
std::string boxStl(double size) {
  const double s = size / 2;
  std::string out = "solid box\n";
  const double v[8][3] = {{-s, -s, -s}, {s, -s, -s}, {s, s, -s}, {-s, s, -s},
                          {-s, -s, s},  {s, -s, s},  {s, s, s},  {-s, s, s}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (const auto& f : faces) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (const int i : f) {
      out += "   vertex " + std::to_string(v[i][0]) + " " + std::to_string(v[i][1]) + " " +
             std::to_string(v[i][2]) + "\n";
    }
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid box\n";
}

Package writePackage() {
  Package p;
  p.root = fs::temp_directory_path() / ("articula-bench-urdf-" + std::to_string(::getpid()));
  const fs::path package = p.root / "bench_robot";
  fs::create_directories(package / "meshes");
  fs::create_directories(package / "urdf");
  writeText(package / "package.xml",
            "<?xml version=\"1.0\"?>\n<package format=\"3\"><name>bench_robot</name>"
            "<version>1.0.0</version><description>bench</description>"
            "<maintainer email=\"a@b.c\">a</maintainer><license>BSD</license></package>\n");
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"bench_robot\">\n"
                     "  <material name=\"grey\"><color rgba=\"0.6 0.6 0.6 1\"/></material>\n";
  for (int i = 0; i < kLinks; ++i) {
    const std::string name = "link" + std::to_string(i);
    const fs::path mesh = package / "meshes" / (name + ".stl");
    writeText(mesh, boxStl(0.05 + 0.001 * i));
    p.meshes.push_back(mesh);
    const std::string uri = "package://bench_robot/meshes/" + name + ".stl";
    urdf += "  <link name=\"" + name + "\">\n    <visual><origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/>"
            "<geometry><mesh filename=\"" + uri + "\"/></geometry><material name=\"grey\"/></visual>\n"
            "    <collision><geometry><mesh filename=\"" + uri + "\"/></geometry></collision>\n"
            "  </link>\n";
    if (i == 0) continue;
    // A spine link0..link5, then four legs of six, each hanging from a spine link.
    const int parent = i < 6 ? i - 1 : ((i - 6) % 6 == 0 ? 1 + (i - 6) / 6 : i - 1);
    urdf += "  <joint name=\"joint" + std::to_string(i) + "\" type=\"revolute\">\n"
            "    <parent link=\"link" + std::to_string(parent) + "\"/><child link=\"" + name + "\"/>\n"
            "    <origin xyz=\"0 0.02 0.1\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"0 -0.7071 0.7071\"/>\n"
            "    <limit lower=\"-1.5\" upper=\"1.5\" effort=\"10\" velocity=\"1\"/>\n" +
            (i == kLinks - 1 ? std::string("    <mimic joint=\"joint28\" multiplier=\"-1\"/>\n") : "") +
            "  </joint>\n";
  }
  urdf += "</robot>\n";
  p.urdf = package / "urdf" / "robot.urdf";
  writeText(p.urdf, urdf);
  return p;
}

const Package& package() {
  static const Package p = writePackage();
  return p;
}

scene::LoadOptions options() {
  scene::LoadOptions load;
  load.packagePaths.push_back(package().root);
  return load;
}

void BM_UrdfLoadScene(benchmark::State& state) {
  const scene::LoadOptions load = options();
  for (auto _ : state) benchmark::DoNotOptimize(scene::loadScene(package().urdf, load));
}
BENCHMARK(BM_UrdfLoadScene)->Unit(benchmark::kMillisecond);

void BM_UrdfSceneAndStage(benchmark::State& state) {
  const scene::LoadOptions load = options();
  for (auto _ : state) {
    const scene::Scene s = scene::loadScene(package().urdf, load);
    benchmark::DoNotOptimize(pipeline::buildStage(s));
  }
}
BENCHMARK(BM_UrdfSceneAndStage)->Unit(benchmark::kMillisecond);

void BM_MeshesAlone(benchmark::State& state) {
  for (auto _ : state) {
    for (const fs::path& mesh : package().meshes) benchmark::DoNotOptimize(io::loadMesh(mesh));
  }
}
BENCHMARK(BM_MeshesAlone)->Unit(benchmark::kMillisecond);

scene::Scene ur5Sweep() {
  const fs::path data = fs::path(ARTICULA_SOURCE_DIR) / "tests" / "data" / "robots";
  scene::LoadOptions load;
  load.packagePaths.push_back(data);
  load.geometry = scene::UrdfGeometry::Collision;
  return scene::loadScene(data / "ur_description" / "urdf" / "ur5.urdf", load);
}

void BM_Ur5SweepStage(benchmark::State& state) {
  const scene::Scene s = ur5Sweep();
  state.counters["frames"] = s.frameCount();
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::buildStage(s));
}
BENCHMARK(BM_Ur5SweepStage)->Unit(benchmark::kMillisecond);

void BM_Ur5SweepCamera(benchmark::State& state) {
  const scene::Scene s = ur5Sweep();
  const pipeline::Stage stage = pipeline::buildStage(s);
  state.counters["points"] = static_cast<double>(stage.framingPoints.size());
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::CameraRig(s, stage, 1280, 720).at(0, 0.0, {}));
}
BENCHMARK(BM_Ur5SweepCamera)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ignored;
  fs::remove_all(package().root, ignored);
  return 0;
}
