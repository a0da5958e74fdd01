#version 330 core
// The depth-difference heatmap of src/common/heatmap.h, per pixel (no enlarged marks, no colour bar):
//   missed by both (16,16,16); hit in a only magenta; hit in b only yellow;
//   both hit: signed a - b on Moreland's cool-warm ends interpolated in CIELAB from mid grey, on a
//   symlog scale t = log(1 + |d|/d0) / log(1 + scale/d0), d0 = scale/1000, saturating at |d| >= scale;
//   different primitive ids with |d| <= d0: cyan.
// Use with display.vert. Output is 8-bit sRGB (a plain, not GL_FRAMEBUFFER_SRGB, target).
in vec2 v_texcoord;

uniform sampler2D u_depth_a;  // eye depth (R32F), +inf where nothing is hit
uniform sampler2D u_depth_b;
uniform usampler2D u_prim_a;  // primitive ids (R32UI), 0xFFFFFFFF where nothing is hit
uniform usampler2D u_prim_b;
uniform bool u_has_prims;     // false: a pixel is hit where its depth is finite
uniform float u_scale;        // |a - b| that saturates (auto_heatmap_scale on the CPU)

out vec4 o_color;

const uint kNoPrim = 0xFFFFFFFFu;
const vec3 kEqual = vec3(128.0, 128.0, 128.0);
const vec3 kPositiveEnd = vec3(180.0, 4.0, 38.0);
const vec3 kNegativeEnd = vec3(59.0, 76.0, 192.0);
const vec3 kOnlyA = vec3(255.0, 0.0, 255.0);
const vec3 kOnlyB = vec3(255.0, 255.0, 0.0);
const vec3 kPrimMismatch = vec3(0.0, 255.0, 255.0);
const vec3 kMissBoth = vec3(16.0, 16.0, 16.0);
const float kLinearFraction = 1e-3;
const vec3 kWhite = vec3(0.95047, 1.0, 1.08883);  // D65

float srgb_decode(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }
float srgb_encode(float linear) {
  if (!(linear > 0.0)) return 0.0;
  if (linear >= 1.0) return 1.0;
  float c = linear <= 0.0031308 ? 12.92 * linear : 1.055 * pow(linear, 1.0 / 2.4) - 0.055;
  return floor(c * 255.0 + 0.5) / 255.0;
}
float lab_f(float t) { const float e = 6.0 / 29.0; return t > e * e * e ? pow(t, 1.0 / 3.0) : t / (3.0 * e * e) + 4.0 / 29.0; }
float lab_f_inverse(float f) { const float e = 6.0 / 29.0; return f > e ? f * f * f : 3.0 * e * e * (f - 4.0 / 29.0); }

// 8-bit sRGB -> CIELAB (D65), as heatmap.cpp's to_lab.
vec3 to_lab(vec3 srgb8) {
  vec3 c = vec3(srgb_decode(srgb8.r / 255.0), srgb_decode(srgb8.g / 255.0), srgb_decode(srgb8.b / 255.0));
  float x = dot(vec3(0.4124564, 0.3575761, 0.1804375), c) / kWhite.x;
  float y = dot(vec3(0.2126729, 0.7151522, 0.0721750), c);
  float z = dot(vec3(0.0193339, 0.1191920, 0.9503041), c) / kWhite.z;
  return vec3(116.0 * lab_f(y) - 16.0, 500.0 * (lab_f(x) - lab_f(y)), 200.0 * (lab_f(y) - lab_f(z)));
}

// CIELAB -> 8-bit sRGB levels in [0, 1].
vec3 from_lab(vec3 lab) {
  float fy = (lab.x + 16.0) / 116.0;
  vec3 xyz = vec3(kWhite.x * lab_f_inverse(fy + lab.y / 500.0), lab_f_inverse(fy), kWhite.z * lab_f_inverse(fy - lab.z / 200.0));
  float r = dot(vec3(3.2404542, -1.5371385, -0.4985314), xyz);
  float g = dot(vec3(-0.9692660, 1.8760108, 0.0415560), xyz);
  float b = dot(vec3(0.0556434, -0.2040259, 1.0572252), xyz);
  return vec3(srgb_encode(r), srgb_encode(g), srgb_encode(b));
}

// Position in [-1, 1] of a signed difference on the symlog scale (heatmap_position).
float heatmap_position(float d, float scale) {
  if (d == 0.0) return 0.0;
  if (isnan(d) || !(scale > 0.0) || isinf(scale)) return 1.0;
  float d0 = scale * kLinearFraction;
  float t = log(1.0 + abs(d) / d0) / log(1.0 + scale / d0);
  return d < 0.0 ? -min(t, 1.0) : min(t, 1.0);
}

vec3 diverging_color(float t) {
  if (t == 0.0) return kEqual / 255.0;
  if (t >= 1.0) return kPositiveEnd / 255.0;
  if (t <= -1.0) return kNegativeEnd / 255.0;
  vec3 from = to_lab(kEqual), to = to_lab(t > 0.0 ? kPositiveEnd : kNegativeEnd);
  return from_lab(mix(from, to, abs(t)));
}

void main() {
  ivec2 size = textureSize(u_depth_a, 0);
  ivec2 p = clamp(ivec2(v_texcoord * vec2(size)), ivec2(0), size - 1);
  float da = texelFetch(u_depth_a, p, 0).r, db = texelFetch(u_depth_b, p, 0).r;
  uint pa = u_has_prims ? texelFetch(u_prim_a, p, 0).r : kNoPrim;
  uint pb = u_has_prims ? texelFetch(u_prim_b, p, 0).r : kNoPrim;
  bool hit_a = u_has_prims ? pa != kNoPrim : !isinf(da);
  bool hit_b = u_has_prims ? pb != kNoPrim : !isinf(db);
  vec3 c;
  if (!hit_a && !hit_b) c = kMissBoth / 255.0;
  else if (!hit_b) c = kOnlyA / 255.0;
  else if (!hit_a) c = kOnlyB / 255.0;
  else {
    float d = da == db ? 0.0 : da - db;  // a non-finite d saturates the map
    bool near_equal = abs(d) <= u_scale * kLinearFraction;
    c = u_has_prims && pa != pb && near_equal ? kPrimMismatch / 255.0 : diverging_color(heatmap_position(d, u_scale));
  }
  o_color = vec4(c, 1.0);
}
