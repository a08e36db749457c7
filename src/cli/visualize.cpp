// `articula visualize`: 8-bit pictures of the depth, ids and normals images that `render --pass`
// writes, which look black (depth at 0.1 mm per unit, ids 1, 2, 3) in an ordinary viewer.
#include <optional>
#include <ostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"
#include "image/passes.hpp"
#include "io/exr.hpp"
#include "io/output_file.hpp"
#include "io/png.hpp"
#include "pipeline/frame_writer.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// Which pass a file holds: its articula_pass text chunk, else its name (frame_0042.depth.png).
std::string passOf(const fs::path& file) {
  if (file.extension() == ".exr") return "depth";
  if (const std::optional<std::string> pass = io::readPngText(file, pipeline::kPassKeyword)) return *pass;
  const std::string name = file.filename().string();
  for (const char* pass : {"depth", "ids", "normals"})
    if (endsWith(name, std::string(".") + pass + ".png")) return pass;
  return "";
}

image::Image picture(const fs::path& file) {
  const std::string pass = passOf(file);
  if (file.extension() == ".exr") return image::visualizeDepth(io::readExrDepth(file));
  if (pass == "depth") return image::visualizeDepth(io::readPng16(file));
  if (pass == "ids") return image::visualizeIds(io::readPng16(file));
  if (pass == "normals") {
    const image::Image16 normals = io::readPng16(file);
    if (normals.channels != 3) fileError(file, "a normals image has 3 channels, this one 1");
    return image::visualizeNormals(normals);
  }
  fileError(file, "not a depth, ids or normals image of articula render (no articula_pass text chunk, and its "
                  "name does not end in .depth.png, .ids.png or .normals.png)");
}

}  // namespace

int visualizeCommand(const VisualizeOptions& options, std::ostream& out) {
  if (options.output && options.files.size() != 1)
    throw InputError("visualize: -o names the picture of one file, but " + std::to_string(options.files.size()) +
                     " were given (leave out -o to write each beside its file)");
  io::InputFiles inputs;
  for (const fs::path& file : options.files) inputs.add(file);
  for (const fs::path& file : options.files) {
    const fs::path target = options.output ? *options.output : fs::path(file).replace_extension(".vis.png");
    inputs.refuse(target, "-o");
    const image::Image image = picture(file);
    io::writePng(image, target);
    out << file.string() << " -> " << target.string() << '\n';
  }
  return kOk;
}

}  // namespace articula::cli
