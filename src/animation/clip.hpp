#pragma once
// A clip: scalar channels, each driving one numbered target. What a target number means (a joint
// variable index, a root coordinate) is the caller's business; the scene module decides it.
#include <cstddef>
#include <span>
#include <vector>

#include "animation/channel.hpp"

namespace articula::animation {

class Clip {
 public:
  struct Track {
    int target = 0;  // index into the output of sample()
    Channel channel;
  };

  Clip() = default;
  // Throws std::invalid_argument on a negative target or a target driven twice.
  explicit Clip(std::vector<Track> tracks);

  const std::vector<Track>& tracks() const { return tracks_; }
  // 1 + the largest target, 0 for an empty clip: the size sample() needs.
  int targetCount() const { return targetCount_; }
  // The earliest first key and the latest last key over all channels (0 for an empty clip).
  double firstTime() const;
  double lastTime() const;

  // out[target] = channel.sample(t) for every track; entries no track drives are left alone.
  // Preconditions (asserted, not checked in release builds): out.size() >= targetCount().
  void sample(double t, std::span<double> out) const;
  // The same values, faster for sequential times: one hint per track (hints.size() ==
  // tracks().size(), zero-initialised for a start), owned by the caller so that several threads
  // can sample one clip.
  void sample(double t, std::span<double> out, std::span<std::size_t> hints) const;
  // A window of the targets: out[target - firstTarget] = channel.sample(t) for every track whose
  // target lies in [firstTarget, firstTarget + out.size()); other entries are left alone. Lets a
  // caller keep groups of targets (joint variables, a root placement) in separate buffers. It takes
  // no hints (each track finds its segment by bisection): Scene::sample serves frames in any order,
  // one at a time, where a hint would rarely help.
  void sampleRange(double t, int firstTarget, std::span<double> out) const;

 private:
  std::vector<Track> tracks_;
  int targetCount_ = 0;
};

}  // namespace articula::animation
