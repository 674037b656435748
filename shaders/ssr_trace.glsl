#version 450 core
// Screen-space reflection rays, one per pixel of the reflection target (full or half
// resolution). METHOD picks the march (values in ssr_interface.h):
//   linear  the fixed-step march (RLR): fixed view-space steps along the reflected ray, first
//           hit wins
//   refine  linear, then a binary search between the last miss and the first hit
//   dda     perspective-correct screen-space DDA with pixel stride, jitter and thickness
//           (McGuire & Mara, JCGT 3(4) 2014)
//   hiz     traversal of a closest-depth mip pyramid: skip whole cells the ray passes in front
//           of, descend where it might hit (Uludag, GPU Pro 5)
// Writes the reflected colour and a confidence (hit x screen-edge fade x facing fade) in alpha;
// with DEBUG_STEPS also the steps taken. A miss is confidence 0.
// HITS (half resolution): writes the hit's uv and confidence instead, for RESOLVE.
// RESOLVE: no march; a full-resolution pass that gives every pixel its own reflection from the
// half-resolution hits around it: each neighbour's hit point is moved onto this pixel's own ray
// and kept only if the depth buffer has a surface there, then the colour is that texel's.
// Reflections keep full-resolution edges, and a neighbour's hit on another object is never
// smeared across a silhouette the way a bilinear upsample of colours would.
// COMPOSITE (with RESOLVE): adds each pixel's reflection to its lit colour in the same pass
// (ssr_composite.glsl) and writes that colour, not the reflection: one full-resolution pass,
// target and barrier fewer than resolve then ssr-composite.
#include "ssr_interface.h"
#ifdef FRAGMENT
// The same march as a fragment shader, kept to measure against the compute version.
layout(location = 0) out vec4 oReflectionFragment;
uniform ivec2 uOutSize;
#else
layout(local_size_x = 8, local_size_y = 8) in;
#endif

layout(binding = SSR_TRACE_COLOUR) uniform sampler2D uColour;          // what reflections show
layout(binding = SSR_TRACE_DEPTH) uniform sampler2D uDepth;           // window depth the rays march against
layout(binding = SSR_TRACE_NORMAL_ROUGHNESS) uniform sampler2D uNormalRoughness; // oct normal, roughness (2: none), weight
layout(binding = SSR_TRACE_ORIGIN_DEPTH) uniform sampler2D uOriginDepth;     // this frame's depth (ray origins)
layout(binding = SSR_TRACE_HIZ) uniform sampler2D uHiZ;             // closest depth, all mips (hiz only)
#ifdef RESOLVE
layout(binding = SSR_TRACE_HITS) uniform sampler2D uHits; // half resolution: hit uv, confidence, found
#ifdef DEBUG_STEPS
layout(binding = SSR_TRACE_TRACE_STEPS) uniform sampler2D uTraceSteps; // half resolution: the trace's steps
#endif
#endif
#ifdef COMPOSITE
layout(binding = SSR_TRACE_BASE) uniform sampler2D uBase; // this frame's lit colour
layout(binding = SSR_TRACE_SPECULAR_CHROMA) uniform sampler2D uSpecularChroma; // weight / its max
#endif
#if defined(HITS) && !defined(FRAGMENT)
layout(binding = SSR_TRACE_OUT_REFLECTION, rgba32f) uniform writeonly image2D oReflection;
#elif !defined(FRAGMENT)
layout(binding = SSR_TRACE_OUT_REFLECTION, rgba16f) uniform writeonly image2D oReflection;
#endif
#ifdef DEBUG_STEPS
layout(binding = SSR_TRACE_OUT_STEPS, r32f) uniform writeonly image2D oSteps;
#endif

uniform mat4 uProj;
uniform mat4 uInvProj;
uniform bool uOrthographic; // view rays are parallel (-Z in view space), not from the origin
uniform mat4 uReproject; // this frame's view space -> the marched buffers' clip space
uniform mat4 uInvReproject;
uniform int uMaxSteps;
uniform float uStepSize;  // linear/refine: metres per step
uniform float uStride;    // dda: pixels per step
uniform float uThickness; // metres
uniform float uMaxDistance;
uniform float uEdgeFade;
uniform float uFacingFade;
uniform float uRoughnessCutoff;
uniform float uJitter; // 0..1 strength
uniform int uFrame;
uniform int uHiZLevels;

// Outside the #ifdef: the loader pastes each file once, wherever it first meets it.
#include "oct_normal.glsl"
#ifdef COMPOSITE
#include "ssr_composite.glsl"
#endif

// Size of the marched depth buffer (the reflection target may be half of it).
ivec2 fullSize() { return textureSize(uDepth, 0); }

vec3 viewFromWindow(vec2 uv, float depth) {
    vec4 v = uInvProj * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    return v.xyz / v.w;
}

// View-space z (negative in front) of a window depth.
float viewZ(float depth) {
    vec4 v = uInvProj * vec4(0.0, 0.0, depth * 2.0 - 1.0, 1.0);
    return v.z / v.w;
}

// This frame's view-space point of a texel of the marched buffers.
vec3 viewFromMarched(vec2 uv, float depth) {
    vec4 v = uInvReproject * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    return v.xyz / v.w;
}

// The marched buffers' uv and window depth of a view-space point of this frame.
vec3 toMarched(vec3 viewPos) {
    vec4 c = uReproject * vec4(viewPos, 1.0);
    return vec3(c.xy / c.w * 0.5 + 0.5, c.z / c.w * 0.5 + 0.5);
}

float sceneDepthAt(vec2 uv) {
    ivec2 q = clamp(ivec2(uv * vec2(fullSize())), ivec2(0), fullSize() - 1);
    return texelFetch(uDepth, q, 0).r;
}

bool onScreen(vec2 uv) { return all(greaterThanEqual(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0))); }

float interleavedGradientNoise(vec2 p) {
    p += float(uFrame % 64) * vec2(5.588238);
    return fract(52.9829189 * fract(dot(p, vec2(0.06711056, 0.00583715))));
}

// How far behind the visible surface at uv a view-space point is (> 0 behind), in metres.
float behindSurface(vec3 viewPos, vec2 uv) {
    float d = sceneDepthAt(uv);
    if (d >= 1.0) {
        return -1e30; // sky: nothing to hit
    }
    vec3 marched = toMarched(viewPos);
    return viewZ(d) - viewZ(clamp(marched.z, 0.0, 1.0));
}

struct Hit {
    bool found;
    vec2 uv;
    float steps;
};

Hit marchLinear(vec3 origin, vec3 dir, float jitter) {
    Hit h = Hit(false, vec2(0.0), 0.0);
    float step = max(uStepSize, 1e-3);
    int steps = min(uMaxSteps, int(uMaxDistance / step) + 1);
    float prevT = 0.0;
    for (int i = 0; i < steps; ++i) {
        float t = step * (float(i) + jitter + 1.0);
        vec3 q = origin + dir * t;
        h.steps = float(i + 1);
        if (q.z >= -1e-4) {
            break; // crossed the eye plane
        }
        vec2 uv = toMarched(q).xy;
        if (!onScreen(uv)) {
            break;
        }
        float behind = behindSurface(q, uv);
        if (behind > 0.0 && behind < uThickness) {
#if METHOD == SSR_METHOD_REFINE
            float lo = prevT;
            float hi = t;
            for (int b = 0; b < 8; ++b) {
                float mid = 0.5 * (lo + hi);
                vec3 m = origin + dir * mid;
                vec2 muv = toMarched(m).xy;
                float mb = behindSurface(m, muv);
                if (mb > 0.0 && mb < uThickness) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            uv = toMarched(origin + dir * hi).xy;
            h.steps += 8.0;
#endif
            h.found = true;
            h.uv = uv;
            return h;
        }
        prevT = t;
    }
    return h;
}

Hit marchDda(vec3 origin, vec3 dir, float jitter) {
    Hit h = Hit(false, vec2(0.0), 0.0);
    // Clip the ray at the near plane (view z = -near), found from the projection.
    float nearZ = viewZ(0.0);
    float rayLength = (origin.z + dir.z * uMaxDistance) > nearZ ? (nearZ - origin.z) / dir.z
                                                                 : uMaxDistance;
    vec3 end = origin + dir * max(rayLength, 1e-4);
    vec2 size = vec2(fullSize());
    vec4 h0 = uReproject * vec4(origin, 1.0);
    vec4 h1 = uReproject * vec4(end, 1.0);
    float k0 = 1.0 / h0.w;
    float k1 = 1.0 / h1.w;
    vec3 q0 = origin * k0;
    vec3 q1 = end * k1;
    vec2 p0 = (h0.xy * k0 * 0.5 + 0.5) * size;
    vec2 p1 = (h1.xy * k1 * 0.5 + 0.5) * size;
    // Clip the screen-space segment to the image so the loop never walks off it.
    vec2 dp = p1 - p0;
    float tEnd = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
        if (dp[axis] > 1e-6) {
            tEnd = min(tEnd, (size[axis] - 0.5 - p0[axis]) / dp[axis]);
        } else if (dp[axis] < -1e-6) {
            tEnd = min(tEnd, (0.5 - p0[axis]) / dp[axis]);
        }
    }
    tEnd = clamp(tEnd, 0.0, 1.0);
    p1 = p0 + dp * tEnd;
    q1 = mix(q0, q1, tEnd);
    k1 = mix(k0, k1, tEnd);
    if (dot(p1 - p0, p1 - p0) < 1e-4) {
        p1 += vec2(0.01);
    }
    vec2 delta = p1 - p0;
    bool permute = abs(delta.x) < abs(delta.y);
    if (permute) {
        delta = delta.yx;
        p0 = p0.yx;
        p1 = p1.yx;
    }
    float stepDir = sign(delta.x);
    float invdx = stepDir / delta.x;
    vec3 dq = (q1 - q0) * invdx;
    float dk = (k1 - k0) * invdx;
    vec2 dP = vec2(stepDir, delta.y * invdx);
    float stride = max(uStride, 1.0);
    dP *= stride;
    dq *= stride;
    dk *= stride;
    vec2 p = p0 + dP * jitter;
    float qz = q0.z + dq.z * jitter;
    float k = k0 + dk * jitter;
    float endX = p1.x * stepDir;
    float prevZ = origin.z;
    for (int i = 0; i < uMaxSteps && p.x * stepDir <= endX; ++i) {
        float rayZMin = prevZ;
        float rayZMax = (dq.z * 0.5 + qz) / (dk * 0.5 + k);
        prevZ = rayZMax;
        if (rayZMin > rayZMax) {
            float t = rayZMin;
            rayZMin = rayZMax;
            rayZMax = t;
        }
        vec2 pixel = permute ? p.yx : p;
        h.steps = float(i + 1);
        float d = texelFetch(uDepth, clamp(ivec2(pixel), ivec2(0), fullSize() - 1), 0).r;
        if (d < 1.0) {
            float sceneZ = viewZ(d);
            // Hit when the ray's depth span over this step overlaps [scene - thickness, scene].
            // Not within 3 pixels of the start: at grazing angles the ray meets its own surface.
            if (float(i) * stride > 3.0 && rayZMin <= sceneZ && rayZMax >= sceneZ - uThickness) {
                h.found = true;
                h.uv = pixel / size;
                return h;
            }
        }
        p += dP;
        qz += dq.z;
        k += dk;
    }
    return h;
}

Hit marchHiZ(vec3 origin, vec3 dir) {
    Hit h = Hit(false, vec2(0.0), 0.0);
    float nearZ = viewZ(0.0);
    float rayLength = (origin.z + dir.z * uMaxDistance) > nearZ ? (nearZ - origin.z) / dir.z
                                                                 : uMaxDistance;
    vec3 s = toMarched(origin);
    vec3 e = toMarched(origin + dir * max(rayLength, 1e-4));
    vec3 d = e - s; // window depth is affine in screen space: the ray is a line in (uv, z)
    vec2 size = vec2(fullSize());
    // Clip to the screen.
    float tMax = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
        if (d[axis] > 1e-9) {
            tMax = min(tMax, (1.0 - s[axis]) / d[axis]);
        } else if (d[axis] < -1e-9) {
            tMax = min(tMax, -s[axis] / d[axis]);
        }
    }
    int level = 0;
    // Leave the origin pixel first, so the surface the ray starts on is not its own hit.
    float texelT = 1.0 / max(length(d.xy * size), 1e-6); // t per full-resolution pixel
    float pixelT = 1.5 * texelT;
    float t = pixelT;
    float candidateFetches = 0.0; // level-0 candidates read the full-resolution depth once more
    for (int i = 0; i < uMaxSteps && t < tMax && level >= 0; ++i) {
        h.steps = float(i + 1) + candidateFetches;
        vec3 pos = s + d * t;
        // A texel of level L covers 2^L full-resolution pixels a side, except the last of a
        // row or column, which hiz_build.comp widens to the image border (odd sizes). Cells
        // are those texels: spreading the level's texel count evenly over the screen instead
        // put a cell's bounds up to half a cell away from the pixels its depth is the minimum
        // of, and rays skipped the objects in the gap (the lamps, at 1080p).
        vec2 cellUv = exp2(float(level)) / size;
        // The level's size by the mip rule, not textureSize(uHiZ, level): llvmpipe answers that
        // with one lane's level for all lanes when the level differs between them.
        vec2 lastCell = vec2(max(fullSize() >> level, ivec2(1)) - 1);
        vec2 cell = min(floor(pos.xy / cellUv), lastCell);
        float minDepth = texelFetch(uHiZ, ivec2(cell), level).r;
        // t at which the ray leaves this cell.
        vec2 upper = mix((cell + 1.0) * cellUv, vec2(1.0), equal(cell, lastCell));
        vec2 boundary = mix(cell * cellUv, upper, step(0.0, d.xy));
        vec2 tCell = vec2(1e30);
        for (int axis = 0; axis < 2; ++axis) {
            if (abs(d[axis]) > 1e-12) {
                tCell[axis] = (boundary[axis] - s[axis]) / d[axis];
            }
        }
        // Step a hundredth of a pixel past the boundary: an offset in uv would vanish in float
        // rounding at fine levels and leave the ray in the same cell until its steps ran out.
        float tExit = min(tCell.x, tCell.y) + 0.01 * texelT;
        if (pos.z < minDepth) {
            // In front of everything in the cell: does it dip below the closest depth inside it?
            float tDepth = d.z > 0.0 ? (minDepth - s.z) / d.z : 1e30;
            if (tDepth < tExit) {
                if (level == 0) {
                    // It reaches this pixel's depth inside the pixel: a hit if not too far behind.
                    vec3 hp = s + d * max(t, tDepth);
                    candidateFetches += 1.0;
                    h.steps += 1.0;
                    float behind = viewZ(sceneDepthAt(hp.xy)) - viewZ(clamp(hp.z, 0.0, 1.0));
                    if (behind >= -1e-3 && behind < uThickness) {
                        h.found = true;
                        h.uv = hp.xy;
                        return h;
                    }
                    t = tExit;
                } else {
                    // Maybe: look closer, from where the ray reaches the cell's closest depth.
                    t = max(t, tDepth);
                    level -= 1;
                }
            } else {
                t = tExit;
                level = min(level + 1, uHiZLevels - 1);
            }
        } else if (level == 0) {
            // Behind the closest surface of the pixel: a hit if not too far behind it.
            float behind = viewZ(minDepth >= 1.0 ? 1.0 : minDepth) - viewZ(clamp(pos.z, 0.0, 1.0));
            if (minDepth < 1.0 && behind < uThickness) {
                h.found = true;
                h.uv = pos.xy;
                return h;
            }
            t = tExit; // passed behind a thin object: keep going
        } else {
            level -= 1;
        }
    }
    return h;
}

// Fades hits whose ray is about to leave the screen, so the cut where rays run off it does not
// pop: by how far the ray would still travel on screen past the hit, in screen fractions along
// its own direction. A ray heading up the screen near its left border leaves through the top,
// not the left: its reflected object stays on screen as long as the reflection does, and
// fading it by the distance to the left border would only remove a correct reflection.
float edgeFade(vec2 startUv, vec2 hitUv) {
    if (uEdgeFade <= 0.0) {
        return 1.0;
    }
    vec2 dir = hitUv - startUv;
    vec2 edge = min(hitUv, 1.0 - hitUv);
    float room = min(edge.x, edge.y); // no direction (a hit at the start): the nearest border
    if (dot(dir, dir) > 1e-12) {
        dir = normalize(dir);
        room = 1e30;
        for (int axis = 0; axis < 2; ++axis) {
            if (abs(dir[axis]) > 1e-6) {
                float ahead = dir[axis] > 0.0 ? 1.0 - hitUv[axis] : hitUv[axis];
                room = min(room, max(ahead, 0.0) / abs(dir[axis]));
            }
        }
    }
    return clamp(room / uEdgeFade, 0.0, 1.0);
}

// The colour of the texel the hit lies in. Not a bilinear sample at the hit's sub-pixel
// position: that blends a one-pixel lamp post with the sky beside it, a colour no surface has.
vec3 hitColour(vec2 uv) {
    ivec2 size = textureSize(uColour, 0);
    return texelFetch(uColour, clamp(ivec2(uv * vec2(size)), ivec2(0), size - 1), 0).rgb;
}

// This frame's reflected ray at a pixel of the full-resolution depth: origin (a hair off the
// surface), direction, and the facing fade; false where the pixel does not reflect.
bool reflectedRay(ivec2 fp, out vec3 origin, out vec3 r, out float facing) {
    ivec2 size = textureSize(uOriginDepth, 0);
    vec4 nr = texelFetch(uNormalRoughness, fp, 0);
    float depth = texelFetch(uOriginDepth, fp, 0).r;
    origin = vec3(0.0);
    r = vec3(0.0, 0.0, -1.0);
    facing = 0.0;
    if (!(nr.z < uRoughnessCutoff && depth < 1.0)) {
        return false;
    }
    // The pixel's own centre: the depth read is that pixel's, so is the position.
    origin = viewFromWindow((vec2(fp) + 0.5) / vec2(size), depth);
    vec3 n = octDecode(nr.xy);
    vec3 incident = uOrthographic ? vec3(0.0, 0.0, -1.0) : normalize(origin);
    r = normalize(reflect(incident, n));
    // View space looks down -Z: r.z > 0 heads back toward the camera.
    facing = 1.0 - smoothstep(0.0, max(uFacingFade, 1e-4), r.z);
    // Start a hair off the surface so it does not hit itself.
    origin += n * 0.01;
    return true;
}

#ifdef RESOLVE
void main() {
    ivec2 q = ivec2(gl_GlobalInvocationID.xy);
    ivec2 outSize = imageSize(oReflection);
    if (any(greaterThanEqual(q, outSize))) {
        return;
    }
    vec3 origin;
    vec3 r;
    float facing;
    vec4 result = vec4(0.0);
    float steps = 0.0; // this pixel's own depth reads (its share of the trace's is added below)
    if (reflectedRay(q, origin, r, facing) && facing > 0.0) {
        // The half-resolution texel p traced full-resolution pixel 2p + 1 (see main below):
        // the four whose traced pixels surround this one.
        ivec2 hitsSize = textureSize(uHits, 0);
        ivec2 base = ivec2(floor((vec2(q) - 1.0) * 0.5));
        vec2 best = vec2(-1.0);
        float bestMiss = 1e30;
        bool neighbourHit = false;
        vec2 size = vec2(fullSize());
        for (int k = 0; k < 4; ++k) {
            ivec2 c = clamp(base + ivec2(k & 1, k >> 1), ivec2(0), hitsSize - 1);
            vec4 h = texelFetch(uHits, c, 0);
            if (h.w <= 0.0) {
                continue;
            }
            neighbourHit = true;
            steps += 2.0;
            // The neighbour's hit point, and the point of this pixel's ray nearest to it.
            vec2 huv = (floor(h.xy * size) + 0.5) / size;
            vec3 hit = viewFromMarched(huv, sceneDepthAt(huv));
            float t = dot(hit - origin, r);
            if (t <= 0.0) {
                continue;
            }
            vec3 onRay = origin + r * t;
            vec2 uv = toMarched(onRay).xy;
            if (!onScreen(uv)) {
                continue;
            }
            // Is there a surface where this ray passes? Then that is this pixel's hit.
            float behind = behindSurface(onRay, uv);
            float miss = length(hit - onRay);
            if (abs(behind) < uThickness && miss < bestMiss) {
                bestMiss = miss;
                best = uv;
            }
        }
        if (best.x < 0.0 && neighbourHit) {
            // A neighbour hit something this ray does not pass: an edge of the reflected image
            // or an object thinner than two pixels. March this pixel's own ray.
#if METHOD == SSR_METHOD_LINEAR || METHOD == SSR_METHOD_REFINE
            Hit own = marchLinear(origin, r, uJitter * interleavedGradientNoise(vec2(q)));
#elif METHOD == SSR_METHOD_DDA
            Hit own = marchDda(origin, r, uJitter * interleavedGradientNoise(vec2(q)));
#else
            Hit own = marchHiZ(origin, r);
#endif
            best = own.found ? own.uv : best;
            steps += own.steps;
        }
        if (best.x >= 0.0) {
            vec3 c = hitColour(best);
            float confidence = edgeFade(toMarched(origin).xy, best) * facing;
            if (any(isnan(c)) || any(isinf(c))) {
                confidence = 0.0;
                c = vec3(0.0);
            }
            result = vec4(c, confidence);
        }
    }
#ifdef COMPOSITE
    vec4 base = texelFetch(uBase, q, 0);
    vec2 uv = (vec2(q) + 0.5) / vec2(outSize);
    Composited c = compositePixel(uv, base.rgb, texelFetch(uNormalRoughness, q, 0),
                                  texelFetch(uOriginDepth, q, 0).r,
                                  texelFetch(uSpecularChroma, q, 0).rgb, result);
    imageStore(oReflection, q, vec4(finite(c.colour, base.rgb), base.a));
#else
    imageStore(oReflection, q, result);
#endif
#ifdef DEBUG_STEPS
    // One half-resolution ray serves a 2x2 quad: a quarter of its steps is this pixel's.
    ivec2 traced = clamp(q / 2, ivec2(0), textureSize(uTraceSteps, 0) - 1);
    float share = texelFetch(uTraceSteps, traced, 0).r * float(max(uMaxSteps, 1)) * 0.25;
    imageStore(oSteps, q, vec4((share + steps) / float(max(uMaxSteps, 1))));
#endif
}
#else
void main() {
#ifdef FRAGMENT
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 outSize = uOutSize;
#else
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 outSize = imageSize(oReflection);
    if (any(greaterThanEqual(p, outSize))) {
        return;
    }
#endif
    // The full-resolution pixel this one traces: itself, or at half resolution pixel 2p + 1, and
    // the ray starts at that pixel's centre (its depth is that pixel's, not the quad corner's).
    ivec2 fullPixels = textureSize(uOriginDepth, 0);
    ivec2 fp = outSize == fullPixels ? p : min(p * 2 + 1, fullPixels - 1);
    vec4 result = vec4(0.0);
    float steps = 0.0;
    vec3 origin;
    vec3 r;
    float facing;
    if (reflectedRay(fp, origin, r, facing)) {
        if (facing > 0.0) {
            float jitter = uJitter * interleavedGradientNoise(vec2(p));
#if METHOD == SSR_METHOD_LINEAR || METHOD == SSR_METHOD_REFINE
            Hit hit = marchLinear(origin, r, jitter);
#elif METHOD == SSR_METHOD_DDA
            Hit hit = marchDda(origin, r, jitter);
#else
            Hit hit = marchHiZ(origin, r);
#endif
            steps = hit.steps;
            if (hit.found) {
                float fade = edgeFade(toMarched(origin).xy, hit.uv);
                vec3 c = hitColour(hit.uv);
                float confidence = fade * facing;
                if (any(isnan(c)) || any(isinf(c))) {
                    confidence = 0.0;
                    c = vec3(0.0);
                }
                result = vec4(c, confidence);
#ifdef HITS
                result = vec4(hit.uv, confidence, 1.0);
#endif
            }
        }
    }
#ifdef FRAGMENT
    oReflectionFragment = result;
#else
    imageStore(oReflection, p, result);
#endif
#ifdef DEBUG_STEPS
    imageStore(oSteps, p, vec4(steps / float(max(uMaxSteps, 1))));
#endif
}
#endif
