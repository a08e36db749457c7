// The passes besides colour (passes.frag): the figure's meshes placed as mesh.vert places them,
// with the eye-space position and normal for depth and normals.
layout(location = 0) in vec3 aPosition;  // mesh frame
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;         // X_WM: mesh to world (may scale)
uniform mat3 uNormalMatrix;  // inverse transpose of X_WM's linear part
uniform mat4 uViewProjection;
uniform mat4 uView;          // world to OpenGL eye space (x right, y up, looking down -z)

out vec3 vEyePosition;
out vec3 vEyeNormal;  // not normalised

void main() {
  vec4 p = uModel * vec4(aPosition, 1.0);
  vEyePosition = (uView * p).xyz;
  vEyeNormal = mat3(uView) * (uNormalMatrix * aNormal);
  gl_Position = uViewProjection * p;
}
