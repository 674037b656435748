#include "render/scene/gpu_scene.h"

#include "render/scene/deformation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace cliphud {
namespace {

GLuint makeSampler(const SamplerInfo& info) {
    GLuint s = 0;
    glCreateSamplers(1, &s);
    GLint mag = info.magFilter == GL_NEAREST ? GL_NEAREST : GL_LINEAR;
    GLint min = GL_LINEAR_MIPMAP_LINEAR;
    switch (info.minFilter) {
    case GL_NEAREST:
    case GL_LINEAR:
    case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST:
    case GL_NEAREST_MIPMAP_LINEAR:
    case GL_LINEAR_MIPMAP_LINEAR:
        min = info.minFilter;
        break;
    default:
        break;
    }
    auto wrap = [](int w) {
        return (w == GL_CLAMP_TO_EDGE || w == GL_MIRRORED_REPEAT) ? GLint(w) : GLint(GL_REPEAT);
    };
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, mag);
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, min);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, wrap(info.wrapS));
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, wrap(info.wrapT));
    return s;
}

GLenum drawMode(PrimitiveMode mode) {
    switch (mode) {
    case PrimitiveMode::Points:
        return GL_POINTS;
    case PrimitiveMode::Lines:
        return GL_LINES;
    default:
        return GL_TRIANGLES; // the importer unrolls strips and fans
    }
}

GpuInstance gpuInstance(const glm::mat4& m) {
    // Columns a, b, c: the cofactor matrix is (b x c, c x a, a x b) = det * inverse transpose.
    const glm::vec3 a(m[0]), b(m[1]), c(m[2]);
    const float sign = glm::dot(a, glm::cross(b, c)) < 0.0f ? -1.0f : 1.0f;
    GpuInstance g;
    g.model = m;
    g.normal = glm::mat4(
        glm::mat3(sign * glm::cross(b, c), sign * glm::cross(c, a), sign * glm::cross(a, b)));
    return g;
}

bool mirrors(const glm::mat4& m) {
    return glm::determinant(glm::mat3(m)) < 0.0f;
}

} // namespace

gl::VertexArrayHandle makeVertexArray(GLuint vertices, GLuint indices) {
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glVertexArrayVertexBuffer(vao, 0, vertices, 0, sizeof(Vertex));
    struct Attribute {
        GLuint location;
        GLint size;
        std::size_t offset;
    } attributes[] = {{0, 3, offsetof(Vertex, position)}, {1, 3, offsetof(Vertex, normal)},
                      {2, 4, offsetof(Vertex, tangent)},  {3, 2, offsetof(Vertex, uv0)},
                      {4, 2, offsetof(Vertex, uv1)},      {5, 4, offsetof(Vertex, colour)}};
    for (const Attribute& a : attributes) {
        glEnableVertexArrayAttrib(vao, a.location);
        glVertexArrayAttribFormat(vao, a.location, a.size, GL_FLOAT, GL_FALSE, GLuint(a.offset));
        glVertexArrayAttribBinding(vao, a.location, 0);
    }
    if (indices != 0) {
        glVertexArrayElementBuffer(vao, indices);
    }
    return gl::VertexArrayHandle(vao);
}

GpuScene::GpuScene(const Scene& scene) : mScene(scene) {
    std::vector<std::vector<int>> meshPrimitives(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        for (const Primitive& prim : scene.meshes[m].primitives) {
            GpuPrimitive gpu;
            gpu.vertices = gl::Buffer(prim.vertices.data(), prim.vertices.size() * sizeof(Vertex));
            gpu.indexed = !prim.indices.empty();
            gpu.hasTangents = prim.hasTangents;
            gpu.count = GLsizei(gpu.indexed ? prim.indices.size() : prim.vertices.size());
            gpu.mode = drawMode(prim.mode);
            gpu.unlit = prim.mode != PrimitiveMode::Triangles && !prim.hasNormals;
            if (gpu.indexed) {
                gpu.indices =
                    gl::Buffer(prim.indices.data(), prim.indices.size() * sizeof(std::uint32_t));
            }
            gpu.vao = makeVertexArray(gpu.vertices.name(), gpu.indexed ? gpu.indices.name() : 0);
            meshPrimitives[m].push_back(int(mPrimitives.size()));
            mPrimitives.push_back(std::move(gpu));
        }
    }
    std::vector<GpuInstance> instances;
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        const Node& node = scene.nodes[n];
        int mesh = node.mesh;
        if (mesh < 0) {
            continue;
        }
        GpuDraw draw;
        draw.node = int(n);
        if (!node.instances.empty()) {
            // Upright instances first, mirrored after: two ranges, two draws.
            draw.firstInstance = int(instances.size());
            for (bool mirrored : {false, true}) {
                for (const glm::mat4& m : node.instances) {
                    if (mirrors(m) == mirrored) {
                        instances.push_back(gpuInstance(m));
                        ++(mirrored ? draw.mirrored : draw.upright);
                    }
                }
            }
        }
        const Mesh& m = scene.meshes[std::size_t(mesh)];
        for (std::size_t p = 0; p < m.primitives.size(); ++p) {
            draw.primitive = meshPrimitives[std::size_t(mesh)][p];
            draw.material = m.primitives[p].material;
            draw.meshPrimitive = int(p);
            mDraws.push_back(draw);
        }
    }
    if (!instances.empty()) {
        mInstances = gl::Buffer(instances.data(), instances.size() * sizeof(GpuInstance));
    }
    mInstanceData = std::move(instances);
    const bool deforms = std::any_of(mDraws.begin(), mDraws.end(), [&](const GpuDraw& d) {
        const Node& node = scene.nodes[std::size_t(d.node)];
        return isDeformed(
            node, scene.meshes[std::size_t(node.mesh)].primitives[std::size_t(d.meshPrimitive)]);
    });
    if (deforms) {
        mDeformation = std::make_unique<GpuDeformation>(scene, mPrimitives, mDraws);
    }
    mSamplers.push_back(makeSampler(SamplerInfo{}));
    for (const SamplerInfo& s : scene.samplers) {
        mSamplers.push_back(makeSampler(s));
    }
}

void GpuScene::updateMaterials() {
    for (GpuDraw& d : mDraws) {
        const Node& node = mScene.nodes[std::size_t(d.node)];
        d.material =
            mScene.meshes[std::size_t(node.mesh)].primitives[std::size_t(d.meshPrimitive)].material;
    }
}

GpuScene::~GpuScene() {
    glDeleteSamplers(GLsizei(mSamplers.size()), mSamplers.data());
}

GLuint GpuScene::vertexArray(const GpuDraw& draw) const {
    if (draw.deformed >= 0 && mDeformation) {
        return mDeformation->draws()[std::size_t(draw.deformed)].vao.get();
    }
    return mPrimitives[std::size_t(draw.primitive)].vao.get();
}

GLuint GpuScene::sampler(int index) const {
    std::size_t i = index < 0 ? 0 : std::size_t(index) + 1;
    return i < mSamplers.size() ? mSamplers[i] : mSamplers[0];
}

GLuint GpuScene::texture(int image, bool srgb) {
    if (image < 0 || std::size_t(image) >= mScene.images.size()) {
        return 0;
    }
    auto key = std::make_pair(image, srgb);
    auto it = mTextures.find(key);
    if (it != mTextures.end()) {
        return it->second.get();
    }
    const ImageData& img = mScene.images[std::size_t(image)];
    if (img.width <= 0 || img.height <= 0 ||
        img.rgba.size() != std::size_t(img.width) * std::size_t(img.height) * 4) {
        return 0;
    }
    int levels = 1 + int(std::floor(std::log2(double(std::max(img.width, img.height)))));
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    glTextureStorage2D(name, levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Image rows are top to bottom and glTF's uv (0,0) is the image's top-left: uploading row 0
    // first puts it at t = 0, which is exactly that mapping.
    glTextureSubImage2D(name, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        img.rgba.data());
    glGenerateTextureMipmap(name);
    mTextureBytes += img.rgba.size() * 4 / 3;
    return mTextures.emplace(key, gl::TextureHandle(name)).first->second.get();
}

} // namespace cliphud
