#version 330 core
// Shows a linear-RGB float image (a FrameBuffer's colour) as 8-bit sRGB, as image_io.cpp's encode_srgb:
// clamp to [0, 1], the IEC 61966-2-1 transfer function, rounded to the nearest of 256 levels. Write into
// a plain (not GL_FRAMEBUFFER_SRGB) 8-bit target, or the encoding is applied twice.
in vec2 v_texcoord;

uniform sampler2D u_image;  // linear RGB, texel row 0 = image row 0

out vec4 o_color;

float srgb_encode(float linear) {
  if (!(linear > 0.0)) return 0.0;  // also NaN
  if (linear >= 1.0) return 1.0;
  float c = linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1.0 / 2.4) - 0.055;
  return floor(c * 255.0 + 0.5) / 255.0;
}

void main() {
  ivec2 size = textureSize(u_image, 0);
  vec3 c = texelFetch(u_image, clamp(ivec2(v_texcoord * vec2(size)), ivec2(0), size - 1), 0).rgb;
  o_color = vec4(srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b), 1.0);
}
