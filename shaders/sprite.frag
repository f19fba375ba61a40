#version 450 core
in vec2 v_uv;
flat in vec4 v_color;
uniform sampler2D u_texture;
uniform vec4 u_layers;        // outline, tuple area, tuple boundary, medial axis (0 or 1)
uniform vec4 u_tuple_fill;
uniform vec4 u_tuple_stroke;
uniform vec4 u_medial;
out vec4 o_color;

// Premultiplied "over".
vec4 over(vec4 src, vec4 dst) { return src + dst * (1.0 - src.a); }
vec4 pm(vec3 rgb, float a) { return vec4(rgb * a, a); }

void main() {
    vec4 t = texture(u_texture, v_uv);
    vec4 c = pm(v_color.rgb, v_color.a * t.r * u_layers.x);
    c = over(pm(u_tuple_fill.rgb, u_tuple_fill.a * t.g * u_layers.y), c);
    c = over(pm(u_tuple_stroke.rgb, u_tuple_stroke.a * t.b * u_layers.z), c);
    c = over(pm(u_medial.rgb, u_medial.a * t.a * u_layers.w), c);
    if (c.a <= 0.002) discard;
    o_color = vec4(c.rgb / c.a, c.a);
}
