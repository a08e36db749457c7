// The multisampled figure layer (premultiplied: colour times coverage, alpha the coverage) over
// the single-sample ground and background, blended GL_ONE, GL_ONE_MINUS_SRC_ALPHA. Its samples
// are averaged here, as a resolve blit would (the same bytes on llvmpipe), without the blit's
// pass through a texture of its own.
uniform sampler2DMS uFigure;
uniform int uSamples;
out vec4 fragColor;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < uSamples; ++i) sum += texelFetch(uFigure, p, i);
  fragColor = sum / float(uSamples);
}
