#include "render/passes/forward_pass.h"

#include "render/frame_plan.h"
#include "render/frustum.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace cliphud {
namespace {

constexpr int kMaxLights = 16;

glm::mat3 textureTransform(const TextureRef& t) {
    // KHR_texture_transform: T * R * S, as a 3x3 on homogeneous uv.
    float c = std::cos(t.rotation);
    float s = std::sin(t.rotation);
    glm::mat3 translation(1.0f);
    translation[2] = glm::vec3(t.offset, 1.0f);
    glm::mat3 rotation(c, -s, 0.0f, s, c, 0.0f, 0.0f, 0.0f, 1.0f);
    glm::mat3 scale(t.scale.x, 0.0f, 0.0f, 0.0f, t.scale.y, 0.0f, 0.0f, 0.0f, 1.0f);
    return translation * rotation * scale;
}

void setLights(const gl::Program& p, const Scene& scene) {
    glm::vec4 position[kMaxLights];
    glm::vec4 direction[kMaxLights];
    glm::vec3 radiance[kMaxLights];
    glm::vec2 cone[kMaxLights];
    int count = 0;
    for (const Light& light : scene.lights) {
        if (light.node < 0 || count == kMaxLights) {
            continue;
        }
        const glm::mat4& world = scene.nodes[std::size_t(light.node)].world;
        int type = light.type == Light::Type::Directional ? 0
                   : light.type == Light::Type::Point     ? 1
                                                          : 2;
        position[count] = glm::vec4(glm::vec3(world[3]), float(type));
        direction[count] = glm::vec4(-glm::normalize(glm::vec3(world[2])), light.range);
        radiance[count] = light.colour * light.intensity;
        // KHR_lights_punctual's recommended smooth cone falloff.
        float cosOuter = std::cos(light.outerConeAngle);
        float cosInner = std::cos(light.innerConeAngle);
        float scale = 1.0f / std::max(1e-3f, cosInner - cosOuter);
        cone[count] = glm::vec2(scale, -cosOuter * scale);
        ++count;
    }
    if (scene.lights.empty()) {
        position[0] = glm::vec4(0.0f);
        direction[0] = glm::vec4(glm::normalize(scene.sun.direction), 0.0f);
        radiance[0] = scene.sun.colour * scene.sun.intensity;
        cone[0] = glm::vec2(0.0f);
        count = 1;
    }
    glProgramUniform1i(p.name(), glGetUniformLocation(p.name(), "uLightCount"), count);
    if (count > 0) {
        glProgramUniform4fv(p.name(), glGetUniformLocation(p.name(), "uLightPosition"), count,
                            &position[0].x);
        glProgramUniform4fv(p.name(), glGetUniformLocation(p.name(), "uLightDirection"), count,
                            &direction[0].x);
        glProgramUniform3fv(p.name(), glGetUniformLocation(p.name(), "uLightRadiance"), count,
                            &radiance[0].x);
        glProgramUniform2fv(p.name(), glGetUniformLocation(p.name(), "uLightCone"), count,
                            &cone[0].x);
    }
}

} // namespace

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
                     bool infiniteFar, bool enabled) {
    CullResult result;
    Frustum frustum(viewProj, infiniteFar);
    std::vector<char> seen(scene.materials.size() + 1, 0);
    const auto& draws = gpu.draws();
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const GpuDraw& d = draws[i];
        const Node& node = scene.nodes[std::size_t(d.node)];
        const Primitive& prim =
            scene.meshes[std::size_t(node.mesh)].primitives[std::size_t(d.meshPrimitive)];
        if (enabled && !frustum.intersects(prim.bounds.transformed(node.world))) {
            ++result.culled;
            continue;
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
    : mMaterial(gl::Program::graphics("forward.vert", "forward.frag")),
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
        if (frame.writeNormals) {
            out.normalRoughness = b.create("normal+roughness", colour);
        }
        ForwardOutputs ids = out;
        ForwardFrame f = frame;
        const CullResult* c = &cull;
        return [this, ids, f, c](PassContext& ctx) {
            std::vector<ResourceId> colours{ids.colour};
            if (ids.normalRoughness >= 0) {
                colours.push_back(ids.normalRoughness);
            }
            GLuint fb = ctx.framebuffer(colours, ids.depth);
            const float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            const float noReflection[4] = {0.0f, 0.0f, 2.0f, 0.0f};
            const float far = 1.0f;
            glClearNamedFramebufferfv(fb, GL_COLOR, 0, black);
            if (ids.normalRoughness >= 0) {
                glClearNamedFramebufferfv(fb, GL_COLOR, 1, noReflection);
            }
            glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &far);
            draw(f, *c, fb, ids.normalRoughness >= 0);
        };
    });
    return out;
}

void ForwardPass::draw(const ForwardFrame& f, const CullResult& cull, GLuint framebuffer,
                       bool withNormals) {
    const Scene& scene = *f.scene;
    GpuScene& gpu = *f.gpu;
    // Mirroring: view * M with M the reflection about y = h, which flips the winding.
    const glm::mat4 mirror = f.mirrored ? mirrorAboutHeight(f.mirrorHeight) : glm::mat4(1.0f);
    const glm::mat4 view = f.camera.view() * mirror;
    const glm::mat4 proj = f.camera.projection(f.aspect);
    const glm::mat4 viewProj = proj * view;
    const glm::vec3 eye = glm::vec3(mirror * glm::vec4(f.camera.eye, 1.0f));
    if (f.mirrored) {
        glFrontFace(GL_CW);
        glEnable(GL_CLIP_DISTANCE0);
    }

    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, f.width, f.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    if (f.samples > 1) {
        glEnable(GL_MULTISAMPLE);
    }

    mMaterial.use();
    mMaterial.set("uViewProj", viewProj);
    mMaterial.set("uView", view);
    mMaterial.set("uEye", eye);
    // Keep only what is above the mirror plane (a hair below, so the plane's own edge is kept).
    mMaterial.set("uClipPlane", f.mirrored ? glm::vec4(0.0f, 1.0f, 0.0f, -f.mirrorHeight + 1e-3f)
                                           : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    mMaterial.set("uSkyZenith", scene.skyZenith);
    mMaterial.set("uSkyHorizon", scene.skyHorizon);
    mMaterial.set("uDeferReflections", withNormals ? 1 : 0);
    setLights(mMaterial, scene);
    static const char* kHas[5] = {"uHasTexture[0]", "uHasTexture[1]", "uHasTexture[2]",
                                  "uHasTexture[3]", "uHasTexture[4]"};
    static const char* kCoord[5] = {"uTexCoord[0]", "uTexCoord[1]", "uTexCoord[2]", "uTexCoord[3]",
                                    "uTexCoord[4]"};
    static const char* kXform[5] = {"uTexTransform[0]", "uTexTransform[1]", "uTexTransform[2]",
                                    "uTexTransform[3]", "uTexTransform[4]"};

    // Opaque and masked first (sorted front to back for early depth rejection), blended last
    // (back to front, no depth writes).
    struct Item {
        int draw;
        float distance;
        bool blend;
    };
    std::vector<Item> items;
    const Material fallback;
    for (int i : cull.visibleDraws) {
        const GpuDraw& d = gpu.draws()[std::size_t(i)];
        const Material& m = d.material >= 0 ? scene.materials[std::size_t(d.material)] : fallback;
        glm::vec3 centre = glm::vec3(scene.nodes[std::size_t(d.node)].world[3]);
        items.push_back({i, glm::distance(centre, eye), m.alphaMode == AlphaMode::Blend});
    }
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
        if (a.blend != b.blend) {
            return !a.blend;
        }
        return a.blend ? a.distance > b.distance : a.distance < b.distance;
    });

    bool skyDrawn = false;
    auto drawSky = [&]() {
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        glDisable(GL_CULL_FACE);
        if (withNormals) {
            glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        }
        mSky.use();
        mSky.set("uInvViewProj", glm::inverse(proj * glm::mat4(glm::mat3(view))));
        SkyParameters sky = skyParameters(scene);
        mSky.set("uSunDirection", sky.sunDirection);
        mSky.set("uSunRadiance", sky.sunRadiance);
        mSky.set("uSkyZenith", scene.skyZenith);
        mSky.set("uSkyHorizon", scene.skyHorizon);
        glBindVertexArray(mEmptyVao.get());
        glDrawArrays(GL_TRIANGLES, 0, 3);
        if (withNormals) {
            glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        }
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        mMaterial.use();
        skyDrawn = true;
    };

    for (const Item& item : items) {
        if (item.blend && !skyDrawn) {
            drawSky();
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            if (withNormals) {
                glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            }
        }
        const GpuDraw& d = gpu.draws()[std::size_t(item.draw)];
        const GpuPrimitive& prim = gpu.primitives()[std::size_t(d.primitive)];
        if (prim.count == 0) {
            continue;
        }
        const Material& m = d.material >= 0 ? scene.materials[std::size_t(d.material)] : fallback;
        const glm::mat4& model = scene.nodes[std::size_t(d.node)].world;
        mMaterial.set("uModel", model);
        mMaterial.set("uNormalMatrix", glm::inverseTranspose(glm::mat3(model)));
        mMaterial.set("uBaseColour", m.baseColor);
        mMaterial.set("uMetallic", m.metallic);
        mMaterial.set("uRoughness", m.roughness);
        mMaterial.set("uEmissive", m.emissive * m.emissiveStrength);
        mMaterial.set("uNormalScale", m.normalScale);
        mMaterial.set("uOcclusionStrength", m.occlusionStrength);
        mMaterial.set("uAlphaMode", int(m.alphaMode));
        mMaterial.set("uAlphaCutoff", m.alphaCutoff);
        mMaterial.set("uReflective", materialReflects(m, f.roughnessCutoff) ? 1.0f : 0.0f);
        mMaterial.set("uHasTangents", prim.hasTangents ? 1 : 0);
        const TextureRef* refs[5] = {&m.baseColorTexture, &m.metallicRoughnessTexture,
                                     &m.normalTexture, &m.occlusionTexture, &m.emissiveTexture};
        for (int slot = 0; slot < 5; ++slot) {
            const TextureRef& t = *refs[slot];
            bool srgb = slot == 0 || slot == 4;
            GLuint tex = t.valid() ? gpu.texture(t.image, srgb) : 0;
            mMaterial.set(kHas[slot], tex != 0 ? 1 : 0);
            mMaterial.set(kCoord[slot], t.texCoord);
            mMaterial.set(kXform[slot], textureTransform(t));
            // Unit bound even when unused: every sampler in the array needs a valid texture type.
            glBindTextureUnit(GLuint(slot), tex);
            glBindSampler(GLuint(slot), gpu.sampler(t.sampler));
        }
        if (m.doubleSided) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
        glBindVertexArray(prim.vao.get());
        if (prim.indexed) {
            glDrawElements(GL_TRIANGLES, prim.count, GL_UNSIGNED_INT, nullptr);
        } else {
            glDrawArrays(GL_TRIANGLES, 0, prim.count);
        }
    }
    if (!skyDrawn) {
        drawSky();
    }
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glDisable(GL_CLIP_DISTANCE0);
    if (withNormals) {
        glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    for (GLuint slot = 0; slot < 5; ++slot) {
        glBindTextureUnit(slot, 0);
        glBindSampler(slot, 0);
    }
    glBindVertexArray(0);
}

} // namespace cliphud
