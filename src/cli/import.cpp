// `articula import robot.urdf -o robot.yaml`: a URDF robot written as the equivalent, editable YAML
// scene (scene::sceneYaml), whose poses are the URDF's bit for bit.
#include <fstream>
#include <ostream>
#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"
#include "scene/scene.hpp"
#include "scene/write_scene.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

// Writes under a temporary name in the same folder, then renames: a reader sees the old file or
// the whole new one, and a failed write leaves nothing behind.
void writeAtomically(const fs::path& path, const std::string& text) {
  const fs::path folder = fs::absolute(path).parent_path();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw EnvironmentError("output: cannot create the folder '" + folder.string() + "': " + ec.message());
  fs::path temporary = path;
  temporary += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      fs::remove(temporary, ec);
      throw EnvironmentError("output: cannot write '" + path.string() + "'");
    }
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw EnvironmentError("output: cannot write '" + path.string() + "': " + ec.message());
  }
}

}  // namespace

int importCommand(const ImportOptions& options, std::ostream& out) {
  if (options.robot.extension() != ".urdf" && options.robot.extension() != ".xacro")
    throw InputError("import: give a URDF robot (.urdf), not '" + options.robot.string() + "'");
  const scene::Scene s = scene::loadScene(options.robot, loadOptions(options.input));
  if (!options.output) {
    out << scene::sceneYaml(s, fs::current_path() / "-");
    return kOk;
  }
  writeAtomically(*options.output, scene::sceneYaml(s, *options.output));
  out << "wrote " << options.output->string() << ": " << s.figure.linkCount() << " links, " << s.figure.dof()
      << " joints, " << s.meshes.size() << " meshes\n";
  return kOk;
}

}  // namespace articula::cli
