// What the prefilter shaders share: the direction of a cubemap texel, the equirectangular
// mapping, and GGX importance sampling of the half vector (Karis 2013).
const float IBL_PI = 3.14159265358979;

// The direction through texel (x, y) of cube face `face` (GL order +X -X +Y -Y +Z -Z), at
// `size` texels per side; row 0 is t = -1, as the GL cube map lookup defines it.
vec3 cubeDirection(ivec3 texel, int size) {
    vec2 st = (vec2(texel.xy) + 0.5) / float(size) * 2.0 - 1.0;
    float s = st.x;
    float t = st.y;
    vec3 d;
    if (texel.z == 0) {
        d = vec3(1.0, -t, -s);
    } else if (texel.z == 1) {
        d = vec3(-1.0, -t, s);
    } else if (texel.z == 2) {
        d = vec3(s, 1.0, t);
    } else if (texel.z == 3) {
        d = vec3(s, -1.0, -t);
    } else if (texel.z == 4) {
        d = vec3(s, -t, 1.0);
    } else {
        d = vec3(-s, -t, -1.0);
    }
    return normalize(d);
}

// Solid angle of texel (x, y) of a face of `size` texels, up to the constant (2 / size)^2.
float cubeTexelWeight(ivec3 texel, int size) {
    vec2 st = (vec2(texel.xy) + 0.5) / float(size) * 2.0 - 1.0;
    float r2 = 1.0 + dot(st, st);
    return 1.0 / (r2 * sqrt(r2));
}

// Equirectangular image coordinates of a direction: u across from -Z at the centre, turning
// toward +X to the right; v from +Y at the top row (0) to -Y at the bottom (1).
vec2 equirectUv(vec3 d) {
    float u = 0.5 + atan(d.x, -d.z) / (2.0 * IBL_PI);
    float v = acos(clamp(d.y, -1.0, 1.0)) / IBL_PI;
    return vec2(u, v);
}

float radicalInverse(uint bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10;
}

vec2 hammersley(uint i, uint n) {
    return vec2((float(i) + 0.5) / float(n), radicalInverse(i));
}

// A half vector round n, distributed as GGX's D(h) * nDotH for alpha = roughness^2.
vec3 importanceSampleGgx(vec2 xi, float alpha, vec3 n) {
    float phi = 2.0 * IBL_PI * xi.y;
    float cosTheta = sqrt((1.0 - xi.x) / (1.0 + (alpha * alpha - 1.0) * xi.x));
    float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
    vec3 h = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 tx = normalize(cross(up, n));
    vec3 ty = cross(n, tx);
    return normalize(tx * h.x + ty * h.y + n * h.z);
}
