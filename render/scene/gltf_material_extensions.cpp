#include "render/scene/gltf_material_extensions.h"

#include "render/scene/gltf_extension_json.h"
#include "render/scene/gltf_material.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cliphud::gltf {
namespace {

// One extension object of a material, with the name messages give it.
struct Extension {
    const tinygltf::Value* object = nullptr;
    std::string where; // "material 0 'paint' KHR_materials_clearcoat"
    explicit operator bool() const { return object != nullptr; }
};

Extension findExtension(const ImportContext& ctx, const tinygltf::Material& m, const char* name,
                        const std::string& where) {
    // The loader's own form drops an extension that is not an object: its JSON text says.
    extensionObject(ctx, m.extensions_json_string, name, where);
    auto it = m.extensions.find(name);
    if (it == m.extensions.end()) {
        return {};
    }
    std::string at = where + " " + name;
    if (!it->second.IsObject()) {
        ctx.fail(at + " must be a JSON object");
    }
    return {&it->second, at};
}

float factor(ImportContext& ctx, const Extension& ext, const char* key, float otherwise) {
    double value = otherwise;
    if (!numberMember(ctx, *ext.object, key, ext.where, value)) {
        return otherwise;
    }
    return clampedFactor(ctx, value, ext.where, key);
}

// An array of `N` numbers, each a factor in [0, 1] (clamped with a warning), or with
// `unbounded` any number from 0 up.
template <int N>
glm::vec<N, float> factors(ImportContext& ctx, const Extension& ext, const char* key,
                           glm::vec<N, float> otherwise, bool unbounded = false) {
    if (!ext.object->Has(key)) {
        return otherwise;
    }
    const tinygltf::Value& v = ext.object->Get(key);
    bool ok = v.IsArray() && v.ArrayLen() == std::size_t(N);
    for (int i = 0; ok && i < N; ++i) {
        ok = v.Get(i).IsNumber() && finiteFloat(v.Get(i).GetNumberAsDouble());
    }
    if (!ok) {
        ctx.fail(ext.where + " " + key + " must be " + std::to_string(N) + " finite numbers");
    }
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i) {
        double c = v.Get(i).GetNumberAsDouble();
        if (unbounded) {
            if (c < 0.0) {
                ctx.warnOnce("factor-range", ext.where + " has " + key + " " + std::to_string(c) +
                                                 " below 0; clamped");
            }
            out[i] = float(std::max(c, 0.0));
        } else {
            out[i] = clampedFactor(ctx, c, ext.where, key);
        }
    }
    return out;
}

// A textureInfo (or normalTextureInfo, whose `scale` goes to `scale`) member; none when absent.
TextureRef texture(ImportContext& ctx, const tinygltf::Model& model, const Extension& ext,
                   const char* key, float* scale = nullptr) {
    if (!ext.object->Has(key)) {
        return {};
    }
    const tinygltf::Value& info = ext.object->Get(key);
    std::string at = ext.where + " " + key;
    if (!info.IsObject()) {
        ctx.fail(at + " must be a JSON object");
    }
    auto integer = [&](const char* member, double otherwise) {
        double value = otherwise;
        if (numberMember(ctx, info, member, at, value) &&
            (value != std::floor(value) || value < 0.0)) {
            ctx.fail(at + " " + member + " must be a non-negative integer");
        }
        return value;
    };
    if (!info.Has("index")) {
        ctx.fail(at + " has no index");
    }
    double index = integer("index", 0.0);
    double texCoord = integer("texCoord", 0.0);
    if (scale != nullptr) {
        double s = 1.0;
        numberMember(ctx, info, "scale", at, s);
        *scale = float(s);
    }
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions")) {
        const tinygltf::Value& e = info.Get("extensions");
        if (!e.IsObject()) {
            ctx.fail(at + " extensions must be a JSON object");
        }
        for (const std::string& name : e.Keys()) {
            extensions[name] = e.Get(name);
        }
    }
    // Past the texture count is an error in textureRef; clamp so the int cannot wrap first.
    return textureRef(ctx, model, int(std::min(index, double(std::numeric_limits<int>::max()))),
                      int(std::min(texCoord, 1e6)), extensions, at);
}

void readClearcoat(ImportContext& ctx, const tinygltf::Model& model, const Extension& ext,
                   Clearcoat& c) {
    c.factor = factor(ctx, ext, "clearcoatFactor", 0.0f);
    c.texture = texture(ctx, model, ext, "clearcoatTexture");
    c.roughness = factor(ctx, ext, "clearcoatRoughnessFactor", 0.0f);
    c.roughnessTexture = texture(ctx, model, ext, "clearcoatRoughnessTexture");
    c.normalTexture = texture(ctx, model, ext, "clearcoatNormalTexture", &c.normalScale);
}

void readSpecular(ImportContext& ctx, const tinygltf::Model& model, const Extension& ext,
                  SpecularLayer& s) {
    s.present = true;
    s.factor = factor(ctx, ext, "specularFactor", 1.0f);
    s.texture = texture(ctx, model, ext, "specularTexture");
    // Above 1 is allowed: F0 = min(dielectric F0 x colour, 1) reaches 1 with ior 1.5 at 25.
    s.colour = factors<3>(ctx, ext, "specularColorFactor", glm::vec3(1.0f), true);
    s.colourTexture = texture(ctx, model, ext, "specularColorTexture");
}

void readSheen(ImportContext& ctx, const tinygltf::Model& model, const Extension& ext, Sheen& s) {
    s.colour = factors<3>(ctx, ext, "sheenColorFactor", glm::vec3(0.0f));
    s.colourTexture = texture(ctx, model, ext, "sheenColorTexture");
    s.roughness = factor(ctx, ext, "sheenRoughnessFactor", 0.0f);
    s.roughnessTexture = texture(ctx, model, ext, "sheenRoughnessTexture");
}

void readSpecularGlossiness(ImportContext& ctx, const tinygltf::Model& model, const Extension& ext,
                            Material& mat) {
    SpecularGlossiness& sg = mat.specularGlossiness;
    sg.present = true;
    mat.baseColor = factors<4>(ctx, ext, "diffuseFactor", glm::vec4(1.0f));
    mat.baseColorTexture = texture(ctx, model, ext, "diffuseTexture");
    sg.specular = factors<3>(ctx, ext, "specularFactor", glm::vec3(1.0f));
    sg.glossiness = factor(ctx, ext, "glossinessFactor", 1.0f);
    sg.texture = texture(ctx, model, ext, "specularGlossinessTexture");
    mat.metallic = 0.0f;
    mat.roughness = 1.0f - sg.glossiness;
    mat.metallicRoughnessTexture = TextureRef{};
}

} // namespace

void readMaterialExtensions(ImportContext& ctx, const tinygltf::Model& model,
                            const tinygltf::Material& source, const std::string& where,
                            Material& mat) {
    if (findExtension(ctx, source, "KHR_materials_unlit", where)) {
        mat.unlit = true;
    }
    if (Extension e = findExtension(ctx, source, "KHR_materials_clearcoat", where)) {
        readClearcoat(ctx, model, e, mat.clearcoat);
    }
    if (Extension e = findExtension(ctx, source, "KHR_materials_specular", where)) {
        readSpecular(ctx, model, e, mat.specular);
    }
    if (Extension e = findExtension(ctx, source, "KHR_materials_sheen", where)) {
        readSheen(ctx, model, e, mat.sheen);
    }
    if (Extension e = findExtension(ctx, source, "KHR_materials_pbrSpecularGlossiness", where)) {
        readSpecularGlossiness(ctx, model, e, mat);
    }
}

} // namespace cliphud::gltf
