// `articula curves`: every animated channel plotted against time, in the scene's units, keys
// marked; the lecture's key-framing figures for a real scene.
#include <cmath>
#include <numbers>
#include <ostream>

#include "canvas/chart.hpp"
#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "io/output_file.hpp"
#include "io/png.hpp"
#include "pipeline/readings.hpp"
#include "scene/scene.hpp"

namespace articula::cli {

int curvesCommand(const CurvesOptions& options, std::ostream& out, std::ostream& err) {
  (void)err;
  const scene::Scene s = scene::loadScene(options.scene, loadOptions(options.input));
  io::InputFiles inputs;
  inputs.add(options.scene);
  inputs.refuse(options.output, "-o");
  const scene::Scene::FileUnit angle = s.unitOf({.kind = scene::ChannelTarget::Kind::RootAngle});
  const double t0 = 0.0;
  const double t1 = std::max(s.timing.duration, 1.0 / s.timing.fps);
  // Four samples a frame show every wiggle a render could show.
  const int samples = std::clamp(static_cast<int>(std::ceil((t1 - t0) * s.timing.fps * 4)) + 1, 200, 20000);

  std::vector<canvas::Series> series;
  for (std::size_t track = 0; track < s.channels.size(); ++track) {
    const scene::AnimatedChannel& c = s.channels[track];
    const animation::Channel& channel = s.clip.tracks()[track].channel;
    canvas::Series line;
    line.name = c.name;
    const scene::Scene::FileUnit unit = s.unitOf(c.target);
    line.unit = unit.name;
    for (int i = 0; i < samples; ++i) {
      const double t = t0 + (t1 - t0) * i / (samples - 1);
      line.t.push_back(t);
      line.v.push_back(channel.sample(t) * unit.perInternal);
    }
    for (const animation::Key& k : channel.spec().keys) {
      line.keyT.push_back(k.t);
      line.keyV.push_back(std::clamp(k.v, channel.spec().clamp ? channel.spec().clamp->first : k.v,
                                     channel.spec().clamp ? channel.spec().clamp->second : k.v) * unit.perInternal);
    }
    series.push_back(std::move(line));
  }
  // A mimic joint is no channel of its own: it is drawn following its source, as it renders.
  std::vector<double> q(static_cast<std::size_t>(s.figure.dof()));
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  for (int j = 0; j < s.figure.dof(); ++j) {
    const auto& mimic = s.figure.mimic(j);
    if (!mimic) continue;
    canvas::Series line;
    line.name = s.figure.jointName(j) + " (mimic of " + s.figure.jointName(mimic->link) + ")";
    const scene::Scene::FileUnit unit = s.unitOf({.kind = scene::ChannelTarget::Kind::Joint, .index = j});
    line.unit = unit.name;
    for (int i = 0; i < samples; ++i) {
      const double t = t0 + (t1 - t0) * i / (samples - 1);
      s.sample(t, q, X_WR);
      line.t.push_back(t);
      line.v.push_back(q[static_cast<std::size_t>(j)] * unit.perInternal);
    }
    series.push_back(std::move(line));
  }
  if (s.rootRotation) {
    const char* names[] = {"root.rotation.psi_x", "root.rotation.theta_y", "root.rotation.phi_z"};
    for (int a = 0; a < 3; ++a) {
      canvas::Series line;
      line.name = names[a];
      line.unit = angle.name;
      for (int i = 0; i < samples; ++i) {
        const double t = t0 + (t1 - t0) * i / (samples - 1);
        line.t.push_back(t);
        line.v.push_back(pipeline::rootAnglesAt(s, t)[a] * angle.perInternal);
      }
      series.push_back(std::move(line));
    }
  }
  canvas::ChartOptions chart;
  chart.width = options.width;
  chart.height = options.height;
  chart.title = s.file.filename().string() + " — " + std::to_string(s.channels.size()) + " channels, " +
                std::to_string(s.frameCount()) + " frames at " + std::to_string(static_cast<int>(std::lround(s.timing.fps))) + " fps";
  chart.t0 = t0;
  chart.t1 = t1;
  chart.fps = s.timing.fps;
  chart.frames = s.frameCount();
  const image::Image image = canvas::drawChart(series, chart);
  io::writePng(image, options.output);
  out << "articula: wrote " << options.output.string() << " (" << series.size()
      << " curves; " << canvas::layoutChart(series, chart).header << ")\n";
  return kOk;
}

}  // namespace articula::cli
