#version 330 core
// Shadow pass: stores the eye depth along the face's axis (what src/raster/shadow_map.cpp stores).
in vec3 v_position;

layout(location = 0) out float o_depth;

uniform vec3 u_light;
uniform vec3 u_forward;  // the face's axis

void main() {
  o_depth = dot(v_position - u_light, u_forward);
}
