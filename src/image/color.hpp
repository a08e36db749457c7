#pragma once
// Colour's one home: the sRGB transfer functions (IEC 61966-2-1) between the display-referred
// values people write and files store (sRGB) and the linear light that lighting works in, and the
// renderer's tone curve. Used by the renderer, the mesh loader and the scene reader alike.

namespace articula::image {

// sRGB-encoded value in [0, 1] to linear light (inputs outside [0, 1] are clamped first).
float srgbToLinear(float encoded);
double srgbToLinear(double encoded);

// Linear light to the sRGB-encoded value in [0, 1] (inputs outside [0, 1] are clamped first).
float linearToSrgb(float linear);

// The renderer's tone curve on linear values (the same as shaders/common.glsl): the identity up
// to 0.8, then a soft shoulder towards 1.
float toneMap(float linear);

}  // namespace articula::image
