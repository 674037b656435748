#include "render/scene/road_scenes.h"

#include "assets/embedded_assets.h"

namespace cliphud {
namespace {

const EmbeddedAsset& asset(const std::string& path) {
    const EmbeddedAsset* a = findEmbeddedAsset(path);
    if (a == nullptr) { // the build embeds every file assets/scenes/ holds: our bug
        throw SceneError("assets/" + path + " is not embedded in this binary");
    }
    return *a;
}

} // namespace

GltfSource roadSceneSource(RoadScene which) {
    const std::string file = which == RoadScene::Wet   ? "wet_road.gltf"
                             : which == RoadScene::Dry ? "dry_road.gltf"
                                                       : "night_road.gltf";
    const EmbeddedAsset& gltf = asset("scenes/" + file);
    GltfSource source;
    source.displayName = file + " (built in)";
    source.bytes.assign(gltf.data, gltf.data + gltf.size);
    // The file's relative URIs name other embedded files beside it (road.bin).
    source.readResource = [](const std::string& uri, std::vector<unsigned char>& bytes,
                             std::string& error) {
        const EmbeddedAsset* a = findEmbeddedAsset("scenes/" + uri);
        if (a == nullptr) {
            error = "resource '" + uri + "' is not embedded beside it";
            return false;
        }
        bytes.assign(a->data, a->data + a->size);
        return true;
    };
    return source;
}

Scene wetRoadScene() {
    return importGltf(roadSceneSource(RoadScene::Wet));
}

Scene dryRoadScene() {
    return importGltf(roadSceneSource(RoadScene::Dry));
}

Scene nightRoadScene() {
    return importGltf(roadSceneSource(RoadScene::Night));
}

} // namespace cliphud
