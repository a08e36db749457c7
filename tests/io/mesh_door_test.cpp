// Every file read on behalf of a mesh goes through one door (io/mesh_files.hpp): the mesh file and
// each file it refers to are confined to the allowed folders where they really are, must be
// regular files, are read once from the descriptor checked, and are at most kMaxMeshFileBytes.
// Issue 19, items 2 and 5. Each case is a file an adversary could write, with the whole message.
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/mesh_files.hpp"
#include "io/mesh_loader.hpp"
#include "support/paths.hpp"

namespace articula::io {
namespace {

namespace fs = std::filesystem;

const fs::path kMeshes = test::sourcePath("tests/data/meshes");

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

// One triangle, (0,0,0) (1,0,0) (0,1,0): the 36 bytes of a glTF buffer.
const std::string kTriangleBase64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";
std::string triangleBytes() {
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  return std::string(reinterpret_cast<const char*>(v), sizeof v);
}

// A glTF file of that triangle, its buffer at uri.
std::string gltfWithBuffer(const std::string& uri) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":")" +
         uri + R"("}]})";
}

// What a load gave, found in a child process so that a load that hangs fails the test instead of
// stopping it (the harness waits 60 s, far beyond any of these loads: no timed assertion).
struct Outcome {
  std::string error;  // InputError's what(), with the test folder as <root>; empty when it loaded
  std::size_t triangles = 0;
  std::vector<std::string> ignored;
  bool hung = false;
};

class MeshDoor : public testing::Test {
 protected:
  void SetUp() override {
    // A short path whatever the checkout's; one folder per test process (ctest runs in parallel).
    root_ = fs::temp_directory_path() / ("articula-mesh-door-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    root_ = fs::canonical(root_);
    scene_ = root_ / "scene";
    outside_ = root_ / "outside";
    fs::create_directories(scene_);
    fs::create_directories(outside_);
    writeText(scene_ / "inside.bin", triangleBytes());
    writeText(outside_ / "x.bin", triangleBytes());  // it would load, were it let in
    fs::copy_file(kMeshes / "checker_2x2.png", outside_ / "checker.png");
    fs::copy_file(kMeshes / "checker_2x2.jpg", outside_ / "checker.jpg");
    writeText(outside_ / "evil.mtl", "newmtl red\nKd 1 0 0\n");
  }
  void TearDown() override { fs::remove_all(root_); }

  // Loads file with the scene's folder as the only allowed folder (and `extra` ones).
  Outcome load(const fs::path& file, std::vector<fs::path> extra = {},
               std::function<void(const std::string&)> afterOpen = {}) {
    extra.insert(extra.begin(), scene_);
    int fds[2];
    if (::pipe(fds) != 0) ADD_FAILURE() << "pipe: " << std::strerror(errno);
    const pid_t child = ::fork();
    if (child == 0) {
      ::close(fds[0]);
      std::string report;
      try {
        const geometry::Mesh mesh = loadMesh(file, {.folders = extra, .afterOpenForTesting = afterOpen});
        std::size_t n = 0;
        for (const geometry::MeshPart& part : mesh.parts) n += part.indices.size() / 3;
        report = "ok\n" + std::to_string(n) + "\n";
        for (const std::string& i : mesh.ignored) report += i + "\n";
      } catch (const InputError& e) {
        report = std::string("error\n") + e.what();
      } catch (const std::exception& e) {
        report = std::string("exception\n") + e.what();
      }
      for (std::size_t done = 0; done < report.size();) {
        const ssize_t n = ::write(fds[1], report.data() + done, report.size() - done);
        if (n <= 0) break;
        done += static_cast<std::size_t>(n);
      }
      ::_exit(0);
    }
    ::close(fds[1]);
    std::string text;
    Outcome o;
    for (;;) {
      pollfd p{fds[0], POLLIN, 0};
      if (::poll(&p, 1, 60'000) == 0) {
        o.hung = true;
        ::kill(child, SIGKILL);
        break;
      }
      char buffer[4096];
      const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
      if (n <= 0) break;
      text.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (!o.hung && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      ADD_FAILURE() << file << ": the load crashed (status " << status << ")";
    text = replaceAll(text, root_.string(), "<root>");
    std::istringstream lines(text);
    std::string kind;
    std::getline(lines, kind);
    if (kind == "ok") {
      std::string line;
      std::getline(lines, line);
      o.triangles = std::stoul(line);
      while (std::getline(lines, line)) o.ignored.push_back(line);
    } else if (kind == "error") {
      o.error = text.substr(kind.size() + 1);
    } else if (!o.hung) {
      ADD_FAILURE() << "not an InputError: " << text;
    }
    return o;
  }

  // A glTF in the scene's folder whose buffer is at uri.
  fs::path gltf(const std::string& uri) {
    const fs::path file = scene_ / "part.gltf";
    writeText(file, gltfWithBuffer(uri));
    return file;
  }

  // An OBJ triangle in the scene's folder whose material library is mtl.
  fs::path obj(const std::string& mtl) {
    const fs::path file = scene_ / "part.obj";
    writeText(file, "mtllib " + mtl + "\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    return file;
  }

  // The test meshes' textured cube in `format` (gltf, obj or dae) in the scene's folder, its
  // texture image at uri.
  fs::path texturedCube(const std::string& format, const std::string& uri) {
    if (format == "obj") {
      writeText(scene_ / "cube.mtl", replaceAll(readText(kMeshes / "textured_cube.mtl"), "checker_2x2.png", uri));
      writeText(scene_ / "cube.obj", replaceAll(readText(kMeshes / "textured_cube.obj"), "textured_cube.mtl", "cube.mtl"));
    } else if (format == "dae") {
      writeText(scene_ / "cube.dae", replaceAll(readText(kMeshes / "textured_cube_jpeg.dae"),
                                                "<init_from>checker_2x2.jpg", "<init_from>" + uri));
    } else {
      writeText(scene_ / "cube.gltf",
                replaceAll(readText(kMeshes / "textured_cube_external.gltf"), "\"checker_2x2.png\"", "\"" + uri + "\""));
    }
    return scene_ / ("cube." + format);
  }

  std::string outsideMessage(const std::string& mesh, const std::string& reference, const std::string& real) {
    return "<root>/scene/" + mesh + ": cannot read '" + reference + "', which it refers to: <root>/" + real +
           " is outside the folders the scene may read; --allow-path " +
           fs::path("<root>/" + real).parent_path().string() + " would allow it";
  }

  fs::path root_, scene_, outside_;
};

// ---- Buffers and material libraries: the mesh fails to load, naming both files -----------------

TEST_F(MeshDoor, AGltfBufferInsideLoads) {
  EXPECT_EQ(load(gltf("inside.bin")).triangles, 1u);
  EXPECT_EQ(load(gltf("../scene/inside.bin")).triangles, 1u);  // a '..' that stays inside
}

TEST_F(MeshDoor, ADataUriBufferLoads) {
  const Outcome o = load(gltf("data:application/octet-stream;base64," + kTriangleBase64));
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.triangles, 1u);
}

TEST_F(MeshDoor, AGltfBufferOutsideIsRefused) {
  const Outcome o = load(gltf("../outside/x.bin"));
  EXPECT_EQ(o.error, outsideMessage("part.gltf", "../outside/x.bin", "outside/x.bin"));
}

TEST_F(MeshDoor, AGltfBufferOutsideIsLetInByItsAllowPath) {
  EXPECT_EQ(load(gltf("../outside/x.bin"), {outside_}).triangles, 1u);
}

TEST_F(MeshDoor, AnAbsoluteBufferUriIsReadInsideTheMeshFolder) {
  // assimp 5.2.5 puts the glTF file's folder before every buffer URI, absolute or not, and then
  // tries a few shorter spellings under that folder: an absolute URI reaches nothing outside.
  const Outcome o = load(gltf((outside_ / "x.bin").string()));
  EXPECT_EQ(o.error, "<root>/scene/part.gltf: assimp cannot import it: GLTF: could not open referenced file "
                     "\"<root>/outside/x.bin\"");
}

TEST_F(MeshDoor, ABufferThatIsDevZeroIsRefused) {
  const Outcome o = load(gltf("../../../../../../../../../../dev/zero"));
  EXPECT_EQ(o.error,
            "<root>/scene/part.gltf: cannot read '../../../../../../../../../../dev/zero', which it refers to: "
            "/dev/zero is a character device, not a regular file");
}

TEST_F(MeshDoor, ABufferThatLinksToDevUrandomIsRefused) {
  fs::create_symlink("/dev/urandom", scene_ / "random.bin");
  const Outcome o = load(gltf("random.bin"));
  EXPECT_EQ(o.error, "<root>/scene/part.gltf: cannot read 'random.bin', which it refers to: "
                     "<root>/scene/random.bin is a character device, not a regular file");
}

TEST_F(MeshDoor, ABufferThatIsAFifoIsRefusedWithoutWaitingForAWriter) {
  ASSERT_EQ(::mkfifo((scene_ / "pipe.bin").c_str(), 0600), 0);
  const Outcome o = load(gltf("pipe.bin"));
  EXPECT_FALSE(o.hung);
  EXPECT_EQ(o.error, "<root>/scene/part.gltf: cannot read 'pipe.bin', which it refers to: "
                     "<root>/scene/pipe.bin is a FIFO, not a regular file");
}

TEST_F(MeshDoor, ABufferThatIsADirectoryIsRefused) {
  fs::create_directories(scene_ / "folder.bin");
  const Outcome o = load(gltf("folder.bin"));
  EXPECT_EQ(o.error, "<root>/scene/part.gltf: cannot read 'folder.bin', which it refers to: "
                     "<root>/scene/folder.bin is a directory, not a regular file");
}

TEST_F(MeshDoor, ASymlinkInsideThatLeadsOutsideIsJudgedByWhereItLeads) {
  fs::create_symlink(outside_ / "x.bin", scene_ / "link.bin");
  EXPECT_EQ(load(gltf("link.bin")).error, outsideMessage("part.gltf", "link.bin", "outside/x.bin"));
}

TEST_F(MeshDoor, ASymlinkedFolderThatLeadsOutsideIsJudgedByWhereItLeads) {
  fs::create_symlink("../outside", scene_ / "shared");
  EXPECT_EQ(load(gltf("shared/x.bin")).error, outsideMessage("part.gltf", "shared/x.bin", "outside/x.bin"));
}

TEST_F(MeshDoor, ASymlinkThatStaysInsideLoads) {
  fs::create_directories(scene_ / "data");
  fs::rename(scene_ / "inside.bin", scene_ / "data" / "inside.bin");
  fs::create_symlink("data/inside.bin", scene_ / "link.bin");
  EXPECT_EQ(load(gltf("link.bin")).triangles, 1u);
}

TEST_F(MeshDoor, AGlbWithAnExternalBufferOutsideIsRefused) {
  // A binary glTF: its BIN chunk is buffer 0, and the triangle is in buffer 1, outside.
  std::string json = replaceAll(gltfWithBuffer("../outside/x.bin"), R"("buffers":[)", R"("buffers":[{"byteLength":4},)");
  json = replaceAll(json, R"("buffer":0)", R"("buffer":1)");
  while (json.size() % 4 != 0) json += ' ';
  const auto le = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  writeText(scene_ / "part.glb", "glTF" + le(2) + le(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + 4)) +
                                     le(static_cast<std::uint32_t>(json.size())) + "JSON" + json + le(4) +
                                     std::string("BIN\0", 4) + std::string(4, '\0'));
  EXPECT_EQ(load(scene_ / "part.glb").error, outsideMessage("part.glb", "../outside/x.bin", "outside/x.bin"));
}

TEST_F(MeshDoor, AnObjMaterialLibraryOutsideIsRefused) {
  EXPECT_EQ(load(obj("../outside/evil.mtl")).error, outsideMessage("part.obj", "../outside/evil.mtl", "outside/evil.mtl"));
}

TEST_F(MeshDoor, AnObjMaterialLibraryThatIsAFifoIsRefusedWithoutHanging) {
  ASSERT_EQ(::mkfifo((scene_ / "pipe.mtl").c_str(), 0600), 0);
  const Outcome o = load(obj("pipe.mtl"));
  EXPECT_FALSE(o.hung);
  EXPECT_EQ(o.error, "<root>/scene/part.obj: cannot read 'pipe.mtl', which it refers to: "
                     "<root>/scene/pipe.mtl is a FIFO, not a regular file");
}

TEST_F(MeshDoor, AnObjMaterialLibraryThatLinksToDevZeroIsRefused) {
  fs::create_symlink("/dev/zero", scene_ / "zero.mtl");
  EXPECT_EQ(load(obj("zero.mtl")).error, "<root>/scene/part.obj: cannot read 'zero.mtl', which it refers to: "
                                         "<root>/scene/zero.mtl is a character device, not a regular file");
}

TEST_F(MeshDoor, AMissingObjMaterialLibraryIsAssimpsBusinessAsBefore) {
  // Not a refusal: assimp draws the triangle in its default material, as it always did.
  const Outcome o = load(obj("nowhere.mtl"));
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.triangles, 1u);
}

// ---- Textures: not drawn, with the reason (an error only with --strict) -----------------------

TEST_F(MeshDoor, AGltfTextureOutsideIsNotDrawn) {
  const Outcome o = load(texturedCube("gltf", "../outside/checker.png"));
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.triangles, 12u);
  EXPECT_EQ(o.ignored, (std::vector<std::string>{
                           "texture '../outside/checker.png' (<root>/outside/checker.png is outside the folders the "
                           "scene may read; --allow-path <root>/outside would allow it)"}));
}

TEST_F(MeshDoor, AnObjTextureThatIsAFifoIsNotDrawnAndDoesNotHang) {
  ASSERT_EQ(::mkfifo((scene_ / "pipe.png").c_str(), 0600), 0);
  const Outcome o = load(texturedCube("obj", "pipe.png"));
  EXPECT_FALSE(o.hung);
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.ignored,
            (std::vector<std::string>{"texture 'pipe.png' (<root>/scene/pipe.png is a FIFO, not a regular file)"}));
}

TEST_F(MeshDoor, AnObjTextureThatLinksToDevUrandomIsNotDrawn) {
  fs::create_symlink("/dev/urandom", scene_ / "noise.png");
  const Outcome o = load(texturedCube("obj", "noise.png"));
  EXPECT_EQ(o.ignored, (std::vector<std::string>{
                           "texture 'noise.png' (<root>/scene/noise.png is a character device, not a regular file)"}));
}

TEST_F(MeshDoor, AColladaInitFromOutsideIsNotDrawn) {
  const Outcome o = load(texturedCube("dae", "../outside/checker.jpg"));
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.ignored, (std::vector<std::string>{
                           "texture '../outside/checker.jpg' (<root>/outside/checker.jpg is outside the folders the "
                           "scene may read; --allow-path <root>/outside would allow it)"}));
}

TEST_F(MeshDoor, AnAbsoluteColladaInitFromOutsideIsNotDrawn) {
  const Outcome o = load(texturedCube("dae", "file://" + (outside_ / "checker.jpg").string()));
  EXPECT_EQ(o.ignored, (std::vector<std::string>{
                           "texture '<root>/outside/checker.jpg' (<root>/outside/checker.jpg is outside the "
                           "folders the scene may read; --allow-path <root>/outside would allow it)"}));
}

TEST_F(MeshDoor, ATextureInsideIsDrawn) {
  fs::copy_file(kMeshes / "checker_2x2.png", scene_ / "checker.png");
  const Outcome o = load(texturedCube("gltf", "checker.png"));
  EXPECT_EQ(o.error, "");
  EXPECT_TRUE(o.ignored.empty());
}

// ---- The mesh file itself ----------------------------------------------------------------------

TEST_F(MeshDoor, AMeshFileThatIsAFifoIsRefusedWithoutHanging) {
  ASSERT_EQ(::mkfifo((scene_ / "pipe.stl").c_str(), 0600), 0);
  const Outcome o = load(scene_ / "pipe.stl");
  EXPECT_FALSE(o.hung);
  EXPECT_EQ(o.error, "<root>/scene/pipe.stl: cannot read mesh: is a FIFO, not a regular file");
}

TEST_F(MeshDoor, AMeshFileThatIsDevZeroIsRefused) {
  fs::create_symlink("/dev/zero", scene_ / "zero.stl");
  EXPECT_EQ(load(scene_ / "zero.stl").error, "<root>/scene/zero.stl: cannot read mesh: is a character device, not a regular file");
}

TEST_F(MeshDoor, AMeshFileLargerThanTheLimitIsRefusedUnread) {
  // Sparse: no disk is used, and the file is never read.
  const fs::path big = scene_ / "big.stl";
  writeText(big, "");
  fs::resize_file(big, kMaxMeshFileBytes + 1);
  EXPECT_EQ(load(big).error, "<root>/scene/big.stl: cannot read mesh: <root>/scene/big.stl has 1073741825 bytes, "
                             "more than the limit of 1 GiB for one file of a mesh");
}

TEST_F(MeshDoor, ABufferLargerThanTheLimitIsRefusedUnread) {
  fs::resize_file(scene_ / "inside.bin", kMaxMeshFileBytes + 1);
  EXPECT_EQ(load(gltf("inside.bin")).error,
            "<root>/scene/part.gltf: cannot read 'inside.bin', which it refers to: <root>/scene/inside.bin has "
            "1073741825 bytes, more than the limit of 1 GiB for one file of a mesh");
}

// ---- Check, then load: the folder swapped for a symbolic link (item 5) -----------------------------

// The scene checked `parts/tri.obj` while `parts` was its own folder; then `parts` became a link
// to a folder outside before the mesh was loaded. The file opened is outside: refused.
TEST_F(MeshDoor, AFolderSwappedForALinkBeforeTheLoadIsRefused) {
  fs::create_directories(scene_ / "parts");
  writeText(scene_ / "parts" / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeText(outside_ / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const fs::path checked = fs::canonical(scene_ / "parts" / "tri.obj");  // what the scene resolved
  fs::rename(scene_ / "parts", root_ / "parts.old");
  fs::create_symlink(outside_, scene_ / "parts");
  EXPECT_EQ(load(checked).error, "<root>/scene/parts/tri.obj: cannot read mesh: <root>/outside/tri.obj is outside the "
                                 "folders the scene may read; --allow-path <root>/outside would allow it");
}

// Swapped after the open, before the checks and the read (the hook runs there; the old folder is
// kept inside the scene's): the file checked and read is the one opened, whatever the path names
// by then.
TEST_F(MeshDoor, AFolderSwappedAfterTheOpenDoesNotChangeWhatIsRead) {
  fs::create_directories(scene_ / "parts");
  writeText(scene_ / "parts" / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeText(outside_ / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const fs::path parts = scene_ / "parts", old = scene_ / "parts.old", outside = outside_;
  const auto swap = [parts, old, outside](const std::string& opened) {
    if (opened.find("tri.obj") == std::string::npos || fs::exists(old)) return;
    fs::rename(parts, old);
    fs::create_symlink(outside, parts);
  };
  const Outcome o = load(scene_ / "parts" / "tri.obj", {}, swap);
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.triangles, 1u) << "the outside file has 2";
}

// A reference swapped the same way after its open: the buffer read is the one inside.
TEST_F(MeshDoor, ABufferFolderSwappedAfterTheOpenDoesNotChangeWhatIsRead) {
  fs::create_directories(scene_ / "data");
  fs::rename(scene_ / "inside.bin", scene_ / "data" / "tri.bin");
  fs::create_directories(outside_ / "data");
  writeText(outside_ / "data" / "tri.bin", std::string(36, '\xff'));  // NaN coordinates: refused if read
  const fs::path data = scene_ / "data", old = scene_ / "data.old", outside = outside_ / "data";
  const auto swap = [data, old, outside](const std::string& opened) {
    if (opened.find("tri.bin") == std::string::npos || fs::exists(old)) return;
    fs::rename(data, old);
    fs::create_symlink(outside, data);
  };
  const Outcome o = load(gltf("data/tri.bin"), {}, swap);
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.triangles, 1u);
}

// ---- Depth and size: what assimp reads recursively is bounded first (item 3) --------------------

const std::string kGuard = " (checked before assimp, which hangs or crashes on such files)";

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// A glTF of the triangle (its buffer a data URI) whose nodes are `nodes` (a JSON array).
std::string gltfWithNodes(const std::string& nodes) {
  return replaceAll(gltfWithBuffer("data:application/octet-stream;base64," + kTriangleBase64),
                    R"("nodes":[{"mesh":0}])", R"("nodes":)" + nodes);
}

// n glTF nodes, each the only child of the one before; the last holds the triangle.
std::string gltfNodeChain(std::size_t n) {
  std::string nodes = "[";
  for (std::size_t i = 0; i + 1 < n; ++i) nodes += R"({"children":[)" + std::to_string(i + 1) + "]},";
  return gltfWithNodes(nodes + R"({"mesh":0}])");
}

// A Collada file whose visual scene is `scene` and whose library of nodes is `library`.
std::string collada(const std::string& scene, const std::string& library = "") {
  return "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<library_nodes>" + library + "</library_nodes>\n"
         "<library_visual_scenes><visual_scene id=\"s\">" + scene + "</visual_scene></library_visual_scenes>\n"
         "<scene><instance_visual_scene url=\"#s\"/></scene>\n</COLLADA>\n";
}

TEST_F(MeshDoor, GltfJsonNested200000DeepIsRefused) {
  const std::string prefix = R"({"asset":{"version":"2.0"},"extras":)";
  writeText(scene_ / "deep.gltf", prefix + repeat("[", 200'000) + repeat("]", 200'000) + "}");
  EXPECT_EQ(load(scene_ / "deep.gltf").error, "<root>/scene/deep.gltf: JSON nesting deeper than 256 levels, at byte " +
                                                  std::to_string(prefix.size() + 255) + kGuard);
}

TEST_F(MeshDoor, BracketsInAJsonStringAreNotNesting) {
  std::string text = gltfWithNodes(R"([{"mesh":0,"name":")" + repeat("[{", 1000) + R"("}])");
  writeText(scene_ / "named.gltf", text);
  EXPECT_EQ(load(scene_ / "named.gltf").triangles, 1u);
}

TEST_F(MeshDoor, GlbJsonChunkNestedDeepIsRefused) {
  std::string json = R"({"asset":{"version":"2.0"},"extras":)" + repeat("{\"a\":", 300) + "0" + repeat("}", 300) + "}";
  while (json.size() % 4 != 0) json += ' ';
  const auto le = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  writeText(scene_ / "deep.glb", "glTF" + le(2) + le(static_cast<std::uint32_t>(20 + json.size())) +
                                     le(static_cast<std::uint32_t>(json.size())) + "JSON" + json);
  // The 256th "{" of the chain is level 257: 20 bytes of headers, then the prefix, 5 bytes a level.
  EXPECT_EQ(load(scene_ / "deep.glb").error, "<root>/scene/deep.glb: JSON nesting deeper than 256 levels, at byte " +
                                                 std::to_string(20 + 36 + 5 * 255) + kGuard);
}

TEST_F(MeshDoor, AChainOf100000GltfNodesIsRefused) {
  writeText(scene_ / "chain.gltf", gltfNodeChain(100'000));
  EXPECT_EQ(load(scene_ / "chain.gltf").error, "<root>/scene/chain.gltf: glTF nodes nest deeper than 256 levels" + kGuard);
}

TEST_F(MeshDoor, AChainOf256GltfNodesLoadsAnd257AreRefused) {
  writeText(scene_ / "chain.gltf", gltfNodeChain(256));
  const Outcome o = load(scene_ / "chain.gltf");
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.triangles, 1u);
  writeText(scene_ / "chain.gltf", gltfNodeChain(257));
  EXPECT_EQ(load(scene_ / "chain.gltf").error, "<root>/scene/chain.gltf: glTF nodes nest deeper than 256 levels" + kGuard);
}

TEST_F(MeshDoor, GltfNodesSharedBetweenParentsThatGrowExponentiallyAreRefused) {
  // 40 layers of two nodes, each a child of both nodes of the layer above: 2^40 nodes in the tree.
  std::string nodes = "[";
  for (int layer = 0; layer < 40; ++layer)
    for (int k = 0; k < 2; ++k)
      nodes += layer == 39 ? std::string(R"({"mesh":0},)")
                           : R"({"children":[)" + std::to_string(2 * layer + 2) + "," + std::to_string(2 * layer + 3) + "]},";
  nodes.back() = ']';
  writeText(scene_ / "shared.gltf", gltfWithNodes(nodes));
  EXPECT_EQ(load(scene_ / "shared.gltf").error,
            "<root>/scene/shared.gltf: glTF nodes make more than 1000000 nodes once each is placed under each of its "
            "parents" + kGuard);
}

TEST_F(MeshDoor, GltfNodesThatAreTheirOwnAncestorsAreRefused) {
  writeText(scene_ / "cycle.gltf", gltfWithNodes(R"([{"children":[1]},{"children":[0],"mesh":0}])"));
  EXPECT_EQ(load(scene_ / "cycle.gltf").error,
            "<root>/scene/cycle.gltf: glTF nodes are their own ancestors (a cycle of children)" + kGuard);
}

TEST_F(MeshDoor, A100000DeepColladaNodeIsRefused) {
  writeText(scene_ / "deep.dae", collada(repeat("<node>", 100'000) + repeat("</node>", 100'000)));
  // Line 4: COLLADA, library_visual_scenes and visual_scene are three levels, so the 254th <node>.
  EXPECT_EQ(load(scene_ / "deep.dae").error, "<root>/scene/deep.dae: line 4: XML nesting deeper than 256 levels" + kGuard);
}

TEST_F(MeshDoor, AChainOf100000ColladaInstanceNodesIsRefused) {
  std::string library;
  for (int i = 0; i < 100'000; ++i)
    library += "<node id=\"n" + std::to_string(i) + "\"><instance_node url=\"#n" + std::to_string(i + 1) + "\"/></node>";
  writeText(scene_ / "chain.dae", collada("<node><instance_node url=\"#n0\"/></node>", library));
  EXPECT_EQ(load(scene_ / "chain.dae").error,
            "<root>/scene/chain.dae: Collada nodes (with their <instance_node>s) nest deeper than 256 levels" + kGuard);
}

TEST_F(MeshDoor, DeepXmlOutsideTheNodesIsRefused) {
  writeText(scene_ / "extra.dae", collada("<node><extra>" + repeat("<a>", 1000) + repeat("</a>", 1000) + "</extra></node>"));
  EXPECT_EQ(load(scene_ / "extra.dae").error, "<root>/scene/extra.dae: line 4: XML nesting deeper than 256 levels" + kGuard);
}

TEST_F(MeshDoor, DeepXmlThatIsNotColladaIsRefusedToo) {
  // assimp guesses another XML reader from the content when the Collada reader declines.
  writeText(scene_ / "other.dae", "<?xml version=\"1.0\"?>\n<X3D>" + repeat("<Group>", 100'000) + repeat("</Group>", 100'000) + "</X3D>\n");
  EXPECT_EQ(load(scene_ / "other.dae").error, "<root>/scene/other.dae: line 2: XML nesting deeper than 256 levels" + kGuard);
}

TEST_F(MeshDoor, AsciiFbxScopesNested100000DeepAreRefused) {
  writeText(scene_ / "deep.fbx", "; FBX 7.4.0 project file\nObjects:  {\n" + repeat("A: {\n", 100'000) + repeat("}\n", 100'001));
  EXPECT_EQ(load(scene_ / "deep.fbx").error, "<root>/scene/deep.fbx: line 258: FBX scopes nested deeper than 256 levels" + kGuard);
}

TEST_F(MeshDoor, BinaryFbxRecordsNestedDeepAreRefused) {
  // FBX 7.4: records of a 13-byte header (end offset, property count, property bytes, name
  // length), a one-letter name, no properties, then their children and a 13-byte empty record.
  const std::size_t levels = 300, start = 27;
  const auto le = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  std::string records;
  for (std::size_t i = 0; i < levels; ++i) {
    const std::size_t at = start + i * 14;
    const std::size_t end = at + (levels - i) * 27;
    records += le(static_cast<std::uint32_t>(end)) + le(0) + le(0) + std::string(1, '\1') + "A";
  }
  for (std::size_t i = 0; i < levels; ++i) records += std::string(13, '\0');
  writeText(scene_ / "deep.fbx", std::string("Kaydara FBX Binary  \0\x1a\0", 23) + le(7400) + records + std::string(13, '\0'));
  EXPECT_EQ(load(scene_ / "deep.fbx").error, "<root>/scene/deep.fbx: FBX records nested deeper than 256 levels, at byte " +
                                                 std::to_string(start + 256 * 14) + kGuard);
}

TEST_F(MeshDoor, AChainOf100000FbxConnectionsIsRefused) {
  std::string connections = "Connections:  {\n";
  for (int i = 1; i <= 100'000; ++i) connections += "\tC: \"OO\"," + std::to_string(i) + "," + std::to_string(i - 1) + "\n";
  writeText(scene_ / "chain.fbx", "; FBX 7.4.0 project file\n" + connections + "}\n");
  EXPECT_EQ(load(scene_ / "chain.fbx").error,
            "<root>/scene/chain.fbx: FBX objects (by their connections) nest deeper than 256 levels" + kGuard);
}

// ---- Small triangles in a file in metres (item 4) ---------------------------------------------

// 200 x 200 squares of 1 mm, two triangles each: every triangle 0.5 mm^2, under the 1e-6 square
// units below which assimp's FindDegenerates would drop it. All 80 000 must be drawn.
TEST_F(MeshDoor, EveryTriangleOfAFineMetrePlateIsKept) {
  const int n = 200;
  std::string positions, indices;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float p[3] = {0.001f * static_cast<float>(i), 0.0f, 0.001f * static_cast<float>(j)};
      positions.append(reinterpret_cast<const char*>(p), sizeof p);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = [&](int a, int b) { return static_cast<std::uint32_t>(b * (n + 1) + a); };
      const std::uint32_t t[6] = {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j), v(i + 1, j + 1), v(i, j + 1)};
      indices.append(reinterpret_cast<const char*>(t), sizeof t);
    }
  writeText(scene_ / "plate.bin", positions + indices);
  const std::string vertices = std::to_string((n + 1) * (n + 1)), corners = std::to_string(6 * n * n);
  writeText(scene_ / "plate.gltf",
            R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
            R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"accessors":[)"
            R"({"bufferView":0,"componentType":5126,"count":)" + vertices + R"(,"type":"VEC3","min":[0,0,0],"max":[0.2,0,0.2]},)"
            R"({"bufferView":1,"componentType":5125,"count":)" + corners + R"(,"type":"SCALAR"}],"bufferViews":[)"
            R"({"buffer":0,"byteLength":)" + std::to_string(positions.size()) + R"(},)"
            R"({"buffer":0,"byteOffset":)" + std::to_string(positions.size()) + R"(,"byteLength":)" +
            std::to_string(indices.size()) + R"(}],"buffers":[{"byteLength":)" +
            std::to_string(positions.size() + indices.size()) + R"(,"uri":"plate.bin"}]})");
  const Outcome o = load(scene_ / "plate.gltf");
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.triangles, 80'000u);
}

}  // namespace
}  // namespace articula::io
