#pragma once
// The CPU-side scene the renderer draws: meshes, materials, a node hierarchy with world
// transforms resolved, cameras and the sun. Filled by the glTF importer or by the built-in
// default scene; plain data, no GL.

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cliphud {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};

struct Primitive {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // triangles; empty means non-indexed
    int material = -1;                  // -1: the default material
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

// glTF metallic-roughness parameters (factors only for now).
struct Material {
    std::string name;
    glm::vec4 baseColor{1.0f};
    float metallic = 1.0f;
    float roughness = 1.0f;
    glm::vec3 emissive{0.0f};
};

struct Node {
    std::string name;
    int parent = -1;
    int mesh = -1;
    int camera = -1;
    glm::mat4 local{1.0f};
    glm::mat4 world{1.0f};
};

struct CameraInfo {
    std::string name;
    bool perspective = true;
    float yfov = 0.8f;        // radians
    float aspectRatio = 0.0f; // 0: follow the viewport
    float zNear = 0.1f;
    float zFar = 0.0f; // 0: infinite far plane (glTF allows it)
    int node = -1;     // node that places this camera, -1 when no node uses it
};

struct DirectionalLight {
    glm::vec3 direction{-0.35f, -0.55f, -0.75f}; // direction the light travels
    glm::vec3 colour{1.0f, 0.95f, 0.88f};
    float intensity = 3.0f;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool empty = true;
    void add(const glm::vec3& p);
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    float radius() const { return empty ? 0.0f : glm::length(max - min) * 0.5f; }
};

struct Scene {
    std::string name;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Node> nodes; // parents come before their children
    std::vector<CameraInfo> cameras;
    DirectionalLight sun;
    glm::vec3 skyZenith{0.25f, 0.45f, 0.85f};
    glm::vec3 skyHorizon{0.75f, 0.82f, 0.9f};

    // Recomputes every node's world matrix from the hierarchy.
    void updateWorldTransforms();
    // World-space bounds of every drawn vertex.
    Bounds bounds() const;
    std::size_t triangleCount() const;
};

} // namespace cliphud
