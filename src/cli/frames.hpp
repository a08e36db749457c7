#pragma once
// Parsing the render command's frame selections and output patterns. Pure functions; errors are
// articula::InputError with a message that names the bad value.
#include <string>
#include <string_view>
#include <vector>

namespace articula::cli {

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

 private:
  std::string pattern_;
  std::string prefix_, suffix_;
  int width_ = 0;
};

// "WxH" with 1 <= W, H <= kMaxImageSide (checked before anything is allocated).
constexpr int kMaxImageSide = 8192;
void parseSize(std::string_view spec, int& width, int& height);

}  // namespace articula::cli
