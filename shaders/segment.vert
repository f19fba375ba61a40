#version 450 core
// Thick line segments (medial axis, velocities, trails, goals, grid): core profile has no wide
// lines, so each segment is a quad expanded in pixels.
layout(location = 0) in vec4 a_ends;    // p0.xy, p1.xy (world)
layout(location = 1) in float a_width;  // pixels
layout(location = 2) in vec4 a_color;
uniform vec4 u_view;
uniform vec2 u_viewport;                // pixels
flat out vec4 v_color;
void main() {
    vec2 p0 = (a_ends.xy * u_view.xy + u_view.zw) * 0.5 * u_viewport;
    vec2 p1 = (a_ends.zw * u_view.xy + u_view.zw) * 0.5 * u_viewport;
    vec2 d = p1 - p0;
    float len = length(d);
    vec2 t = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 n = vec2(-t.y, t.x) * (0.5 * a_width);
    vec2 e = t * (0.5 * a_width);
    const vec3 corners[6] = vec3[](vec3(0, -1, -1), vec3(1, -1, 1), vec3(1, 1, 1),
                                   vec3(0, -1, -1), vec3(1, 1, 1), vec3(0, 1, -1));
    vec3 c = corners[gl_VertexID];
    vec2 p = mix(p0, p1, c.x) + n * c.y + e * c.z;
    gl_Position = vec4(p / (0.5 * u_viewport), 0.0, 1.0);
    v_color = a_color;
}
