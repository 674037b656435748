// Vertex colours (COLOR_0) multiply the base colour: a white quad whose vertices are red renders
// red where the same quad without vertex colours renders grey-white.

#include "render/scene/scene.h"
#include "tests/support/gl_test.h"

namespace cliphud::test {
namespace {

class VertexColour : public GlTest {};

constexpr int kSize = 32;

glm::vec3 centreOfQuad(const glm::vec4& colour) {
    Scene s;
    Primitive p;
    for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        Vertex v;
        v.position = {c.x, c.y, 0.0f};
        v.normal = {0.0f, 0.0f, 1.0f};
        v.colour = colour;
        p.vertices.push_back(v);
    }
    p.indices = {0, 1, 2, 0, 2, 3};
    p.updateBounds();
    Mesh mesh;
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    Node n;
    n.mesh = 0;
    s.nodes.push_back(n);
    s.updateWorldTransforms();

    sharedContext().resize(kSize, kSize);
    auto session = testSession(std::move(s));
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    Settings settings;
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session->draw({c, sharedContext().target(), &settings.options(), {}, &rb});
    const std::vector<float>& px = rb["hdr colour"];
    const std::size_t i = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
    return px.size() > i + 2 ? glm::vec3(px[i], px[i + 1], px[i + 2]) : glm::vec3(-1.0f);
}

TEST_F(VertexColour, MultipliesTheBaseColour) {
    const glm::vec3 white = centreOfQuad(glm::vec4(1.0f));
    const glm::vec3 red = centreOfQuad({1.0f, 0.0f, 0.0f, 1.0f});
    const glm::vec3 half = centreOfQuad({0.5f, 0.5f, 0.5f, 1.0f});
    ASSERT_GT(white.g, 0.05f);
    // Red keeps the red channel's light and loses the others' diffuse; half halves the diffuse.
    EXPECT_GT(red.r, 4.0f * red.g) << red.r << " " << red.g;
    EXPECT_LT(red.g, 0.5f * white.g);
    EXPECT_LT(half.g, white.g);
    EXPECT_GT(half.g, 0.3f * white.g);
}

} // namespace
} // namespace cliphud::test
