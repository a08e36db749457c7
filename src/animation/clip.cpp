#include "animation/clip.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>
#include <string>

namespace articula::animation {

Clip::Clip(std::vector<Track> tracks) : tracks_(std::move(tracks)) {
  std::vector<int> targets;
  for (const Track& track : tracks_) {
    if (track.target < 0) {
      throw std::invalid_argument("animation::Clip: negative target " +
                                  std::to_string(track.target));
    }
    targets.push_back(track.target);
    targetCount_ = std::max(targetCount_, track.target + 1);
  }
  std::sort(targets.begin(), targets.end());
  const auto twice = std::adjacent_find(targets.begin(), targets.end());
  if (twice != targets.end()) {
    throw std::invalid_argument("animation::Clip: target " + std::to_string(*twice) +
                                " is driven by more than one channel");
  }
}

double Clip::firstTime() const {
  if (tracks_.empty()) return 0.0;
  double t = std::numeric_limits<double>::infinity();
  for (const Track& track : tracks_) t = std::min(t, track.channel.firstTime());
  return t;
}

double Clip::lastTime() const {
  if (tracks_.empty()) return 0.0;
  double t = -std::numeric_limits<double>::infinity();
  for (const Track& track : tracks_) t = std::max(t, track.channel.lastTime());
  return t;
}

void Clip::sample(double t, std::span<double> out) const {
  assert(out.size() >= static_cast<std::size_t>(targetCount_));
  for (const Track& track : tracks_)
    out[static_cast<std::size_t>(track.target)] = track.channel.sample(t);
}

void Clip::sample(double t, std::span<double> out, std::span<std::size_t> hints) const {
  assert(out.size() >= static_cast<std::size_t>(targetCount_));
  assert(hints.size() == tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Track& track = tracks_[i];
    out[static_cast<std::size_t>(track.target)] = track.channel.sample(t, hints[i]);
  }
}

void Clip::sampleRange(double t, int firstTarget, std::span<double> out) const {
  for (const Track& track : tracks_) {
    const int index = track.target - firstTarget;
    if (index >= 0 && static_cast<std::size_t>(index) < out.size())
      out[static_cast<std::size_t>(index)] = track.channel.sample(t);
  }
}

}  // namespace articula::animation
