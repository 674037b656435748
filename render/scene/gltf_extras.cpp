#include "render/scene/gltf_extras.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace cliphud::gltf {
namespace {

using nlohmann::json;

// The "cliphud" object of an extras text, or null when there is none. tinygltf wrote the text
// from JSON it parsed, so a parse failure here would be our bug; it is still reported cleanly.
json cliphudObject(const ImportContext& ctx, const std::string& extrasJson,
                   const std::string& owner) {
    if (extrasJson.empty()) {
        return nullptr;
    }
    json extras = json::parse(extrasJson, nullptr, false);
    if (extras.is_discarded()) {
        ctx.fail(owner + " has extras that are not valid JSON");
    }
    if (!extras.is_object()) {
        return nullptr;
    }
    auto it = extras.find("cliphud");
    if (it == extras.end()) {
        return nullptr;
    }
    if (!it->is_object()) {
        ctx.fail(owner + " extras.cliphud must be an object");
    }
    return *it;
}

void warnUnknownKeys(ImportContext& ctx, const json& object,
                     std::initializer_list<const char*> known, const std::string& where) {
    for (const auto& item : object.items()) {
        bool found = false;
        for (const char* k : known) {
            found = found || item.key() == k;
        }
        if (!found) {
            ctx.warnOnce("cliphud-key", where + " has unknown key '" + item.key() + "', ignored");
        }
    }
}

// `value` as an array of `least` to `most` finite floats (at least 0 with `nonNegative`) into
// the first components of `out`; false when it is anything else.
bool readFloats(const json& value, std::size_t least, std::size_t most, bool nonNegative,
                glm::vec4& out) {
    if (!value.is_array() || value.size() < least || value.size() > most) {
        return false;
    }
    for (std::size_t i = 0; i < value.size(); ++i) {
        const json& v = value[i];
        if (!v.is_number() || !std::isfinite(v.get<double>()) ||
            std::fabs(v.get<double>()) > double(std::numeric_limits<float>::max()) ||
            (nonNegative && v.get<double>() < 0.0)) {
            return false;
        }
        out[int(i)] = float(v.get<double>());
    }
    return true;
}

TrackInfo readTrack(ImportContext& ctx, const json& track, std::size_t nodeIndex, const Node& node,
                    const std::string& where) {
    if (!track.is_object()) {
        ctx.fail(where + " must be an object");
    }
    warnUnknownKeys(ctx, track, {"label", "kind", "priority", "colour"}, where);
    TrackInfo info;
    info.label = node.name.empty() ? "node " + std::to_string(nodeIndex) : node.name;
    if (auto it = track.find("label"); it != track.end()) {
        if (!it->is_string()) {
            ctx.fail(where + ".label must be a string");
        }
        info.label = it->get<std::string>();
    }
    if (auto it = track.find("kind"); it != track.end()) {
        if (!it->is_string() || it->get_ref<const std::string&>().empty()) {
            ctx.fail(where + ".kind must be a non-empty string");
        }
        info.kind = it->get<std::string>();
    }
    if (auto it = track.find("priority"); it != track.end()) {
        // 2.0 is as good an integer as 2 in JSON; 2.5 is not.
        double p = it->is_number() ? it->get<double>() : 0.5;
        if (!it->is_number() || p != std::floor(p) || std::fabs(p) > 1e9) {
            ctx.fail(where + ".priority must be an integer");
        }
        info.priority = int(p);
    }
    if (auto it = track.find("colour"); it != track.end()) {
        glm::vec4 c(1.0f);
        if (!readFloats(*it, 3, 4, false, c)) {
            ctx.fail(where + ".colour must be 3 or 4 finite numbers (r, g, b[, a])");
        }
        info.colour = c;
    }
    return info;
}

} // namespace

void readNodeExtras(ImportContext& ctx, const std::string& extrasJson, std::size_t nodeIndex,
                    Node& node) {
    node.extrasJson = extrasJson;
    std::string owner = describe("node", nodeIndex, node.name);
    json cliphud = cliphudObject(ctx, extrasJson, owner);
    if (cliphud.is_null()) {
        return;
    }
    warnUnknownKeys(ctx, cliphud, {"track"}, owner + " extras.cliphud");
    if (auto it = cliphud.find("track"); it != cliphud.end()) {
        node.track = readTrack(ctx, *it, nodeIndex, node, owner + " extras.cliphud.track");
    }
}

namespace {

// The one boolean `key` an owner's extras.cliphud may hold, absent when it is not there.
std::optional<bool> readOnlyFlag(ImportContext& ctx, const std::string& extrasJson,
                                 const std::string& owner, const char* key) {
    json cliphud = cliphudObject(ctx, extrasJson, owner);
    if (cliphud.is_null()) {
        return std::nullopt;
    }
    warnUnknownKeys(ctx, cliphud, {key}, owner + " extras.cliphud");
    auto it = cliphud.find(key);
    if (it == cliphud.end()) {
        return std::nullopt;
    }
    if (!it->is_boolean()) {
        ctx.fail(owner + " extras.cliphud." + key + " must be true or false");
    }
    return it->get<bool>();
}

} // namespace

std::optional<bool> readMaterialReflective(ImportContext& ctx, const std::string& extrasJson,
                                           const std::string& materialLabel) {
    return readOnlyFlag(ctx, extrasJson, materialLabel, "reflective");
}

std::optional<bool> readLightCastShadows(ImportContext& ctx, const std::string& extrasJson,
                                         const std::string& lightLabel) {
    return readOnlyFlag(ctx, extrasJson, lightLabel, "castShadows");
}

void readSceneExtras(ImportContext& ctx, const std::string& extrasJson,
                     const std::string& sceneLabel, Scene& scene) {
    json cliphud = cliphudObject(ctx, extrasJson, sceneLabel);
    if (cliphud.is_null()) {
        return;
    }
    warnUnknownKeys(ctx, cliphud, {"sky", "bloom"}, sceneLabel + " extras.cliphud");
    if (auto bloom = cliphud.find("bloom"); bloom != cliphud.end()) {
        if (!bloom->is_boolean()) {
            ctx.fail(sceneLabel + " extras.cliphud.bloom must be true or false");
        }
        scene.bloom = bloom->get<bool>();
    }
    auto sky = cliphud.find("sky");
    if (sky == cliphud.end()) {
        return;
    }
    const std::string where = sceneLabel + " extras.cliphud.sky";
    if (!sky->is_object()) {
        ctx.fail(where + " must be an object");
    }
    warnUnknownKeys(ctx, *sky, {"zenith", "horizon"}, where);
    for (auto [key, colour] :
         {std::pair{"zenith", &scene.skyZenith}, std::pair{"horizon", &scene.skyHorizon}}) {
        auto it = sky->find(key);
        if (it == sky->end()) {
            continue;
        }
        glm::vec4 c(0.0f);
        if (!readFloats(*it, 3, 3, true, c)) {
            ctx.fail(where + "." + key +
                     " must be 3 finite numbers of at least 0 (linear r, g, b)");
        }
        *colour = glm::vec3(c);
    }
}

} // namespace cliphud::gltf
