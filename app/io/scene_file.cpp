#include "app/io/scene_file.h"

#include "app/exit_codes.h"
#include "app/io/file_bytes.h"
#include "render/scene/gltf_import.h"
#include "render/scene/road_scenes.h"

#include <filesystem>
#include <utility>

namespace cliphud {
namespace {
constexpr std::size_t kMaxSceneBytes = std::size_t(1) << 30;

// The file's own import, with the command line's choices; its errors in the CLI's terms.
Scene importWithOptions(GltfSource source, const SceneLoadOptions& options) {
    source.scene = options.scene;
    source.strict = options.strict;
    try {
        return importGltf(source);
    } catch (const NoSuchSceneError& e) {
        throw UsageError("--scene " + std::to_string(options.scene) + ": " + e.what());
    } catch (const SceneError& e) {
        throw BadInputError(e.what());
    }
}

} // namespace

Scene loadScene(const std::optional<std::string>& path, const SceneLoadOptions& options) {
    if (!path) {
        // assets/scenes/wet_road.gltf as the binary carries it: what opening the file gives.
        return importWithOptions(roadSceneSource(RoadScene::Wet), options);
    }
    namespace fs = std::filesystem;
    std::string ext = fs::path(*path).extension().string();
    for (char& c : ext) {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    if (ext != ".gltf" && ext != ".glb") {
        throw BadInputError(*path + ": not a glTF scene (expected a .gltf or .glb file)");
    }
    GltfSource source;
    source.displayName = *path;
    std::string error;
    if (!readFileBytes(*path, kMaxSceneBytes, source.bytes, error)) {
        throw BadInputError(*path + ": " + error);
    }
    fs::path folder = fs::path(*path).parent_path();
    source.baseDir = folder.string();
    source.readResource = [folder](const std::string& uri, std::vector<unsigned char>& bytes,
                                   std::string& err) {
        // tinygltf has already joined uri to baseDir; only refuse what is not a plain file.
        if (!readFileBytes(uri, kMaxSceneBytes, bytes, err)) {
            err = "resource '" + fs::path(uri).lexically_relative(folder).string() + "' " + err;
            return false;
        }
        return true;
    };
    return importWithOptions(std::move(source), options);
}

} // namespace cliphud
