#include "render/shadows/shadow_maps.h"

#include "render/frustum.h"
#include "render/gl/gl_error.h"
#include "shaders/forward_interface.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <string>

namespace cliphud {
namespace {

// A depth texture sampled with hardware comparison (less-or-equal) and bilinear filtering, so
// one tap is already a 2 x 2 PCF.
void setComparison(GLuint texture) {
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTextureParameteri(texture, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
}

bool casts(const Material& m, const GpuPrimitive& prim) {
    return prim.count > 0 && prim.mode == GL_TRIANGLES && m.alphaMode != AlphaMode::Blend &&
           !m.transmission.transmits();
}

} // namespace

void requireForwardTextureUnits() {
    static const GLint units = [] {
        GLint n = 0;
        glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &n);
        return n;
    }();
    if (units < FORWARD_UNITS_NEEDED) {
        throw gl::GlError("this OpenGL device has " + std::to_string(units) +
                          " fragment texture units; the forward pass binds " +
                          std::to_string(FORWARD_UNITS_NEEDED) +
                          " (materials, environment and shadow maps)");
    }
}

ShadowMaps::ShadowMaps() : mDepth(gl::Program::graphics("forward.vert", "shadow_depth.frag")) {
    requireForwardTextureUnits();
    GLuint fb = 0;
    glCreateFramebuffers(1, &fb);
    mFramebuffer = gl::FramebufferHandle(fb);
}

void ShadowMaps::prepare(ShadowLayout layout, const LodSelection* lod) {
    mLayout = std::move(layout);
    mLod = lod;
    if (mLayout.layers == 0) {
        mCascades.reset();
        mCascadeLayers = 0;
    } else if (!mCascades || mCascadeSize != mLayout.mapSize || mCascadeLayers != mLayout.layers) {
        GLuint t = 0;
        glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &t);
        glTextureStorage3D(t, 1, GL_DEPTH_COMPONENT32F, mLayout.mapSize, mLayout.mapSize,
                           mLayout.layers);
        setComparison(t);
        mCascades = gl::TextureHandle(t);
        mCascadeSize = mLayout.mapSize;
        mCascadeLayers = mLayout.layers;
    }
    if (mLayout.atlasSize.x == 0) {
        mAtlas.reset();
        mAtlasSize = glm::ivec2(0);
    } else if (!mAtlas || mAtlasSize != mLayout.atlasSize) {
        GLuint t = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &t);
        glTextureStorage2D(t, 1, GL_DEPTH_COMPONENT32F, mLayout.atlasSize.x, mLayout.atlasSize.y);
        setComparison(t);
        mAtlas = gl::TextureHandle(t);
        mAtlasSize = mLayout.atlasSize;
    }
    const std::size_t bytes =
        sizeof(GpuShadowHeader) +
        std::max<std::size_t>(1, mLayout.records.size()) * sizeof(GpuShadowRecord);
    if (!mRecords || bytes > mRecordCapacity) {
        mRecordCapacity = std::max(bytes, mRecordCapacity * 2);
        GLuint b = 0;
        glCreateBuffers(1, &b);
        glNamedBufferStorage(b, GLsizeiptr(mRecordCapacity), nullptr, GL_DYNAMIC_STORAGE_BIT);
        mRecords = gl::BufferHandle(b);
    }
    glNamedBufferSubData(mRecords.get(), 0, sizeof(GpuShadowHeader), &mLayout.header);
    if (!mLayout.records.empty()) {
        glNamedBufferSubData(mRecords.get(), sizeof(GpuShadowHeader),
                             GLsizeiptr(mLayout.records.size() * sizeof(GpuShadowRecord)),
                             mLayout.records.data());
    }
}

void ShadowMaps::release() {
    mLayout = ShadowLayout();
    mLod = nullptr;
    mCascades.reset();
    mAtlas.reset();
    mRecords.reset();
    mCascadeLayers = mCascadeSize = 0;
    mAtlasSize = glm::ivec2(0);
    mRecordCapacity = 0;
}

std::size_t ShadowMaps::byteSize() const {
    const std::size_t cascade = std::size_t(mCascadeSize) * std::size_t(mCascadeSize) * 4u;
    const std::size_t atlas = std::size_t(mAtlasSize.x) * std::size_t(mAtlasSize.y) * 4u;
    return cascade * std::size_t(mCascadeLayers) + atlas + mRecordCapacity;
}

void ShadowMaps::addPasses(FrameGraph& graph, const Scene& scene, GpuScene& gpu, float depthBias,
                           const std::string& cascadesWhy, const std::string& spotsWhy) {
    if (!mLayout.cascades.empty()) {
        graph.addPass("shadow-cascades", cascadesWhy, [&](PassBuilder& b) {
            b.markOutput();
            const Scene* s = &scene;
            GpuScene* g = &gpu;
            return [this, s, g, depthBias](PassContext&) { renderCascades(*s, *g, depthBias); };
        });
    }
    if (!mLayout.spots.empty()) {
        graph.addPass("shadow-spots", spotsWhy, [&](PassBuilder& b) {
            b.markOutput();
            const Scene* s = &scene;
            GpuScene* g = &gpu;
            return [this, s, g, depthBias](PassContext&) { renderSpots(*s, *g, depthBias); };
        });
    }
}

void ShadowMaps::renderCascades(const Scene& scene, GpuScene& gpu, float depthBias) const {
    drawViews(scene, gpu, mLayout.cascades, mCascades.get(), true, depthBias);
}

void ShadowMaps::renderSpots(const Scene& scene, GpuScene& gpu, float depthBias) const {
    drawViews(scene, gpu, mLayout.spots, mAtlas.get(), false, depthBias);
}

void ShadowMaps::drawViews(const Scene& scene, GpuScene& gpu, const std::vector<ShadowView>& views,
                           GLuint texture, bool layered, float depthBias) const {
    if (views.empty() || texture == 0) {
        return;
    }
    const GLuint fb = mFramebuffer.get();
    glNamedFramebufferDrawBuffer(fb, GL_NONE);
    glNamedFramebufferReadBuffer(fb, GL_NONE);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    // Both faces cast: an open mesh (a sign, a roof plane) still throws a shadow.
    glDisable(GL_CULL_FACE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(depthBias, depthBias);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    mDepth.use();
    mDepth.set("uClipPlane", glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    static const Material kDefault;
    static const glm::mat4 kIdentity(1.0f);
    // Each view's visible instances of the instanced draws, all views' in one upload.
    const std::vector<GpuDraw>& draws = gpu.draws();
    std::vector<std::vector<InstanceRange>> ranges(views.size());
    mVisible.clear();
    for (std::size_t v = 0; v < views.size(); ++v) {
        ranges[v].assign(draws.size(), InstanceRange{});
        const Frustum frustum(views[v].viewProj);
        for (std::size_t i = 0; i < draws.size(); ++i) {
            if (draws[i].firstInstance >= 0) {
                ranges[v][i] = mVisible.add(scene, gpu, draws[i], &frustum, mLod);
            }
        }
    }
    mVisible.bind(mInstanceStream, FORWARD_INSTANCES);
    int attachedLayer = -2;
    for (std::size_t v = 0; v < views.size(); ++v) {
        const ShadowView& view = views[v];
        if (layered && view.layer != attachedLayer) {
            glNamedFramebufferTextureLayer(fb, GL_DEPTH_ATTACHMENT, texture, 0, view.layer);
            attachedLayer = view.layer;
        } else if (!layered && attachedLayer == -2) {
            glNamedFramebufferTexture(fb, GL_DEPTH_ATTACHMENT, texture, 0);
            attachedLayer = -1;
        }
        glViewport(view.viewport.x, view.viewport.y, view.viewport.z, view.viewport.w);
        glEnable(GL_SCISSOR_TEST);
        glScissor(view.viewport.x, view.viewport.y, view.viewport.z, view.viewport.w);
        const float far = 1.0f;
        glClearBufferfv(GL_DEPTH, 0, &far);
        mDepth.set("uViewProj", view.viewProj);
        const Frustum frustum(view.viewProj);
        for (std::size_t i = 0; i < draws.size(); ++i) {
            const GpuDraw& d = draws[i];
            const InstanceRange& r = ranges[v][i];
            if (d.firstInstance >= 0 && r.count() == 0) {
                continue; // none of its instances reach this view
            }
            if (mLod && d.firstInstance < 0 && !mLod->drawn(scene, d.node)) {
                continue; // another level of its object is drawn
            }
            const GpuPrimitive& prim = gpu.primitives()[std::size_t(d.primitive)];
            const Material& m =
                d.material >= 0 ? scene.materials[std::size_t(d.material)] : kDefault;
            if (!casts(m, prim) || !frustum.intersects(scene.primitiveWorldBounds(
                                       std::size_t(d.node), std::size_t(d.meshPrimitive)))) {
                continue;
            }
            const glm::mat4& world =
                d.worldSpace ? kIdentity : scene.nodes[std::size_t(d.node)].world;
            mDepth.set("uModel", world);
            mDepth.set("uNormalMatrix", glm::mat3(1.0f));
            const bool masked = m.alphaMode == AlphaMode::Mask;
            mDepth.set("uMasked", masked ? 1 : 0);
            if (masked) {
                const TextureRef& t = m.baseColorTexture;
                const GLuint tex = t.valid() ? gpu.texture(t.image, true) : 0;
                mDepth.set("uAlphaCutoff", m.alphaCutoff);
                mDepth.set("uBaseAlpha", m.baseColor.a);
                mDepth.set("uHasBaseTexture", tex != 0 ? 1 : 0);
                mDepth.set("uBaseTexCoord", t.texCoord);
                mDepth.set("uBaseTexTransform", t.uvTransform());
                glBindTextureUnit(0, tex);
                glBindSampler(0, gpu.sampler(t.sampler));
            }
            glBindVertexArray(gpu.vertexArray(d));
            const int instances = r.first < 0 ? 1 : r.count();
            mDepth.set("uFirstInstance", r.first);
            if (prim.indexed) {
                glDrawElementsInstanced(prim.mode, prim.count, GL_UNSIGNED_INT, nullptr, instances);
            } else {
                glDrawArraysInstanced(prim.mode, 0, prim.count, instances);
            }
        }
    }
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_CULL_FACE);
    glBindTextureUnit(0, 0);
    glBindSampler(0, 0);
    glBindVertexArray(0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, FORWARD_INSTANCES, 0);
    glNamedFramebufferTexture(fb, GL_DEPTH_ATTACHMENT, 0, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ShadowMaps::bind() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, FORWARD_SHADOWS, mRecords.get());
    glBindTextureUnit(FORWARD_UNIT_SHADOW_CASCADES, mCascades.get());
    glBindTextureUnit(FORWARD_UNIT_SHADOW_ATLAS, mAtlas.get());
}

void ShadowMaps::unbind() {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, FORWARD_SHADOWS, 0);
    glBindTextureUnit(FORWARD_UNIT_SHADOW_CASCADES, 0);
    glBindTextureUnit(FORWARD_UNIT_SHADOW_ATLAS, 0);
}

} // namespace cliphud
