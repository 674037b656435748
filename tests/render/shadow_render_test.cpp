// Shadows drawn (render/shadows/, shaders/shadows.glsl): a point under an occluder is dark and
// one beside it lit, under the sun's cascades and under a spot light's atlas tile; a scene with
// no casting light has no shadow pass and holds no shadow texture; the soft edge widens with
// shadows.filter; the shadow test at fixed world points holds still on a slow drive with the
// cascades snapped (and flips without); and a golden of a box and a pole on a ground under the
// sun and a spot light.
//
// Golden tolerance: as golden_render_test (the same renderer on Mesa llvmpipe gives the same
// bytes; another Mesa/LLVM build may round by one and move silhouette pixels): mean channel
// difference at most 0.5, at most 0.5% of pixels off by more than 8, no channel off by more
// than 96. A missing or moved shadow changes thousands of pixels by far more than 8.

#include "app/io/png_file.h"
#include "render/gl/readback.h"
#include "tests/support/gl_test.h"
#include "tests/support/image_compare.h"

#include <glm/gtc/quaternion.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace cliphud::test {
namespace {

class ShadowRender : public GlTest {};

// An axis-aligned box of half size `half` round the origin, outward normals.
Primitive boxPrimitive(glm::vec3 half, int material) {
    Primitive p;
    for (int axis = 0; axis < 3; ++axis) {
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f);
            n[axis] = sign;
            const glm::vec3 u = axis == 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
            const glm::vec3 v = glm::cross(n, u);
            const auto base = std::uint32_t(p.vertices.size());
            for (glm::vec2 c :
                 {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                Vertex vert;
                vert.position = (n + u * c.x + v * c.y) * half;
                vert.normal = n;
                p.vertices.push_back(vert);
            }
            p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    }
    p.material = material;
    p.updateBounds();
    return p;
}

// A node showing mesh `mesh` at `at`.
void addNode(Scene& s, const char* name, int mesh, glm::vec3 at) {
    Node n;
    n.name = name;
    n.mesh = mesh;
    n.translation = at;
    s.nodes.push_back(n);
}

// A 40 x 40 m ground (y = 0) and a 1 m box whose underside is 1 m up, at (0, 1.5, 0); a pole
// (0.2 x 3 m) at (-3, 1.5, -2) with `pole`.
Scene groundAndBox(bool pole = false) {
    Scene s;
    Material ground;
    ground.name = "ground";
    ground.baseColor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    ground.metallic = 0.0f;
    ground.roughness = 0.9f;
    Material paint = ground;
    paint.name = "paint";
    paint.baseColor = glm::vec4(0.7f, 0.2f, 0.1f, 1.0f);
    s.materials = {ground, paint};
    Mesh floor;
    floor.primitives.push_back(boxPrimitive({20.0f, 0.01f, 20.0f}, 0));
    Mesh box;
    box.primitives.push_back(boxPrimitive({0.5f, 0.5f, 0.5f}, 1));
    Mesh post;
    post.primitives.push_back(boxPrimitive({0.1f, 1.5f, 0.1f}, 1));
    s.meshes = {floor, box, post};
    addNode(s, "ground", 0, {0.0f, -0.01f, 0.0f});
    addNode(s, "box", 1, {0.0f, 1.5f, 0.0f});
    if (pole) {
        addNode(s, "pole", 2, {-3.0f, 1.5f, -2.0f});
    }
    s.updateWorldTransforms();
    return s;
}

// A spot light at `at` pointing straight down, casting.
void addSpot(Scene& s, glm::vec3 at, float intensity) {
    Light l;
    l.name = "lamp";
    l.type = Light::Type::Spot;
    l.intensity = intensity;
    l.range = 30.0f;
    l.outerConeAngle = glm::radians(40.0f);
    l.innerConeAngle = glm::radians(30.0f);
    l.castShadows = true;
    l.node = int(s.nodes.size());
    Node n;
    n.name = "lamp";
    n.translation = at;
    n.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
    n.light = int(s.lights.size());
    s.nodes.push_back(n);
    s.lights.push_back(l);
    s.updateWorldTransforms();
}

Camera overview() {
    Camera c;
    c.eye = {0.0f, 8.0f, 8.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    c.zNear = 0.1f;
    c.zFar = 200.0f;
    return c;
}

struct Frame {
    std::vector<float> colour;
    int size = 0;
    glm::mat4 viewProj{1.0f};
    // The red channel where the world point `p` lands.
    float at(glm::vec3 p) const {
        const glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
        const glm::vec2 uv = glm::vec2(clip) / clip.w * 0.5f + 0.5f;
        const int x = std::clamp(int(uv.x * float(size)), 0, size - 1);
        const int y = std::clamp(int(uv.y * float(size)), 0, size - 1);
        return colour[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 4];
    }
};

Frame render(FrameSession& session, const Settings& settings, const Camera& camera, int size) {
    sharedContext().resize(size, size);
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session.draw({camera, sharedContext().target(), &settings.options(), {}, &rb});
    Frame f;
    f.colour = rb["hdr colour"];
    f.size = size;
    f.viewProj = camera.projection(1.0f) * camera.view();
    return f;
}

Settings noEnvironment() {
    Settings s;
    s.set("env.source", "none"); // only the lights: a shadowed point is black
    return s;
}

TEST_F(ShadowRender, UnderTheBoxTheSunIsShadowed) {
    Scene s = groundAndBox();
    s.sun.direction = glm::normalize(glm::vec3(1.0f, -1.0f, 0.0f)); // shadow 1.5 m to +x
    auto session = testSession(std::move(s));
    Settings settings = noEnvironment();
    const Frame f = render(*session, settings, overview(), 128);
    EXPECT_TRUE(session->plan().runs("shadow-cascades"));
    const float under = f.at({1.5f, 0.0f, 0.0f});
    const float beside = f.at({-2.0f, 0.0f, 0.0f});
    EXPECT_GT(beside, 0.3f);
    EXPECT_LT(under, 0.02f * beside) << "under " << under << ", beside " << beside;
    settings.set("shadows.lights", "none");
    const Frame off = render(*session, settings, overview(), 128);
    EXPECT_NEAR(off.at({1.5f, 0.0f, 0.0f}), beside, 0.05f * beside);
}

TEST_F(ShadowRender, UnderTheBoxTheSpotIsShadowed) {
    Scene s = groundAndBox();
    addSpot(s, {0.0f, 6.0f, 0.0f}, 200.0f);
    auto session = testSession(std::move(s));
    Settings settings = noEnvironment();
    const Frame f = render(*session, settings, overview(), 128);
    EXPECT_TRUE(session->plan().runs("shadow-spots"));
    EXPECT_FALSE(session->plan().runs("shadow-cascades")); // a spot-only scene has no sun
    EXPECT_EQ(session->stats().shadowTextures, 1);         // the atlas alone
    const float under = f.at({0.0f, 0.0f, 0.0f});
    const float beside = f.at({2.5f, 0.0f, 0.0f});
    EXPECT_GT(beside, 0.3f);
    EXPECT_LT(under, 0.02f * beside) << "under " << under << ", beside " << beside;
}

TEST_F(ShadowRender, NoCastingLightNoShadowWork) {
    Scene s = groundAndBox();
    Light bulb;
    bulb.type = Light::Type::Point;
    bulb.intensity = 50.0f;
    bulb.node = int(s.nodes.size());
    Node n;
    n.translation = {0.0f, 4.0f, 0.0f};
    n.light = 0;
    s.nodes.push_back(n);
    s.lights.push_back(bulb);
    s.updateWorldTransforms();
    auto session = testSession(std::move(s));
    Settings settings;
    render(*session, settings, overview(), 64);
    EXPECT_FALSE(session->plan().runs("shadow-cascades"));
    EXPECT_FALSE(session->plan().runs("shadow-spots"));
    for (const PassRecord& p : session->stats().passes) {
        EXPECT_EQ(p.name.rfind("shadow", 0), std::string::npos) << p.name;
    }
    EXPECT_EQ(session->stats().shadowTextures, 0);
    EXPECT_EQ(session->stats().shadowBytes, 0u);
    EXPECT_EQ(session->renderer().shadows(), nullptr); // nothing was even made
}

TEST_F(ShadowRender, SwitchingShadowsOffFreesTheMaps) {
    auto session = testSession(groundAndBox());
    Settings settings;
    render(*session, settings, overview(), 64);
    EXPECT_EQ(session->stats().shadowTextures, 1);
    const ShadowOptions& o = settings.options().shadows; // the default cascades, 32-bit depth
    EXPECT_GE(session->stats().shadowBytes,
              std::size_t(o.cascades) * std::size_t(o.mapSize) * std::size_t(o.mapSize) * 4u);
    settings.set("shadows.lights", "none");
    render(*session, settings, overview(), 64);
    EXPECT_EQ(session->stats().shadowTextures, 0);
    EXPECT_EQ(session->stats().shadowBytes, 0u);
}

// Pixels of a line across the shadow's edge that are neither lit nor shadowed.
int penumbraPixels(const Frame& f) {
    const float lit = f.at({4.0f, 0.0f, 4.0f});
    int count = 0;
    for (int i = 0; i < 400; ++i) {
        // Along z through the shadow's +z edge (the box's shadow spans z -0.5..0.5 at x 1.5).
        const float v = f.at({1.5f, 0.0f, -1.0f + 0.005f * float(i)});
        count += v > 0.1f * lit && v < 0.9f * lit ? 1 : 0;
    }
    return count;
}

TEST_F(ShadowRender, TheSoftEdgeWidensWithTheFilter) {
    Scene s = groundAndBox();
    s.sun.direction = glm::normalize(glm::vec3(1.0f, -1.0f, 0.0f));
    auto session = testSession(std::move(s));
    Settings settings = noEnvironment();
    settings.set("shadows.mapSize", "512"); // texels large enough to see the filter in pixels
    settings.set("shadows.cascades", "1");
    settings.set("shadows.distance", "30");
    Camera close = overview();
    close.eye = {1.5f, 3.0f, 3.0f};
    close.target = {1.5f, 0.0f, 0.0f};
    int previous = -1;
    for (const char* filter : {"1", "4", "12"}) {
        settings.set("shadows.filter", filter);
        const int width = penumbraPixels(render(*session, settings, close, 256));
        std::printf("shadows.filter=%s: %d of 400 samples across the edge in the penumbra\n",
                    filter, width);
        EXPECT_GT(width, previous) << "filter " << filter;
        previous = width;
    }
}

// The shadow test at fixed world points, read from the cascade map the frame drew (nearest
// texel, as the shader's one tap would): 1 where the point is shadowed.
std::vector<char> shadowedAt(const ShadowMaps& maps, const std::vector<glm::vec3>& points) {
    const ShadowLayout& layout = maps.layout();
    const int size = layout.mapSize;
    std::vector<float> depth(std::size_t(size) * std::size_t(size) * std::size_t(layout.layers));
    glGetTextureImage(maps.cascadeTexture(), 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                      GLsizei(depth.size() * sizeof(float)), depth.data());
    const glm::mat4& vp = layout.records[0].viewProj;
    // 5 cm of the light's depth range, in [0, 1] depth.
    const float perMetre = 0.5f * glm::length(glm::vec3(vp[0][2], vp[1][2], vp[2][2]));
    std::vector<char> out;
    for (const glm::vec3& p : points) {
        const glm::vec3 ndc = glm::vec3(vp * glm::vec4(p, 1.0f));
        const int x = std::clamp(int((ndc.x * 0.5f + 0.5f) * float(size)), 0, size - 1);
        const int y = std::clamp(int((ndc.y * 0.5f + 0.5f) * float(size)), 0, size - 1);
        const float stored = depth[std::size_t(y) * std::size_t(size) + std::size_t(x)];
        out.push_back(stored + 0.05f * perMetre < ndc.z * 0.5f + 0.5f ? 1 : 0);
    }
    return out;
}

// Flips per frame of the shadow test at a grid of ground points round the box's shadow, the
// camera driving 2 cm a frame.
double flipsPerFrame(bool snap, int frames, std::size_t* pointsOut) {
    Scene s = groundAndBox();
    s.sun.direction = glm::normalize(glm::vec3(0.6f, -1.0f, 0.3f));
    auto session = testSession(std::move(s));
    Settings settings;
    settings.set("shadows.snap", snap ? "true" : "false");
    settings.set("shadows.mapSize", "1024");
    settings.set("shadows.cascades", "1");
    settings.set("shadows.distance", "40");
    std::vector<glm::vec3> points;
    for (int i = 0; i < 120; ++i) {
        for (int j = 0; j < 120; ++j) {
            points.push_back({-0.5f + 0.025f * float(i), 0.0f, -1.5f + 0.025f * float(j)});
        }
    }
    *pointsOut = points.size();
    std::vector<char> last;
    long flips = 0;
    for (int frame = 0; frame < frames; ++frame) {
        Camera c = overview();
        c.eye = {-6.0f, 1.5f, 10.0f - 0.02f * float(frame)};
        c.target = c.eye + glm::vec3(0.3f, -0.15f, -1.0f);
        render(*session, settings, c, 32);
        const std::vector<char> now = shadowedAt(*session->renderer().shadows(), points);
        for (std::size_t k = 0; k < now.size() && !last.empty(); ++k) {
            flips += now[k] != last[k] ? 1 : 0;
        }
        last = now;
    }
    return double(flips) / double(frames - 1);
}

TEST_F(ShadowRender, SnappedCascadesHoldStillOnASlowDrive) {
    std::size_t points = 0;
    const double snapped = flipsPerFrame(true, 40, &points);
    const double sliding = flipsPerFrame(false, 40, &points);
    std::printf("shadow test flips per frame at %zu fixed ground points, 2 cm/frame: snapped "
                "%.2f, unsnapped %.2f\n",
                points, snapped, sliding);
    EXPECT_LE(snapped, 0.5);
    EXPECT_GT(sliding, 5.0); // the measure sees the shimmering that snapping removes
}

TEST_F(ShadowRender, GoldenBoxAndPoleUnderSunAndSpot) {
    Scene s = groundAndBox(true);
    Light sun;
    sun.name = "sun";
    sun.type = Light::Type::Directional;
    sun.intensity = 2.5f;
    sun.colour = {1.0f, 0.95f, 0.85f};
    sun.node = int(s.nodes.size());
    Node n;
    n.name = "sun";
    n.rotation =
        glm::quatLookAt(glm::normalize(glm::vec3(-0.5f, -0.8f, -0.4f)), glm::vec3(0, 1, 0));
    n.light = 0;
    s.nodes.push_back(n);
    s.lights.push_back(sun);
    addSpot(s, {0.8f, 5.0f, 0.6f}, 60.0f); // the box shadows the middle of its pool
    const std::filesystem::path golden =
        std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "shadows_320x180.png";
    EglContext& context = sharedContext();
    context.resize(320, 180);
    auto session = testSession(std::move(s));
    Settings settings;
    Camera c = overview();
    c.eye = {4.0f, 5.0f, 9.0f};
    c.target = {0.0f, 0.5f, 0.0f};
    session->draw({c, context.target(), &settings.options()});
    EXPECT_TRUE(session->plan().runs("shadow-cascades"));
    EXPECT_TRUE(session->plan().runs("shadow-spots"));
    RenderTarget t = context.target();
    expectMatchesGolden(golden, gl::readPixels(t.framebuffer, t.width, t.height), "shadows");
}

} // namespace
} // namespace cliphud::test
