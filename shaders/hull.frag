#version 450 core
in vec2 v_world;
flat in vec3 v_c1;
flat in vec3 v_c2;
flat in vec4 v_fill;
flat in vec4 v_stroke;
uniform float u_px_per_m;
uniform float u_stroke_px;
out vec4 o_color;

// Signed distance to the convex hull of two circles. In the frame with c1 at the origin and c2 on
// the +x axis at distance d, the outer tangent's normal is n = (b, a) with b = (r1 - r2) / d and
// a = sqrt(1 - b^2); the tangent touches circle 1 at r1 n and circle 2 at (d, 0) + r2 n. Points
// whose projection on the tangent direction falls before (after) those contacts are nearest to
// circle 1 (circle 2).
float hull_distance(vec2 p, vec3 c1, vec3 c2) {
    vec2 axis = c2.xy - c1.xy;
    float d = length(axis);
    if (d <= abs(c1.z - c2.z) + 1e-9) {   // one circle contains the other
        return c1.z >= c2.z ? length(p - c1.xy) - c1.z : length(p - c2.xy) - c2.z;
    }
    vec2 u = axis / d;
    vec2 q = p - c1.xy;
    float s = dot(q, u);
    float t = abs(dot(q, vec2(-u.y, u.x)));
    float b = (c1.z - c2.z) / d;
    float a = sqrt(max(0.0, 1.0 - b * b));
    float along = a * s - b * t;           // projection on the tangent direction (a, -b)
    if (along < 0.0) return length(vec2(s, t)) - c1.z;
    if (along > a * d) return length(vec2(s - d, t)) - c2.z;
    return b * s + a * t - c1.z;
}

void main() {
    float sd_px = hull_distance(v_world, v_c1, v_c2) * u_px_per_m;
    float inside = clamp(0.5 - sd_px, 0.0, 1.0);
    float ring = clamp(0.5 * u_stroke_px + 0.5 - abs(sd_px), 0.0, 1.0);
    vec4 c = vec4(v_fill.rgb, v_fill.a * inside);
    c = mix(c, v_stroke, ring * v_stroke.a);
    if (c.a <= 0.002) discard;
    o_color = c;
}
