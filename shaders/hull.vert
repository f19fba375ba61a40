#version 450 core
// Circle hulls (CTMAT tuples, paper Fig. 2b; a disc is a hull with two equal circles): one
// screen-aligned quad per instance that covers both circles plus the stroke; the fragment shader
// evaluates the exact signed distance.
layout(location = 0) in vec3 a_c1;     // centre x, y, radius (world)
layout(location = 1) in vec3 a_c2;
layout(location = 2) in vec4 a_fill;
layout(location = 3) in vec4 a_stroke;
uniform vec4 u_view;
uniform float u_px_per_m;
uniform float u_stroke_px;
out vec2 v_world;
flat out vec3 v_c1;
flat out vec3 v_c2;
flat out vec4 v_fill;
flat out vec4 v_stroke;
void main() {
    const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1),
                                   vec2(0, 0), vec2(1, 1), vec2(0, 1));
    float margin = (u_stroke_px + 2.0) / u_px_per_m;
    vec2 lo = min(a_c1.xy - a_c1.z, a_c2.xy - a_c2.z) - margin;
    vec2 hi = max(a_c1.xy + a_c1.z, a_c2.xy + a_c2.z) + margin;
    vec2 w = mix(lo, hi, corners[gl_VertexID]);
    v_world = w;
    v_c1 = a_c1;
    v_c2 = a_c2;
    v_fill = a_fill;
    v_stroke = a_stroke;
    gl_Position = vec4(w * u_view.xy + u_view.zw, 0.0, 1.0);
}
