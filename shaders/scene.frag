#version 330 core
// Main pass of the GL reference: the Blinn-Phong of src/common/shading.cpp, texture modulating the
// diffuse colour, shadows from the cube shadow maps with the bias of src/raster/shadow_map.cpp.
// Writes linear colour (RGBA32F) and the primitive id (R32UI). MAX_LIGHTS is defined by the loader.

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
flat in vec3 v_face_normal;
flat in uint v_prim;  // a vertex attribute rather than gl_PrimitiveID, which Mesa's softpipe does not feed

layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_prim;

uniform vec3 u_eye;
uniform vec3 u_ambient;

// The material of this draw.
uniform vec3 u_diffuse;
uniform vec3 u_specular;
uniform float u_shininess;
uniform bool u_has_texture;
uniform sampler2D u_texture;  // linear RGB, row 0 = the image's top row

// What this draw is: scene triangles, or one tessellated sphere.
uniform bool u_is_sphere;
uniform vec3 u_sphere_center;
uniform bool u_vertex_normals;

// Point lights; shadow_layer is the first of the light's six cube faces in u_shadow_maps, or -1.
uniform int u_light_count;
uniform vec3 u_light_position[MAX_LIGHTS];
uniform vec3 u_light_color[MAX_LIGHTS];
uniform int u_light_shadow_layer[MAX_LIGHTS];

// Cube shadow maps: eye depth along each face's axis, one layer per face; the six face frames.
uniform sampler2DArray u_shadow_maps;
uniform int u_shadow_size;
uniform float u_shadow_bias;
uniform float u_shadow_normal_offset;  // texels
uniform vec3 u_face_right[6];
uniform vec3 u_face_up[6];
uniform vec3 u_face_forward[6];

const float kPi = 3.14159265358979323846;

// Is `p` (unit geometric normal gn) lit by the light whose faces start at `layer`? As CubeShadowMap::lit:
// the point pushed u_shadow_normal_offset texels off the surface toward the light, the face of the largest axis, the texel
// under it, and a relative bias on the comparison.
bool lit(int layer, vec3 light, vec3 p, vec3 gn) {
  vec3 to_light = light - p;
  float texel = 2.0 * length(to_light) / float(u_shadow_size);  // texel side at this distance (90-degree faces)
  vec3 n = dot(gn, to_light) >= 0.0 ? gn : -gn;
  vec3 d = p + n * (u_shadow_normal_offset * texel) - light;
  vec3 a = abs(d);
  int face = a.x >= a.y && a.x >= a.z ? (d.x > 0.0 ? 0 : 1) : a.y >= a.z ? (d.y > 0.0 ? 2 : 3) : (d.z > 0.0 ? 4 : 5);
  float depth = dot(d, u_face_forward[face]);
  if (depth <= 0.0) return true;
  float size = float(u_shadow_size);
  float x = clamp(floor((dot(d, u_face_right[face]) / depth + 1.0) * 0.5 * size), 0.0, size - 1.0);
  float y = clamp(floor((1.0 - dot(d, u_face_up[face]) / depth) * 0.5 * size), 0.0, size - 1.0);
  float stored = texelFetch(u_shadow_maps, ivec3(int(x), int(y), layer + face), 0).r;
  return depth <= stored * (1.0 + u_shadow_bias);
}

void main() {
  vec3 p = v_position;
  vec3 gn, n;
  vec2 uv = v_uv;
  if (u_is_sphere) {
    // The analytic sphere at the tessellation's point: normal from the centre, uv the spherical angles.
    gn = normalize(p - u_sphere_center);
    n = gn;
    uv = vec2(0.5 + atan(n.z, n.x) / (2.0 * kPi), 0.5 + asin(clamp(n.y, -1.0, 1.0)) / kPi);
  } else {
    gn = v_face_normal;
    float len = length(v_normal);
    n = u_vertex_normals && len > 0.0 ? v_normal / len : gn;
  }
  // Both normals toward the viewer (scenes are not assumed consistently wound).
  if (dot(gn, u_eye - p) < 0.0) gn = -gn;
  if (dot(n, gn) < 0.0) n = -n;

  vec3 kd = u_diffuse;
  if (u_has_texture) kd *= texture(u_texture, vec2(uv.x, 1.0 - uv.y)).rgb;  // v up, rows top-down
  vec3 color = u_ambient * kd;
  vec3 v = normalize(u_eye - p);
  bool has_specular = u_shininess > 0.0 && any(greaterThan(u_specular, vec3(0.0)));
  for (int i = 0; i < u_light_count; ++i) {
    vec3 to_light = u_light_position[i] - p;
    int layer = u_light_shadow_layer[i];
    if (layer >= 0 && dot(n, to_light) > 0.0 && !lit(layer, u_light_position[i], p, gn)) continue;
    vec3 l = normalize(to_light);
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0) continue;  // light behind the surface
    vec3 c = kd * n_dot_l;         // Lambert: kd (n . l)
    if (has_specular) {
      vec3 h = normalize(l + v);   // Blinn's half vector
      c += u_specular * pow(max(0.0, dot(n, h)), u_shininess);
    }
    color += u_light_color[i] * c;
  }
  o_color = vec4(color, 1.0);
  o_prim = v_prim;
}
