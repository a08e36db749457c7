#pragma once
// Which frames a render makes and where they go: frame lists, output patterns, shards of a list
// and the image size, each read from the text a user gives (the CLI passes its arguments here).
// Pure functions; errors are articula::InputError with a message that names the bad value.
#include <string>
#include <string_view>
#include <vector>

#include "render/passes.hpp"

namespace articula::pipeline {

// "A-B" (inclusive), "A-BxS" (every S-th from A), "N", and comma lists of these, e.g. "0-10,20,30-40x5".
// Frames are returned sorted and without duplicates; each must be < frameCount.
std::vector<int> parseFrameList(std::string_view spec, int frameCount);

// An output pattern with one frame-number field: a run of '#' (zero-padded to its length) or a
// printf-style %d / %0Nd. Throws InputError when there is no field or more than one.
class OutputPattern {
 public:
  explicit OutputPattern(std::string pattern);
  std::string path(int frame) const;
  const std::string& text() const { return pattern_; }

  // The pattern of a file beside each frame: the file name's extension (from its last '.' after
  // the frame number; none when there is no '.' there) replaced by `tail`:
  // out/frame_####.png with ".depth.png" gives out/frame_####.depth.png, out/frame_#### gives
  // out/frame_####.depth.png too.
  OutputPattern beside(std::string_view tail) const;

 private:
  std::string pattern_;
  std::string prefix_, field_, suffix_;  // field_: the frame number's field as written ("####")
  int width_ = 0;
};

// One process's share of a frame list: shard K of N takes the K-th of N contiguous chunks, as
// even as they can be (sizes differ by at most one frame). Contiguous, not interleaved, so that
// each process writes one unbroken piece of the clip, which can be checked or encoded on its own.
// The most shards a render is split into (--shard, --shard-from-env): more than any cluster's
// job array, and every shard index fits an int.
inline constexpr long long kMaxShards = 1000000;

struct Shard {
  int index = 0;  // K, 0-based
  int count = 1;  // N
};
// "K/N" with 0 <= K < N.
Shard parseShard(std::string_view spec);
// From SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT (or SLURM_ARRAY_TASK_MIN/MAX), else
// Kubernetes' JOB_COMPLETION_INDEX with count (required then). getenv is passed in for tests.
Shard shardFromEnvironment(const char* (*getenv)(const char*), int count);
std::vector<int> shardFrames(const std::vector<int>& frames, const Shard& shard);

// "color,depth,ids,normals": render pass names (render::name) separated by commas, in any order,
// at least one; a name given twice counts once. An unknown name is an InputError that suggests
// the closest pass.
render::PassSet parsePassList(std::string_view spec);

// "WxH" with 1 <= W, H <= kMaxImageSide (checked before anything is allocated).
constexpr int kMaxImageSide = 8192;
void parseSize(std::string_view spec, int& width, int& height);

}  // namespace articula::pipeline
