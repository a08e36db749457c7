// `articula import robot.urdf -o robot.yaml`: a URDF robot written as the equivalent, editable YAML
// scene (scene::sceneYaml), whose poses are the URDF's bit for bit.
#include <ostream>
#include <span>

#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"
#include "io/output_file.hpp"
#include "scene/scene.hpp"
#include "scene/write_scene.hpp"

namespace articula::cli {

namespace fs = std::filesystem;

int importCommand(const ImportOptions& options, std::ostream& out) {
  if (options.robot.extension() != ".urdf" && options.robot.extension() != ".xacro")
    throw InputError("import: give a URDF robot (.urdf), not '" + options.robot.string() + "'");
  const scene::Scene s = scene::loadScene(options.robot, loadOptions(options.input));
  if (!options.output) {
    out << scene::sceneYaml(s, fs::current_path() / "-");
    return kOk;
  }
  io::InputFiles inputs;
  inputs.add(options.robot);
  inputs.refuse(*options.output, "-o");
  const std::string yaml = scene::sceneYaml(s, *options.output);
  io::writeOutputFile(*options.output, std::as_bytes(std::span(yaml)));
  out << "wrote " << options.output->string() << ": " << s.figure.linkCount() << " links, " << s.figure.dof()
      << " joints, " << s.meshes.size() << " meshes\n";
  return kOk;
}

}  // namespace articula::cli
