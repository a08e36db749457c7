// Depth, ids and normals in one single-sample pass with three targets (any of them may be
// GL_NONE): no blending, no multisampling, no filtering, so every pixel is one surface's value.
in vec3 vEyePosition;
in vec3 vEyeNormal;

uniform uint uId;  // the link's index + 1 (0 is the background)

layout(location = 0) out float outDepth;  // R32F: planar depth, metres along the view axis
layout(location = 1) out uint outId;      // R16UI
layout(location = 2) out vec4 outNormal;  // RGBA16: the camera-space normal, OpenCV axes, n * 0.5 + 0.5

void main() {
  outDepth = -vEyePosition.z;
  outId = uId;
  vec3 n = normalize(vEyeNormal);
  if (!gl_FrontFacing) n = -n;  // the side that is seen, as mesh.frag lights it
  // OpenGL's eye axes (x right, y up, z back towards the viewer) to OpenCV's (x right, y down,
  // z forward).
  outNormal = vec4(vec3(n.x, -n.y, -n.z) * 0.5 + 0.5, 1.0);
}
