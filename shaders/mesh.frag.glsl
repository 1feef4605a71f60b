// mesh.frag: simple sun + sky lighting for the vehicle, dimmed and tinted
// with depth under water, then fogged by the water between it and the
// camera. A slack umbilical is drawn with dashes along its length.
in vec3 v_rel;
in vec3 v_normal;
in float v_arc;
uniform vec3 u_color;
uniform vec3 u_color2;      // the dash colour
uniform float u_dash_m;     // dash length; 0 = no dashes
uniform float u_shininess;
out vec4 frag;
void main()
{
    vec3 n = normalize(v_normal);
    vec3 v = -normalize(v_rel);
    if (dot(n, v) < 0.0)
        n = -n;                          // thin parts are seen from both sides
    vec3 base = u_color;
    if (u_dash_m > 0.0 && mod(v_arc, 2.0 * u_dash_m) > u_dash_m)
        base = u_color2;
    float depth = max(-(v_rel.y + u_cam_height), 0.0);
    float sun_att = exp(-0.06 * depth);
    float diff = max(dot(n, u_sun_dir), 0.0) * sun_att;
    // sky light from above, some upwelling light from below, and a weak
    // light from the camera so that shapes read against dark water
    float amb = 0.42 + 0.2 * n.y + 0.25 * max(dot(n, v), 0.0);
    vec3 h = normalize(u_sun_dir + v);
    float spec = u_shininess > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) * 0.35 * sun_att : 0.0;
    vec3 light = vec3(1.0, 0.97, 0.92) * diff + mix(vec3(0.55, 0.65, 0.8), vec3(0.25, 0.55, 0.6), step(0.5, depth)) * amb;
    vec3 c = base * light + vec3(spec);
    frag = vec4(apply_fog(c, v_rel), 1.0);
}
