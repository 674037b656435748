// The built-in sky: a horizon-to-zenith gradient over a dim ground, in linear HDR. The one
// definition the background (sky.frag) and the environment it lights with (ibl_source.comp)
// share; the sun is a light of the scene, so only the background adds its disc (skySun).

vec3 skyRadiance(vec3 dir, vec3 zenith, vec3 horizon) {
    float elevation = clamp(dir.y, -1.0, 1.0);
    float t = pow(clamp(elevation, 0.0, 1.0), 0.45);
    vec3 sky = mix(horizon, zenith, t);
    return mix(sky, horizon * 0.25, clamp(-elevation * 4.0, 0.0, 1.0)); // below the horizon
}

// The sun's disc and glow, seen along dir; sunDirection is the way its light travels.
vec3 skySun(vec3 dir, vec3 sunDirection, vec3 sunRadiance) {
    float sunCos = dot(dir, -normalize(sunDirection));
    return sunRadiance *
           (pow(max(sunCos, 0.0), 2000.0) * 20.0 + pow(max(sunCos, 0.0), 24.0) * 0.12);
}
