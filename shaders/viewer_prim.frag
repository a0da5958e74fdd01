#version 330 core
// The viewer's "primitive id" view of a frame (use with display.vert): each primitive in its own colour, from
// a hash of its id, so neighbouring triangles differ; pixels nothing hit are black.
in vec2 v_texcoord;

uniform usampler2D u_prim;  // primitive ids (R32UI), 0xFFFFFFFF where nothing is hit

out vec4 o_color;

// A 32-bit integer hash (the "lowbias32" constants of Chris Wellons' hash prospector).
uint hash(uint x) {
  x ^= x >> 16; x *= 0x7feb352du;
  x ^= x >> 15; x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

void main() {
  ivec2 size = textureSize(u_prim, 0);
  uint id = texelFetch(u_prim, clamp(ivec2(v_texcoord * vec2(size)), ivec2(0), size - 1), 0).r;
  if (id == 0xFFFFFFFFu) {
    o_color = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  uint h = hash(id);
  vec3 c = vec3(float(h & 255u), float((h >> 8) & 255u), float((h >> 16) & 255u)) / 255.0;
  o_color = vec4(0.25 + 0.7 * c, 1.0);  // never near black, so misses stay distinct
}
