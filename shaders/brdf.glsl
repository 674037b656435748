// The microfacet BRDF pieces every lit shader shares: GGX distribution, height-correlated Smith
// visibility and Schlick's Fresnel (the glTF 2.0 specification's Appendix B).
const float PI = 3.14159265358979;

float distributionGgx(float nDotH, float alpha) {
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

float visibilitySmith(float nDotV, float nDotL, float alpha) {
    float a2 = alpha * alpha;
    float gv = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
    float gl = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
    return 0.5 / max(gv + gl, 1e-5);
}

vec3 fresnelSchlick(vec3 f0, vec3 f90, float vDotH) {
    return f0 + (f90 - f0) * pow(1.0 - vDotH, 5.0);
}

// The base layer's response to one light, before radiance and n.l: Lambert diffuse under GGX
// specular. nDotH comes back for the layers above it (sheen).
vec3 baseLobes(vec3 n, vec3 v, vec3 l, float nDotV, float nDotL, float alpha, vec3 f0, vec3 f90,
               vec3 diffuseColour, out float nDotH) {
    vec3 h = normalize(v + l);
    nDotH = max(dot(n, h), 0.0);
    float vDotH = max(dot(v, h), 0.0);
    vec3 fresnel = fresnelSchlick(f0, f90, vDotH);
    vec3 specular = fresnel * distributionGgx(nDotH, alpha) * visibilitySmith(nDotV, nDotL, alpha);
    return (1.0 - fresnel) * diffuseColour / PI + specular;
}
