#pragma once
// What is computed from the render passes besides colour (render::Pass) once they are read back:
// depth quantised to 16 bits, the box each id covers, and 8-bit pictures of depth, ids and
// normals for people to look at (`articula visualize`). Pure functions, no GL, no files.
#include <cstddef>
#include <optional>
#include <vector>

#include "image/image.hpp"
#include "image/raster.hpp"

namespace articula::image {

// The largest value a 16-bit sample holds.
inline constexpr int kMax16 = 65535;

struct DepthQuantization {
  std::size_t saturated = 0;  // drawn pixels deeper than 65535 units, stored as 65535
  double maxDepth = 0;        // metres: the deepest drawn pixel, saturated or not (0: none drawn)
};

// The 16-bit depth image of `depth` (metres, 0 = nothing drawn) at metresPerUnit (> 0): each drawn
// pixel becomes round(depth / metresPerUnit), at least 1 (so that it never reads as nothing) and
// at most 65535 (saturated); 0 stays 0. `out` is resized (its storage reused). Returns how many
// pixels saturated and the largest depth.
DepthQuantization quantizeDepth(const DepthImage& depth, double metresPerUnit, Image16& out);

// Pixels (x0, y0) to (x1, y1), both corners included: x right, y down, (0, 0) the top-left pixel.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool operator==(const PixelBox&) const = default;
};

// For each id 1..count of a 1-channel id image, the smallest box holding every pixel of that id
// (element id - 1), or nothing when no pixel has it. Ids above count are ignored.
std::vector<std::optional<PixelBox>> idBoxes(const Image16& ids, int count);

// Pictures for people (opaque RGBA8):
// depth (1 channel, any unit; 0 = nothing drawn): the nearest drawn pixel white, the farthest
// dark grey (40), linear in between; nothing drawn black.
Image visualizeDepth(const Raster<float>& depth);
Image visualizeDepth(const Image16& depth);
// ids (1 channel): each id its own saturated colour, neighbouring ids far apart in hue (steps of
// the golden ratio around the colour wheel); 0 black.
Image visualizeIds(const Image16& ids);
// normals (3 channels, 16-bit): the top 8 bits of each channel, as they are stored.
Image visualizeNormals(const Image16& normals);

}  // namespace articula::image
