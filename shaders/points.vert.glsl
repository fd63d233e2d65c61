#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform float u_point_px;      // splat diameter in pixels when u_world_radius <= 0
uniform float u_world_radius;  // splat radius in metres (perspective-correct size) when > 0
uniform float u_focal_px;
uniform float u_clip_z;        // drop everything above this height (ceiling cut)
out vec3 v_color;
out float v_view_depth;
out float v_clipped;
void main() {
    vec4 view_pos = u_view * vec4(a_position, 1.0);
    gl_Position = u_proj * view_pos;
    v_color = a_color;
    v_view_depth = -view_pos.z;
    v_clipped = a_position.z > u_clip_z ? 1.0 : 0.0;
    float size = u_world_radius > 0.0 ? 2.0 * u_world_radius * u_focal_px / max(-view_pos.z, 1e-3) : u_point_px;
    gl_PointSize = clamp(size, 1.0, 64.0);
}
