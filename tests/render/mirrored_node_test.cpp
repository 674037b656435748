// Mirrored nodes: a node whose world matrix has a negative determinant (a scale of -1 on one
// axis) turns its triangles' winding over. Its front faces must still be the ones facing the
// camera, so a single-sided surface is drawn, and a double-sided one is lit from its front.

#include "render/scene/scene.h"
#include "tests/support/gl_test.h"

#include <glm/gtc/matrix_transform.hpp>

namespace cliphud::test {
namespace {

class MirroredNode : public GlTest {};

// The quad (gl_test.h) on a node scaled by `scale`, single-sided or double-sided.
Scene mirroredQuad(const glm::vec3& scale, bool doubleSided) {
    Material twoSided;
    twoSided.name = "two-sided";
    twoSided.doubleSided = true;
    twoSided.roughness = 0.9f;
    return quadScene(scale, glm::vec4(1.0f), doubleSided ? &twoSided : nullptr);
}

glm::vec4 centre(Scene scene) {
    return centreColour(std::move(scene));
}

float difference(const glm::vec4& a, const glm::vec4& b) {
    const glm::vec3 d = glm::abs(glm::vec3(a) - glm::vec3(b));
    return std::max(d.x, std::max(d.y, d.z));
}

TEST_F(MirroredNode, SingleSidedSurfaceStaysVisible) {
    const glm::vec4 plain = centre(mirroredQuad({1, 1, 1}, false));
    // Without the quad the centre shows the sky: the check below can tell the two apart.
    const glm::vec4 sky = centre(mirroredQuad({0.01f, 0.01f, 1}, false));
    ASSERT_GT(difference(plain, sky), 0.05f) << "the quad must differ from the sky";
    // Mirrored in x or in y the quad lies where it lay, its front still toward the camera.
    for (const glm::vec3 scale : {glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1)}) {
        EXPECT_LT(difference(centre(mirroredQuad(scale, false)), plain), 1e-3f)
            << "scale " << scale.x << " " << scale.y << ": culled or unlit";
    }
    // Mirrored in z the same triangles lie in the same plane, but its front now faces away
    // (the normal matrix turns the normal to -z): culled, the sky behind it shows.
    EXPECT_LT(difference(centre(mirroredQuad({1, 1, -1}, false)), sky), 1e-3f);
    // Two mirrors make a rotation: the front as it was.
    EXPECT_LT(difference(centre(mirroredQuad({-1, -1, 1}, false)), plain), 1e-3f);
}

TEST_F(MirroredNode, DoubleSidedFrontIsLitAsTheFront) {
    const glm::vec4 plain = centre(mirroredQuad({1, 1, 1}, true));
    // Mirrored in x, the face toward the camera is still the front (its normal, transformed by
    // the normal matrix, still points at +z), so it is lit exactly as without the mirror.
    EXPECT_LT(difference(centre(mirroredQuad({-1, 1, 1}, true)), plain), 1e-3f);
}

} // namespace
} // namespace cliphud::test
