#version 450 core
// The shadow maps' depth-only draws (render/shadows/shadow_maps.cpp): depth is all they write;
// an alpha-masked material discards where its base colour's alpha is under the cut-off, so a
// leaf's shadow has the leaf's shape.
in vec2 vUv0;
in vec2 vUv1;
in vec4 vColour;

uniform bool uMasked;
uniform float uAlphaCutoff;
uniform float uBaseAlpha;
uniform bool uHasBaseTexture;
uniform int uBaseTexCoord;
uniform mat3 uBaseTexTransform;
layout(binding = 0) uniform sampler2D uBaseTexture;

void main() {
    if (uMasked) {
        float alpha = uBaseAlpha * vColour.a;
        if (uHasBaseTexture) {
            vec2 uv = uBaseTexCoord == 1 ? vUv1 : vUv0;
            alpha *= texture(uBaseTexture, (uBaseTexTransform * vec3(uv, 1.0)).xy).a;
        }
        if (alpha < uAlphaCutoff) {
            discard;
        }
    }
}
