#include "render/path/scene_camera_path.h"

#include "render/scene/animation.h"

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

// The node of camera `camera` and its parents.
std::vector<int> chain(const Scene& scene, int camera) {
    std::vector<int> nodes;
    if (camera < 0 || std::size_t(camera) >= scene.cameras.size()) {
        return nodes;
    }
    int node = scene.cameras[std::size_t(camera)].node;
    // Parents come before children (scene.h), so the walk ends; the cap is for malformed input.
    while (node >= 0 && std::size_t(node) < scene.nodes.size() &&
           nodes.size() <= scene.nodes.size()) {
        nodes.push_back(node);
        node = scene.nodes[std::size_t(node)].parent;
    }
    return nodes;
}

// The longest duration of the animations that move any of `nodes`; 0 when none does.
float movingDuration(const Scene& scene, const std::vector<int>& nodes) {
    float duration = 0.0f;
    for (const Animation& anim : scene.animations) {
        for (const AnimationChannel& ch : anim.channels) {
            if (ch.node >= 0 && std::size_t(ch.node) < scene.nodes.size() &&
                std::find(nodes.begin(), nodes.end(), ch.node) != nodes.end() &&
                !scene.nodes[std::size_t(ch.node)].hasMatrix) {
                duration = std::max(duration, anim.duration);
            }
        }
    }
    return duration;
}

} // namespace

bool sceneCameraIsAnimated(const Scene& scene, int camera) {
    return movingDuration(scene, chain(scene, camera)) > 0.0f;
}

int firstAnimatedCamera(const Scene& scene) {
    for (std::size_t c = 0; c < scene.cameras.size(); ++c) {
        if (sceneCameraIsAnimated(scene, int(c))) {
            return int(c);
        }
    }
    return -1;
}

std::optional<CameraPath> pathFromSceneCamera(const Scene& scene, int camera,
                                              double samplesPerSecond) {
    std::vector<int> nodes = chain(scene, camera);
    float duration = movingDuration(scene, nodes);
    if (!(duration > 0.0f) || !(samplesPerSecond > 0.0)) {
        return std::nullopt;
    }
    // Only what the animation touches: the nodes, not the meshes and images.
    Scene light;
    light.nodes = scene.nodes;
    light.animations = scene.animations;
    const CameraInfo& info = scene.cameras[std::size_t(camera)];
    CameraPath path;
    path.loop = true;
    path.period = double(duration);
    int samples = std::max(1, int(std::ceil(double(duration) * samplesPerSecond)));
    // The last sample at the full duration: an animation that does not come back to its start
    // jumps there, and so does the path (a cut at the seam, not a glide back).
    for (int i = 0; i <= samples; ++i) {
        double t = double(duration) * i / samples;
        animateScene(light, float(t), false); // t = duration is the end, not the start again
        const glm::mat4& world = light.nodes[std::size_t(info.node)].world;
        glm::dmat3 basis(glm::normalize(glm::dvec3(world[0])), glm::normalize(glm::dvec3(world[1])),
                         glm::normalize(glm::dvec3(world[2])));
        PathKey key;
        key.t = t;
        key.eye = glm::dvec3(world[3]);
        key.orientation = glm::normalize(glm::quat_cast(basis));
        key.fovDegrees = glm::degrees(double(info.yfov));
        path.keys.push_back(key);
    }
    return path;
}

} // namespace cliphud
