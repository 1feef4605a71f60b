// mesh.vert: the float, the glider and the umbilical tube. The model matrix
// maps body coordinates to camera-relative world coordinates.
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_arc;   // arc length along the cable, m (0 elsewhere)
uniform mat4 u_model;
uniform mat4 u_view_proj;
out vec3 v_rel;
out vec3 v_normal;
out float v_arc;
void main()
{
    vec4 w = u_model * vec4(a_pos, 1.0);
    v_rel = w.xyz;
    v_normal = mat3(u_model) * a_normal;
    v_arc = a_arc;
    gl_Position = u_view_proj * w;
}
