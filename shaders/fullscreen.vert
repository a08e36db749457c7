// One triangle that covers the viewport, with no vertex buffer; vUv is 0..1 over the viewport.
// Depth is 1 (the far plane), so with GL_LEQUAL it fills only what nothing else covered.
out vec2 vUv;
void main() {
  vUv = vec2((gl_VertexID & 1) != 0 ? 2.0 : 0.0, (gl_VertexID & 2) != 0 ? 2.0 : 0.0);
  gl_Position = vec4(2.0 * vUv - 1.0, 1.0, 1.0);
}
