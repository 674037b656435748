#include "render/scene/default_scene.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace cliphud {
namespace {

Vertex vertex(const glm::vec3& position, const glm::vec3& normal) {
    Vertex v;
    v.position = position;
    v.normal = normal;
    return v;
}

// An axis-aligned box from min to max with outward face normals (24 vertices, 12 triangles).
Primitive box(const glm::vec3& lo, const glm::vec3& hi, int material) {
    Primitive p;
    p.material = material;
    auto face = [&](glm::vec3 n, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        auto base = std::uint32_t(p.vertices.size());
        for (const glm::vec3& corner : {a, b, c, d}) {
            p.vertices.push_back(vertex(corner, n));
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) {
            p.indices.push_back(base + i);
        }
    };
    // Counter-clockwise seen from outside, as glTF expects.
    face({1, 0, 0}, {hi.x, lo.y, hi.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z});
    face({-1, 0, 0}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z},
         {lo.x, hi.y, lo.z});
    face({0, 1, 0}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z});
    face({0, -1, 0}, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z},
         {lo.x, lo.y, hi.z});
    face({0, 0, 1}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z});
    face({0, 0, -1}, {hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z},
         {hi.x, hi.y, lo.z});
    p.updateBounds();
    return p;
}

// A horizontal quad at height y facing up.
Primitive quad(float x0, float z0, float x1, float z1, float y, int material) {
    Primitive p;
    p.material = material;
    glm::vec3 n{0, 1, 0};
    p.vertices = {vertex({x0, y, z1}, n), vertex({x1, y, z1}, n), vertex({x1, y, z0}, n),
                  vertex({x0, y, z0}, n)};
    p.indices = {0, 1, 2, 0, 2, 3};
    p.updateBounds();
    return p;
}

int addMaterial(Scene& s, const char* name, glm::vec3 colour, float metallic, float roughness,
                glm::vec3 emissive = glm::vec3(0.0f)) {
    Material m;
    m.name = name;
    m.baseColor = glm::vec4(colour, 1.0f);
    m.metallic = metallic;
    m.roughness = roughness;
    m.emissive = emissive;
    s.materials.push_back(m);
    return int(s.materials.size()) - 1;
}

int addNode(Scene& s, const char* name, Mesh mesh, const glm::vec3& translation) {
    mesh.name = name;
    s.meshes.push_back(std::move(mesh));
    Node node;
    node.name = name;
    node.mesh = int(s.meshes.size()) - 1;
    node.translation = translation;
    s.nodes.push_back(node);
    return int(s.nodes.size()) - 1;
}

void track(Scene& s, int node, const char* label, const char* kind, int priority) {
    TrackInfo t;
    t.label = label;
    t.kind = kind;
    t.priority = priority;
    s.nodes[std::size_t(node)].track = t;
}

Mesh vehicle(int bodyMaterial, int glassMaterial, float length) {
    Mesh m;
    m.primitives.push_back(
        box({-0.9f, 0.3f, -length * 0.5f}, {0.9f, 1.1f, length * 0.5f}, bodyMaterial));
    m.primitives.push_back(
        box({-0.8f, 1.1f, -length * 0.25f}, {0.8f, 1.6f, length * 0.2f}, glassMaterial));
    return m;
}

} // namespace

Scene makeDefaultScene() {
    Scene s;
    s.name = "default road (built in)";
    const int asphalt = addMaterial(s, "wet asphalt", {0.05f, 0.05f, 0.055f}, 0.0f, 0.12f);
    const int paint = addMaterial(s, "lane paint", {0.8f, 0.8f, 0.75f}, 0.0f, 0.4f);
    const int grass = addMaterial(s, "verge", {0.09f, 0.14f, 0.05f}, 0.0f, 0.9f);
    const int red = addMaterial(s, "red paint", {0.6f, 0.05f, 0.04f}, 0.0f, 0.35f);
    const int blue = addMaterial(s, "blue paint", {0.05f, 0.15f, 0.5f}, 0.0f, 0.35f);
    const int white = addMaterial(s, "white paint", {0.75f, 0.75f, 0.72f}, 0.0f, 0.35f);
    const int glass = addMaterial(s, "glass", {0.02f, 0.02f, 0.03f}, 0.0f, 0.05f);
    const int steel = addMaterial(s, "steel", {0.6f, 0.6f, 0.62f}, 1.0f, 0.4f);
    const int lamp = addMaterial(s, "lamp", {1.0f, 0.8f, 0.5f}, 0.0f, 0.5f, {8.0f, 6.0f, 3.0f});
    const int concrete = addMaterial(s, "concrete", {0.35f, 0.33f, 0.3f}, 0.0f, 0.8f);
    const int hazardPaint =
        addMaterial(s, "hazard orange", {0.9f, 0.25f, 0.02f}, 0.0f, 0.5f, {0.4f, 0.08f, 0.0f});

    const float roadStart = 30.0f;
    const float roadEnd = -600.0f;
    Mesh ground;
    ground.primitives.push_back(quad(-400.0f, roadEnd, 400.0f, roadStart, -0.02f, grass));
    addNode(s, "ground", ground, glm::vec3(0.0f));

    Mesh road;
    road.primitives.push_back(quad(-4.0f, roadEnd, 4.0f, roadStart, 0.0f, asphalt));
    addNode(s, "road", road, glm::vec3(0.0f));

    Mesh markings;
    for (float z = roadStart; z > roadEnd; z -= 9.0f) { // dashed centre line
        markings.primitives.push_back(quad(-0.08f, z - 3.0f, 0.08f, z, 0.005f, paint));
    }
    markings.primitives.push_back(quad(-3.85f, roadEnd, -3.7f, roadStart, 0.005f, paint));
    markings.primitives.push_back(quad(3.7f, roadEnd, 3.85f, roadStart, 0.005f, paint));
    addNode(s, "lane markings", markings, glm::vec3(0.0f));

    auto at = [](float x, float z) { return glm::vec3(x, 0.0f, z); };
    const int carRed = addNode(s, "car red", vehicle(red, glass, 4.4f), at(1.9f, -22.0f));
    const int carBlue = addNode(s, "car blue", vehicle(blue, glass, 4.2f), at(-1.9f, -160.0f));
    const int van = addNode(s, "van white", vehicle(white, glass, 5.5f), at(1.9f, -75.0f));
    // The oncoming car faces +Z.
    s.nodes[std::size_t(carBlue)].rotation = glm::angleAxis(glm::pi<float>(), glm::vec3(0, 1, 0));
    track(s, carRed, "Car 12", "vehicle", 2);
    track(s, carBlue, "Oncoming 7", "vehicle", 1);
    track(s, van, "Van 3", "vehicle", 1);

    // The waypoint ahead and the hazard behind the driver: what the HUD's edge arrows are for.
    Mesh cone;
    cone.primitives.push_back(box({-0.25f, 0.0f, -0.25f}, {0.25f, 0.7f, 0.25f}, hazardPaint));
    int hazard = addNode(s, "hazard cone", cone, at(-1.6f, 24.0f));
    track(s, hazard, "Debris", "hazard", 3);
    Node waypoint;
    waypoint.name = "waypoint exit 4";
    waypoint.translation = glm::vec3(1.9f, 0.0f, -320.0f);
    s.nodes.push_back(waypoint);
    track(s, int(s.nodes.size()) - 1, "Exit 4", "waypoint", 2);

    // Traffic on a 20 s loop: the red car pulls away, the oncoming car passes the driver and
    // ends behind, the van creeps.
    Animation traffic;
    traffic.name = "traffic";
    auto drive = [&](int node, glm::vec3 from, glm::vec3 to) {
        AnimationSampler sampler;
        sampler.times = {0.0f, 20.0f};
        sampler.values = {glm::vec4(from, 0.0f), glm::vec4(to, 0.0f)};
        sampler.interpolation = Interpolation::Linear;
        traffic.samplers.push_back(sampler);
        traffic.channels.push_back(
            {int(traffic.samplers.size()) - 1, node, AnimationPath::Translation});
    };
    drive(carRed, at(1.9f, -22.0f), at(1.9f, -262.0f));
    drive(carBlue, at(-1.9f, -160.0f), at(-1.9f, 60.0f));
    drive(van, at(1.9f, -75.0f), at(1.9f, -115.0f));
    traffic.duration = 20.0f;
    s.animations.push_back(traffic);

    for (int i = 0; i < 14; ++i) {
        float z = 10.0f - 30.0f * float(i);
        Mesh post;
        post.primitives.push_back(box({-0.08f, 0.0f, -0.08f}, {0.08f, 7.0f, 0.08f}, steel));
        post.primitives.push_back(box({-1.6f, 6.9f, -0.1f}, {0.0f, 7.05f, 0.1f}, steel));
        post.primitives.push_back(box({-1.6f, 6.75f, -0.25f}, {-0.9f, 6.9f, 0.25f}, lamp));
        addNode(s, "lamp post", post, at(5.5f, z));
    }
    for (int i = 0; i < 10; ++i) {
        float z = -20.0f - 55.0f * float(i);
        float h = 6.0f + float((i * 7) % 5) * 3.0f;
        Mesh block;
        block.primitives.push_back(box({-6.0f, 0.0f, -10.0f}, {6.0f, h, 10.0f}, concrete));
        addNode(s, "roadside block", block, at(i % 2 == 0 ? -18.0f : 20.0f, z));
    }

    CameraInfo driver;
    driver.name = "driver";
    driver.yfov = glm::radians(55.0f);
    driver.zNear = 0.1f;
    driver.zFar = 1000.0f;
    Node camNode;
    camNode.name = "driver camera";
    camNode.camera = 0;
    glm::vec3 eye{1.9f, 1.5f, 6.0f};
    camNode.hasMatrix = true;
    camNode.local = glm::inverse(glm::lookAt(eye, glm::vec3(0.8f, 0.6f, -60.0f), {0, 1, 0}));
    s.nodes.push_back(camNode);
    driver.node = int(s.nodes.size()) - 1;
    s.cameras.push_back(driver);

    s.sun.direction = glm::normalize(glm::vec3(0.25f, -0.35f, 1.0f));
    s.sun.colour = {1.0f, 0.78f, 0.55f};
    s.sun.intensity = 3.0f;
    s.skyZenith = {0.07f, 0.13f, 0.34f};
    s.skyHorizon = {0.6f, 0.4f, 0.28f};
    s.updateWorldTransforms();
    return s;
}

} // namespace cliphud
