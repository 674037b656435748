// KHR_materials_transmission with KHR_materials_volume and KHR_materials_ior: light through a
// surface (glass), as the Khronos glTF Sample Viewer and Filament compute it. The transmission
// stage binds a copy of the opaque scene's colour with its mips: a pixel reads it where the
// view ray, refracted at the surface (ior) and carried `thickness` through the volume, leaves it
// (thin-walled, thickness 0: where it entered, no offset), at a level chosen from the roughness
// (ior 1 does not blur), tinted by the base colour and by Beer-Lambert absorption over the
// distance. The transmitted part replaces the dielectric's diffuse; reflection stays on top,
// weighted as the environment's specular is.
//
// Where there is no copy (the mirrored planar pass), the surface is blended instead: what it
// reflects over the scene behind, dimmed by the share let through (premultiplied alpha; the
// forward pass sets that blend for these draws).
//
// Included by forward.frag after its sampleSlot (and brdf.glsl, environment.glsl).
uniform float uTransmission;        // transmissionFactor; 0: an opaque material
uniform float uThickness;           // thicknessFactor, mesh units
uniform float uAttenuationDistance; // world units; 0: infinite (nothing absorbed)
uniform vec3 uAttenuationColour;
uniform bool uHasSceneColour; // the transmission stage: uSceneColour holds the copy
uniform mat4 uViewProj;       // as forward.vert has it
layout(binding = FORWARD_UNIT_SCENE_COLOUR) uniform sampler2D uSceneColour;
in vec3 vModelScale;

// transmissionFactor times its texture: the share of the dielectric's diffuse let through.
float transmissionFactor() {
    if (uTransmission <= 0.0) {
        return 0.0;
    }
    return uTransmission * sampleSlot(FORWARD_SLOT_TRANSMISSION, vec4(1.0)).r;
}

// The copy's level for this roughness: the Sample Viewer's, which scales the roughness by the
// ior so that ior 1 (no refraction) gives no blur and 1.5 the full amount.
float transmissionLevel(float roughness) {
    float scaled = roughness * clamp(uIor * 2.0 - 2.0, 0.0, 1.0);
    return log2(float(textureSize(uSceneColour, 0).x)) * scaled;
}

// The light that comes through toward the eye, before the share (only with the copy).
vec3 transmittedLight(vec3 n, vec3 v, float roughness, vec3 baseColour, vec3 specularWeight) {
    float thickness = uThickness * sampleSlot(FORWARD_SLOT_THICKNESS, vec4(1.0)).g;
    // ior 0 (KHR_materials_ior's mirror) refracts as nothing does: straight on.
    vec3 refracted = refract(-v, n, 1.0 / max(uIor, 1.0));
    vec3 ray = (dot(refracted, refracted) > 0.0 ? normalize(refracted) : -v) * thickness *
               vModelScale;
    vec4 clip = uViewProj * vec4(vWorldPos + ray, 1.0);
    vec2 uv = clamp(clip.xy / max(clip.w, 1e-6) * 0.5 + 0.5, 0.0, 1.0);
    vec3 light = textureLod(uSceneColour, uv, transmissionLevel(roughness)).rgb;
    float distance = length(ray);
    if (uAttenuationDistance > 0.0 && distance > 0.0) {
        light *= pow(uAttenuationColour, vec3(distance / uAttenuationDistance));
    }
    return (1.0 - specularWeight) * baseColour * light;
}

// The pixel's output for a transmissive surface, `share` the part of all light let through
// (the factor times the dielectric part): with the copy, `colour` plus what comes through;
// without, premultiplied for blending over the scene behind.
vec4 transmissionOutput(vec3 colour, float alpha, float share, vec3 n, vec3 v, float roughness,
                        vec3 baseColour, vec3 specularWeight) {
    if (uHasSceneColour) {
        return vec4(colour + share * transmittedLight(n, v, roughness, baseColour, specularWeight),
                    alpha);
    }
    return vec4(colour * alpha, alpha * (1.0 - share));
}
