#pragma once
// Colour's one home: the sRGB transfer functions (IEC 61966-2-1) between the display-referred
// values people write and files store (sRGB) and the linear light that lighting works in, and the
// renderer's tone curve, and the palette of link colours. Used by the renderer, the mesh loader
// and the scene reader alike.
#include <Eigen/Core>

namespace articula::image {

// sRGB-encoded value in [0, 1] to linear light (inputs outside [0, 1] are clamped first).
float srgbToLinear(float encoded);
double srgbToLinear(double encoded);

// Linear light to the sRGB-encoded value in [0, 1] (inputs outside [0, 1] are clamped first).
float linearToSrgb(float linear);

// The renderer's tone curve on linear values (the same as shaders/common.glsl): the identity up
// to kToneKnee, then a Reinhard shoulder (slope 1 at the knee) that approaches 1.
inline constexpr float kToneKnee = 0.5f;
float toneMap(float linear);

// An 8-bit sRGB colour (each channel 0..255) as linear RGB in [0, 1].
Eigen::Vector3f linearFromSrgb8(int red, int green, int blue);

// A pleasant palette of distinguishable, muted colours (linear RGB); cycles through 8 colours, so
// any index, negative too, has one.
Eigen::Vector3f paletteColor(int index);

}  // namespace articula::image
