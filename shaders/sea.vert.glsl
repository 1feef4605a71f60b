// sea.vert: sea-surface vertices, camera-relative (computed in double on
// the CPU from the simulation's wave field).
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_proj;
out vec3 v_rel;
out vec3 v_normal;
void main()
{
    v_rel = a_pos;
    v_normal = a_normal;
    gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
