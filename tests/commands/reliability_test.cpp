// Reliability, end to end, without a GL context (issue 7): every bad input exits 2 with its one
// expected message and writes nothing; mesh paths stay inside the scene's folder; when no GL
// context can be made, a render exits 3 saying what was tried. tests/cli/reliability_test.cpp has
// the cases that need a context: output folders, a full disk, a signal.
//
// The bad corpus (tests/data/scenes/bad/, see its README) runs through cli::run in this process,
// which is what main() calls: every file, fast. A few cases also run through the real executable.
// Every case here fails before a context is made, so the whole file passes without a usable GL.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run.hpp"
#include "render/gl_context.hpp"
#include "support/bad_corpus.hpp"
#include "support/run_support.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

using test::arm;
using test::corpus;
using test::kFoundWhenMeshesLoad;
using test::listing;
using test::namesWithExtension;
using test::Outcome;
using test::readText;
using test::renderArgs;
using test::replaceAll;
using test::runExecutable;
using test::source;
using test::updating;

// A fresh, empty folder in the build tree.
fs::path freshDir(const std::string& name) { return test::freshDir("reliability_test", name); }

// cli::run in this process, as main() calls it.
Outcome runInProcess(std::vector<std::string> args) {
  args.insert(args.begin(), "articula");
  std::ostringstream out, err;
  Outcome o;
  o.exitCode = run(args, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

std::string withPlaceholders(const std::string& text, const fs::path& out,
                             const fs::path& folder = corpus()) {
  return replaceAll(
      replaceAll(replaceAll(text, out.string(), "<out>"), folder.string(), "<corpus>"),
      source().string(), "<source>");
}

std::string expectedFor(const std::string& name, const fs::path& folder = corpus()) {
  const fs::path file = folder / (name + ".expected");
  EXPECT_TRUE(fs::exists(file)) << "missing " << file
                                << " (ARTICULA_UPDATE_EXPECTED=1 writes it; review it)";
  return readText(file);
}

// ---- The bad corpus through the command line ---------------------------------------------------

// One test per kind for the whole corpus (one process under CTest); each failure names its file.
// Renders every NAME`extension` in `folder`: exit 2, NAME.expected on stderr, nothing written.
void expectEveryRenderFails(const fs::path& folder, const std::string& extension,
                            const std::set<std::string>& foundWhenMeshesLoad) {
  for (const std::string& name : namesWithExtension(extension, folder)) {
    SCOPED_TRACE("scene: " + (folder / (name + extension)).string());
    const fs::path out = freshDir("scene_" + name);
    const Outcome o = runInProcess({"render", (folder / (name + extension)).string(), "--size",
                                    "64x48", "-q", "-o", (out / "frames" / "f_####.png").string()});
    const std::string err = withPlaceholders(o.err, out, folder);
    if (updating() && foundWhenMeshesLoad.count(name))
      std::ofstream(folder / (name + ".expected"), std::ios::binary | std::ios::trunc) << err;
    EXPECT_EQ(o.exitCode, kBadInput) << err;
    EXPECT_EQ(err, expectedFor(name, folder));
    EXPECT_EQ(o.out, "");
    EXPECT_EQ(listing(out), std::vector<std::string>{})
        << "a bad scene must not create the output folder";
    fs::remove_all(out);
  }
}

TEST(BadCorpusEndToEnd, EveryBadSceneExitsTwoWithItsMessageAndWritesNothing) {
  expectEveryRenderFails(corpus(), ".yaml", kFoundWhenMeshesLoad);
}

TEST(BadCorpusEndToEnd, EveryBadUrdfExitsTwoWithItsMessageAndWritesNothing) {
  expectEveryRenderFails(test::urdfCorpus(), ".urdf", test::kUrdfFoundWhenMeshesLoad);
}

// NAME.args: one command line (after "articula"), words separated by spaces, with <source>,
// <corpus> and <out> (an empty folder that must stay empty) for the paths.
TEST(BadCorpusEndToEnd, EveryBadCommandLineExitsTwoWithItsMessageAndWritesNothing) {
  for (const std::string& name : namesWithExtension(".args")) {
    SCOPED_TRACE("command line: " + (corpus() / (name + ".args")).string());
    const fs::path out = freshDir("args_" + name);
    std::string line = readText(corpus() / (name + ".args"));
    line = replaceAll(
        replaceAll(replaceAll(line, "<source>", source().string()), "<corpus>", corpus().string()),
        "<out>", out.string());
    const Outcome o = runInProcess(words(line));
    const std::string err = withPlaceholders(o.err, out);
    if (updating())
      std::ofstream(corpus() / (name + ".expected"), std::ios::binary | std::ios::trunc) << err;
    EXPECT_EQ(o.exitCode, kBadInput) << err;
    EXPECT_EQ(err, expectedFor(name));
    EXPECT_EQ(o.out, "");
    EXPECT_EQ(listing(out), std::vector<std::string>{}) << "bad arguments must not write anything";
    fs::remove_all(out);
  }
}

// The same, through the real executable, for one of each kind.
TEST(Reliability, TheExecutableGivesTheSameMessagesAndExitCodes) {
  const fs::path out = freshDir("executable");
  for (const char* name : {"unknown_parent", "mesh_truncated_stl", "yaml_unclosed_quote"}) {
    const Outcome o =
        runExecutable("render " + (corpus() / (std::string(name) + ".yaml")).string() + " -q -o " +
                      (out / "frames" / "f_####.png").string());
    EXPECT_EQ(o.exitCode, 2) << name;
    EXPECT_EQ(withPlaceholders(o.err, out), expectedFor(name)) << name;
  }
  for (const char* name : {"unknown_parent", "mesh_cannot_be_loaded", "xacro_macro"}) {
    const Outcome o = runExecutable("render " + (test::urdfCorpus() / (std::string(name) + ".urdf")).string() +
                                    " -q -o " + (out / "frames" / "f_####.png").string());
    EXPECT_EQ(o.exitCode, 2) << name;
    EXPECT_EQ(withPlaceholders(o.err, out, test::urdfCorpus()), expectedFor(name, test::urdfCorpus())) << name;
  }
  const Outcome o = runExecutable("render " + arm().string() + " --size 100000x100000 -o " +
                                  (out / "frames" / "f_####.png").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(withPlaceholders(o.err, out), expectedFor("size_too_large"));
  EXPECT_EQ(listing(out), std::vector<std::string>{});
}

// ---- Mesh paths stay inside the scene's folder
// ---------------------------------------------------

// A scene folder with a mesh in it, a folder outside it with another, and symlinks between them.
class MeshPaths : public testing::Test {
 protected:
  void SetUp() override {
    // One folder per test process (ctest runs this fixture's tests in parallel), with a short
    // path whatever the checkout's: the expected messages quote the source line, and a long one
    // would be shown as a window around the column.
    root_ = fs::temp_directory_path() / ("articula-mesh-paths-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    root_ = fs::canonical(root_);
    scenes_ = root_ / "scenes";
    outside_ = root_ / "outside";
    fs::create_directories(scenes_ / "parts");
    fs::create_directories(outside_);
    fs::copy_file(source() / "tests/data/meshes/box_ascii.stl", scenes_ / "parts" / "box.stl");
    fs::copy_file(source() / "tests/data/meshes/box_ascii.stl", outside_ / "box.stl");
    fs::create_symlink(outside_ / "box.stl", scenes_ / "link_to_outside.stl");  // absolute target
    fs::create_symlink("../outside", scenes_ / "outside_folder");            // relative, a folder
    fs::create_symlink("parts/box.stl", scenes_ / "link_inside.stl");        // stays inside
    fs::create_symlink(scenes_ / "parts", outside_ / "parts_from_outside");  // into the folder
  }

  // `articula pose` checks mesh paths as `render` does, without needing GL.
  Outcome pose(const std::string& file, const std::vector<std::string>& extra = {}) {
    const fs::path scene = scenes_ / "scene.yaml";
    std::ofstream(scene, std::ios::trunc)
        << "articula: 1\nfigure:\n  links:\n    - name: base\n      meshes: [{file: " << file
        << "}]\n";
    std::vector<std::string> args{"pose", scene.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    Outcome o = runInProcess(args);
    o.err = replaceAll(o.err, root_.string(), "<root>");
    return o;
  }

  // The same through the real executable, with `env` before it (ARTICULA_ALLOW_PATH=...).
  Outcome poseExecutable(const std::string& file, const std::string& env) {
    pose(file);  // writes the scene
    Outcome o = runExecutable("pose " + (scenes_ / "scene.yaml").string(), env);
    o.err = replaceAll(o.err, root_.string(), "<root>");
    return o;
  }

  std::string refused(const std::string& file, const std::string& folder) {
    return "<root>/scenes/scene.yaml:5:23: error: mesh file '" + file +
           "' is outside the scene's folder '<root>/scenes'\n"
           " 5 |       meshes: [{file: " +
           file +
           "}]\n"
           "   |                       ^\n"
           "<root>/scenes/scene.yaml: note: scenes may read files only under their own folder; to "
           "allow another, "
           "pass --allow-path " +
           folder + "\n";
  }

  void TearDown() override { fs::remove_all(root_); }

  fs::path root_, scenes_, outside_;
};

TEST_F(MeshPaths, AFileInsideTheFolderLoads) {
  EXPECT_EQ(pose("parts/box.stl").exitCode, 0);
  EXPECT_EQ(pose("parts/../parts/box.stl").exitCode, 0);                  // '..' that stays inside
  EXPECT_EQ(pose((scenes_ / "parts" / "box.stl").string()).exitCode, 0);  // absolute, inside
  EXPECT_EQ(pose("link_inside.stl").exitCode, 0);  // a symlink whose target is inside
}

TEST_F(MeshPaths, DotDotThatLeavesTheFolderIsRefusedWithTheWayToAllowIt) {
  const Outcome o = pose("../outside/box.stl");
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, refused("../outside/box.stl", "<root>/outside"));
}

TEST_F(MeshPaths, AnAbsolutePathOutsideIsRefused) {
  const Outcome o = pose((outside_ / "box.stl").string());
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, refused("<root>/outside/box.stl", "<root>/outside"));
}

TEST_F(MeshPaths, SymlinksArePathsToWhereTheyPoint) {
  Outcome o = pose("link_to_outside.stl");
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, refused("link_to_outside.stl", "<root>/outside"));
  o = pose("outside_folder/box.stl");  // through a symlinked folder
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, refused("outside_folder/box.stl", "<root>/outside"));
}

TEST_F(MeshPaths, AllowPathLetsAnotherFolderIn) {
  EXPECT_EQ(pose("../outside/box.stl", {"--allow-path", outside_.string()}).exitCode, 0);
  EXPECT_EQ(pose("link_to_outside.stl", {"--allow-path", outside_.string()}).exitCode, 0);
  // Allowed by where it points, not by how it is named: a symlink into the scene's folder is fine.
  EXPECT_EQ(pose((outside_ / "parts_from_outside" / "box.stl").string()).exitCode, 0);
  // And a relative --allow-path is relative to the working directory, not to the scene.
  const fs::path cwd = fs::current_path();
  fs::current_path(root_);
  const Outcome o = pose("../outside/box.stl", {"--allow-path", "outside"});
  fs::current_path(cwd);
  EXPECT_EQ(o.exitCode, 0) << o.err;
}

// articula's asset library is readable from any scene, and ARTICULA_ALLOW_PATH adds folders as
// --allow-path does; neither lets a scene reach anything else: what a path names is judged after
// `..` and symbolic links are resolved, so a path through the library that leaves it is refused.
TEST_F(MeshPaths, AnUntrustedSceneStaysConfinedBesideTheAssetLibraryAndTheEnvironment) {
  const std::string env = "ARTICULA_ALLOW_PATH=" + outside_.string();
  Outcome o = poseExecutable("/etc/passwd", env);
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, refused("/etc/passwd", "/etc"));
  o = poseExecutable("../../secret", env);
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, refused("../../secret", root_.parent_path().string()));
  const std::string throughTheLibrary = (source() / "assets" / ".." / "README.md").string();
  o = poseExecutable(throughTheLibrary, env);
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, refused(throughTheLibrary, source().string()));
  // The library's own files are allowed to every scene.
  o = poseExecutable((source() / "assets" / "arm_base.stl").string(), "ARTICULA_ALLOW_PATH=");
  EXPECT_EQ(o.exitCode, 0) << o.err;
}

TEST_F(MeshPaths, ArticulaAllowPathIsAColonSeparatedAllowPath) {
  EXPECT_EQ(poseExecutable("../outside/box.stl", "ARTICULA_ALLOW_PATH=").err, refused("../outside/box.stl", "<root>/outside"));
  const Outcome o = poseExecutable("../outside/box.stl", "ARTICULA_ALLOW_PATH=::/nowhere::" + outside_.string() + ":");
  EXPECT_EQ(o.exitCode, 0) << o.err;
}

// A loop of symbolic links gave exit 3, "internal error: filesystem error: status: Too many levels
// of symbolic links" with no file or line (issue 19 item 12): it is the mesh entry's error, located.
TEST_F(MeshPaths, ALoopOfSymlinksIsTheMeshEntrysError) {
  fs::create_symlink("loop_b", scenes_ / "loop_a");
  fs::create_symlink("loop_a", scenes_ / "loop_b");
  for (const std::string file : {"loop_a", "loop_a/box.stl"}) {
    const Outcome o = pose(file);
    EXPECT_EQ(o.exitCode, kBadInput);
    EXPECT_EQ(o.err, "<root>/scenes/scene.yaml:5:23: error: mesh file '" + file + "' cannot be resolved: <root>/scenes/" +
                         file + ": Too many levels of symbolic links\n"
                         " 5 |       meshes: [{file: " + file + "}]\n"
                         "   |                       ^\n");
  }
}

// An allowed folder through a loop is only consulted for a file outside the scene's folder, and
// then it is that file's error; a file inside loads as before.
TEST_F(MeshPaths, AnAllowedFolderThroughALoopIsAnErrorOfTheFileItWouldAllow) {
  fs::create_symlink("loop_b", root_ / "loop_a");
  fs::create_symlink("loop_a", root_ / "loop_b");
  const std::string loop = (root_ / "loop_a").string();
  EXPECT_EQ(pose("parts/box.stl", {"--allow-path", loop}).exitCode, 0);
  const Outcome o = pose("../outside/box.stl", {"--allow-path", loop});
  EXPECT_EQ(o.exitCode, kBadInput);
  EXPECT_EQ(o.err, "<root>/scenes/scene.yaml:5:23: error: mesh file '../outside/box.stl' cannot be resolved: "
                   "<root>/loop_a: Too many levels of symbolic links\n"
                   " 5 |       meshes: [{file: ../outside/box.stl}]\n"
                   "   |                       ^\n");
}

// `--allow-path ''` gave exit 3, "internal error: filesystem error: cannot make absolute path:
// Invalid argument"; an empty name is no folder.
TEST_F(MeshPaths, AnEmptyAllowPathOrPackagePathIsABadArgument) {
  for (const std::string option : {"--allow-path", "--package-path"}) {
    const Outcome o = pose("parts/box.stl", {option, ""});
    EXPECT_EQ(o.exitCode, kBadInput);
    EXPECT_EQ(o.err, "articula: error: " + option + " '': an empty folder name (give a folder, such as " + option +
                         " .)\n");
  }
}

// ---- No GL context: exit 3, nothing written
// -----------------------------------------------

bool osmesaBuilt() {
  const std::span<const render::GlBackend> built = render::builtGlBackends();
  return std::find(built.begin(), built.end(), render::GlBackend::Osmesa) != built.end();
}

TEST(Reliability, NoGlContextExitsThreeSayingWhatWasTriedAndWritesNothing) {
  const fs::path out = freshDir("no_gl");
  // Mesa cannot offer the 3.3 core profile articula asks for when told to expose GL 2.1 only, so
  // OSMesaCreateContextAttribs fails as it does on a machine without a usable driver.
  if (!osmesaBuilt()) GTEST_SKIP() << "this build has no OSMesa";
  const Outcome o = runExecutable(renderArgs(out / "frames" / "f_####.png", "0-2"),
                                  "ARTICULA_GL=osmesa MESA_GL_VERSION_OVERRIDE=2.1");
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err,
            "articula: error: OSMesa: OSMesaCreateContextAttribs failed for an OpenGL 3.3 "
            "core-profile context (RGBA8, "
            "24-bit depth); libOSMesa from Mesa with the llvmpipe driver is needed (Debian: "
            "libosmesa6); Mesa's "
            "environment has MESA_GL_VERSION_OVERRIDE=2.1, which may forbid it\n");
  EXPECT_EQ(listing(out), std::vector<std::string>{}) << "no output folder without a GL context";
}

// Mesa 22.3's OSMesaCreateContextAttribs dereferences a null screen when GALLIUM_DRIVER names a
// driver libOSMesa does not have, and the process would die of SIGSEGV inside it: the context
// refuses such a value first.
TEST(Reliability, AnUnknownGalliumDriverExitsThreeInsteadOfCrashingInMesa) {
  if (!osmesaBuilt()) GTEST_SKIP() << "this build has no OSMesa";
  const fs::path out = freshDir("unknown_gallium_driver");
  const Outcome o =
      runExecutable(renderArgs(out / "frames" / "f_####.png", "0"), "ARTICULA_GL=osmesa GALLIUM_DRIVER=nonexistent");
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err,
            "articula: error: OSMesa: GALLIUM_DRIVER=nonexistent names a driver that libOSMesa "
            "does not have (it has "
            "llvmpipe and softpipe); unset GALLIUM_DRIVER or set it to llvmpipe\n");
  EXPECT_EQ(listing(out), std::vector<std::string>{});
}

}  // namespace
}  // namespace articula::cli
