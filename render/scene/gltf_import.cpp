#include "render/scene/gltf_import.h"

#include "render/log.h"
#include "render/scene/gltf_animation.h"
#include "render/scene/gltf_camera.h"
#include "render/scene/gltf_context.h"
#include "render/scene/gltf_draco.h"
#include "render/scene/gltf_extras.h"
#include "render/scene/gltf_glb.h"
#include "render/scene/gltf_image.h"
#include "render/scene/gltf_light.h"
#include "render/scene/gltf_loader_prepass.h"
#include "render/scene/gltf_material.h"
#include "render/scene/gltf_mesh.h"
#include "render/scene/gltf_morph.h"
#include "render/scene/gltf_meshopt.h"
#include "render/scene/gltf_node.h"
#include "render/scene/gltf_tangents.h"
#include "render/scene/gltf_variants.h"
#include "render/scene/gltf_skin.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <exception>

namespace cliphud {
namespace {

// A .gltf or .glb larger than this is refused before parsing, and so is any one resource.
constexpr std::size_t kMaxFileBytes = std::size_t(1) << 30;
// All external resources together: many buffers may name the same large file.
constexpr std::size_t kMaxResourceBytes = std::size_t(2) << 30;
// Decoded geometry and keyframes may exceed the bytes backing them (several primitives may
// share one accessor), but not by more than this factor beyond a fixed allowance.
constexpr std::size_t kDecodeFactor = 32;
constexpr std::size_t kDecodeAllowance = std::size_t(64) << 20;
// Decompressed geometry backs the readers after it as buffers do, but counts for no more than
// this many times the compressed bytes it came from (Draco's real meshes decode to about 10 to
// 20 times their size), so a small compressed file cannot raise the cap by declaring much.
constexpr std::size_t kMaxCompressionRatio = 16;

// What the file-system callbacks need: the source's reader, and what they saw.
struct LoaderIo {
    const GltfSource* source = nullptr;
    gltf::ResourceLog log;
    std::size_t bytesRead = 0;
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
    auto* io = static_cast<LoaderIo*>(user);
    auto failed = [&](const std::string& why) {
        io->log.recordFailure(path, why);
        if (err) {
            *err = why;
        }
        out->clear();
        return false;
    };
    if (!io->source->readResource) {
        return failed("external resource '" + path + "' cannot be read here");
    }
    std::string error;
    if (!io->source->readResource(path, *out, error)) {
        return failed(error.empty() ? "resource '" + path + "' cannot be read" : error);
    }
    if (out->size() > kMaxFileBytes) {
        return failed("resource '" + path + "' is larger than 1 GiB");
    }
    io->bytesRead += out->size();
    if (io->bytesRead > kMaxResourceBytes) {
        return failed("external resources together exceed 2 GiB at '" + path + "'");
    }
    return true;
}

bool writeWhole(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) {
        *err = "the importer never writes files";
    }
    return false;
}

// tinygltf's message for a failed load, made specific where its own is vague.
std::string explainLoaderError(const std::string& err, const gltf::ResourceLog& log) {
    if (err.empty()) {
        return "not a valid glTF file";
    }
    if (err.find("File read error") != std::string::npos && !log.lastFailure().empty()) {
        // Only buffers make tinygltf fail on a read (images are checked afterwards).
        return "a buffer cannot be read: " + log.lastFailure();
    }
    if (err.find("Failed to decode 'uri'") != std::string::npos &&
        err.find("in Buffer") != std::string::npos) {
        return "a buffer's data: URI is not base64 of exactly its byteLength bytes";
    }
    return err;
}

// Image extensions whose images cliphud cannot decode (no KTX2/Basis or WebP decoder in Debian
// 12's packages we build on). They degrade, texture by texture: a texture with a PNG/JPEG
// `source` beside the extension is drawn from it; one without gets a warning and is left out
// of its material (gltf_material.h). So even a file that requires one loads: the spec's
// "required" means it has no fallbacks, and every viewer without the decoder draws it
// untextured.
bool isImageExtension(const std::string& name) {
    return name == "KHR_texture_basisu" || name == "EXT_texture_webp" ||
           name == "EXT_texture_avif" || name == "MSFT_texture_dds";
}

// Required extensions we cannot honour make the file unreadable; others are only ignored.
void checkExtensions(gltf::ImportContext& ctx, const tinygltf::Model& model) {
    static const char* const kSupported[] = {"KHR_lights_punctual",
                                             "KHR_texture_transform",
                                             "KHR_materials_emissive_strength",
                                             "KHR_materials_ior",
                                             "EXT_mesh_gpu_instancing",
                                             "MSFT_lod",
                                             "KHR_materials_variants",
                                             "KHR_draco_mesh_compression",
                                             "EXT_meshopt_compression",
                                             "KHR_mesh_quantization",
                                             "KHR_materials_unlit",
                                             "KHR_materials_clearcoat",
                                             "KHR_materials_specular",
                                             "KHR_materials_sheen",
                                             "KHR_materials_pbrSpecularGlossiness",
                                             "KHR_materials_transmission",
                                             "KHR_materials_volume"};
    auto supported = [](const std::string& name) {
        for (const char* s : kSupported) {
            if (name == s) {
                return true;
            }
        }
        return false;
    };
    for (const std::string& name : model.extensionsRequired) {
        // A required image extension is no reason to refuse: each texture it leaves without
        // an image is named in its own warning.
        if (!supported(name) && !isImageExtension(name)) {
            ctx.fail("requires extension " + name + ", which is not supported");
        }
    }
    std::string ignored;
    for (const std::string& name : model.extensionsUsed) {
        if (!supported(name) && !isImageExtension(name)) {
            ignored += (ignored.empty() ? "" : ", ") + name;
        }
    }
    if (!ignored.empty()) {
        ctx.warnOnce("extensions", "uses extensions that are ignored: " + ignored);
    }
}

} // namespace

Scene importGltf(const GltfSource& source) {
    gltf::ImportContext ctx(source.displayName);
    if (source.bytes.empty()) {
        ctx.fail("file is empty");
    }
    if (source.bytes.size() > kMaxFileBytes) {
        ctx.fail("file is larger than 1 GiB");
    }
    bool binary = source.bytes.size() >= 4 && std::memcmp(source.bytes.data(), "glTF", 4) == 0;
    if (binary) {
        gltf::checkGlbContainer(ctx, source.bytes);
    }

    LoaderIo io;
    io.source = &source;
    tinygltf::TinyGLTF loader;
    tinygltf::FsCallbacks fs{fileExists, expandPath, readWhole, writeWhole, &io};
    loader.SetFsCallbacks(fs);
    loader.SetImageLoader(gltf::keepEncodedImage, nullptr);
    // Node::extrasJson wants the extras as JSON text; tinygltf keeps it when asked.
    loader.SetStoreOriginalJSONForExtrasAndExtensions(true);

    gltf::LoaderPrepass prepass = gltf::prepareForLoader(source.bytes, binary);
    const std::vector<unsigned char>& bytes = prepass.bytes.empty() ? source.bytes : prepass.bytes;
    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool ok = false;
    try {
        if (binary) {
            ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                             unsigned(bytes.size()), source.baseDir);
        } else {
            ok = loader.LoadASCIIFromString(&model, &err, &warn,
                                            reinterpret_cast<const char*>(bytes.data()),
                                            unsigned(bytes.size()), source.baseDir);
        }
    } catch (const std::exception& e) {
        // tinygltf indexes with at() in places it does not check first (an empty buffer in a
        // .glb, for one); whatever escapes it is still a broken file, not a crash.
        ctx.fail(std::string("the glTF loader gave up: ") + e.what());
    }
    if (!ok) {
        ctx.fail(explainLoaderError(err, io.log));
    }
    gltf::restoreAfterLoader(prepass, model);
    // tinygltf reports some problems (a factor array of the wrong length, say) and goes on
    // with a default; the user should still hear about them. It also complains about a skin
    // without inverseBindMatrices, which glTF allows (identity matrices), so a valid file would
    // fail --strict: that line is not passed on.
    std::string loaderWarnings;
    for (std::size_t start = 0; start < err.size();) {
        std::size_t end = err.find('\n', start);
        std::string line = err.substr(start, end == std::string::npos ? end : end - start);
        start = end == std::string::npos ? err.size() : end + 1;
        if (!line.empty() &&
            line.find("'inverseBindMatrices' property is missing") == std::string::npos) {
            loaderWarnings += (loaderWarnings.empty() ? "" : "\n") + line;
        }
    }
    if (!loaderWarnings.empty()) {
        ctx.warnOnce("loader", "glTF loader: " + loaderWarnings);
    }
    checkExtensions(ctx, model);

    std::size_t backing = source.bytes.size();
    for (const tinygltf::Buffer& b : model.buffers) {
        backing += b.data.size();
    }
    ctx.setDecodeBudget(kDecodeAllowance + kDecodeFactor * backing);

    Scene scene;
    scene.name = source.displayName;
    // Compressed data becomes plain buffers first, so everything after reads one kind of data.
    // The decoding itself is paid for from the budget of the file's own bytes.
    gltf::DecodeStats meshopt = gltf::decodeMeshoptViews(ctx, model);
    gltf::DecodeStats draco = gltf::decodeDracoPrimitives(ctx, model);
    for (const gltf::DecodeStats& stats : {meshopt, draco}) {
        ctx.extendDecodeBudget(
            kDecodeFactor *
            std::min(stats.plainBytes, kMaxCompressionRatio * stats.compressedBytes));
    }
    scene.compression.meshoptViews = meshopt.decoded;
    scene.compression.dracoPrimitives = draco.decoded;
    scene.compression.quantized =
        std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(),
                  "KHR_mesh_quantization") != model.extensionsUsed.end();
    // Cheap checks first, so a broken file fails before its images are decoded.
    scene.samplers = gltf::importSamplers(ctx, model);
    scene.materials = gltf::importMaterials(ctx, model);
    for (std::size_t i = 0; i < model.cameras.size(); ++i) {
        scene.cameras.push_back(gltf::importCamera(ctx, model.cameras[i], i));
    }
    for (std::size_t i = 0; i < model.lights.size(); ++i) {
        scene.lights.push_back(gltf::importLight(ctx, model.lights[i], i));
        scene.lights.back().castShadows =
            gltf::readLightCastShadows(ctx, model.lights[i].extras_json_string,
                                       gltf::describe("light", i, model.lights[i].name));
    }
    std::vector<int> nodeMap = gltf::importNodes(ctx, model, source.scene, scene);
    gltf::listScenes(model, source.scene, scene);
    if (scene.fileScene >= 0) {
        const tinygltf::Scene& chosen = model.scenes[std::size_t(scene.fileScene)];
        gltf::readSceneExtras(ctx, chosen.extras_json_string,
                              gltf::describe("scene", std::size_t(scene.fileScene), chosen.name),
                              scene);
    }
    scene.skins = gltf::importSkins(ctx, model, nodeMap);
    scene.animations = gltf::importAnimations(ctx, model, nodeMap, scene.nodes);
    for (std::size_t i = 0; i < model.meshes.size(); ++i) {
        scene.meshes.push_back(gltf::importMesh(ctx, model, i));
    }
    gltf::checkSkinnedNodes(ctx, model, nodeMap, scene);
    gltf::setNodeWeights(ctx, model, nodeMap, scene);
    gltf::generateMissingTangents(ctx, scene.meshes, scene.materials);
    scene.images = gltf::decodeImages(ctx, model, io.log,
                                      gltf::imagesUsed(scene.materials, model.images.size()));
    gltf::dropTexturesWithoutPixels(scene.materials, scene.images);
    gltf::importVariants(ctx, model, scene);
    scene.updateWorldTransforms();
    scene.updateInstanceBounds();
    ctx.flushWarnings(source.strict);
    return scene;
}

} // namespace cliphud
