#version 450 core
// Filled outlines: one triangulated mesh per shape (local frame), instanced per agent pose.
layout(location = 0) in vec2 a_local;
layout(location = 1) in vec4 a_pose;   // x, y, cos(heading), sin(heading)
layout(location = 2) in vec4 a_color;
uniform vec4 u_view;                   // world -> clip: scale.xy, offset.zw
out vec4 v_color;
void main() {
    vec2 w = a_pose.xy + vec2(a_pose.z * a_local.x - a_pose.w * a_local.y,
                              a_pose.w * a_local.x + a_pose.z * a_local.y);
    gl_Position = vec4(w * u_view.xy + u_view.zw, 0.0, 1.0);
    v_color = a_color;
}
