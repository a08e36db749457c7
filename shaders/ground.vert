// A ground rectangle uCorner + {0,1} uEdgeA + {0,1} uEdgeB, drawn as a four-vertex triangle strip
// with no vertex buffer: the whole ground square, or the part of it where the shadow can fall.
uniform vec3 uCorner;
uniform vec3 uEdgeA;
uniform vec3 uEdgeB;
uniform mat4 uViewProjection;
out vec3 vPosition;
void main() {
  vPosition = uCorner + ((gl_VertexID & 1) != 0 ? uEdgeA : vec3(0.0)) + ((gl_VertexID & 2) != 0 ? uEdgeB : vec3(0.0));
  gl_Position = uViewProjection * vec4(vPosition, 1.0);
}
