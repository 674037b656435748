// Vertex colours (COLOR_0) multiply the base colour: a white quad whose vertices are red renders
// red where the same quad without vertex colours renders grey-white.

#include "render/scene/scene.h"
#include "tests/support/gl_test.h"

namespace cliphud::test {
namespace {

class VertexColour : public GlTest {};

glm::vec3 centreOfQuad(const glm::vec4& colour) {
    return glm::vec3(centreColour(quadScene(glm::vec3(1.0f), colour)));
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
