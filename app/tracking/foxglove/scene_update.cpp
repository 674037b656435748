#include "app/tracking/foxglove/scene_update.h"

#include <nlohmann/json.hpp>

namespace cliphud {

std::string readSceneUpdate(const nlohmann::json&, std::vector<TrackUpdate>&) {
    return "foxglove.SceneUpdate: not read yet";
}

} // namespace cliphud
