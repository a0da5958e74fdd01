#version 330 core
// Main pass of the GL reference: world-space triangles through the camera's view-projection.
// The projection negates y so that GL's window row 0 is the image's top row (see src/glref/gl_depth.h).
layout(location = 0) in vec3 a_position;     // world space
layout(location = 1) in vec3 a_normal;       // vertex normal (the face normal when the scene has none)
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_face_normal;  // unit geometric normal of the triangle, as winding gives it
layout(location = 4) in uint a_prim;         // primitive id: the triangle's, or the tessellated sphere's

uniform mat4 u_view_projection;

out vec3 v_position;
out vec3 v_normal;
out vec2 v_uv;
flat out vec3 v_face_normal;
flat out uint v_prim;

void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_uv = a_uv;
  v_face_normal = a_face_normal;
  v_prim = a_prim;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
