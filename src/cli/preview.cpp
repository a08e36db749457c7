// `articula preview`: a contact sheet of mesh files (a few turntable views of each, its name, its
// triangle count and its size), or a turntable PNG sequence per file. One renderer for the whole
// run (one OSMesa context per process); each view draws one asset on a dummy link rotated about z.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "canvas/draw.hpp"
#include "canvas/font.hpp"
#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "common/input_file.hpp"
#include "common/error.hpp"
#include "io/output_file.hpp"
#include "io/mesh_loader.hpp"
#include "io/png.hpp"
#include "pipeline/stage.hpp"
#include "pipeline/turntable.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

struct Asset {
  fs::path file;
  std::string label;            // the file's name; for a URDF's mesh "LINK: file name"
  bool loaded = false;
  std::string error{};          // assimp's (or the loader's) message when !loaded
  int mesh = -1;                // Renderer::addMesh index
  pipeline::Turntable turntable{};
};

// "0.12 x 0.08 x 0.30": the largest dimension with three significant digits, the others alike.
std::string formatSize(const Eigen::Vector3d& size) {
  const double largest = std::max(size.maxCoeff(), 1e-12);
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(largest))), 0, 6);
  std::string text;
  for (int i = 0; i < 3; ++i) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, size[i]);
    text += (i ? " x " : "") + std::string(buffer);
  }
  return text;
}

// Sizes are in metres only for the formats the loader converts to metres; the others are as written.
std::string unitSuffix(const fs::path& file) {
  const io::MeshFormat* format = io::meshFormatOf(file);
  return format != nullptr && format->metres ? " m" : "";
}

std::string withThousands(std::size_t n) {
  std::string digits = std::to_string(n), text;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) text += ',';
    text += digits[i];
  }
  return text;
}

// Words to lines no wider than width; a word wider than a line is broken between characters.
std::vector<std::string> wrap(canvas::Font& font, const std::string& text, int pixelSize, int width) {
  std::vector<std::string> words, lines;
  std::string word;
  for (const char ch : text + ' ') {
    if (ch == ' ' || ch == '\n' || ch == '\t') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += ch;
    }
  }
  std::string line;
  for (std::string w : words) {
    const std::string candidate = line.empty() ? w : line + ' ' + w;
    if (font.measure(candidate, pixelSize).width <= width) {
      line = candidate;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line.clear();
    while (font.measure(w, pixelSize).width > width && w.size() > 1) {
      std::size_t n = 1;
      while (n < w.size() && font.measure(w.substr(0, n + 1), pixelSize).width <= width) ++n;
      // Do not split a UTF-8 sequence.
      while (n > 1 && n < w.size() && (static_cast<unsigned char>(w[n]) & 0xC0) == 0x80) --n;
      lines.push_back(w.substr(0, n));
      w = w.substr(n);
    }
    line = w;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// The files under folder, recursively, that the mesh loader reads (by extension, any case), in
// path order. Hidden files and folders (a leading '.') are left out; symbolic links to folders
// are not followed, links to files are taken.
std::vector<fs::path> meshFilesUnder(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().starts_with('.')) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (io::meshFormatOf(it->path()) != nullptr && it->is_regular_file(ec)) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void blit(image::Image& sheet, const image::Image& view, int x0, int y0) {
  for (int y = 0; y < view.height; ++y) {
    const std::uint8_t* src = view.pixel(0, y);
    std::copy(src, src + static_cast<std::ptrdiff_t>(view.width) * 4, sheet.pixel(x0, y0 + y));
  }
}

constexpr canvas::Color kPaper = canvas::rgb(0xeceff4);
constexpr canvas::Color kCard = canvas::rgb(0xffffff);
constexpr canvas::Color kBorder = canvas::rgb(0xc8ced8);
constexpr canvas::Color kInk = canvas::rgb(0x2e3440);
constexpr canvas::Color kMuted = canvas::rgb(0x5b6577);
constexpr canvas::Color kError = canvas::rgb(0xb03a48);
constexpr canvas::Color kErrorBack = canvas::rgb(0xfbecee);

}  // namespace

int previewCommand(const PreviewOptions& options, std::ostream& out, std::ostream& err) {
  if (options.assets.empty()) throw InputError("preview: give at least one mesh file or folder");
  if (options.views < 1 || options.views > 64) throw InputError("preview: --views must be 1-64");
  if (options.cellSize < 32 || options.cellSize > 2048) throw InputError("preview: --cell-size must be 32-2048");
  if (options.frames < 1 || options.frames > 100000) throw InputError("preview: --frames must be 1-100000");

  // What to show, before a GL context is made (bad input is found first). A folder stands for the
  // mesh files under it, each labelled with its path inside the folder; a robot (.urdf) for the
  // mesh files on its links, each labelled with its link (its built-in shapes have nothing to
  // check and are left out).
  std::vector<Asset> assets;
  for (const fs::path& given : options.assets) {
    std::error_code ec;
    if (fs::is_directory(given, ec)) {
      const std::vector<fs::path> files = meshFilesUnder(given);
      if (files.empty())
        throw InputError("preview: no mesh files (" + io::meshFormatList(" ") + ") under '" + given.string() + "'");
      for (const fs::path& file : files)
        assets.push_back({.file = file, .label = file.lexically_relative(given).string()});
    } else if (given.extension() == ".urdf") {
      const scene::Scene robot = scene::loadScene(given, loadOptions(options.input));
      for (const scene::MeshSpec& mesh : robot.meshes)
        if (mesh.kind == scene::MeshSpec::Kind::File)
          assets.push_back({.file = mesh.file,
                            .label = robot.figure.name(mesh.attachment.link) + ": " + mesh.file.filename().string()});
    } else {
      assets.push_back({.file = given, .label = given.filename().string()});
    }
  }

  // A file named on the command line is refused before assimp opens it if it is a FIFO (the open
  // would block), a device or a socket; and no output replaces an input.
  io::InputFiles inputs;
  for (const fs::path& given : options.assets) {
    inputs.add(given);
    struct stat status {};
    if (::stat(given.c_str(), &status) == 0 && !S_ISREG(status.st_mode) && !S_ISDIR(status.st_mode))
      fileError(given, "cannot read the mesh file: it is " + fileKindOf(status.st_mode) + ", not a regular file");
  }
  for (const Asset& asset : assets) inputs.add(asset.file);
  if (!options.turntable) inputs.refuse(options.output, "-o");

  render::Settings settings;
  settings.width = settings.height = options.cellSize;
  settings.backFaceCulling = false;  // arbitrary files: open or inconsistently wound meshes too
  settings.gl = glRequest(options.gl, processEnvironment);
  render::Renderer renderer(settings);
  noteSkippedGlBackends(renderer.skippedGlBackends(), err);

  for (Asset& asset : assets) {
    const fs::path file = asset.file;
    try {
      const geometry::Mesh mesh = io::loadMesh(file);
      if (!mesh.ignored.empty()) {
        const pipeline::Ignored ignored{file, mesh.ignored};
        if (options.strict) {
          asset.error = ignored.what() + " (an error with --strict)";
          continue;
        }
        err << ignored.warning() << '\n';
      }
      asset.mesh = renderer.addMesh(mesh);
      asset.turntable = pipeline::placeOnTurntable(mesh);
      asset.loaded = true;
    } catch (const InputError& e) {
      asset.error = e.what();
    } catch (const std::invalid_argument& e) {
      asset.error = e.what();
    }
  }

  std::vector<const Asset*> failed;
  for (const Asset& a : assets)
    if (!a.loaded) failed.push_back(&a);

  if (options.turntable) {
    std::set<std::string> used;
    image::Image frame;
    for (const Asset& asset : assets) {
      if (!asset.loaded) continue;
      std::string stem = asset.file.stem().string();
      if (!used.insert(stem).second) {
        stem = asset.file.filename().string();
        std::replace(stem.begin(), stem.end(), '.', '_');
        used.insert(stem);
      }
      const fs::path folder = *options.turntable / stem;
      for (int f = 0; f < options.frames; ++f) {
        pipeline::drawTurntableView(renderer, asset.mesh, asset.turntable, f, options.frames, frame);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", f);
        inputs.refuse(folder / name, "--turntable");
        io::writePng(frame, folder / name);
      }
      out << "preview: " << asset.file.string() << " -> " << folder.string() << " (" << options.frames << " frames)\n";
    }
  } else {
    // Layout: cells in a grid, each cell N views side by side over a label strip.
    const int margin = 20, gap = 16, pad = 8, nameSize = 15, infoSize = 13;
    canvas::Font font;
    const canvas::TextMetrics nameM = font.measure("Ag", nameSize), infoM = font.measure("Ag", infoSize);
    const int stripH = pad + nameM.height() + 4 + infoM.height() + pad;
    const int viewsW = options.views * options.cellSize;
    const int cellW = viewsW, cellH = options.cellSize + stripH;
    const int count = static_cast<int>(assets.size());
    const int columns = std::clamp(2400 / (cellW + gap), 1, count);
    const int rows = (count + columns - 1) / columns;
    image::Image sheet(margin * 2 + columns * cellW + (columns - 1) * gap, margin * 2 + rows * cellH + (rows - 1) * gap);
    canvas::fill(sheet, kPaper);

    image::Image image;
    for (int i = 0; i < count; ++i) {
      const Asset& asset = assets[static_cast<std::size_t>(i)];
      const int x0 = margin + (i % columns) * (cellW + gap);
      const int y0 = margin + (i / columns) * (cellH + gap);
      const double x0d = x0, y0d = y0;
      canvas::fillRect(sheet, {x0d - 1, y0d - 1, x0d + cellW + 1, y0d + cellH + 1}, kBorder);
      canvas::fillRect(sheet, {x0d, y0d, x0d + cellW, y0d + cellH}, kCard);
      const int textW = cellW - 2 * pad;
      const double textX = x0 + pad;
      const double nameY = y0 + options.cellSize + pad + nameM.ascent;
      const double infoY = nameY + nameM.descent + 4 + infoM.ascent;
      const std::string name = canvas::fitText(font, asset.label, nameSize, textW, canvas::Ellipsis::middle);
      if (asset.loaded) {
        for (int v = 0; v < options.views; ++v) {
          pipeline::drawTurntableView(renderer, asset.mesh, asset.turntable, v, options.views, image);
          blit(sheet, image, x0 + v * options.cellSize, y0);
        }
        for (int v = 1; v < options.views; ++v) {  // hairlines between the views
          const double x = x0 + v * options.cellSize;
          canvas::fillRect(sheet, {x, y0d, x + 1, y0d + options.cellSize}, canvas::rgb(0xffffff, 160));
        }
        font.draw(sheet, name, {textX, nameY}, {nameSize, kInk});
        const std::size_t triangles = asset.turntable.triangles;
        const std::string info = withThousands(triangles) + (triangles == 1 ? " triangle" : " triangles") +
                                 "   \u00b7   " + formatSize(asset.turntable.size) + unitSuffix(asset.file);
        font.draw(sheet, canvas::fitText(font, info, infoSize, textW), {textX, infoY}, {infoSize, kMuted});
      } else {
        canvas::fillRect(sheet, {x0d, y0d, x0d + cellW, y0d + options.cellSize}, kErrorBack);
        const canvas::Clip clip{x0 + pad, y0 + pad, x0 + cellW - pad, y0 + options.cellSize - pad};
        double y = y0 + 2 * pad + nameM.ascent;
        font.draw(sheet, "Cannot load this file", {textX, y}, {nameSize, kError}, clip);
        y += nameM.descent + 8;
        for (const std::string& line : wrap(font, asset.error, infoSize, textW)) {
          y += infoM.ascent;
          font.draw(sheet, line, {textX, y}, {infoSize, kInk}, clip);
          y += infoM.descent + 2;
        }
        font.draw(sheet, name, {textX, nameY}, {nameSize, kInk});
        font.draw(sheet, "failed to load", {textX, infoY}, {infoSize, kError});
      }
    }
    io::writePng(sheet, options.output);
    out << "preview: " << options.output.string() << " (" << count << " files, " << failed.size() << " failed, "
        << sheet.width << "x" << sheet.height << ")\n";
  }

  for (const Asset* a : failed) err << "articula: preview: cannot load '" << a->file.string() << "': " << a->error << '\n';
  if (!failed.empty()) {
    err << "articula: preview: " << failed.size() << " of " << assets.size() << " files failed to load:";
    for (const Asset* a : failed) err << ' ' << a->file.string();
    err << '\n';
    return kNegative;
  }
  return kOk;
}

}  // namespace articula::cli
