in vec2 vUv;
uniform vec3 uBackgroundBottom;  // sRGB
uniform vec3 uBackgroundTop;
out vec4 fragColor;
void main() { fragColor = vec4(backgroundColor(uBackgroundBottom, uBackgroundTop, vUv.y), 1.0); }
