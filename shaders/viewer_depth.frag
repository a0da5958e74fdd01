#version 330 core
// The viewer's "depth" view of a frame (use with display.vert): eye depth as grey, near bright and far dark,
// linear between u_near and u_far (the frame's nearest and farthest hit); pixels nothing hit are black.
in vec2 v_texcoord;

uniform sampler2D u_depth;  // eye depth (R32F), +inf where nothing is hit
uniform float u_near;
uniform float u_far;

out vec4 o_color;

void main() {
  ivec2 size = textureSize(u_depth, 0);
  float d = texelFetch(u_depth, clamp(ivec2(v_texcoord * vec2(size)), ivec2(0), size - 1), 0).r;
  if (isinf(d) || isnan(d)) {
    o_color = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  float t = clamp((d - u_near) / max(u_far - u_near, 1e-30), 0.0, 1.0);
  float grey = mix(0.95, 0.12, t);
  o_color = vec4(vec3(grey), 1.0);
}
