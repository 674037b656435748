#include "tests/support/gl_test.h"

#include "render/camera.h"
#include "render/gl/debug_output.h"

#include <map>
#include <string>
#include <vector>

namespace cliphud::test {

EglContext& sharedContext() {
    // Leaked on purpose: destroying it in a static destructor races Mesa's own teardown.
    static EglContext* context = new EglContext(64, 64, true);
    return *context;
}

std::unique_ptr<FrameSession> testSession(Scene scene) {
    return std::make_unique<FrameSession>(std::move(scene), HudHook::Mode::Headless);
}

FrameView defaultView(const FrameSession& session, const Settings& settings) {
    return {defaultCamera(session.scene()), sharedContext().target(), &settings.options()};
}

Scene quadScene(const glm::vec3& scale, const glm::vec4& colour, const Material* material) {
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
    if (material) {
        s.materials.push_back(*material);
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

std::vector<float> frontHdrImage(Scene scene, int size) {
    sharedContext().resize(size, size);
    auto session = testSession(std::move(scene));
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    Settings s;
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    return rb["hdr colour"];
}

glm::vec4 centreColour(Scene scene, int size) {
    const std::vector<float> px = frontHdrImage(std::move(scene), size);
    const std::size_t i = (std::size_t(size / 2) * std::size_t(size) + std::size_t(size / 2)) * 4;
    return px.size() > i + 3 ? glm::vec4(px[i], px[i + 1], px[i + 2], px[i + 3]) : glm::vec4(-1);
}

void GlTest::SetUp() {
    sharedContext();
    gl::checkErrors("before test");
    gl::resetErrorCount();
}

void GlTest::TearDown() {
    gl::checkErrors("after test");
    EXPECT_EQ(gl::errorCount(), 0) << "OpenGL reported errors during this test (see the log)";
    gl::resetErrorCount();
}

} // namespace cliphud::test
