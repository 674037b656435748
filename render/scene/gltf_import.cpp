#include "render/scene/gltf_import.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <limits>

namespace cliphud {
namespace {

// A .gltf larger than this is refused before parsing; resources are capped too, so a tiny
// file cannot make us allocate gigabytes.
constexpr std::size_t kMaxFileBytes = std::size_t(1) << 30;
constexpr std::size_t kMaxVertices = std::size_t(1) << 26;

struct Context {
    const GltfSource& source;
    [[noreturn]] void fail(const std::string& problem) const {
        throw SceneError(source.displayName + ": " + problem);
    }
};

bool fileExists(const std::string& /*path*/, void* /*user*/) {
    // Existence is decided by the read itself, so the error names the real cause.
    return true;
}

std::string expandPath(const std::string& path, void* /*user*/) {
    return path;
}

bool readWhole(std::vector<unsigned char>* out, std::string* err, const std::string& path,
               void* user) {
    const auto* source = static_cast<const GltfSource*>(user);
    if (!source->readResource) {
        if (err) {
            *err = "external resource '" + path + "' cannot be read here";
        }
        return false;
    }
    std::string error;
    if (!source->readResource(path, *out, error)) {
        if (err) {
            *err = error;
        }
        return false;
    }
    if (out->size() > kMaxFileBytes) {
        if (err) {
            *err = "resource '" + path + "' is larger than 1 GiB";
        }
        out->clear();
        return false;
    }
    return true;
}

bool writeWhole(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) {
        *err = "the importer never writes files";
    }
    return false;
}

// Images are not used by the renderer yet; keep them undecoded so a huge or broken image
// cannot cost memory or time here.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
}

std::string oneLine(std::string text) {
    for (char& c : text) {
        if (c == '\n' || c == '\r') {
            c = ' ';
        }
    }
    while (!text.empty() && text.back() == ' ') {
        text.pop_back();
    }
    return text;
}

std::size_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

// Where an accessor's elements live, checked to be inside its buffer.
struct AccessorView {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
};

AccessorView viewAccessor(const Context& ctx, const tinygltf::Model& model, int index,
                          int wantComponents, const char* what) {
    std::string label = std::string(what) + " accessor " + std::to_string(index);
    if (index < 0 || std::size_t(index) >= model.accessors.size()) {
        ctx.fail(label + " does not exist (" + std::to_string(model.accessors.size()) +
                 " accessors)");
    }
    const tinygltf::Accessor& acc = model.accessors[std::size_t(index)];
    if (acc.sparse.isSparse) {
        ctx.fail(label + " is sparse, which is not supported yet");
    }
    int components = tinygltf::GetNumComponentsInType(std::uint32_t(acc.type));
    if (components != wantComponents) {
        ctx.fail(label + " has " + std::to_string(components) + " components, expected " +
                 std::to_string(wantComponents));
    }
    std::size_t compSize = componentSize(acc.componentType);
    if (compSize == 0) {
        ctx.fail(label + " has an invalid component type " + std::to_string(acc.componentType));
    }
    if (acc.bufferView < 0 || std::size_t(acc.bufferView) >= model.bufferViews.size()) {
        ctx.fail(label + " refers to missing buffer view " + std::to_string(acc.bufferView));
    }
    const tinygltf::BufferView& bv = model.bufferViews[std::size_t(acc.bufferView)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size()) {
        ctx.fail("buffer view " + std::to_string(acc.bufferView) + " refers to missing buffer " +
                 std::to_string(bv.buffer));
    }
    const tinygltf::Buffer& buf = model.buffers[std::size_t(bv.buffer)];
    std::size_t elemSize = compSize * std::size_t(components);
    std::size_t stride = bv.byteStride > 0 ? bv.byteStride : elemSize;
    if (stride < elemSize) {
        ctx.fail(label + " has a byte stride smaller than its element");
    }
    if (acc.count > kMaxVertices) {
        ctx.fail(label + " has " + std::to_string(acc.count) + " elements, more than the limit");
    }
    // Overflow-safe: every term is below 2^40 after the checks above.
    std::size_t viewEnd = bv.byteOffset + bv.byteLength;
    if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset) {
        ctx.fail("buffer view " + std::to_string(acc.bufferView) + " (" + std::to_string(viewEnd) +
                 " bytes) runs past its buffer (" + std::to_string(buf.data.size()) + " bytes)");
    }
    std::size_t needed = acc.count == 0 ? 0 : acc.byteOffset + stride * (acc.count - 1) + elemSize;
    if (needed > bv.byteLength) {
        ctx.fail(label + " needs " + std::to_string(needed) + " bytes but its buffer view has " +
                 std::to_string(bv.byteLength));
    }
    AccessorView view;
    view.data = buf.data.data() + bv.byteOffset + acc.byteOffset;
    view.stride = stride;
    view.count = acc.count;
    return view;
}

std::vector<glm::vec3> readVec3(const Context& ctx, const tinygltf::Model& model, int index,
                                const char* what) {
    AccessorView v = viewAccessor(ctx, model, index, 3, what);
    if (model.accessors[std::size_t(index)].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
        ctx.fail(std::string(what) + " accessor " + std::to_string(index) + " must hold floats");
    }
    std::vector<glm::vec3> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
        std::memcpy(&out[i], v.data + i * v.stride, sizeof(glm::vec3));
        if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z)) {
            ctx.fail(std::string(what) + " accessor " + std::to_string(index) +
                     " holds a non-finite value at element " + std::to_string(i));
        }
    }
    return out;
}

std::vector<std::uint32_t> readIndices(const Context& ctx, const tinygltf::Model& model, int index,
                                       std::size_t vertexCount) {
    AccessorView v = viewAccessor(ctx, model, index, 1, "index");
    int type = model.accessors[std::size_t(index)].componentType;
    std::vector<std::uint32_t> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
        const unsigned char* p = v.data + i * v.stride;
        std::uint32_t value = 0;
        if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
            value = *p;
        } else if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t s;
            std::memcpy(&s, p, 2);
            value = s;
        } else if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            std::memcpy(&value, p, 4);
        } else {
            ctx.fail("index accessor " + std::to_string(index) +
                     " must use an unsigned component type");
        }
        if (value >= vertexCount) {
            ctx.fail("index accessor " + std::to_string(index) + " element " + std::to_string(i) +
                     " is " + std::to_string(value) + ", out of range for " +
                     std::to_string(vertexCount) + " vertices");
        }
        out[i] = value;
    }
    return out;
}

// Area-weighted vertex normals for meshes exported without them.
void computeNormals(Primitive& prim) {
    for (Vertex& v : prim.vertices) {
        v.normal = glm::vec3(0.0f);
    }
    auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        glm::vec3 n = glm::cross(prim.vertices[b].position - prim.vertices[a].position,
                                 prim.vertices[c].position - prim.vertices[a].position);
        prim.vertices[a].normal += n;
        prim.vertices[b].normal += n;
        prim.vertices[c].normal += n;
    };
    std::size_t n = prim.indices.empty() ? prim.vertices.size() : prim.indices.size();
    for (std::size_t i = 0; i + 2 < n; i += 3) {
        if (prim.indices.empty()) {
            tri(std::uint32_t(i), std::uint32_t(i + 1), std::uint32_t(i + 2));
        } else {
            tri(prim.indices[i], prim.indices[i + 1], prim.indices[i + 2]);
        }
    }
    for (Vertex& v : prim.vertices) {
        float len = glm::length(v.normal);
        v.normal = len > 0.0f ? v.normal / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
}

Mesh importMesh(const Context& ctx, const tinygltf::Model& model, std::size_t meshIndex) {
    const tinygltf::Mesh& src = model.meshes[meshIndex];
    Mesh mesh;
    mesh.name = src.name;
    for (std::size_t p = 0; p < src.primitives.size(); ++p) {
        const tinygltf::Primitive& sp = src.primitives[p];
        std::string where = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p);
        if (sp.mode != TINYGLTF_MODE_TRIANGLES && sp.mode != -1) {
            // Points and lines are legal glTF but not something a road scene draws.
            continue;
        }
        auto pos = sp.attributes.find("POSITION");
        if (pos == sp.attributes.end()) {
            ctx.fail(where + " has no POSITION attribute");
        }
        Primitive prim;
        std::vector<glm::vec3> positions = readVec3(ctx, model, pos->second, "POSITION");
        prim.vertices.resize(positions.size());
        for (std::size_t i = 0; i < positions.size(); ++i) {
            prim.vertices[i].position = positions[i];
        }
        if (sp.indices >= 0) {
            prim.indices = readIndices(ctx, model, sp.indices, positions.size());
        }
        auto nrm = sp.attributes.find("NORMAL");
        if (nrm != sp.attributes.end()) {
            std::vector<glm::vec3> normals = readVec3(ctx, model, nrm->second, "NORMAL");
            if (normals.size() != positions.size()) {
                ctx.fail(where + " has " + std::to_string(normals.size()) + " normals for " +
                         std::to_string(positions.size()) + " positions");
            }
            for (std::size_t i = 0; i < normals.size(); ++i) {
                prim.vertices[i].normal = normals[i];
            }
        } else {
            computeNormals(prim);
        }
        if (sp.material >= int(model.materials.size())) {
            ctx.fail(where + " refers to missing material " + std::to_string(sp.material));
        }
        prim.material = sp.material;
        prim.updateBounds();
        mesh.primitives.push_back(std::move(prim));
    }
    return mesh;
}

// Fills the node's TRS (or its matrix), refusing non-finite values.
void readNodeTransform(const Context& ctx, const tinygltf::Node& src, std::size_t index,
                       Node& node) {
    auto finite = [&](const std::vector<double>& v) {
        for (double d : v) {
            if (!std::isfinite(d)) {
                ctx.fail("node " + std::to_string(index) + " has a non-finite transform");
            }
        }
    };
    if (src.matrix.size() == 16) {
        finite(src.matrix);
        for (int i = 0; i < 16; ++i) {
            glm::value_ptr(node.local)[i] = float(src.matrix[std::size_t(i)]);
        }
        node.hasMatrix = true;
        return;
    }
    if (!src.matrix.empty()) {
        ctx.fail("node " + std::to_string(index) + " has a matrix of " +
                 std::to_string(src.matrix.size()) + " values, expected 16");
    }
    if (src.translation.size() == 3) {
        finite(src.translation);
        node.translation = glm::vec3(float(src.translation[0]), float(src.translation[1]),
                                     float(src.translation[2]));
    }
    if (src.rotation.size() == 4) {
        finite(src.rotation);
        glm::quat q(float(src.rotation[3]), float(src.rotation[0]), float(src.rotation[1]),
                    float(src.rotation[2]));
        float len = glm::length(q);
        if (len < 1e-6f) {
            ctx.fail("node " + std::to_string(index) + " has a zero rotation quaternion");
        }
        node.rotation = q / len;
    }
    if (src.scale.size() == 3) {
        finite(src.scale);
        node.scale = glm::vec3(float(src.scale[0]), float(src.scale[1]), float(src.scale[2]));
    }
}

} // namespace

Scene importGltf(const GltfSource& source) {
    Context ctx{source};
    if (source.bytes.empty()) {
        ctx.fail("file is empty");
    }
    if (source.bytes.size() > kMaxFileBytes) {
        ctx.fail("file is larger than 1 GiB");
    }

    tinygltf::TinyGLTF loader;
    tinygltf::FsCallbacks fs{fileExists, expandPath, readWhole, writeWhole,
                             const_cast<GltfSource*>(&source)};
    loader.SetFsCallbacks(fs);
    loader.SetImageLoader(skipImage, nullptr);

    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool binary = source.bytes.size() >= 4 && std::memcmp(source.bytes.data(), "glTF", 4) == 0;
    bool ok = false;
    if (binary) {
        ok = loader.LoadBinaryFromMemory(&model, &err, &warn, source.bytes.data(),
                                         unsigned(source.bytes.size()), source.baseDir);
    } else {
        ok = loader.LoadASCIIFromString(&model, &err, &warn,
                                        reinterpret_cast<const char*>(source.bytes.data()),
                                        unsigned(source.bytes.size()), source.baseDir);
    }
    if (!ok) {
        ctx.fail(oneLine(err.empty() ? "not a valid glTF file" : err));
    }

    Scene scene;
    scene.name = source.displayName;
    for (const tinygltf::Material& m : model.materials) {
        Material mat;
        mat.name = m.name;
        const auto& pbr = m.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4) {
            mat.baseColor = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                      float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
        }
        mat.metallic = float(pbr.metallicFactor);
        mat.roughness = float(pbr.roughnessFactor);
        if (m.emissiveFactor.size() == 3) {
            mat.emissive = glm::vec3(float(m.emissiveFactor[0]), float(m.emissiveFactor[1]),
                                     float(m.emissiveFactor[2]));
        }
        if (!std::isfinite(mat.baseColor.r + mat.baseColor.g + mat.baseColor.b + mat.baseColor.a +
                           mat.metallic + mat.roughness + mat.emissive.r + mat.emissive.g +
                           mat.emissive.b)) {
            ctx.fail("material '" + m.name + "' has a non-finite factor");
        }
        scene.materials.push_back(mat);
    }
    for (std::size_t i = 0; i < model.meshes.size(); ++i) {
        scene.meshes.push_back(importMesh(ctx, model, i));
    }
    for (const tinygltf::Camera& c : model.cameras) {
        CameraInfo cam;
        cam.name = c.name;
        cam.perspective = c.type != "orthographic";
        if (cam.perspective) {
            cam.yfov = float(c.perspective.yfov);
            cam.aspectRatio = float(c.perspective.aspectRatio);
            cam.zNear = float(c.perspective.znear);
            cam.zFar = float(c.perspective.zfar);
            if (!(cam.yfov > 0.0f && cam.yfov < 3.14f) || !(cam.zNear > 0.0f) ||
                !std::isfinite(cam.zFar) || (cam.zFar != 0.0f && cam.zFar <= cam.zNear)) {
                ctx.fail("camera '" + c.name + "' has an invalid perspective (yfov, znear, zfar)");
            }
        }
        scene.cameras.push_back(cam);
    }

    // Flatten the default scene's hierarchy parents-first, refusing cycles and shared children.
    int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        if (std::size_t(sceneIndex) >= model.scenes.size()) {
            ctx.fail("default scene " + std::to_string(sceneIndex) + " does not exist");
        }
        roots = model.scenes[std::size_t(sceneIndex)].nodes;
    } else {
        for (std::size_t i = 0; i < model.nodes.size(); ++i) {
            roots.push_back(int(i));
        }
    }
    std::vector<char> visited(model.nodes.size(), 0);
    std::vector<std::pair<int, int>> stack; // (gltf node, parent index in scene.nodes)
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
        stack.emplace_back(*it, -1);
    }
    while (!stack.empty()) {
        auto [gi, parent] = stack.back();
        stack.pop_back();
        if (gi < 0 || std::size_t(gi) >= model.nodes.size()) {
            ctx.fail("node " + std::to_string(gi) + " does not exist");
        }
        if (visited[std::size_t(gi)]) {
            ctx.fail("node " + std::to_string(gi) +
                     " is reached twice: the node graph has a cycle or a shared child");
        }
        visited[std::size_t(gi)] = 1;
        const tinygltf::Node& src = model.nodes[std::size_t(gi)];
        Node node;
        node.name = src.name;
        node.parent = parent;
        readNodeTransform(ctx, src, std::size_t(gi), node);
        if (src.mesh >= int(model.meshes.size())) {
            ctx.fail("node " + std::to_string(gi) + " refers to missing mesh " +
                     std::to_string(src.mesh));
        }
        node.mesh = src.mesh;
        if (src.camera >= int(model.cameras.size())) {
            ctx.fail("node " + std::to_string(gi) + " refers to missing camera " +
                     std::to_string(src.camera));
        }
        node.camera = src.camera;
        scene.nodes.push_back(node);
        int self = int(scene.nodes.size()) - 1;
        if (node.camera >= 0 && scene.cameras[std::size_t(node.camera)].node < 0) {
            scene.cameras[std::size_t(node.camera)].node = self;
        }
        for (auto c = src.children.rbegin(); c != src.children.rend(); ++c) {
            stack.emplace_back(*c, self);
        }
    }
    scene.updateWorldTransforms();
    return scene;
}

} // namespace cliphud
