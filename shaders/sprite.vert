#version 450 core
// Agent impostors: each shape's outline, tuples and medial axis are rendered once into a texture
// (channels: outline, tuple area, tuple boundaries, medial axis), and every agent is one quad
// sampling it. On llvmpipe the cost of a frame is dominated by the number of primitives, so a
// thousand agents cost two thousand triangles whatever their tuple count.
layout(location = 1) in vec4 a_pose;   // x, y, cos(heading), sin(heading)
layout(location = 2) in vec4 a_color;  // outline fill colour
uniform vec4 u_view;                   // world -> clip
uniform vec4 u_box;                    // sprite extent in the local frame: lo.xy, hi.zw
out vec2 v_uv;
flat out vec4 v_color;
void main() {
    const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1),
                                   vec2(0, 0), vec2(1, 1), vec2(0, 1));
    vec2 uv = corners[gl_VertexID];
    vec2 local = mix(u_box.xy, u_box.zw, uv);
    vec2 w = a_pose.xy + vec2(a_pose.z * local.x - a_pose.w * local.y,
                              a_pose.w * local.x + a_pose.z * local.y);
    gl_Position = vec4(w * u_view.xy + u_view.zw, 0.0, 1.0);
    v_uv = uv;
    v_color = a_color;
}
