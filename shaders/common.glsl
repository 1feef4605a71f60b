// common.glsl: shared by every glidesim shader (prepended after #version).
// Sky, water colours and fog, so that the sky behind the sea, the sea's far
// edge and the underwater fog all meet in the same colours. No noise or hash
// functions: frames must be bit-identical across runs and thread counts.
// GL world: x east, y up, z south; positions are camera-relative.

uniform vec3 u_sun_dir;     // unit vector toward the sun
uniform float u_cam_height; // world height of the camera above still water, m
uniform int u_under;        // 1 when the camera is below the still-water level

const vec3 SKY_ZENITH = vec3(0.30, 0.52, 0.80);
const vec3 SKY_HAZE = vec3(0.76, 0.84, 0.91);
const vec3 WATER_DEEP = vec3(0.02, 0.13, 0.20);
const vec3 WATER_SCATTER = vec3(0.05, 0.30, 0.36);
const float WATER_SIGMA = 0.035;  // 1/m: clear ocean water, glider visible at 7 m depth

// the gradient alone, without the sun: cheap enough for every sea fragment
vec3 sky_gradient(vec3 d)
{
    float up = clamp(d.y, 0.0, 1.0);
    return mix(SKY_HAZE, SKY_ZENITH, sqrt(up * (2.0 - up)));
}

vec3 sky_colour(vec3 d)
{
    vec3 c = sky_gradient(d);
    float s = max(dot(d, u_sun_dir), 0.0);
    c += vec3(1.0, 0.92, 0.75) * (0.25 * pow(s, 8.0) + 6.0 * pow(s, 2000.0));
    if (d.y < 0.0)
        c = mix(SKY_HAZE, WATER_DEEP, smoothstep(0.0, 0.05, -d.y));
    return c;
}

// the colour of water itself seen along direction d from under the surface
vec3 underwater_colour(vec3 d)
{
    return mix(WATER_DEEP * 0.6, WATER_SCATTER * 1.3, smoothstep(-0.6, 1.0, d.y));
}

// metres of water on the straight path from the camera to a point at
// camera-relative position rel (the surface taken as the still-water plane)
float water_path(vec3 rel)
{
    float wy = rel.y + u_cam_height, len = length(rel);
    if (u_under == 0) {
        if (wy >= 0.0)
            return 0.0;
        return len * clamp(-wy / max(u_cam_height - wy, 1e-3), 0.0, 1.0);
    }
    if (wy <= 0.0)
        return len;
    return len * clamp(-u_cam_height / max(wy - u_cam_height, 1e-3), 0.0, 1.0);
}

// air haze toward the horizon colour
float air_transmittance(float dist)
{
    float q = dist / 850.0;
    return exp(-q * q);
}

vec3 apply_fog(vec3 c, vec3 rel)
{
    float tw = exp(-WATER_SIGMA * water_path(rel));
    vec3 fogc = u_under == 1 ? underwater_colour(normalize(-rel)) : WATER_SCATTER * 0.8;
    c = mix(fogc, c, tw);
    if (u_under == 0)
        c = mix(SKY_HAZE, c, air_transmittance(length(rel)));
    return c;
}
