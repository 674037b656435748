#include "render/scene/gltf_material.h"

#include "render/scene/gltf_extras.h"
#include "render/scene/gltf_transmission.h"
#include "render/scene/gltf_material_extensions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cliphud::gltf {

bool numberMember(const ImportContext& ctx, const tinygltf::Value& object, const char* key,
                  const std::string& where, double& out) {
    if (!object.Has(key)) {
        return false;
    }
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsNumber() || !finiteFloat(v.GetNumberAsDouble())) {
        ctx.fail(where + " " + key + " must be a finite number");
    }
    out = v.GetNumberAsDouble();
    return true;
}

namespace {

bool vec2Member(const ImportContext& ctx, const tinygltf::Value& object, const char* key,
                const std::string& where, glm::vec2& out) {
    if (!object.Has(key)) {
        return false;
    }
    const tinygltf::Value& v = object.Get(key);
    bool ok = v.IsArray() && v.ArrayLen() == 2;
    for (int i = 0; ok && i < 2; ++i) {
        ok = v.Get(i).IsNumber() && finiteFloat(v.Get(i).GetNumberAsDouble());
        out[i] = ok ? float(v.Get(i).GetNumberAsDouble()) : 0.0f;
    }
    if (!ok) {
        ctx.fail(where + " " + key + " must be two finite numbers");
    }
    return true;
}

// Image extensions that name a source in a format cliphud cannot decode; a texture using one
// is drawn from its PNG/JPEG `source` when it has one (the fallback those extensions allow).
const char* imageExtension(const tinygltf::Texture& texture) {
    for (const char* ext :
         {"KHR_texture_basisu", "EXT_texture_webp", "EXT_texture_avif", "MSFT_texture_dds"}) {
        if (texture.extensions.count(ext) != 0) {
            return ext;
        }
    }
    return nullptr;
}

} // namespace

TextureRef textureRef(ImportContext& ctx, const tinygltf::Model& model, int index, int texCoord,
                      const tinygltf::ExtensionMap& extensions, const std::string& where) {
    TextureRef ref;
    if (index == -1) {
        return ref;
    }
    if (index < 0 || std::size_t(index) >= model.textures.size()) {
        ctx.fail(where + " refers to missing texture " + std::to_string(index));
    }
    const tinygltf::Texture& texture = model.textures[std::size_t(index)];
    std::string textureName = describe("texture", std::size_t(index), texture.name);
    if (texture.source == -1) {
        // No fallback: as if the material had no such texture, as other viewers draw it.
        const char* ext = imageExtension(texture);
        ctx.warnOnce("texture " + std::to_string(index),
                     textureName + " has no PNG or JPEG source" +
                         (ext ? std::string(" (its image comes through ") + ext +
                                    ", which cliphud cannot decode)"
                              : std::string()) +
                         "; drawn without this texture");
        return ref;
    }
    if (texture.source < 0 || std::size_t(texture.source) >= model.images.size()) {
        ctx.fail(textureName + " refers to missing image " + std::to_string(texture.source));
    }
    if (texture.sampler < -1 || texture.sampler >= int(model.samplers.size())) {
        ctx.fail(textureName + " refers to missing sampler " + std::to_string(texture.sampler));
    }
    ref.image = texture.source;
    ref.sampler = texture.sampler;
    ref.texCoord = texCoord;
    auto transform = extensions.find("KHR_texture_transform");
    if (transform != extensions.end() && transform->second.IsObject()) {
        const tinygltf::Value& t = transform->second;
        std::string tw = where + " KHR_texture_transform";
        vec2Member(ctx, t, "offset", tw, ref.offset);
        vec2Member(ctx, t, "scale", tw, ref.scale);
        double rotation = 0.0;
        if (numberMember(ctx, t, "rotation", tw, rotation)) {
            ref.rotation = float(rotation);
        }
        double set = 0.0;
        if (numberMember(ctx, t, "texCoord", tw, set)) {
            if (set != std::floor(set)) {
                ctx.fail(tw + " texCoord must be an integer");
            }
            ref.texCoord = int(std::clamp(set, -1.0, 1e6));
        }
    }
    if (ref.texCoord != 0 && ref.texCoord != 1) {
        ctx.fail(where + " uses TEXCOORD_" + std::to_string(ref.texCoord) +
                 "; only TEXCOORD_0 and TEXCOORD_1 are supported");
    }
    return ref;
}

float clampedFactor(ImportContext& ctx, double value, const std::string& where, const char* name) {
    if (!finiteFloat(value)) {
        ctx.fail(where + " has a non-finite " + name);
    }
    if (value < 0.0 || value > 1.0) {
        ctx.warnOnce("factor-range", where + " has " + name + " " + std::to_string(value) +
                                         " outside [0, 1]; clamped");
    }
    return float(std::clamp(value, 0.0, 1.0));
}

namespace {

Material importMaterial(ImportContext& ctx, const tinygltf::Model& model, std::size_t index) {
    const tinygltf::Material& m = model.materials[index];
    std::string where = describe("material", index, m.name);
    Material mat;
    mat.name = m.name;
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() != 4) {
        ctx.fail(where + " has a baseColorFactor of " + std::to_string(pbr.baseColorFactor.size()) +
                 " values, expected 4");
    }
    for (int c = 0; c < 4; ++c) {
        mat.baseColor[c] =
            clampedFactor(ctx, pbr.baseColorFactor[std::size_t(c)], where, "baseColorFactor");
    }
    mat.metallic = clampedFactor(ctx, pbr.metallicFactor, where, "metallicFactor");
    mat.roughness = clampedFactor(ctx, pbr.roughnessFactor, where, "roughnessFactor");
    if (!m.emissiveFactor.empty()) {
        if (m.emissiveFactor.size() != 3) {
            ctx.fail(where + " has an emissiveFactor of " +
                     std::to_string(m.emissiveFactor.size()) + " values, expected 3");
        }
        for (int c = 0; c < 3; ++c) {
            mat.emissive[c] =
                clampedFactor(ctx, m.emissiveFactor[std::size_t(c)], where, "emissiveFactor");
        }
    }
    auto strength = m.extensions.find("KHR_materials_emissive_strength");
    if (strength != m.extensions.end() && strength->second.IsObject()) {
        double s = 1.0;
        if (numberMember(ctx, strength->second, "emissiveStrength",
                         where + " KHR_materials_emissive_strength", s)) {
            if (s < 0.0) {
                ctx.fail(where + " has a negative emissiveStrength");
            }
            mat.emissiveStrength = float(s);
        }
    }
    auto ior = m.extensions.find("KHR_materials_ior");
    if (ior != m.extensions.end() && ior->second.IsObject()) {
        double value = 1.5;
        if (numberMember(ctx, ior->second, "ior", where + " KHR_materials_ior", value)) {
            // The extension allows 0 (F0 of 1: a mirror) or anything from 1 up.
            if (value != 0.0 && value < 1.0) {
                ctx.fail(where + " has ior " + std::to_string(value) +
                         "; KHR_materials_ior allows 0 or a value of at least 1");
            }
            mat.ior = float(value);
        }
    }

    mat.baseColorTexture =
        textureRef(ctx, model, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                   pbr.baseColorTexture.extensions, where + " baseColorTexture");
    mat.metallicRoughnessTexture = textureRef(
        ctx, model, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
        pbr.metallicRoughnessTexture.extensions, where + " metallicRoughnessTexture");
    mat.normalTexture = textureRef(ctx, model, m.normalTexture.index, m.normalTexture.texCoord,
                                   m.normalTexture.extensions, where + " normalTexture");
    if (!finiteFloat(m.normalTexture.scale)) {
        ctx.fail(where + " has a non-finite normalTexture scale");
    }
    mat.normalScale = float(m.normalTexture.scale);
    mat.occlusionTexture =
        textureRef(ctx, model, m.occlusionTexture.index, m.occlusionTexture.texCoord,
                   m.occlusionTexture.extensions, where + " occlusionTexture");
    mat.occlusionStrength =
        clampedFactor(ctx, m.occlusionTexture.strength, where, "occlusionTexture strength");
    mat.emissiveTexture =
        textureRef(ctx, model, m.emissiveTexture.index, m.emissiveTexture.texCoord,
                   m.emissiveTexture.extensions, where + " emissiveTexture");

    if (m.alphaMode == "OPAQUE") {
        mat.alphaMode = AlphaMode::Opaque;
    } else if (m.alphaMode == "MASK") {
        mat.alphaMode = AlphaMode::Mask;
    } else if (m.alphaMode == "BLEND") {
        mat.alphaMode = AlphaMode::Blend;
    } else {
        ctx.fail(where + " has alphaMode '" + m.alphaMode + "'; expected OPAQUE, MASK or BLEND");
    }
    if (!finiteFloat(m.alphaCutoff) || m.alphaCutoff < 0.0) {
        ctx.fail(where + " has an alphaCutoff that is not a finite number >= 0");
    }
    mat.alphaCutoff = float(m.alphaCutoff);
    mat.doubleSided = m.doubleSided;
    mat.reflective = readMaterialReflective(ctx, m.extras_json_string, where);
    mat.transmission = importTransmission(ctx, model, m, where);
    readMaterialExtensions(ctx, model, m, where, mat);
    return mat;
}

bool oneOf(int value, std::initializer_list<int> allowed) {
    return std::find(allowed.begin(), allowed.end(), value) != allowed.end();
}

} // namespace

std::vector<TextureRef*> materialTextures(Material& m) {
    return {&m.baseColorTexture,
            &m.metallicRoughnessTexture,
            &m.normalTexture,
            &m.occlusionTexture,
            &m.emissiveTexture,
            &m.clearcoat.texture,
            &m.clearcoat.roughnessTexture,
            &m.clearcoat.normalTexture,
            &m.specular.texture,
            &m.specular.colourTexture,
            &m.sheen.colourTexture,
            &m.sheen.roughnessTexture,
            &m.specularGlossiness.texture,
            &m.transmission.texture,
            &m.transmission.thicknessTexture};
}

std::vector<const TextureRef*> materialTextures(const Material& m) {
    std::vector<TextureRef*> all = materialTextures(const_cast<Material&>(m));
    return {all.begin(), all.end()};
}

float extensionFactor(ImportContext& ctx, const tinygltf::Value& object, const char* key,
                      const std::string& where, float otherwise) {
    double value = otherwise;
    return numberMember(ctx, object, key, where, value) ? clampedFactor(ctx, value, where, key)
                                                        : otherwise;
}

TextureRef extensionTexture(ImportContext& ctx, const tinygltf::Model& model,
                            const tinygltf::Value& object, const char* key,
                            const std::string& where) {
    if (!object.Has(key)) {
        return {};
    }
    const tinygltf::Value& info = object.Get(key);
    const std::string what = where + " " + key;
    double index = -1.0;
    if (!info.IsObject() || !numberMember(ctx, info, "index", what, index) || index < 0.0 ||
        index != std::floor(index)) {
        ctx.fail(what + " must be an object with a texture index");
    }
    double texCoord = 0.0;
    if (numberMember(ctx, info, "texCoord", what, texCoord) &&
        (texCoord < 0.0 || texCoord != std::floor(texCoord))) {
        ctx.fail(what + " texCoord must be a non-negative integer");
    }
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions") && info.Get("extensions").IsObject()) {
        const tinygltf::Value& e = info.Get("extensions");
        for (const std::string& name : e.Keys()) {
            extensions[name] = e.Get(name);
        }
    }
    return textureRef(ctx, model, int(std::min(index, 1e9)), int(std::min(texCoord, 1e6)),
                      extensions, what);
}

std::vector<bool> imagesUsed(const std::vector<Material>& materials, std::size_t imageCount) {
    std::vector<bool> used(imageCount, false);
    for (const Material& m : materials) {
        for (const TextureRef* t : materialTextures(m)) {
            if (t->image >= 0 && std::size_t(t->image) < imageCount) {
                used[std::size_t(t->image)] = true;
            }
        }
    }
    return used;
}

void dropTexturesWithoutPixels(std::vector<Material>& materials,
                               const std::vector<ImageData>& images) {
    for (Material& m : materials) {
        for (TextureRef* t : materialTextures(m)) {
            int image = t->image;
            if (image >= 0 &&
                (std::size_t(image) >= images.size() || images[std::size_t(image)].rgba.empty())) {
                *t = TextureRef{};
            }
        }
    }
}

std::vector<SamplerInfo> importSamplers(const ImportContext& ctx, const tinygltf::Model& model) {
    std::vector<SamplerInfo> out;
    for (std::size_t i = 0; i < model.samplers.size(); ++i) {
        const tinygltf::Sampler& s = model.samplers[i];
        std::string where = describe("sampler", i, s.name);
        if (!oneOf(s.magFilter,
                   {-1, TINYGLTF_TEXTURE_FILTER_NEAREST, TINYGLTF_TEXTURE_FILTER_LINEAR})) {
            ctx.fail(where + " has an invalid magFilter " + std::to_string(s.magFilter));
        }
        if (!oneOf(s.minFilter,
                   {-1, TINYGLTF_TEXTURE_FILTER_NEAREST, TINYGLTF_TEXTURE_FILTER_LINEAR,
                    TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST,
                    TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST,
                    TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR,
                    TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR})) {
            ctx.fail(where + " has an invalid minFilter " + std::to_string(s.minFilter));
        }
        for (int wrap : {s.wrapS, s.wrapT}) {
            if (!oneOf(wrap, {TINYGLTF_TEXTURE_WRAP_REPEAT, TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE,
                              TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT})) {
                ctx.fail(where + " has an invalid wrap mode " + std::to_string(wrap));
            }
        }
        SamplerInfo info;
        info.magFilter = s.magFilter < 0 ? 0 : s.magFilter;
        info.minFilter = s.minFilter < 0 ? 0 : s.minFilter;
        info.wrapS = s.wrapS;
        info.wrapT = s.wrapT;
        out.push_back(info);
    }
    return out;
}

std::vector<Material> importMaterials(ImportContext& ctx, const tinygltf::Model& model) {
    std::vector<Material> out;
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        out.push_back(importMaterial(ctx, model, i));
    }
    return out;
}

} // namespace cliphud::gltf
