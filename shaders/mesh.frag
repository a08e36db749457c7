// Compiled twice: UNLIT 0 for the figure, UNLIT 1 for the axis triads (flat colour with a hint of
// shading, so that they read clearly over anything); and MATERIAL 1 (with UNLIT 0) for the
// figure's parts that have a texture, vertex colours or glTF metallic-roughness factors, apart so
// that every other part is drawn by exactly the code it always was. LATE_DEPTH_TEST 1 on llvmpipe
// with MSAA (below).
in vec3 vPosition;
in vec3 vNormal;
#if MATERIAL
in vec2 vUv;
in vec3 vColor;
uniform sampler2D uBaseColorTexture;  // sRGB texels, read as linear; a white texel if none
uniform float uShininess;             // from roughness
uniform float uMetallic;
#endif

uniform vec3 uBaseColor;  // linear RGB

out vec4 fragColor;

#if LATE_DEPTH_TEST
// A store that never happens (uNeverTrue stays false: nothing sets it) into a buffer that is never
// bound: a shader that can write memory has its depth tested after it runs, not before. On
// llvmpipe with multisampling that is faster: with the early test it shades both 8-pixel halves
// of every 4x4 block that a triangle touches, covered or not, and with the late one it skips a
// half that no sample of the triangle covers, which on the figure's small triangles is often. The
// depth test is per sample either way, so the pixels come out the same bytes.
buffer NeverWritten { uint neverWritten; };
uniform bool uNeverTrue;
#endif

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;  // open meshes: light the inside as a surface too
#if UNLIT
  vec3 color = uBaseColor * (0.65 + 0.35 * max(dot(n, viewVector(vPosition)), 0.0));
#elif MATERIAL
  vec3 albedo = uBaseColor * vColor * texture(uBaseColorTexture, vUv).rgb;
  vec3 color = shadeMetal(albedo, n, vPosition, uShininess, uMetallic);
#else
  vec3 color = shade(uBaseColor, n, vPosition, 48.0, 0.04);
#endif
  fragColor = vec4(linearToSrgb(toneMap(color)), 1.0);
#if LATE_DEPTH_TEST
  if (uNeverTrue) neverWritten = 1u;
#endif
}
