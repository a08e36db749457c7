#include "pipeline/frames.hpp"

#include <algorithm>
#include <charconv>

#include "common/error.hpp"
#include "scene/diagnostics.hpp"

namespace articula::pipeline {
namespace {

bool parseInt(std::string_view s, long long& out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::vector<int> parseFrameList(std::string_view spec, int frameCount) {
  std::vector<int> frames;
  auto bad = [&](std::string_view part, const std::string& why) {
    return InputError("--frames '" + std::string(spec) + "': '" + std::string(part) + "' " + why +
                      " (use A-B, A-BxS, N or a comma list; the clip has frames 0-" + std::to_string(frameCount - 1) + ")");
  };
  if (spec.empty()) throw bad(spec, "is empty");
  std::size_t start = 0;
  while (start <= spec.size()) {
    std::size_t comma = spec.find(',', start);
    if (comma == std::string_view::npos) comma = spec.size();
    const std::string_view part = spec.substr(start, comma - start);
    long long a = 0, b = 0, step = 1;
    const std::size_t dash = part.find('-');
    if (dash == std::string_view::npos) {
      if (!parseInt(part, a)) throw bad(part, "is not a frame number");
      b = a;
    } else {
      std::string_view rest = part.substr(dash + 1);
      const std::size_t x = rest.find('x');
      if (x != std::string_view::npos) {
        if (!parseInt(rest.substr(x + 1), step) || step < 1) throw bad(part, "has a bad step (a whole number >= 1)");
        rest = rest.substr(0, x);
      }
      if (!parseInt(part.substr(0, dash), a) || !parseInt(rest, b)) throw bad(part, "is not a range A-B");
      if (b < a) throw bad(part, "ends before it starts");
    }
    if (a < 0 || b >= frameCount) throw bad(part, "is outside the clip");
    // b - f < step, not f + step > b: a step near the largest number must not overflow.
    for (long long f = a;; f += step) {
      frames.push_back(static_cast<int>(f));
      if (b - f < step) break;
    }
    start = comma + 1;
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

OutputPattern::OutputPattern(std::string pattern) : pattern_(std::move(pattern)) {
  auto bad = [&](const std::string& why) {
    return InputError("output pattern '" + pattern_ + "' " + why +
                      " (use a run of '#' or %04d for the frame number, e.g. out/frame_####.png)");
  };
  const std::size_t hash = pattern_.find('#');
  const std::size_t percent = pattern_.find('%');
  if (hash != std::string::npos && percent != std::string::npos) throw bad("has both '#' and '%'");
  if (hash != std::string::npos) {
    std::size_t end = hash;
    while (end < pattern_.size() && pattern_[end] == '#') ++end;
    if (pattern_.find('#', end) != std::string::npos) throw bad("has more than one run of '#'");
    prefix_ = pattern_.substr(0, hash);
    field_ = pattern_.substr(hash, end - hash);
    suffix_ = pattern_.substr(end);
    width_ = static_cast<int>(end - hash);
  } else if (percent != std::string::npos) {
    std::size_t i = percent + 1;
    std::size_t digitsStart = i;
    while (i < pattern_.size() && pattern_[i] >= '0' && pattern_[i] <= '9') ++i;
    if (i >= pattern_.size() || pattern_[i] != 'd') throw bad("has a '%' that is not %d or %0Nd");
    long long w = 0;
    if (i > digitsStart && (!parseInt(std::string_view(pattern_).substr(digitsStart, i - digitsStart), w) || w > 12))
      throw bad("has a field width over 12");
    if (pattern_.find('%', i) != std::string::npos) throw bad("has more than one '%' field");
    prefix_ = pattern_.substr(0, percent);
    field_ = pattern_.substr(percent, i + 1 - percent);
    suffix_ = pattern_.substr(i + 1);
    width_ = static_cast<int>(w);
  } else {
    throw bad("has no frame-number field");
  }
  if (width_ > 12) throw bad("has a field wider than 12 digits");
  if (suffix_.find('/') != std::string::npos) throw bad("has the frame number in a folder name");
  if (prefix_.empty() && suffix_.empty()) throw bad("is only a frame number");
}

std::string OutputPattern::path(int frame) const {
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < width_) number.insert(0, static_cast<std::size_t>(width_) - number.size(), '0');
  return prefix_ + number + suffix_;
}

OutputPattern OutputPattern::beside(std::string_view tail) const {
  const std::size_t dot = suffix_.rfind('.');
  return OutputPattern(prefix_ + field_ + suffix_.substr(0, dot) + std::string(tail));
}

render::PassSet parsePassList(std::string_view spec) {
  std::vector<std::string_view> names;
  for (const render::Pass pass : render::kAllPasses) names.push_back(render::name(pass));
  const auto list = [&] { return scene::nameList(names, " or "); };
  render::PassSet passes;
  std::size_t start = 0;
  while (start <= spec.size()) {
    std::size_t comma = spec.find(',', start);
    if (comma == std::string_view::npos) comma = spec.size();
    const std::string_view part = spec.substr(start, comma - start);
    if (part.empty())
      throw InputError("--pass '" + std::string(spec) + "': an empty pass name (use " + list() +
                       ", separated by commas)");
    const std::optional<render::Pass> pass = render::passNamed(part);
    if (!pass) {
      const std::string suggestion = scene::didYouMean(part, names);
      throw InputError("--pass '" + std::string(spec) + "': unknown pass " + scene::quote(part) +
                       (suggestion.empty() ? " (use " + list() + ")" : suggestion));
    }
    passes.add(*pass);
    start = comma + 1;
  }
  return passes;
}

Shard parseShard(std::string_view spec) {
  const std::size_t slash = spec.find('/');
  long long k = 0, n = 0;
  if (slash == std::string_view::npos || !parseInt(spec.substr(0, slash), k) || !parseInt(spec.substr(slash + 1), n) ||
      n < 1 || k < 0 || k >= n || n > kMaxShards)
    throw InputError("--shard '" + std::string(spec) + "' is not K/N with 0 <= K < N (e.g. 0/4 is the first of four)");
  return {static_cast<int>(k), static_cast<int>(n)};
}

Shard shardFromEnvironment(const char* (*getenv)(const char*), int count) {
  auto number = [&](const char* name, long long& out) {
    const char* v = getenv(name);
    if (!v) return false;
    if (!parseInt(v, out)) throw InputError(std::string("--shard-from-env: ") + name + "='" + v + "' is not a whole number");
    return true;
  };
  long long id = 0, n = 0, lo = 0, hi = 0;
  if (number("SLURM_ARRAY_TASK_ID", id)) {
    if (number("SLURM_ARRAY_TASK_MIN", lo) && number("SLURM_ARRAY_TASK_MAX", hi)) {
      if (lo < 0 || hi < lo || hi - lo >= kMaxShards)
        throw InputError("--shard-from-env: SLURM_ARRAY_TASK_MIN=" + std::to_string(lo) + " and SLURM_ARRAY_TASK_MAX=" +
                         std::to_string(hi) + " are not an array of 1 to " + std::to_string(kMaxShards) + " tasks");
      n = hi - lo + 1;
      id -= lo;
    } else if (!number("SLURM_ARRAY_TASK_COUNT", n)) {
      throw InputError("--shard-from-env: SLURM_ARRAY_TASK_ID is set but neither SLURM_ARRAY_TASK_COUNT nor "
                       "SLURM_ARRAY_TASK_MIN/MAX (is this a job array, sbatch --array=0-N?)");
    }
  } else if (number("JOB_COMPLETION_INDEX", id)) {
    if (count < 1)
      throw InputError("--shard-from-env: JOB_COMPLETION_INDEX is set; give the number of shards with --shard-count "
                       "(the Job's completions)");
    n = count;
  } else {
    throw InputError("--shard-from-env: neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set");
  }
  if (count > 0 && n != count)
    throw InputError("--shard-from-env: the environment says " + std::to_string(n) + " shards, --shard-count " +
                     std::to_string(count));
  if (n < 1 || n > kMaxShards)
    throw InputError("--shard-from-env: " + std::to_string(n) + " shards is out of range (1 to " +
                     std::to_string(kMaxShards) + ")");
  if (id < 0 || id >= n)
    throw InputError("--shard-from-env: shard " + std::to_string(id) + " of " + std::to_string(n) + " is out of range");
  return {static_cast<int>(id), static_cast<int>(n)};
}

std::vector<int> shardFrames(const std::vector<int>& frames, const Shard& shard) {
  const auto size = static_cast<long long>(frames.size());
  const auto begin = static_cast<std::size_t>(size * shard.index / shard.count);
  const auto end = static_cast<std::size_t>(size * (shard.index + 1) / shard.count);
  return {frames.begin() + static_cast<std::ptrdiff_t>(begin), frames.begin() + static_cast<std::ptrdiff_t>(end)};
}

void parseSize(std::string_view spec, int& width, int& height) {
  const std::size_t x = spec.find('x');
  long long w = 0, h = 0;
  if (x == std::string_view::npos || !parseInt(spec.substr(0, x), w) || !parseInt(spec.substr(x + 1), h))
    throw InputError("--size '" + std::string(spec) + "' is not WIDTHxHEIGHT (e.g. 1280x720)");
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw InputError("--size '" + std::string(spec) + "' is outside 1x1 to " + std::to_string(kMaxImageSide) + "x" +
                     std::to_string(kMaxImageSide) + " pixels (the limit of one off-screen frame)");
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

}  // namespace articula::pipeline
