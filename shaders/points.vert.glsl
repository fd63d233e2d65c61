#version 330 core
// Points as round splats: a fixed pixel size, or a world radius made perspective-correct.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform float u_point_px;
uniform float u_world_radius;
uniform float u_focal_px;
out vec3 v_color;
out float v_view_depth;
out float v_world_z;
void main() {
    vec4 view_pos = u_view * vec4(a_position, 1.0);
    gl_Position = u_proj * view_pos;
    v_color = a_color;
    v_view_depth = -view_pos.z;
    v_world_z = a_position.z;
    float size = u_world_radius > 0.0 ? 2.0 * u_world_radius * u_focal_px / max(-view_pos.z, 1e-3) : u_point_px;
    gl_PointSize = clamp(size, 1.0, 24.0);
}
