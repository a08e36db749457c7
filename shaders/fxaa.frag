// Fast approximate anti-aliasing over the single-sample sRGB image (after Lottes' FXAA, in its
// small "console" form): find the local edge direction from the diagonal neighbours' luma, blend
// along it, and keep the wider blend only if it stays within the neighbourhood's luma range.
in vec2 vUv;
uniform sampler2D uScene;  // bilinear (the blend taps), exact texels (the neighbourhood); sRGB-encoded RGBA (premultiplied where transparent)
uniform vec2 uTexel;       // 1 / size
out vec4 fragColor;

float luma(vec4 c) { return dot(c.rgb, vec3(0.299, 0.587, 0.114)); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(uScene, 0) - 1;
  vec4 m = texelFetch(uScene, p, 0);
  float lm = luma(m);
  float lnw = luma(texelFetch(uScene, clamp(p + ivec2(-1, 1), ivec2(0), last), 0));
  float lne = luma(texelFetch(uScene, clamp(p + ivec2(1, 1), ivec2(0), last), 0));
  float lsw = luma(texelFetch(uScene, clamp(p + ivec2(-1, -1), ivec2(0), last), 0));
  float lse = luma(texelFetch(uScene, clamp(p + ivec2(1, -1), ivec2(0), last), 0));
  float lmin = min(lm, min(min(lnw, lne), min(lsw, lse)));
  float lmax = max(lm, max(max(lnw, lne), max(lsw, lse)));
  if (lmax - lmin < max(0.04, 0.12 * lmax)) {  // no visible edge: leave the pixel alone
    fragColor = m;
    return;
  }
  vec2 dir = vec2(-((lnw + lne) - (lsw + lse)), (lnw + lsw) - (lne + lse));
  float reduce = max(0.25 * (lnw + lne + lsw + lse) / 8.0, 1.0 / 128.0);
  dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), vec2(-8.0), vec2(8.0)) * uTexel;
  vec4 near = 0.5 * (texture(uScene, vUv - dir / 6.0) + texture(uScene, vUv + dir / 6.0));
  vec4 far = 0.5 * near + 0.25 * (texture(uScene, vUv - 0.5 * dir) + texture(uScene, vUv + 0.5 * dir));
  float lfar = luma(far);
  fragColor = (lfar < lmin || lfar > lmax) ? near : far;
}
