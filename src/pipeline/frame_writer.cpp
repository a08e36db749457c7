#include "pipeline/frame_writer.hpp"

#include <charconv>
#include <cmath>
#include <span>
#include <iomanip>
#include <sstream>

#include "image/passes.hpp"
#include "io/exr.hpp"
#include "io/output_file.hpp"
#include "pipeline/render_stamp.hpp"

namespace articula::pipeline {
namespace {

// The shortest text without an exponent that reads back as the same double: 0.0001, not 1e-04.
std::string shortest(double value) {
  char buffer[400];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

io::PngOptions withText(io::PngOptions png, std::vector<std::pair<std::string, std::string>> text) {
  png.text = std::move(text);
  return png;
}

}  // namespace

FrameWriter::FrameWriter(const scene::Scene& scene, FrameOutputs outputs, io::PngOptions png, std::string stamp,
                         int width, int height, std::string camera)
    : outputs_(std::move(outputs)),
      sidecar_(scene, outputs_, width, height, stamp, std::move(camera)),
      stamp_(std::move(stamp)) {
  const double scale = outputs_.settings().depthScale;
  color_ = withText(png, {{kStampKeyword, stamp_}});
  png.alpha = false;
  depth_ = withText(png, {{kStampKeyword, stamp_},
                          {kPassKeyword, "depth"},
                          {kDepthKindKeyword, "planar"},
                          {kDepthScaleKeyword, shortest(scale)},
                          {"Description", "planar depth (along the camera's view axis), " + shortest(scale) +
                                              " m per unit, 0 = nothing drawn"}});
  ids_ = withText(png, {{kStampKeyword, stamp_},
                        {kPassKeyword, "ids"},
                        {"Description", "link ids: link i of the figure is i + 1, 0 = nothing drawn; the sidecar "
                                        "JSON names the links"}});
  normals_ = withText(png, {{kStampKeyword, stamp_},
                            {kPassKeyword, "normals"},
                            {"Description", "camera-space unit normals n, OpenCV axes (x right, y down, z forward), "
                                            "round((n + 1) / 2 * 65535) per channel, 0 = nothing drawn"}});
}

void FrameWriter::write(const RenderedFrame& frame) {
  // Scratch for the quantised depth, per thread: no frame-sized allocation per frame.
  thread_local image::Image16 depth16;
  for (const FrameFile& file : outputs_.files(frame.frame)) {
    switch (file.kind) {
      case FileKind::Sidecar: {
        const std::string text = sidecar_.json(frame);
        io::writeOutputFile(file.path, std::as_bytes(std::span(text)),
                            {.subsystem = "json", .sync = color_.sync, .failAfterBytesForTesting = std::nullopt});
        break;
      }
      case FileKind::Depth:
        if (outputs_.settings().depthFormat == DepthFormat::Exr) {
          io::ExrOptions exr;
          exr.attributes = {{kStampKeyword, stamp_},
                            {kPassKeyword, "depth"},
                            {kDepthKindKeyword, "planar"},
                            {kDepthScaleKeyword, "1"}};
          exr.sync = color_.sync;
          io::writeExrDepth(frame.images.depth, file.path, exr);
        } else {
          const image::DepthQuantization q =
              image::quantizeDepth(frame.images.depth, outputs_.settings().depthScale, depth16);
          if (q.saturated > 0) {
            std::lock_guard lock(mutex_);
            ++saturation_.frames;
            saturation_.maxDepth = std::max(saturation_.maxDepth, q.maxDepth);
          }
          io::writePng16(depth16, file.path, depth_);
        }
        break;
      case FileKind::Ids:
        io::writePng16(frame.images.ids, file.path, ids_);
        break;
      case FileKind::Normals:
        io::writePng16(frame.images.normals, file.path, normals_);
        break;
      case FileKind::Color:
        io::writePng(frame.images.color, file.path, color_);
        break;
    }
  }
}

DepthSaturation FrameWriter::saturation() const {
  std::lock_guard lock(mutex_);
  return saturation_;
}

std::string depthSaturationWarning(const DepthSaturation& saturation, double depthScale) {
  // The scale that holds the largest depth, rounded up to two significant digits: digits * 10^e.
  const double needed = saturation.maxDepth / image::kMax16;
  const int e = static_cast<int>(std::floor(std::log10(needed))) - 1;
  const double digits = std::ceil(needed / std::pow(10.0, e) * (1 - 1e-12));
  std::ostringstream suggested;
  suggested << std::fixed << std::setprecision(std::max(0, -e)) << digits * std::pow(10.0, e);
  std::ostringstream out;
  out.precision(6);
  out << "depth up to " << saturation.maxDepth << " m does not fit the 16-bit depth PNGs at --depth-scale "
      << shortest(depthScale) << " (at most " << depthScale * image::kMax16 << " m): " << saturation.frames
      << (saturation.frames == 1 ? " frame has" : " frames have") << " pixels saturated at " << image::kMax16
      << "; --depth-scale " << suggested.str() << " would hold it";
  return out.str();
}

}  // namespace articula::pipeline
