// Compiled twice: UNLIT 0 for the figure, UNLIT 1 for the axis triads (flat colour with a hint of
// shading, so that they read clearly over anything).
in vec3 vPosition;
in vec3 vNormal;

uniform vec3 uBaseColor;  // linear RGB

out vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;  // open meshes: light the inside as a surface too
#if UNLIT
  vec3 color = uBaseColor * (0.65 + 0.35 * max(dot(n, viewVector(vPosition)), 0.0));
#else
  vec3 color = shade(uBaseColor, n, vPosition, 48.0, 0.04);
#endif
  fragColor = vec4(linearToSrgb(toneMap(color)), 1.0);
}
