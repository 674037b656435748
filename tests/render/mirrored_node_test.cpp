// Mirrored nodes: a node whose world matrix has a negative determinant (a scale of -1 on one
// axis) turns its triangles' winding over. Its front faces must still be the ones facing the
// camera, so a single-sided surface is drawn, and a double-sided one is lit from its front.

#include "render/scene/scene.h"
#include "tests/support/gl_test.h"

#include <glm/gtc/matrix_transform.hpp>

namespace cliphud::test {
namespace {

class MirroredNode : public GlTest {};

constexpr int kSize = 32;

// A unit quad in the z = 0 plane, counter-clockwise (front) seen from +z, on a node scaled by
// `scale`; the glTF default material (single-sided) unless doubleSided.
Scene quadScene(const glm::vec3& scale, bool doubleSided) {
    Scene s;
    Primitive p;
    for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        Vertex v;
        v.position = {c.x, c.y, 0.0f};
        v.normal = {0.0f, 0.0f, 1.0f};
        p.vertices.push_back(v);
    }
    p.indices = {0, 1, 2, 0, 2, 3};
    if (doubleSided) {
        Material m;
        m.name = "two-sided";
        m.doubleSided = true;
        m.roughness = 0.9f;
        s.materials.push_back(m);
        p.material = 0;
    }
    p.updateBounds();
    Mesh mesh;
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    Node n;
    n.name = "quad";
    n.mesh = 0;
    n.scale = scale;
    s.nodes.push_back(n);
    s.updateWorldTransforms();
    return s;
}

// The HDR colour at the centre of the view from +z, looking at the quad.
glm::vec4 centre(Scene scene) {
    sharedContext().resize(kSize, kSize);
    auto session = testSession(std::move(scene));
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    Settings s;
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    const std::vector<float>& px = rb["hdr colour"];
    const std::size_t i = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
    return px.size() > i + 3 ? glm::vec4(px[i], px[i + 1], px[i + 2], px[i + 3]) : glm::vec4(-1);
}

float difference(const glm::vec4& a, const glm::vec4& b) {
    const glm::vec3 d = glm::abs(glm::vec3(a) - glm::vec3(b));
    return std::max(d.x, std::max(d.y, d.z));
}

TEST_F(MirroredNode, SingleSidedSurfaceStaysVisible) {
    const glm::vec4 plain = centre(quadScene({1, 1, 1}, false));
    // Without the quad the centre shows the sky: the check below can tell the two apart.
    const glm::vec4 sky = centre(quadScene({0.01f, 0.01f, 1}, false));
    ASSERT_GT(difference(plain, sky), 0.05f) << "the quad must differ from the sky";
    // Mirrored in x or in y the quad lies where it lay, its front still toward the camera.
    for (const glm::vec3 scale : {glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1)}) {
        EXPECT_LT(difference(centre(quadScene(scale, false)), plain), 1e-3f)
            << "scale " << scale.x << " " << scale.y << ": culled or unlit";
    }
    // Mirrored in z the same triangles lie in the same plane, but its front now faces away
    // (the normal matrix turns the normal to -z): culled, the sky behind it shows.
    EXPECT_LT(difference(centre(quadScene({1, 1, -1}, false)), sky), 1e-3f);
    // Two mirrors make a rotation: the front as it was.
    EXPECT_LT(difference(centre(quadScene({-1, -1, 1}, false)), plain), 1e-3f);
}

TEST_F(MirroredNode, DoubleSidedFrontIsLitAsTheFront) {
    const glm::vec4 plain = centre(quadScene({1, 1, 1}, true));
    // Mirrored in x, the face toward the camera is still the front (its normal, transformed by
    // the normal matrix, still points at +z), so it is lit exactly as without the mirror.
    EXPECT_LT(difference(centre(quadScene({-1, 1, 1}, true)), plain), 1e-3f);
}

} // namespace
} // namespace cliphud::test
