// Shared by every stage (render prepends "#version 330 core" and then this file).
// Colour: lighting happens in linear RGB; the framebuffers hold sRGB-encoded RGBA8, written by the
// shaders themselves (no GL_FRAMEBUFFER_SRGB), so what glReadPixels returns is what a PNG stores.

// A soft shoulder above 0.8 instead of a hard clip, so that highlights do not flatten.
vec3 toneMap(vec3 c) {
  vec3 over = max(c - 0.8, 0.0);
  return min(c, vec3(0.8)) + 0.2 * (1.0 - exp(-over / 0.2));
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
