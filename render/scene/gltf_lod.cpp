#include "render/scene/gltf_lod.h"

#include <glm/glm.hpp>

#include <cmath>

namespace cliphud::gltf {
namespace {

constexpr const char* kExtension = "MSFT_lod";
constexpr const char* kCoverage = "MSFT_screencoverage";

} // namespace

LodLinks readLodLinks(ImportContext& ctx, const tinygltf::Model& model, const tinygltf::Node& node,
                      const std::string& where) {
    LodLinks links;
    auto ext = node.extensions.find(kExtension);
    if (ext == node.extensions.end()) {
        return links;
    }
    const tinygltf::Value& e = ext->second;
    if (!e.IsObject() || !e.Has("ids") || !e.Get("ids").IsArray()) {
        ctx.warnOnce("lod-ids", where + " has " + kExtension +
                                    " without an ids array; it is drawn at its finest level");
        return links;
    }
    const tinygltf::Value& ids = e.Get("ids");
    for (std::size_t i = 0; i < ids.ArrayLen(); ++i) {
        const tinygltf::Value& v = ids.Get(int(i));
        const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
        if (!v.IsNumber() || d < 0.0 || d != std::floor(d) || d >= double(model.nodes.size())) {
            ctx.warnOnce("lod-ids", where + " has " + kExtension + " level " +
                                        std::to_string(i + 1) +
                                        " that is not a node; it is drawn at its finest level");
            return {};
        }
        links.ids.push_back(int(d));
    }
    if (links.ids.empty()) {
        return links;
    }
    if (!node.extras.IsObject() || !node.extras.Has(kCoverage)) {
        return links; // no hint: the finest level is drawn (gltf_lod.h)
    }
    const tinygltf::Value& c = node.extras.Get(kCoverage);
    const std::size_t levels = links.ids.size() + 1;
    bool ok = c.IsArray() && (c.ArrayLen() == levels || c.ArrayLen() == levels - 1);
    std::vector<float> coverage;
    for (std::size_t i = 0; ok && i < c.ArrayLen(); ++i) {
        const tinygltf::Value& v = c.Get(int(i));
        const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
        ok = v.IsNumber() && std::isfinite(d) && d >= 0.0 && d <= 1.0 &&
             (coverage.empty() || float(d) <= coverage.back());
        coverage.push_back(float(d));
    }
    if (!ok) {
        ctx.warnOnce("lod-coverage",
                     where + " has " + kCoverage + " that is not " + std::to_string(levels - 1) +
                         " or " + std::to_string(levels) +
                         " non-increasing numbers in [0, 1]; it is drawn at its finest level");
        return {};
    }
    links.coverage = std::move(coverage);
    return links;
}

void finishLodGroups(ImportContext& ctx, Scene& scene) {
    auto mirrors = [](const glm::mat4& m) { return glm::determinant(glm::mat3(m)) < 0.0f; };
    for (LodGroup& group : scene.lodGroups) {
        Node& finest = scene.nodes[std::size_t(group.levels[0])];
        bool ok = true;
        for (std::size_t k = 1; k < group.levels.size(); ++k) {
            Node& level = scene.nodes[std::size_t(group.levels[k])];
            if (level.instances.empty() && level.mesh >= 0) {
                // The copies count against the file's decode budget like the finest's own.
                ctx.reserveDecoded(finest.instances.size() * sizeof(glm::mat4),
                                   "node '" + level.name + "' " + kExtension + " instances");
                level.instances = finest.instances;
            } else if (level.instances.size() != finest.instances.size()) {
                ok = false;
            } else {
                // Instances are matched by their place in GpuScene's order (upright first, then
                // mirrored): the same place must be the same object in every level.
                for (std::size_t i = 0; ok && i < level.instances.size(); ++i) {
                    ok = mirrors(level.instances[i]) == mirrors(finest.instances[i]);
                }
            }
        }
        if (!ok) {
            ctx.warnOnce("lod-instances",
                         "node '" + finest.name + "' has " + kExtension +
                             " levels with other EXT_mesh_gpu_instancing counts (or mirrorings) "
                             "than its own; it is drawn at its finest level");
            group.levels.resize(1); // the coarser levels' nodes are then never chosen
            group.coverage.clear();
        }
    }
}

} // namespace cliphud::gltf
