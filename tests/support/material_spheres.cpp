#include "tests/support/material_spheres.h"

#include "render/gl/readback.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <string>

namespace cliphud::test {
namespace {

constexpr int kRings = 32;
constexpr int kSegments = 48;
constexpr float kPi = 3.14159265358979f;

struct SphereMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint16_t> indices;
};

SphereMesh sphereMesh() {
    SphereMesh m;
    for (int r = 0; r <= kRings; ++r) {
        float theta = kPi * float(r) / float(kRings);
        for (int s = 0; s <= kSegments; ++s) {
            float phi = 2.0f * kPi * float(s) / float(kSegments);
            m.positions.push_back({std::sin(theta) * std::sin(phi), std::cos(theta),
                                   std::sin(theta) * std::cos(phi)});
            m.uvs.push_back({float(s) / float(kSegments), float(r) / float(kRings)});
        }
    }
    for (int r = 0; r < kRings; ++r) {
        for (int s = 0; s < kSegments; ++s) {
            auto at = [](int ring, int seg) { return std::uint16_t(ring * (kSegments + 1) + seg); };
            // Counter-clockwise seen from outside.
            m.indices.insert(m.indices.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1)});
            m.indices.insert(m.indices.end(), {at(r, s), at(r + 1, s + 1), at(r, s + 1)});
        }
    }
    return m;
}

Camera sphereCamera() {
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    return c;
}

} // namespace

Scene sphereScene(const Material& material) {
    SphereMesh m = sphereMesh();
    Primitive p;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        Vertex v;
        v.position = m.positions[i];
        v.normal = m.positions[i];
        v.uv0 = m.uvs[i];
        p.vertices.push_back(v);
    }
    p.indices.assign(m.indices.begin(), m.indices.end());
    p.material = 0;
    p.updateBounds();
    Scene s;
    s.materials.push_back(material);
    Mesh mesh;
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    Node n;
    n.name = "sphere";
    n.mesh = 0;
    s.nodes.push_back(n);
    s.updateWorldTransforms();
    return s;
}

nlohmann::json sphereGltf(const nlohmann::json& material) {
    SphereMesh m = sphereMesh();
    GltfBuilder b;
    std::vector<float> positions, uvs;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        positions.insert(positions.end(), {m.positions[i].x, m.positions[i].y, m.positions[i].z});
        uvs.insert(uvs.end(), {m.uvs[i].x, m.uvs[i].y});
    }
    int pos = b.addFloats(positions, "VEC3");
    int normal = b.addFloats(positions, "VEC3");
    int uv = b.addFloats(uvs, "VEC2");
    int indices = b.addIndices(m.indices);
    int mat = b.add("materials", material);
    b.addRootNode(
        {{"mesh",
          b.addMesh({{"attributes", {{"POSITION", pos}, {"NORMAL", normal}, {"TEXCOORD_0", uv}}},
                     {"indices", indices},
                     {"material", mat}})}});
    nlohmann::json doc = b.gltf();
    if (material.contains("extensions")) {
        for (const auto& item : material["extensions"].items()) {
            doc["extensionsUsed"].push_back(item.key());
        }
    }
    return doc;
}

HdrImage renderHdr(Scene scene, int size) {
    sharedContext().resize(size, size);
    auto session = testSession(std::move(scene));
    Settings settings;
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session->draw({sphereCamera(), sharedContext().target(), &settings.options(), {}, &rb});
    HdrImage img;
    img.width = size;
    img.height = size;
    const std::vector<float>& px = rb["hdr colour"];
    for (std::size_t i = 0; i + 3 < px.size(); i += 4) {
        img.pixels.push_back({px[i], px[i + 1], px[i + 2], px[i + 3]});
    }
    return img;
}

Image renderDisplay(Scene scene, int size) {
    EglContext& context = sharedContext();
    context.resize(size, size);
    auto session = testSession(std::move(scene));
    Settings settings;
    session->draw({sphereCamera(), context.target(), &settings.options()});
    RenderTarget t = context.target();
    return gl::readPixels(t.framebuffer, t.width, t.height);
}

SpherePoint spherePoint(const HdrImage& image, int x, int y) {
    Camera c = sphereCamera();
    glm::mat4 inverse = glm::inverse(c.projection(1.0f) * c.view());
    glm::vec2 ndc((float(x) + 0.5f) / float(image.width) * 2.0f - 1.0f,
                  (float(y) + 0.5f) / float(image.height) * 2.0f - 1.0f);
    glm::vec4 far = inverse * glm::vec4(ndc, 0.5f, 1.0f);
    glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - c.eye);
    // |eye + t dir| = 1
    float b = glm::dot(c.eye, dir);
    float disc = b * b - (glm::dot(c.eye, c.eye) - 1.0f);
    SpherePoint p;
    if (disc < 0.0f) {
        return p;
    }
    p.hit = true;
    p.normal = glm::normalize(c.eye + (-b - std::sqrt(disc)) * dir);
    p.nDotV = glm::dot(p.normal, -dir);
    return p;
}

} // namespace cliphud::test
