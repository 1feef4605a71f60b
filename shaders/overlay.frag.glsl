// overlay.frag: flat colour, fogged like the rest of the scene.
in vec3 v_rel;
uniform vec3 u_color;
out vec4 frag;
void main()
{
    frag = vec4(apply_fog(u_color, v_rel), 1.0);
}
