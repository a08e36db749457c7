// The figure: meshes on links, lit. Also the unlit-ish frame triads (uUnlit = 1). Compiled with
// MATERIAL 1 for parts with a texture, vertex colours or glTF factors (attributes 2 and 3).
layout(location = 0) in vec3 aPosition;  // mesh frame
layout(location = 1) in vec3 aNormal;
#if MATERIAL
layout(location = 2) in vec2 aUv;     // t = 0 at the image's top row
layout(location = 3) in vec3 aColor;  // linear RGB, white where the file has none
out vec2 vUv;
out vec3 vColor;
#endif

uniform mat4 uModel;         // X_WM: mesh to world (may scale)
uniform mat3 uNormalMatrix;  // inverse transpose of X_WM's linear part
uniform mat4 uViewProjection;

out vec3 vPosition;  // world
out vec3 vNormal;    // world, not normalised

void main() {
  vec4 p = uModel * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = uNormalMatrix * aNormal;
#if MATERIAL
  vUv = aUv;
  vColor = aColor;
#endif
  gl_Position = uViewProjection * p;
}
