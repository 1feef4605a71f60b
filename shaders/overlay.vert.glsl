// overlay.vert: screen-space lines (the trajectory trail), positions given
// camera-relative like everything else.
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
out vec3 v_rel;
void main()
{
    v_rel = a_pos;
    gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
