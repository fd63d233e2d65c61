#version 330 core
in vec3 v_color;
in vec3 v_world;
in float v_view_depth;
uniform float u_clip_z;
uniform int u_texture;
uniform int u_shade;      // 1: light by the face normal so flat colours still read as 3D
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;
void main() {
    if (v_world.z > u_clip_z) discard;
    vec3 base = u_texture != 0 ? v_color : vec3(0.62);
    if (u_shade != 0) {
        vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
        float light = 0.55 + 0.3 * abs(n.z) + 0.15 * abs(dot(n, normalize(vec3(0.4, 0.7, 0.0))));
        base *= light;
    }
    o_color = vec4(base, 1.0);
    o_depth = v_view_depth;
}
