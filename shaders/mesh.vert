// The figure: meshes on links, lit. Also the unlit-ish frame triads (uUnlit = 1).
layout(location = 0) in vec3 aPosition;  // mesh frame
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;         // X_WM: mesh to world (may scale)
uniform mat3 uNormalMatrix;  // inverse transpose of X_WM's linear part
uniform mat4 uViewProjection;

out vec3 vPosition;  // world
out vec3 vNormal;    // world, not normalised

void main() {
  vec4 p = uModel * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uViewProjection * p;
}
