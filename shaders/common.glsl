// Shared by every stage (render prepends "#version 330 core" and then this file).
// Colour: lighting happens in linear RGB; the framebuffers hold sRGB-encoded RGBA8, written by the
// shaders themselves (no GL_FRAMEBUFFER_SRGB), so what glReadPixels returns is what a PNG stores.

// Linear light below 0.5 (the shaded and mid tones keep their values), and above it a Reinhard
// shoulder with slope 1 at the knee that approaches 1 without reaching it: a white surface in the
// key light (radiance about 1.9) comes out at 0.87 with its shading visible instead of clipped.
// image::toneMap (C++) is the same curve, for colours computed on the CPU.
vec3 toneMap(vec3 c) {
  vec3 over = max(c - 0.5, 0.0);
  return min(c, vec3(0.5)) + over / (1.0 + 2.0 * over);
}

// The exact sRGB transfer function (IEC 61966-2-1).
vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 low = 12.92 * c;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}

// The background: a vertical gradient in display (sRGB) space; y is 0 at the bottom, 1 at the top.
vec3 backgroundColor(vec3 bottom, vec3 top, float y) {
  return mix(bottom, top, smoothstep(0.0, 1.0, y));
}
