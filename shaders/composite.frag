// The resolved multisampled figure layer (premultiplied: colour times coverage, alpha the
// coverage) over the single-sample ground and background, blended GL_ONE, GL_ONE_MINUS_SRC_ALPHA.
uniform sampler2D uFigure;
out vec4 fragColor;
void main() { fragColor = texelFetch(uFigure, ivec2(gl_FragCoord.xy), 0); }
