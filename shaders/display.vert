#version 330 core
// A full-viewport triangle (draw 3 vertices, no vertex buffer) for the display and heatmap shaders.
// v_texcoord puts texel row 0 -- the image's top row, as FrameBuffer and Image8 store it -- at the top of
// the viewport; with u_flip_y it goes to the bottom instead, which is what a texture drawn into an FBO
// and then shown by ImGui::Image (uv 0,0 at its top-left) or read back by glReadPixels needs.
uniform bool u_flip_y;

out vec2 v_texcoord;

void main() {
  vec2 ndc = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));  // (-1,-1) (3,-1) (-1,3)
  float t = 0.5 - 0.5 * ndc.y;  // 0 at the top edge of the viewport
  v_texcoord = vec2(0.5 + 0.5 * ndc.x, u_flip_y ? 1.0 - t : t);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
