#version 330 core
// The viewer's colour difference of two frames (use with display.vert): both encoded to 8-bit sRGB as the
// PNGs are (display.frag's encoding), then the largest per-channel |a - b| in levels, times u_gain, as grey:
// black where the pixels are equal, white where the difference reaches 255 / u_gain levels or more.
in vec2 v_texcoord;

uniform sampler2D u_color_a;  // linear RGB
uniform sampler2D u_color_b;
uniform float u_gain;

out vec4 o_color;

float srgb_encode(float linear) {
  if (!(linear > 0.0)) return 0.0;
  if (linear >= 1.0) return 1.0;
  float c = linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1.0 / 2.4) - 0.055;
  return floor(c * 255.0 + 0.5) / 255.0;
}
vec3 srgb(vec3 c) { return vec3(srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b)); }

void main() {
  ivec2 size = textureSize(u_color_a, 0);
  ivec2 p = clamp(ivec2(v_texcoord * vec2(size)), ivec2(0), size - 1);
  vec3 d = abs(srgb(texelFetch(u_color_a, p, 0).rgb) - srgb(texelFetch(u_color_b, p, 0).rgb));
  float m = max(d.r, max(d.g, d.b));
  o_color = vec4(vec3(clamp(m * u_gain, 0.0, 1.0)), 1.0);
}
