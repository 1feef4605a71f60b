// post.vert: one full-screen triangle for the post-process passes (no
// vertex buffer: the corners come from gl_VertexID).
void main()
{
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    gl_Position = vec4(p, 0.0, 1.0);
}
