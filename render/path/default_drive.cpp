#include "render/path/default_drive.h"

namespace cliphud {

CameraPath defaultDrivePath() {
    struct Stop {
        double t;
        glm::dvec3 eye;
        glm::dvec3 target;
        double fov;
        Easing ease;
    };
    // Traffic (assets/scenes/wet_road.gltf, from scripts/make_road_scenes.cpp; the RoadScenes
    // test checks these): the red car leaves z = -22 at 12 m/s in our lane, the
    // oncoming car meets us near z = -73 at t = 7.9 s, the van creeps from z = -75 at 2 m/s.
    const Stop stops[] = {
        {0.0, {1.9, 1.5, 6.0}, {1.6, 1.0, -60.0}, 55.0, Easing::Linear},
        {4.0, {1.9, 1.5, -34.0}, {1.6, 1.0, -100.0}, 55.0, Easing::Linear},
        {8.0, {1.9, 1.5, -74.0}, {1.0, 1.0, -140.0}, 55.0, Easing::Linear},
        {9.5, {-1.9, 1.5, -89.0}, {-1.6, 1.0, -150.0}, 55.0, Easing::Linear},
        {10.8, {-1.9, 1.5, -102.0}, {0.0, 1.0, -170.0}, 55.0, Easing::Linear},
        {12.0, {1.9, 1.5, -114.0}, {1.9, 1.0, -180.0}, 55.0, Easing::Linear},
        {14.0, {1.9, 6.0, -130.0}, {1.9, 0.0, -190.0}, 60.0, Easing::Linear},
        {17.0, {0.0, 14.0, -60.0}, {0.0, 0.0, -130.0}, 65.0, Easing::Linear},
        {19.0, {1.9, 4.0, 14.0}, {1.6, 0.5, -50.0}, 58.0, Easing::Linear},
    };
    CameraPath path;
    for (const Stop& s : stops) {
        PathKey key;
        key.t = s.t;
        key.eye = s.eye;
        key.target = s.target;
        key.fovDegrees = s.fov;
        key.ease = s.ease;
        path.keys.push_back(key);
    }
    path.loop = true;
    path.period = 20.0; // the traffic's loop, so every lap sees the same cars
    return path;
}

} // namespace cliphud
