// The ground is flat and matte, so its lighting is the same everywhere but for the key light's
// shadow: the renderer passes the four final (tone-mapped, sRGB) colours of bare ground and grid
// line, lit and in shadow, and this only mixes them. Compiled with SHADOWS 1 for the rectangle
// where the figure's shadow can fall, SHADOWS 0 for the rest.
in vec3 vPosition;

uniform vec3 uGround;          // centre of the ground (x, y) and its height z: the fades are radial
uniform vec3 uGroundLit;       // sRGB: bare ground in the key light
uniform vec3 uGroundShadowed;  // ... in the key light's shadow
uniform vec3 uLineLit;         // ... a grid line in the key light
uniform vec3 uLineShadowed;    // ... and in the shadow
uniform float uGridStep;       // metres between minor lines; every fifth line is a major one
uniform vec2 uGridFade;        // radial distances where the grid starts and ends fading out
uniform vec2 uGroundFade;      // radial distances where the ground starts and ends fading out
uniform vec3 uBackgroundBottom;  // sRGB, as in background.frag
uniform vec3 uBackgroundTop;
uniform vec2 uViewportSize;

out vec4 fragColor;

// Coverage of grid lines `widthPixels` wide at coordinate g (in cells), anti-aliased with the
// screen-space derivative, and faded out where cells get too small to show without moire.
float gridLines(vec2 g, float widthPixels) {
  vec2 w = fwidth(g);
  vec2 d = abs(fract(g - 0.5) - 0.5) / max(w, vec2(1e-6));
  vec2 line = 1.0 - clamp(d - 0.5 * widthPixels + 0.5, 0.0, 1.0);
  float lod = 1.0 - smoothstep(0.08, 0.3, max(w.x, w.y));
  return max(line.x, line.y) * lod;
}

void main() {
  float r = length(vPosition.xy - uGround.xy);
  float grid = max(0.55 * gridLines(vPosition.xy / uGridStep, 1.0),
                   gridLines(vPosition.xy / (5.0 * uGridStep), 1.5));
  grid *= 1.0 - smoothstep(uGridFade.x, uGridFade.y, r);
  float lit = keyVisibility(vPosition, vec3(0.0, 0.0, 1.0));
  vec3 color = mix(mix(uGroundShadowed, uGroundLit, lit), mix(uLineShadowed, uLineLit, lit), grid);
  float fade = smoothstep(uGroundFade.x, uGroundFade.y, r);
#if TRANSPARENT
  fragColor = vec4(color * (1.0 - fade), 1.0 - fade);  // premultiplied, blended over (0, 0, 0, 0)
#else
  vec3 background = backgroundColor(uBackgroundBottom, uBackgroundTop, gl_FragCoord.y / uViewportSize.y);
  fragColor = vec4(mix(color, background, fade), 1.0);
#endif
}
