#version 330 core
// The viewer's mismatch view of two frames (use with display.vert): the pixels the two loops classify
// differently, in heatmap.frag's loud colours, over a dimmed copy of frame a:
//   hit in a only magenta, hit in b only yellow, both hit but other primitives cyan (at any depth).
in vec2 v_texcoord;

uniform usampler2D u_prim_a;  // primitive ids, 0xFFFFFFFF where nothing is hit
uniform usampler2D u_prim_b;
uniform sampler2D u_color_a;  // linear RGB, the dimmed backdrop

out vec4 o_color;

const uint kNoPrim = 0xFFFFFFFFu;

void main() {
  ivec2 size = textureSize(u_prim_a, 0);
  ivec2 p = clamp(ivec2(v_texcoord * vec2(size)), ivec2(0), size - 1);
  uint a = texelFetch(u_prim_a, p, 0).r, b = texelFetch(u_prim_b, p, 0).r;
  vec3 c;
  if (a != kNoPrim && b == kNoPrim) c = vec3(1.0, 0.0, 1.0);
  else if (a == kNoPrim && b != kNoPrim) c = vec3(1.0, 1.0, 0.0);
  else if (a != b) c = vec3(0.0, 1.0, 1.0);
  else {
    vec3 backdrop = texelFetch(u_color_a, p, 0).rgb;
    c = vec3(0.06) + 0.3 * sqrt(clamp(backdrop, 0.0, 1.0));  // sqrt: about the sRGB curve, dimmed
  }
  o_color = vec4(c, 1.0);
}
