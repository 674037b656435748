#version 450 core
// Forward pass: glTF metallic-roughness (GGX, Smith, Schlick) lit by the sun and a sky/ground
// hemisphere, written as linear HDR radiance.
in vec3 vWorldPos;
in vec3 vNormal;

uniform vec3 uEye;
uniform vec3 uSunDirection; // direction the light travels
uniform vec3 uSunRadiance;
uniform vec3 uSkyZenith;
uniform vec3 uSkyHorizon;
uniform vec4 uBaseColour;
uniform float uMetallic;
uniform float uRoughness;
uniform vec3 uEmissive;

layout(location = 0) out vec4 oColour;

const float PI = 3.14159265358979;

float distributionGgx(float nDotH, float alpha) {
    float a2 = alpha * alpha;
    float d = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

float visibilitySmith(float nDotV, float nDotL, float alpha) {
    // Height-correlated Smith-GGX visibility (Heitz 2014), as Filament uses.
    float a2 = alpha * alpha;
    float gv = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
    float gl = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
    return 0.5 / max(gv + gl, 1e-5);
}

void main() {
    vec3 n = normalize(vNormal);
    vec3 v = normalize(uEye - vWorldPos);
    if (!gl_FrontFacing) {
        n = -n;
    }
    vec3 l = -normalize(uSunDirection);
    vec3 h = normalize(v + l);
    float nDotV = max(dot(n, v), 1e-4);
    float nDotL = max(dot(n, l), 0.0);
    float nDotH = max(dot(n, h), 0.0);
    float vDotH = max(dot(v, h), 0.0);

    float roughness = clamp(uRoughness, 0.045, 1.0);
    float alpha = roughness * roughness;
    vec3 base = uBaseColour.rgb;
    vec3 f0 = mix(vec3(0.04), base, uMetallic);
    vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - vDotH, 5.0);
    vec3 specular = fresnel * distributionGgx(nDotH, alpha) * visibilitySmith(nDotV, nDotL, alpha);
    vec3 diffuse = (1.0 - uMetallic) * base / PI;
    vec3 direct = (diffuse + specular) * uSunRadiance * nDotL;

    // Hemisphere ambient: the sky above, dim ground bounce below.
    float up = n.y * 0.5 + 0.5;
    vec3 ambientLight = mix(uSkyHorizon * 0.15, mix(uSkyHorizon, uSkyZenith, 0.5), up);
    vec3 ambientSpecular = mix(uSkyHorizon, uSkyZenith, clamp(reflect(-v, n).y, 0.0, 1.0));
    vec3 fresnelAmbient = f0 + (1.0 - f0) * pow(1.0 - nDotV, 5.0) * (1.0 - roughness);
    vec3 ambient = (1.0 - uMetallic) * base * ambientLight +
                   fresnelAmbient * ambientSpecular * (1.0 - 0.7 * roughness);

    oColour = vec4(direct + ambient + uEmissive, 1.0);
}
