#version 330 core
in vec3 v_color;
in float v_view_depth;
in float v_world_z;
uniform float u_clip_z;   // ceiling cut: nothing above this height
uniform int u_texture;    // 0: flat grey (texture ablation)
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;
void main() {
    if (v_world_z > u_clip_z) discard;
    vec2 c = gl_PointCoord - vec2(0.5);
    if (dot(c, c) > 0.25) discard;
    o_color = vec4(u_texture != 0 ? v_color : vec3(0.62), 1.0);
    o_depth = v_view_depth;
}
