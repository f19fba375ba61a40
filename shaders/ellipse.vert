#version 450 core
// Ellipse outlines (ERVO's proxy): an oriented quad per instance.
layout(location = 0) in vec4 a_ellipse;  // centre x, y, semi-axes a, b
layout(location = 1) in float a_angle;
layout(location = 2) in vec4 a_color;
uniform vec4 u_view;
uniform float u_px_per_m;
uniform float u_stroke_px;
out vec2 v_local;
flat out vec2 v_axes;
flat out vec4 v_color;
void main() {
    const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1),
                                   vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    float margin = (u_stroke_px + 2.0) / u_px_per_m;
    vec2 local = corners[gl_VertexID] * (a_ellipse.zw + margin);
    float cs = cos(a_angle), sn = sin(a_angle);
    vec2 w = a_ellipse.xy + vec2(cs * local.x - sn * local.y, sn * local.x + cs * local.y);
    v_local = local;
    v_axes = a_ellipse.zw;
    v_color = a_color;
    gl_Position = vec4(w * u_view.xy + u_view.zw, 0.0, 1.0);
}
