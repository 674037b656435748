#include "render/scene/gltf_transmission.h"

#include "render/scene/gltf_material.h"

#include <algorithm>

namespace cliphud::gltf {
namespace {

// The extension's object, or null when the material has none (tinygltf keeps only objects).
const tinygltf::Value* extensionOf(const tinygltf::Material& material, const char* name) {
    auto it = material.extensions.find(name);
    return it != material.extensions.end() && it->second.IsObject() ? &it->second : nullptr;
}

} // namespace

Transmission importTransmission(ImportContext& ctx, const tinygltf::Model& model,
                                const tinygltf::Material& material, const std::string& where) {
    Transmission t;
    if (const tinygltf::Value* e = extensionOf(material, "KHR_materials_transmission")) {
        const std::string w = where + " KHR_materials_transmission";
        t.factor = extensionFactor(ctx, *e, "transmissionFactor", w, 0.0f);
        t.texture = extensionTexture(ctx, model, *e, "transmissionTexture", w);
    }
    const tinygltf::Value* e = extensionOf(material, "KHR_materials_volume");
    if (e == nullptr) {
        return t;
    }
    const std::string w = where + " KHR_materials_volume";
    double value = 0.0;
    if (numberMember(ctx, *e, "thicknessFactor", w, value)) {
        if (value < 0.0) {
            ctx.fail(w + " has a negative thicknessFactor");
        }
        t.thickness = float(value);
    }
    t.thicknessTexture = extensionTexture(ctx, model, *e, "thicknessTexture", w);
    if (numberMember(ctx, *e, "attenuationDistance", w, value)) {
        if (value <= 0.0) {
            ctx.fail(w + " has attenuationDistance " + std::to_string(value) +
                     "; it must be greater than 0");
        }
        t.attenuationDistance = float(value);
    }
    if (e->Has("attenuationColor")) {
        const tinygltf::Value& c = e->Get("attenuationColor");
        if (!c.IsArray() || c.ArrayLen() != 3) {
            ctx.fail(w + " attenuationColor must be three numbers");
        }
        for (int i = 0; i < 3; ++i) {
            const tinygltf::Value& v = c.Get(i);
            if (!v.IsNumber() || !finiteFloat(v.GetNumberAsDouble())) {
                ctx.fail(w + " attenuationColor must be three finite numbers");
            }
            const double channel = v.GetNumberAsDouble();
            if (channel < 0.0 || channel > 1.0) {
                // The same kind as the core factors' clamps: one line for all of them.
                ctx.warnOnce("factor-range", w + " has attenuationColor " +
                                                 std::to_string(channel) +
                                                 " outside [0, 1]; clamped");
            }
            t.attenuationColour[i] = float(std::clamp(channel, 0.0, 1.0));
        }
    }
    return t;
}

} // namespace cliphud::gltf
