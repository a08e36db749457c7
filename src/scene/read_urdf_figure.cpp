// `figure: {urdf: FILE, root: FRAME, links: {LINK: {color: COLOR}}}` in a YAML scene: the figure
// and its meshes come from the URDF, the scene keeps its own animation, camera and look.
#include <fstream>
#include <sstream>

#include "kinematics/state_vector.hpp"
#include "scene/input_text.hpp"
#include "scene/read_urdf.hpp"
#include "scene/reader_context.hpp"

namespace articula::scene::detail {

void readUrdfFigureSection(ReaderContext& context, const YAML::Node& figure) {
  namespace fs = std::filesystem;
  YamlReader& yaml = context.yaml;
  Scene& scene = context.scene;
  if (!yaml.expectMap(figure, "'figure' (from a URDF)", {"urdf", "root", "links"})) return;
  const YAML::Node urdf = *YamlReader::child(figure, "urdf");
  const auto value = yaml.string(urdf, "'figure.urdf'");
  if (!value) return;
  if (fs::path(*value).extension() == ".xacro") {
    yaml.error(urdf, "'figure.urdf' names a xacro file, a macro program that makes a URDF: " +
                         xacroAdvice(*value) + ", and name the URDF");
    return;
  }
  const auto resolved = resolveInputFile(context, urdf, *value, "URDF file");
  if (!resolved) return;
  // Messages name the URDF as the scene does, relative to where the scene was named from.
  const bool plainPath = value->find("://") == std::string::npos && !fs::path(*value).is_absolute();
  const fs::path shown = plainPath ? (context.file.parent_path() / *value).lexically_normal() : *resolved;
  std::string reason;
  const std::optional<std::string> text = readInputText(*resolved, "the URDF file " + quote(resolved->string()), reason);
  if (!text) {
    yaml.error(urdf, reason);
    return;
  }
  std::string_view view = *text;
  if (view.substr(0, 3) == "\xEF\xBB\xBF") view.remove_prefix(3);
  std::vector<Diagnostic> found;
  const bool read = readUrdfFigure(shown, view, context.options, context.packages, scene, found);
  yaml.report(std::move(found));
  if (!read) return;

  // The scene's numbers (root, keys, --joints) are in its own units; the URDF's were SI.
  for (int j = 0; j < scene.figure.dof(); ++j)
    scene.jointUnitScale[static_cast<std::size_t>(j)] =
        kinematics::jointTraits(scene.figure.joint(scene.figure.linkOfJoint(j)).type).variable ==
                kinematics::JointVariable::Length
            ? context.units.length
            : context.units.angle;
  if (const auto root = YamlReader::child(figure, "root")) {
    if (const auto X = readFrame(context, *root, "'figure.root'")) {
      scene.rootPosition = X->translation();
      const kinematics::StateVector s = kinematics::stateVector(*X);
      scene.rootRpy = {s.psi_x, s.theta_y, s.phi_z};
    }
  }
  const auto links = YamlReader::child(figure, "links");
  if (!links) return;
  if (!links->IsMap()) {
    yaml.error(*links, "'figure.links' of a URDF figure must be a mapping from link names to overrides "
                       "({LINK: {color: ...}}), not " + describe(*links));
    return;
  }
  std::vector<std::string> names;
  for (int l = 0; l < scene.figure.linkCount(); ++l) names.push_back(scene.figure.name(l));
  for (const auto& entry : *links) {
    const auto key = yaml.string(entry.first, "a link name in 'figure.links'");
    if (!key) continue;
    const std::string& name = *key;
    const int link = scene.figure.findLink(name);
    if (link < 0) {
      yaml.error(entry.first, "the URDF has no link " + quote(name) + didYouMean(name, names));
      continue;
    }
    const std::string what = "the override of link " + quote(name);
    if (!yaml.expectMap(entry.second, what, {"color"})) continue;
    if (const auto c = YamlReader::child(entry.second, "color")) {
      const auto color = readColor(context, *c, what + " color");
      if (!color) continue;
      for (MeshSpec& mesh : scene.meshes)
        if (mesh.attachment.link == link) mesh.attachment.color = *color;
    }
  }
}

}  // namespace articula::scene::detail
