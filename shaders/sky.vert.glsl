// sky.vert: one full-screen triangle at the far plane, drawn last with
// depth test LEQUAL, so only pixels nothing else covered are shaded (the sky
// is the most expensive fragment on llvmpipe per pixel it is not needed).
uniform mat4 u_inv_view_proj;
out vec3 v_dir;
void main()
{
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    vec4 w = u_inv_view_proj * vec4(p, 1.0, 1.0);
    v_dir = w.xyz / w.w;
    gl_Position = vec4(p, 1.0, 1.0);
}
