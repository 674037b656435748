// The light that reaches a surface from its surroundings, apart from the scene's own lights:
// what the forward pass adds for diffuse and specular reflection of the environment. Every
// shader that shades with the environment includes this one file, so they agree.
//
// The environment is a hemisphere: the sky's gradient above, a dim ground bounce below.
uniform vec3 uSkyZenith;
uniform vec3 uSkyHorizon;

// Diffuse light arriving round normal n, already divided by pi (times albedo gives radiance).
vec3 environmentDiffuse(vec3 n) {
    float up = n.y * 0.5 + 0.5;
    return mix(uSkyHorizon * 0.15, mix(uSkyHorizon, uSkyZenith, 0.5), up);
}

// Light arriving along the reflected direction r for a surface of this roughness.
vec3 environmentSpecular(vec3 r, float roughness) {
    return mix(uSkyHorizon, uSkyZenith, clamp(r.y, 0.0, 1.0));
}

// The share of environmentSpecular a surface of this F0 reflects toward the eye.
vec3 environmentSpecularWeight(vec3 f0, float nDotV, float roughness) {
    vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - nDotV, 5.0) * (1.0 - roughness);
    return fresnel * (1.0 - 0.7 * roughness);
}
