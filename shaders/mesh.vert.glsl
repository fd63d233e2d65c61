#version 330 core
// Triangles (meshes and layout boxes) and lines (box edges) with per-vertex colour.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_color;
out vec3 v_world;
out float v_view_depth;
void main() {
    vec4 view_pos = u_view * vec4(a_position, 1.0);
    gl_Position = u_proj * view_pos;
    v_color = a_color;
    v_world = a_position;
    v_view_depth = -view_pos.z;
}
