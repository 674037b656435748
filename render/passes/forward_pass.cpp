#include "render/passes/forward_pass.h"

#include "render/frame_plan.h"
#include "render/frustum.h"
#include "shaders/environment_interface.h"
#include "shaders/forward_interface.h"
#include "shaders/light_cluster_interface.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cliphud {
namespace {

// The frame's matrices and eye, with the scene mirrored for a planar reflection.
struct FrameView {
    glm::mat4 view, proj, viewProj;
    glm::vec3 eye;
    glm::vec3 towardEye; // orthographic: the direction toward the eye from every point
    bool orthographic;
};

FrameView frameView(const ForwardFrame& f) {
    // Mirroring: view * M with M the reflection about y = h, which flips the winding.
    const glm::mat4 mirror = f.mirrored ? mirrorAboutHeight(f.mirrorHeight) : glm::mat4(1.0f);
    FrameView v;
    v.view = f.camera.view() * mirror;
    v.proj = f.camera.projection(f.aspect);
    v.viewProj = v.proj * v.view;
    v.eye = glm::vec3(mirror * glm::vec4(f.camera.eye, 1.0f));
    v.towardEye = glm::vec3(mirror * glm::vec4(f.camera.backward(), 0.0f));
    v.orthographic = f.camera.orthographic;
    return v;
}

// The fixed-function state of the opaque draws; endPass puts back what other passes expect.
void beginPass(const ForwardFrame& f, GLuint framebuffer, const CullResult& cull,
               gl::Buffer& instanceStream) {
    if (f.mirrored) {
        glFrontFace(GL_CW);
        glEnable(GL_CLIP_DISTANCE0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, f.width, f.height);
    // The surface base colour target is sRGB: stored with 8 bits where the eye needs them.
    if (f.deferDirect) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    if (f.samples > 1) {
        glEnable(GL_MULTISAMPLE);
    }
    glPointSize(f.pointSize);
    cull.instances.bind(instanceStream, FORWARD_INSTANCES); // the view's visible instances
}

// Attachments 1 and up (normal+roughness, specular chroma, the deferred surface data) are
// written only by the opaque draws; unused ones are masked too, which costs nothing.
void maskReflectionTargets(bool withNormals, GLboolean write) {
    if (withNormals) {
        for (GLuint i = 1; i <= 5; ++i) {
            glColorMaski(i, write, write, write, write);
        }
    }
}

// Blended draws write neither depth nor normal+roughness, so the screen-space passes see the
// opaque surface behind them.
void beginBlending(bool withNormals) {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    maskReflectionTargets(withNormals, GL_FALSE);
}

// Back to the state the other passes assume, textures and vertex array unbound.
void endPass(bool withNormals) {
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glDisable(GL_CLIP_DISTANCE0);
    maskReflectionTargets(withNormals, GL_TRUE);
    for (GLuint slot = 0; slot < FORWARD_SLOTS; ++slot) {
        glBindTextureUnit(slot, 0);
        glBindSampler(slot, 0);
    }
    glBindTextureUnit(FORWARD_UNIT_SCENE_COLOUR, 0);
    glBindVertexArray(0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, FORWARD_INSTANCES, 0);
    glPointSize(1.0f);
    EnvironmentLighting::unbind();
    unbindPunctualLights();
}

// Where no opaque draw wrote depth, the background: the environment (the built-in sky drawn with
// its sun disc, or the environment cubemap at mip 0), or nothing (the clear's flat black) with
// env.background=false or no environment. Leaves the material program bound.
void drawSky(const gl::Program& sky, const gl::Program& material, GLuint emptyVao,
             const ForwardFrame& f, const FrameView& v, bool withNormals) {
    const EnvironmentRequest* env = f.environment ? f.environment->held() : nullptr;
    if (!f.env.background || env == nullptr) {
        return;
    }
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    maskReflectionTargets(withNormals, GL_FALSE);
    sky.use();
    f.environment->bind(sky, f.env);
    sky.set("uBackground",
            env->source == EnvironmentSource::Sky ? ENV_BACKGROUND_SKY : ENV_BACKGROUND_CUBE);
    sky.set("uInvViewProj", glm::inverse(v.proj * glm::mat4(glm::mat3(v.view))));
    sky.set("uOrthographic", v.orthographic ? 1 : 0);
    const SkyParameters parameters = skyParameters(*f.scene);
    sky.set("uSunDirection", parameters.sunDirection);
    sky.set("uSunRadiance", parameters.sunRadiance);
    sky.set("uSkyZenith", env->skyZenith);
    sky.set("uSkyHorizon", env->skyHorizon);
    glBindVertexArray(emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    maskReflectionTargets(withNormals, GL_TRUE);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    material.use();
}

// Uniforms that are the same for every draw of the frame; leaves the material program bound.
void setFrameUniforms(const gl::Program& p, const ForwardFrame& f, const FrameView& v,
                      bool withNormals) {
    p.use();
    p.set("uViewProj", v.viewProj);
    p.set("uView", v.view);
    p.set("uEye", v.eye);
    p.set("uOrthographic", v.orthographic ? 1 : 0);
    p.set("uTowardEye", v.towardEye);
    // Keep only what is above the mirror plane (a hair below, so the plane's own edge is kept).
    p.set("uClipPlane", f.mirrored ? glm::vec4(0.0f, 1.0f, 0.0f, -f.mirrorHeight + 1e-3f)
                                   : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (f.environment) {
        f.environment->bind(p, f.env);
    } else {
        p.set("uEnvIrradiance", ENV_IRRADIANCE_NONE);
    }
    // Deferred shading writes normals for itself: reflections wait for SSR only when it runs.
    p.set("uDeferReflections", withNormals && f.writeNormals ? 1 : 0);
    p.set("uDeferDirect", f.deferDirect ? 1 : 0);
    p.set("uHasSceneColour", 0); // the transmission stage sets it after binding the copy
    bindPunctualLights(p, f);
}

const Material& materialOf(const Scene& scene, const GpuDraw& d) {
    static const Material fallback;
    return d.material >= 0 ? scene.materials[std::size_t(d.material)] : fallback;
}

// Opaque and masked draws first, then (in a frame with the scene colour's copy) transmissive
// ones, then blended ones.
enum class DrawStage { Opaque, Transmissive, Blended };

struct DrawItem {
    int draw;
    float distance;
    DrawStage stage;
};

// Opaque and masked first (sorted front to back for early depth rejection), the others back to
// front (so each blends over, or refracts, what is behind it). Without the copy (`withCopy`
// false) transmissive draws are blended ones.
// Orthographic: by depth along the view instead of distance, since every ray is parallel (a
// near object off to the side can be further from the eye than a far one straight ahead).
std::vector<DrawItem> sortedItems(const Scene& scene, const GpuScene& gpu, const CullResult& cull,
                                  const FrameView& v, bool withCopy) {
    std::vector<DrawItem> items;
    for (int i : cull.visibleDraws) {
        const GpuDraw& d = gpu.draws()[std::size_t(i)];
        const Material& m = materialOf(scene, d);
        // A skinned mesh is wherever its joints put it, not at its node.
        glm::vec3 centre =
            d.worldSpace
                ? scene.primitiveWorldBounds(std::size_t(d.node), std::size_t(d.meshPrimitive))
                      .centre()
                : glm::vec3(scene.nodes[std::size_t(d.node)].world[3]);
        const float distance =
            v.orthographic ? glm::dot(v.eye - centre, v.towardEye) : glm::distance(centre, v.eye);
        const DrawStage stage = m.alphaMode == AlphaMode::Blend ? DrawStage::Blended
                                : !m.transmission.transmits()   ? DrawStage::Opaque
                                : withCopy                      ? DrawStage::Transmissive
                                                                : DrawStage::Blended;
        items.push_back({i, distance, stage});
    }
    std::stable_sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) {
        if (a.stage != b.stage) {
            return a.stage < b.stage;
        }
        return a.stage != DrawStage::Opaque ? a.distance > b.distance : a.distance < b.distance;
    });
    return items;
}

// The first item of `stage` or a later one.
std::vector<DrawItem>::const_iterator firstOf(const std::vector<DrawItem>& items, DrawStage stage) {
    return std::find_if(items.begin(), items.end(),
                        [stage](const DrawItem& item) { return item.stage >= stage; });
}

// The uniforms of texture slot N: uHasTexture[N], uTexCoord[N], uTexTransform[N].
struct SlotUniforms {
    std::string has, coord, transform;
};

const SlotUniforms& slotUniforms(int slot) {
    static const std::vector<SlotUniforms> names = [] {
        std::vector<SlotUniforms> out;
        for (int i = 0; i < FORWARD_SLOTS; ++i) {
            std::string n = "[" + std::to_string(i) + "]";
            out.push_back({"uHasTexture" + n, "uTexCoord" + n, "uTexTransform" + n});
        }
        return out;
    }();
    return names[std::size_t(slot)];
}

void bindSlot(const gl::Program& p, GpuScene& gpu, int slot, const TextureRef& t, bool srgb) {
    GLuint tex = t.valid() ? gpu.texture(t.image, srgb) : 0;
    const SlotUniforms& u = slotUniforms(slot);
    p.set(u.has.c_str(), tex != 0 ? 1 : 0);
    p.set(u.coord.c_str(), t.texCoord);
    p.set(u.transform.c_str(), t.uvTransform());
    // Unit bound even when unused: every sampler in the array needs a valid texture type.
    glBindTextureUnit(GLuint(slot), tex);
    glBindSampler(GLuint(slot), gpu.sampler(t.sampler));
}

// The material extensions' lobes (material_lobes.glsl): a flag each, and their values and
// textures only where the material has the extension (the shader reads no more than that).
void setExtensionUniforms(const gl::Program& p, GpuScene& gpu, const Material& m) {
    const Clearcoat& coat = m.clearcoat;
    p.set("uClearcoat", coat.enabled() ? coat.factor : 0.0f);
    if (coat.enabled()) {
        p.set("uClearcoatRoughness", coat.roughness);
        p.set("uClearcoatNormalScale", coat.normalScale);
        bindSlot(p, gpu, FORWARD_SLOT_CLEARCOAT, coat.texture, false);
        bindSlot(p, gpu, FORWARD_SLOT_CLEARCOAT_ROUGHNESS, coat.roughnessTexture, false);
        bindSlot(p, gpu, FORWARD_SLOT_CLEARCOAT_NORMAL, coat.normalTexture, false);
    }
    const SpecularGlossiness& sg = m.specularGlossiness;
    p.set("uSpecularGlossiness", sg.present ? 1 : 0);
    if (sg.present) {
        p.set("uSpecularGlossinessSpecular", sg.specular);
        p.set("uGlossiness", sg.glossiness);
        bindSlot(p, gpu, FORWARD_SLOT_SPECULAR_COLOUR, sg.texture, true);
    }
    // Specular-glossiness sets F0 itself; KHR_materials_specular applies to metallic-roughness.
    const bool specular = m.specular.present && !sg.present;
    p.set("uSpecularLayer", specular ? 1 : 0);
    if (specular) {
        p.set("uSpecularFactor", m.specular.factor);
        p.set("uSpecularColour", m.specular.colour);
        bindSlot(p, gpu, FORWARD_SLOT_SPECULAR, m.specular.texture, false);
        bindSlot(p, gpu, FORWARD_SLOT_SPECULAR_COLOUR, m.specular.colourTexture, true);
    }
    const Sheen& sheen = m.sheen;
    p.set("uSheen", sheen.enabled() ? 1 : 0);
    if (sheen.enabled()) {
        p.set("uSheenColour", sheen.colour);
        p.set("uSheenRoughness", sheen.roughness);
        bindSlot(p, gpu, FORWARD_SLOT_SHEEN_COLOUR, sheen.colourTexture, true);
        bindSlot(p, gpu, FORWARD_SLOT_SHEEN_ROUGHNESS, sheen.roughnessTexture, false);
    }
}

// KHR_materials_transmission and KHR_materials_volume (transmission.glsl).
void setTransmissionUniforms(const gl::Program& p, GpuScene& gpu, const Transmission& t) {
    p.set("uTransmission", t.factor);
    p.set("uThickness", t.thickness);
    p.set("uAttenuationDistance",
          std::isfinite(t.attenuationDistance) ? t.attenuationDistance : 0.0f);
    p.set("uAttenuationColour", t.attenuationColour);
    // Bound only for glass: transmission.glsl reads its slots only where uTransmission > 0.
    if (t.transmits()) {
        bindSlot(p, gpu, FORWARD_SLOT_TRANSMISSION, t.texture, false);
        bindSlot(p, gpu, FORWARD_SLOT_THICKNESS, t.thicknessTexture, false);
    }
}

void setMaterialUniforms(const gl::Program& p, GpuScene& gpu, const Material& m,
                         const GpuPrimitive& prim, const glm::mat4& model, float roughnessCutoff) {
    p.set("uModel", model);
    p.set("uNormalMatrix", glm::inverseTranspose(glm::mat3(model)));
    p.set("uBaseColour", m.baseColor);
    p.set("uMetallic", m.metallic);
    p.set("uRoughness", m.roughness);
    p.set("uIor", m.ior);
    // KHR_materials_unlit: the base colour alone, so no emission either.
    p.set("uEmissive", m.unlit ? glm::vec3(0.0f) : m.emissive * m.emissiveStrength);
    p.set("uNormalScale", m.normalScale);
    p.set("uOcclusionStrength", m.occlusionStrength);
    p.set("uAlphaMode", int(m.alphaMode));
    p.set("uAlphaCutoff", m.alphaCutoff);
    p.set("uReflective", materialReflects(m, roughnessCutoff) ? 1.0f : 0.0f);
    p.set("uHasTangents", prim.hasTangents ? 1 : 0);
    p.set("uUnlit", prim.unlit || m.unlit ? 1 : 0);
    setTransmissionUniforms(p, gpu, m.transmission);
    static const TextureRef kNone;
    const TextureRef* refs[FORWARD_FIRST_EXTENSION_SLOT] = {};
    refs[FORWARD_SLOT_BASE_COLOUR] = &m.baseColorTexture;
    refs[FORWARD_SLOT_METALLIC_ROUGHNESS] = &m.metallicRoughnessTexture;
    refs[FORWARD_SLOT_NORMAL] = &m.normalTexture;
    refs[FORWARD_SLOT_OCCLUSION] = &m.occlusionTexture;
    refs[FORWARD_SLOT_EMISSIVE] = m.unlit ? &kNone : &m.emissiveTexture;
    for (int slot = 0; slot < FORWARD_FIRST_EXTENSION_SLOT; ++slot) {
        bool srgb = slot == FORWARD_SLOT_BASE_COLOUR || slot == FORWARD_SLOT_EMISSIVE;
        bindSlot(p, gpu, slot, *refs[slot], srgb);
    }
    setExtensionUniforms(p, gpu, m);
}

// `instances` copies of the primitive (starting at the program's uFirstInstance) with the front
// face clockwise when `flipped`.
void drawInstances(const GpuPrimitive& prim, bool flipped, int instances) {
    if (instances <= 0) {
        return;
    }
    glFrontFace(flipped ? GL_CW : GL_CCW);
    if (prim.indexed) {
        glDrawElementsInstanced(prim.mode, prim.count, GL_UNSIGNED_INT, nullptr, instances);
    } else {
        glDrawArraysInstanced(prim.mode, 0, prim.count, instances);
    }
}

// Draws [first, last) with the material program, in order; whether they blend is the caller's.
// A transmissive draw among blended ones without the copy blends premultiplied
// (transmission.glsl's fallback).
void drawItems(const gl::Program& p, const ForwardFrame& f, const CullResult& cull,
               std::vector<DrawItem>::const_iterator first,
               std::vector<DrawItem>::const_iterator last) {
    const Scene& scene = *f.scene;
    GpuScene& gpu = *f.gpu;
    bool premultiplied = false;
    for (auto item = first; item != last; ++item) {
        const GpuDraw& d = gpu.draws()[std::size_t(item->draw)];
        const GpuPrimitive& prim = gpu.primitives()[std::size_t(d.primitive)];
        if (prim.count == 0) {
            continue;
        }
        const Material& m = materialOf(scene, d);
        const bool fallback = m.transmission.transmits() && item->stage == DrawStage::Blended &&
                              !(f.transmission && !f.mirrored);
        if (fallback != premultiplied) {
            premultiplied = fallback;
            glBlendFuncSeparate(fallback ? GL_ONE : GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                GL_ONE_MINUS_SRC_ALPHA);
        }
        // Skinned vertices come out of the deform pass in world space already.
        static const glm::mat4 kIdentity(1.0f);
        const glm::mat4& world = d.worldSpace ? kIdentity : scene.nodes[std::size_t(d.node)].world;
        setMaterialUniforms(p, gpu, m, prim, world, f.roughnessCutoff);
        if (m.doubleSided) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
        // A mirrored node (negative determinant) turns its triangles' winding over, and so does
        // the planar reflection's mirror: the front face follows both, for culling and for
        // gl_FrontFacing (a double-sided back face's normal).
        const bool flipped = (glm::determinant(glm::mat3(world)) < 0.0f) != f.mirrored;
        glBindVertexArray(gpu.vertexArray(d));
        const InstanceRange& r = cull.ranges[std::size_t(item->draw)];
        if (r.first < 0) {
            p.set("uFirstInstance", -1);
            drawInstances(prim, flipped, 1);
        } else {
            // A mirrored instance turns the winding once more: its own draw, other front face.
            p.set("uFirstInstance", r.first);
            drawInstances(prim, flipped, r.upright);
            p.set("uFirstInstance", r.first + r.upright);
            drawInstances(prim, !flipped, r.mirrored);
        }
    }
    glFrontFace(f.mirrored ? GL_CW : GL_CCW); // the pass's own, as beginPass set it
    if (premultiplied) {
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
}

} // namespace

void bindPunctualLights(const gl::Program& p, const ForwardFrame& f) {
    f.lights->bind(FORWARD_LIGHTS);
    p.set("uLightCount", f.lights->count());
    if (f.shadows) {
        f.shadows->bind();
    }
    if (f.clusters) {
        f.clusters->bind(p);
    } else {
        p.set("uClustered", 0);
    }
}

void unbindPunctualLights() {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_GRID, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LIGHT_CLUSTER_INDICES, 0);
    ShadowMaps::unbind();
}

SkyParameters skyParameters(const Scene& scene) {
    SkyParameters sky{scene.skyZenith, scene.skyHorizon, glm::normalize(scene.sun.direction),
                      scene.sun.colour * scene.sun.intensity};
    for (const Light& l : scene.lights) {
        if (l.type == Light::Type::Directional && l.node >= 0) {
            sky.sunDirection =
                glm::normalize(-glm::vec3(scene.nodes[std::size_t(l.node)].world[2]));
            sky.sunRadiance = l.colour * l.intensity;
            break;
        }
    }
    return sky;
}

glm::mat4 mirrorAboutHeight(float height) {
    glm::mat4 m(1.0f);
    m[1][1] = -1.0f;
    m[3][1] = 2.0f * height;
    return m;
}

CullResult cullDraws(const Scene& scene, const GpuScene& gpu, const glm::mat4& viewProj,
                     bool infiniteFar, bool enabled, const LodSelection* lod) {
    CullResult result;
    Frustum frustum(viewProj, infiniteFar);
    std::vector<char> seen(scene.materials.size() + 1, 0);
    const auto& draws = gpu.draws();
    result.ranges.assign(draws.size(), InstanceRange{});
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const GpuDraw& d = draws[i];
        if (lod && d.firstInstance < 0 && !lod->drawn(scene, d.node)) {
            continue; // another level of its object is drawn: not culled, not drawn
        }
        // An instanced draw is kept while any of its instances may be seen (each instance is
        // tested then); a deformed one while its moved mesh may be.
        if (enabled && !frustum.intersects(scene.primitiveWorldBounds(
                           std::size_t(d.node), std::size_t(d.meshPrimitive)))) {
            ++result.culled;
            continue;
        }
        if (d.firstInstance >= 0) {
            const InstanceRange r =
                result.instances.add(scene, gpu, d, enabled ? &frustum : nullptr, lod);
            if (r.count() == 0) {
                ++result.culled;
                continue;
            }
            result.ranges[i] = r;
        }
        result.visibleDraws.push_back(int(i));
        std::size_t slot = std::size_t(d.material + 1);
        if (!seen[slot]) {
            seen[slot] = 1;
            result.visibleMaterials.push_back(d.material);
        }
    }
    return result;
}

ForwardPass::ForwardPass()
    : mMaterial(
          (requireForwardTextureUnits(), gl::Program::graphics("forward.vert", "forward.frag"))),
      mSky(gl::Program::graphics("fullscreen.vert", "sky.frag")) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    mEmptyVao = gl::VertexArrayHandle(vao);
}

ForwardOutputs ForwardPass::add(FrameGraph& graph, const ForwardFrame& frame,
                                const CullResult& cull, const std::string& reason,
                                const std::string& passName) {
    ForwardOutputs out;
    graph.addPass(passName, reason, [&](PassBuilder& b) {
        TextureDesc colour{GL_RGBA16F, frame.width, frame.height, frame.samples, 1};
        TextureDesc depth{GL_DEPTH_COMPONENT32F, frame.width, frame.height, frame.samples, 1};
        std::string prefix = frame.mirrored ? "planar " : "";
        out.colour = b.create(prefix + "hdr colour", colour);
        out.depth = b.create(prefix + "depth", depth);
        if (frame.writeNormals || frame.deferDirect) {
            out.normalRoughness = b.create("normal+roughness", colour);
            TextureDesc chroma = colour;
            chroma.format = GL_RGB10_A2;
            out.specularChroma = b.create("specular chroma", chroma);
        }
        if (frame.deferDirect) {
            TextureDesc base = colour;
            base.format = GL_SRGB8_ALPHA8;
            out.surfaceBase = b.create("surface base", base);
            out.surfaceShape = b.create("surface shape", colour);
            TextureDesc viewDepth = colour;
            viewDepth.format = GL_R32F;
            out.surfaceDepth = b.create("surface depth", viewDepth);
        }
        ForwardOutputs ids = out;
        ForwardFrame f = frame;
        const CullResult* c = &cull;
        return [this, ids, f, c](PassContext& ctx) {
            GLuint fb = ctx.framebuffer(attachments(ids), ids.depth);
            const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            const float noReflection[4] = {0.0f, 0.0f, 2.0f, 0.0f};
            const float unlit[4] = {0.0f, 0.0f, 0.0f, 0.0f}; // roughness 0: nothing to light
            const float far = 1.0f;
            glClearNamedFramebufferfv(fb, GL_COLOR, 0, black);
            if (ids.normalRoughness >= 0) {
                glClearNamedFramebufferfv(fb, GL_COLOR, 1, noReflection);
                glClearNamedFramebufferfv(fb, GL_COLOR, 2, black);
            }
            if (ids.surfaceShape >= 0) {
                glClearNamedFramebufferfv(fb, GL_COLOR, 3, unlit);
                glClearNamedFramebufferfv(fb, GL_COLOR, 4, unlit);
                glClearNamedFramebufferfv(fb, GL_COLOR, 5, unlit);
            }
            glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &far);
            draw(f, *c, fb, ids.normalRoughness >= 0);
        };
    });
    return out;
}

std::vector<ResourceId> ForwardPass::attachments(const ForwardOutputs& t) {
    std::vector<ResourceId> colours{t.colour};
    for (ResourceId r :
         {t.normalRoughness, t.specularChroma, t.surfaceBase, t.surfaceShape, t.surfaceDepth}) {
        if (r >= 0) {
            colours.push_back(r);
        }
    }
    return colours;
}

void ForwardPass::draw(const ForwardFrame& f, const CullResult& cull, GLuint framebuffer,
                       bool withNormals) {
    const FrameView v = frameView(f);
    const bool withCopy = f.transmission && !f.mirrored;
    beginPass(f, framebuffer, cull, mInstanceStream);
    setFrameUniforms(mMaterial, f, v, withNormals);
    const std::vector<DrawItem> items = sortedItems(*f.scene, *f.gpu, cull, v, withCopy);
    // The sky fills what the opaque draws left, before the blended draws can cover it.
    const auto firstOther = firstOf(items, DrawStage::Transmissive);
    drawItems(mMaterial, f, cull, items.begin(), firstOther);
    drawSky(mSky, mMaterial, mEmptyVao.get(), f, v, withNormals);
    // With the copy, the rest waits for the transmission stage; with deferred shading for the
    // opaque pixels to be lit (forward-blend); otherwise it is all blended here.
    if (!withCopy && !f.deferDirect && firstOther != items.end()) {
        beginBlending(withNormals);
        drawItems(mMaterial, f, cull, firstOther, items.end());
    }
    endPass(withNormals);
}

void ForwardPass::addTransmission(FrameGraph& graph, const ForwardFrame& frame,
                                  const CullResult& cull, const ForwardOutputs& targets,
                                  ResourceId sceneColour, const std::string& reason) {
    graph.addPass(sceneColour >= 0 ? "transmission" : "forward-blend", reason, [&](PassBuilder& b) {
        if (sceneColour >= 0) {
            b.read(sceneColour);
        }
        b.write(targets.colour);
        b.write(targets.depth);
        if (targets.normalRoughness >= 0) {
            b.write(targets.normalRoughness);
            b.write(targets.specularChroma);
        }
        const ForwardOutputs ids = targets;
        const ForwardFrame f = frame;
        const CullResult* c = &cull;
        return [this, ids, f, c, sceneColour](PassContext& ctx) {
            std::vector<ResourceId> colours{ids.colour};
            if (ids.normalRoughness >= 0) {
                colours.push_back(ids.normalRoughness);
                colours.push_back(ids.specularChroma);
            }
            drawTransmission(f, *c, ctx.framebuffer(colours, ids.depth), ids.normalRoughness >= 0,
                             sceneColour >= 0 ? ctx.texture(sceneColour) : 0);
        };
    });
}

void ForwardPass::drawTransmission(const ForwardFrame& f, const CullResult& cull,
                                   GLuint framebuffer, bool withNormals, GLuint sceneColour) {
    const FrameView v = frameView(f);
    // What is drawn here is never deferred: no surface data to write, no sRGB target.
    ForwardFrame stage = f;
    stage.deferDirect = false;
    beginPass(stage, framebuffer, cull, mInstanceStream);
    setFrameUniforms(mMaterial, stage, v, withNormals);
    const bool withCopy = sceneColour != 0;
    mMaterial.set("uHasSceneColour", withCopy ? 1 : 0);
    glBindTextureUnit(FORWARD_UNIT_SCENE_COLOUR, sceneColour);
    const std::vector<DrawItem> items = sortedItems(*f.scene, *f.gpu, cull, v, withCopy);
    // Transmissive draws write depth (a double-sided glass keeps its nearest face) and, with
    // roughness 2, mark their pixels as not reflecting; blended ones after them, over both.
    const auto first = firstOf(items, DrawStage::Transmissive);
    const auto firstBlended = firstOf(items, DrawStage::Blended);
    drawItems(mMaterial, f, cull, first, firstBlended);
    if (firstBlended != items.end()) {
        beginBlending(withNormals);
        drawItems(mMaterial, f, cull, firstBlended, items.end());
    }
    endPass(withNormals);
}

} // namespace cliphud
