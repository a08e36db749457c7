#include "scene/joint_sweep.hpp"

#include <algorithm>
#include <numbers>
#include <utility>
#include <vector>

namespace articula::scene {

void setJointSweep(Scene& scene) {
  const kinematics::Figure& figure = scene.figure;
  std::vector<animation::Clip::Track> tracks;
  std::vector<AnimatedChannel> channels;
  std::vector<double> shotStarts;
  double start = 0.0;
  for (const int j : figure.independentJoints()) {
    const int link = figure.linkOfJoint(j);
    const auto& limits = figure.limits(link);
    const kinematics::JointTraits traits = kinematics::jointTraits(figure.joint(link).type);
    animation::ChannelSpec spec;
    spec.interpolation = animation::Interpolation::Monotone;
    const double h = kSweepSecondsPerJoint;
    const ChannelTarget target{ChannelTarget::Kind::Joint, j};
    if (limits) {
      const double rest = std::clamp(0.0, limits->lower, limits->upper);
      if (!(limits->lower < limits->upper)) {
        // No range to sweep, but the rest value may not be 0: held there by a constant channel.
        if (rest != 0.0) {
          spec.keys = {{.t = 0.0, .v = rest}};
          tracks.push_back({scene.clipTarget(target), animation::Channel(std::move(spec))});
          channels.push_back({target, figure.jointName(j)});
        }
        continue;
      }
      spec.keys = {{.t = start, .v = rest},
                   {.t = start + 0.25 * h, .v = limits->upper},
                   {.t = start + 0.75 * h, .v = limits->lower},
                   {.t = start + h, .v = rest}};
      spec.clamp = std::make_pair(limits->lower, limits->upper);
    } else if (traits.rotates) {
      constexpr double kTurn = 2.0 * std::numbers::pi;
      spec.keys = {{.t = start, .v = 0.0}, {.t = start + 0.5 * h, .v = 0.5 * kTurn},
                   {.t = start + h, .v = kTurn}};
    } else {
      continue;  // a prismatic joint without limits has no range to show
    }
    tracks.push_back({scene.clipTarget(target), animation::Channel(std::move(spec))});
    channels.push_back({target, figure.jointName(j)});
    if (start > 0) shotStarts.push_back(start);
    start += h;
  }
  scene.clip = animation::Clip(std::move(tracks));
  scene.channels = std::move(channels);
  scene.shotStarts = std::move(shotStarts);
  scene.rootRotation.reset();
  scene.timing = animation::Timing{.fps = 30.0, .duration = start, .start = 0.0, .loop = true};
}

}  // namespace articula::scene
