#include "render/scene/lamp_road.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace cliphud {
namespace {

constexpr float kRoadHalfWidth = 6.0f;

// An axis-aligned box from min to max, outward normals, one material.
Primitive box(const glm::vec3& lo, const glm::vec3& hi, int material) {
    Primitive p;
    p.material = material;
    const glm::vec3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        // Two axes across the face, chosen so (u, v, n) is right-handed (counter-clockwise
        // seen from outside).
        const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(0, 0, n.y) : glm::vec3(-n.z, 0, n.x);
        const glm::vec3 v = glm::cross(n, u);
        const glm::vec3 centre = (lo + hi) * 0.5f + n * (hi - lo) * 0.5f;
        const glm::vec3 half = (hi - lo) * 0.5f;
        const auto base = std::uint32_t(p.vertices.size());
        for (glm::vec2 c :
             {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            Vertex vert;
            vert.position = centre + u * half * c.x + v * half * c.y;
            vert.normal = n;
            p.vertices.push_back(vert);
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) {
            p.indices.push_back(base + i);
        }
    }
    p.updateBounds();
    return p;
}

Material material(const char* name, const glm::vec3& colour, float roughness, float metallic) {
    Material m;
    m.name = name;
    m.baseColor = glm::vec4(colour, 1.0f);
    m.roughness = roughness;
    m.metallic = metallic;
    return m;
}

int addNode(Scene& s, const char* name, const glm::vec3& at) {
    Node n;
    n.name = name;
    n.translation = at;
    s.nodes.push_back(n);
    return int(s.nodes.size()) - 1;
}

} // namespace

Scene lampRoadScene(int lamps) {
    Scene s;
    lamps = std::max(lamps, 0);
    const int perSide = (lamps + 1) / 2;
    const float length = std::max(200.0f, float(perSide) * kLampSpacing + 100.0f);
    // Night: a sky of a hundredth of the day's, so the lamps are what lights the street.
    s.skyZenith = glm::vec3(0.004f, 0.006f, 0.015f);
    s.skyHorizon = glm::vec3(0.012f, 0.012f, 0.018f);
    s.materials.push_back(material("asphalt", glm::vec3(0.08f), 0.7f, 0.0f));
    s.materials.push_back(material("pole", glm::vec3(0.4f), 0.5f, 1.0f));

    Mesh road;
    road.name = "road";
    Primitive plane =
        box({-kRoadHalfWidth - 4.0f, -0.1f, -length}, {kRoadHalfWidth + 4.0f, 0.0f, 50.0f}, 0);
    road.primitives.push_back(plane);
    s.meshes.push_back(road);
    s.nodes[std::size_t(addNode(s, "road", glm::vec3(0.0f)))].mesh = 0;

    // Facades along both pavements, which the lamps light and the wet road mirrors.
    s.materials.push_back(material("facade", glm::vec3(0.35f, 0.3f, 0.27f), 0.9f, 0.0f));
    Mesh facades;
    facades.name = "facades";
    for (float side : {-1.0f, 1.0f}) {
        const float inner = side * (kRoadHalfWidth + 3.0f);
        const float outer = side * (kRoadHalfWidth + 4.0f);
        facades.primitives.push_back(box({std::min(inner, outer), 0.0f, -length},
                                         {std::max(inner, outer), 14.0f, 50.0f}, 2));
    }
    s.meshes.push_back(facades);
    s.nodes[std::size_t(addNode(s, "facades", glm::vec3(0.0f)))].mesh = 1;

    Mesh pole;
    pole.name = "pole";
    pole.primitives.push_back(box({-0.1f, 0.0f, -0.1f}, {0.1f, kLampHeight, 0.1f}, 1));
    s.meshes.push_back(pole);
    const int poles = addNode(s, "poles", glm::vec3(0.0f));
    s.nodes[std::size_t(poles)].mesh = 2;

    // The sun far below the horizon's glow: a dim blue dusk, so the lamps are what lights it.
    Light sun;
    sun.name = "sun";
    sun.type = Light::Type::Directional;
    sun.colour = {0.6f, 0.7f, 1.0f};
    sun.intensity = 0.05f;
    const int sunNode = addNode(s, "sun", glm::vec3(0.0f));
    s.nodes[std::size_t(sunNode)].rotation =
        glm::quat_cast(glm::rotate(glm::mat4(1.0f), glm::radians(-60.0f), glm::vec3(1, 0, 0)));
    sun.node = sunNode;
    s.nodes[std::size_t(sunNode)].light = 0;
    s.lights.push_back(sun);

    for (int i = 0; i < lamps; ++i) {
        const bool left = i % 2 == 0;
        const float x = left ? -kRoadHalfWidth : kRoadHalfWidth;
        const float z = -float(i / 2) * kLampSpacing - (left ? 0.0f : kLampSpacing * 0.5f);
        s.nodes[std::size_t(poles)].instances.push_back(
            glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.0f, z)));
        Light lamp;
        lamp.name = "lamp " + std::to_string(i);
        lamp.type = left ? Light::Type::Spot : Light::Type::Point;
        lamp.colour = left ? glm::vec3(1.0f, 0.75f, 0.45f) : glm::vec3(0.85f, 0.9f, 1.0f);
        lamp.intensity = left ? 300.0f : 150.0f;
        lamp.range = kLampRange;
        lamp.innerConeAngle = glm::radians(30.0f);
        lamp.outerConeAngle = glm::radians(60.0f);
        const int node = addNode(s, "lamp", glm::vec3(x * 0.8f, kLampHeight, z));
        // Spot lights shine down their node's -Z: turned to point at the ground.
        s.nodes[std::size_t(node)].rotation =
            glm::quat_cast(glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0)));
        s.nodes[std::size_t(node)].light = int(s.lights.size());
        lamp.node = node;
        s.lights.push_back(lamp);
    }
    s.updateWorldTransforms();
    s.updateInstanceBounds();
    return s;
}

Camera lampRoadCamera(int frame) {
    Camera c;
    c.eye = glm::vec3(2.0f, 1.5f, 10.0f - 0.4f * float(frame));
    c.target = c.eye + glm::vec3(-0.05f, -0.08f, -1.0f);
    c.fovY = glm::radians(60.0f);
    c.zNear = 0.1f;
    c.zFar = 1000.0f;
    return c;
}

} // namespace cliphud
