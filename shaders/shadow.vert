#version 330 core
// Shadow pass: one face of a light's cube map, a 90-degree camera at the light (reversed-z projection).
layout(location = 0) in vec3 a_position;  // world space

uniform mat4 u_view_projection;

out vec3 v_position;

void main() {
  v_position = a_position;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
