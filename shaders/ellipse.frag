#version 450 core
in vec2 v_local;
flat in vec2 v_axes;
flat in vec4 v_color;
uniform float u_px_per_m;
uniform float u_stroke_px;
out vec4 o_color;
void main() {
    // First-order distance to the ellipse: f / |grad f| with f = |p / axes| - 1. Exact on the
    // curve, which is all a stroke needs.
    vec2 q = v_local / v_axes;
    float k = length(q);
    float f = k - 1.0;
    vec2 grad = q / (max(k, 1e-6) * v_axes);
    float sd_px = f / max(length(grad), 1e-9) * u_px_per_m;
    float ring = clamp(0.5 * u_stroke_px + 0.5 - abs(sd_px), 0.0, 1.0);
    if (ring * v_color.a <= 0.002) discard;
    o_color = vec4(v_color.rgb, v_color.a * ring);
}
