// KHR_materials_transmission through the renderer: the plan runs the copy and the transmissive
// draws only in a frame where a transmissive material is visible (no pass and no target
// otherwise); glass shows the colour of what is behind it where an opaque surface does not; its
// thickness and ior shift the image behind (more with a higher ior, none when thin-walled or
// ior 1), attenuationColor tints more with distance, and roughness blurs.

#include "render/frame_plan.h"
#include "render/scene/scene.h"
#include "tests/support/gl_test.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace cliphud::test {
namespace {

constexpr int kSize = 64;

Material emissive(const std::string& name, const glm::vec3& colour) {
    Material m;
    m.name = name;
    m.baseColor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallic = 0.0f;
    m.emissive = colour;
    return m;
}

Material glass(float thickness = 0.0f, float ior = 1.5f, float roughness = 0.0f) {
    Material m;
    m.name = "glass";
    m.metallic = 0.0f;
    m.roughness = roughness;
    m.ior = ior;
    m.transmission.factor = 1.0f;
    m.transmission.thickness = thickness;
    return m;
}

// A 2 x 2 quad facing +z on its own node, scaled, turned and moved; returns the node.
int addQuad(Scene& s, const Material& material, const glm::vec3& translation,
            const glm::vec3& scale, const glm::quat& rotation = glm::quat(1, 0, 0, 0)) {
    Primitive p;
    for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        Vertex v;
        v.position = {c.x, c.y, 0.0f};
        v.normal = {0.0f, 0.0f, 1.0f};
        v.uv0 = c * 0.5f + 0.5f;
        p.vertices.push_back(v);
    }
    p.indices = {0, 1, 2, 0, 2, 3};
    s.materials.push_back(material);
    p.material = int(s.materials.size()) - 1;
    p.updateBounds();
    Mesh mesh;
    mesh.primitives.push_back(p);
    s.meshes.push_back(mesh);
    Node n;
    n.name = material.name;
    n.mesh = int(s.meshes.size()) - 1;
    n.translation = translation;
    n.scale = scale;
    n.rotation = rotation;
    s.nodes.push_back(n);
    return int(s.nodes.size()) - 1;
}

// An emissive wall at z = -2 behind the origin: red left of x = 0, green right of it (or one
// colour), bright enough that the sky's reflection on the glass hardly counts.
void addBackdrop(Scene& s, const glm::vec3& left, const glm::vec3& right) {
    addQuad(s, emissive("left", left), {-3.0f, 0.0f, -2.0f}, {3.0f, 4.0f, 1.0f});
    addQuad(s, emissive("right", right), {3.0f, 0.0f, -2.0f}, {3.0f, 4.0f, 1.0f});
}

const glm::vec3 kRed(4.0f, 0.0f, 0.0f);
const glm::vec3 kGreen(0.0f, 4.0f, 0.0f);
const glm::vec3 kWhite(4.0f);

struct Frame {
    std::vector<glm::vec4> pixels; // rows bottom to top (GL), kSize x kSize
    FramePlan plan;
    FrameStats stats;
    glm::vec4 at(int x, int y) const { return pixels[std::size_t(y * kSize + x)]; }
    glm::vec4 centre() const { return at(kSize / 2, kSize / 2); }
};

// The HDR colour of the scene from (0, 0, 3) toward the origin.
Frame render(Scene scene, const Settings& settings = Settings(),
             const std::string& target = "hdr colour") {
    scene.updateWorldTransforms();
    sharedContext().resize(kSize, kSize);
    auto session = testSession(std::move(scene));
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    std::map<std::string, std::vector<float>> rb{{target, {}}};
    session->draw({c, sharedContext().target(), &settings.options(), {}, &rb});
    Frame f;
    const std::vector<float>& px = rb[target];
    for (std::size_t i = 0; i + 3 < px.size(); i += 4) {
        f.pixels.emplace_back(px[i], px[i + 1], px[i + 2], px[i + 3]);
    }
    f.plan = session->plan();
    f.stats = session->stats();
    return f;
}

bool passRan(const FrameStats& stats, const std::string& name) {
    return std::any_of(stats.passes.begin(), stats.passes.end(),
                       [&](const PassRecord& p) { return p.name == name && !p.culled; });
}

bool hasTarget(const FrameStats& stats, const std::string& name) {
    return std::any_of(stats.targets.begin(), stats.targets.end(),
                       [&](const TargetRecord& t) { return t.name == name; });
}

// Where the red-to-green edge is seen along the middle row: the first column that is greener
// than red, in pixels.
int edgeColumn(const Frame& f) {
    for (int x = 0; x < kSize; ++x) {
        const glm::vec4 c = f.at(x, kSize / 2);
        if (c.g > c.r) {
            return x;
        }
    }
    return kSize;
}

// Columns of the middle row where red and green mix (each over a fifth of the brighter).
int mixedColumns(const Frame& f) {
    int n = 0;
    for (int x = 0; x < kSize; ++x) {
        const glm::vec4 c = f.at(x, kSize / 2);
        const float top = std::max(c.r, c.g);
        n += (c.r > 0.2f * top && c.g > 0.2f * top) ? 1 : 0;
    }
    return n;
}

class TransmissionRender : public GlTest {};

// --- the plan -------------------------------------------------------------------------------

std::set<std::string> running(const FramePlan& plan) {
    std::set<std::string> names;
    for (const PassDecision& d : plan.decisions) {
        if (d.runs) {
            names.insert(d.pass);
        }
    }
    return names;
}

TEST(TransmissionPlan, NoTransmissiveMaterialMeansNoPass) {
    Scene s;
    addBackdrop(s, kRed, kGreen);
    Settings settings;
    const FramePlan plan = planFrame(s, settings.options(), nullptr, 0);
    EXPECT_FALSE(plan.transmission);
    EXPECT_EQ(running(plan).count("transmission-copy"), 0u);
    EXPECT_EQ(running(plan).count("transmission"), 0u);
    EXPECT_NE(plan.reason("transmission-copy").find("no used material is transmissive"),
              std::string::npos)
        << plan.reason("transmission-copy");
}

TEST(TransmissionPlan, VisibleGlassRunsBothPassesAndSaysWhich) {
    Scene s;
    addBackdrop(s, kRed, kGreen);
    addQuad(s, glass(0.25f), {0, 0, 0}, {1, 1, 1});
    Settings settings;
    const std::vector<int> visible{0, 1, 2};
    const FramePlan plan = planFrame(s, settings.options(), &visible, 0);
    EXPECT_TRUE(plan.transmission);
    EXPECT_EQ(running(plan).count("transmission-copy"), 1u);
    EXPECT_EQ(running(plan).count("transmission"), 1u);
    const std::string why = plan.reason("transmission-copy");
    EXPECT_NE(why.find("1 visible transmissive material"), std::string::npos) << why;
    EXPECT_NE(why.find("'glass' (transmission 1.00, thickness 0.25)"), std::string::npos) << why;
    // Glass out of view: the same scene plans neither pass.
    const std::vector<int> walls{0, 1};
    const FramePlan culled = planFrame(s, settings.options(), &walls, 0);
    EXPECT_FALSE(culled.transmission);
    EXPECT_EQ(running(culled).count("transmission-copy"), 0u);
    EXPECT_NE(culled.reason("transmission").find("no visible material is transmissive"),
              std::string::npos);
}

TEST(TransmissionPlan, SmoothGlassIsNotReflective) {
    // Roughness 0 would make any other material SSR-reflective; glass shows its refraction.
    Material g = glass();
    EXPECT_FALSE(materialReflects(g, 0.3f));
    g.reflective = true;
    EXPECT_FALSE(materialReflects(g, 0.3f));
    g.transmission.factor = 0.0f;
    EXPECT_TRUE(materialReflects(g, 0.3f));
    Scene s;
    addQuad(s, glass(), {0, 0, 0}, {1, 1, 1});
    Settings settings;
    EXPECT_FALSE(planFrame(s, settings.options(), nullptr, 0).ssr);
}

TEST_F(TransmissionRender, NoVisibleGlassMeansNoCopyAndNoTarget) {
    Scene walls;
    addBackdrop(walls, kRed, kGreen);
    Frame none = render(walls);
    EXPECT_FALSE(passRan(none.stats, "transmission-copy"));
    EXPECT_FALSE(passRan(none.stats, "transmission"));
    EXPECT_FALSE(hasTarget(none.stats, "scene colour"));
    // Glass far off to the side is culled: still no pass, no target.
    Scene aside = walls;
    addQuad(aside, glass(), {40.0f, 0.0f, 0.0f}, {1, 1, 1});
    Frame culled = render(aside);
    EXPECT_GT(culled.stats.drawsCulled, 0);
    EXPECT_FALSE(culled.plan.transmission);
    EXPECT_FALSE(passRan(culled.stats, "transmission-copy"));
    EXPECT_FALSE(hasTarget(culled.stats, "scene colour"));
    // In view: the copy (with its mips) and the transmissive draws run.
    Scene inView = walls;
    addQuad(inView, glass(), {0, 0, 0}, {1, 1, 1});
    Frame seen = render(inView);
    EXPECT_TRUE(passRan(seen.stats, "transmission-copy"));
    EXPECT_TRUE(passRan(seen.stats, "transmission"));
    auto copy = std::find_if(seen.stats.targets.begin(), seen.stats.targets.end(),
                             [](const TargetRecord& t) { return t.name == "scene colour"; });
    ASSERT_NE(copy, seen.stats.targets.end());
    EXPECT_EQ(copy->desc.levels, 7) << "64 x 64 down to 1 x 1";
}

// --- what glass shows -----------------------------------------------------------------------

TEST_F(TransmissionRender, GlassShowsWhatIsBehindAndAnOpaqueSurfaceDoesNot) {
    Scene s;
    addBackdrop(s, kRed, kRed);
    addQuad(s, glass(), {0, 0, 0}, {1, 1, 1});
    const glm::vec4 through = render(s).centre();
    // Nearly all of the red wall comes through (less what the surface reflects instead).
    EXPECT_GT(through.r, 0.8f * kRed.r) << through.r;
    EXPECT_LT(through.g, 0.1f * through.r);
    EXPECT_LT(through.b, 0.1f * through.r);
    // The same material without transmission is a white surface, lit: no red wall in it.
    s.materials.back().transmission.factor = 0.0f;
    const glm::vec4 opaque = render(s).centre();
    EXPECT_LT(opaque.r, 1.5f * opaque.g) << opaque.r << " " << opaque.g;
    EXPECT_LT(opaque.r, 0.5f * kRed.r);
    // Half transmission: between the two.
    s.materials.back().transmission.factor = 0.5f;
    const glm::vec4 half = render(s).centre();
    EXPECT_GT(half.r, opaque.r + 0.3f * (through.r - opaque.r));
    EXPECT_LT(half.r, through.r - 0.3f * (through.r - opaque.r));
}

TEST_F(TransmissionRender, BaseColourTintsWhatComesThrough) {
    Scene s;
    addBackdrop(s, kWhite, kWhite);
    Material tinted = glass();
    tinted.baseColor = glm::vec4(0.2f, 1.0f, 0.5f, 1.0f);
    addQuad(s, tinted, {0, 0, 0}, {1, 1, 1});
    const glm::vec4 c = render(s).centre();
    EXPECT_NEAR(c.r / c.g, 0.2f, 0.05f);
    EXPECT_NEAR(c.b / c.g, 0.5f, 0.05f);
}

TEST_F(TransmissionRender, ThicknessAndIorShiftTheImageBehind) {
    Scene walls;
    addBackdrop(walls, kRed, kGreen);
    const int plain = edgeColumn(render(walls));
    ASSERT_GT(plain, 16);
    ASSERT_LT(plain, kSize - 16);
    // Glass turned 40 degrees about y, 1 deep: the view ray refracts off its way.
    const glm::quat turned = glm::angleAxis(glm::radians(40.0f), glm::vec3(0, 1, 0));
    auto shift = [&](float thickness, float ior) {
        Scene s = walls;
        addQuad(s, glass(thickness, ior), {0, 0, 0}, {1.5f, 1.5f, 1.5f}, turned);
        return std::abs(edgeColumn(render(s)) - plain);
    };
    EXPECT_EQ(shift(0.0f, 1.5f), 0) << "thin-walled: no offset";
    EXPECT_EQ(shift(1.0f, 1.0f), 0) << "ior 1 does not bend the ray";
    const int low = shift(1.0f, 1.5f);
    const int high = shift(1.0f, 2.0f);
    EXPECT_GE(low, 3);
    EXPECT_GT(high, low) << "a higher ior bends more";
    EXPECT_GT(shift(2.0f, 1.5f), low) << "a thicker volume carries the ray further";
}

TEST_F(TransmissionRender, AttenuationTintsMoreWithDistance) {
    Scene walls;
    addBackdrop(walls, kWhite, kWhite);
    auto through = [&](float thickness) {
        Scene s = walls;
        Material m = glass(thickness);
        m.transmission.attenuationColour = glm::vec3(1.0f, 0.5f, 0.25f);
        m.transmission.attenuationDistance = 1.0f;
        addQuad(s, m, {0, 0, 0}, {1, 1, 1});
        return render(s).centre();
    };
    // Facing the camera the ray goes straight through: thickness is the distance travelled.
    for (float d : {0.5f, 1.0f, 2.0f}) {
        const glm::vec4 c = through(d);
        EXPECT_NEAR(c.g / c.r, std::pow(0.5f, d), 0.03f) << "thickness " << d;
        EXPECT_NEAR(c.b / c.r, std::pow(0.25f, d), 0.03f) << "thickness " << d;
    }
    // Thin-walled: nothing is absorbed.
    const glm::vec4 thin = through(0.0f);
    EXPECT_NEAR(thin.g / thin.r, 1.0f, 0.03f);
}

TEST_F(TransmissionRender, RoughnessBlurs) {
    Scene walls;
    addBackdrop(walls, kRed, kGreen);
    auto mixed = [&](float roughness) {
        Scene s = walls;
        addQuad(s, glass(0.0f, 1.5f, roughness), {0, 0, 0}, {1, 1, 1});
        return mixedColumns(render(s));
    };
    const int sharp = mixed(0.0f);
    const int rough = mixed(0.5f);
    const int rougher = mixed(0.8f);
    EXPECT_LE(sharp, 2);
    EXPECT_GT(rough, sharp + 3);
    EXPECT_GT(rougher, rough);
}

TEST_F(TransmissionRender, WorksWithMsaa) {
    Scene s;
    addBackdrop(s, kRed, kRed);
    addQuad(s, glass(), {0, 0, 0}, {1, 1, 1});
    Settings msaa;
    msaa.set("render.msaa", "4");
    Frame f = render(s, msaa, "resolved colour");
    ASSERT_FALSE(f.pixels.empty());
    EXPECT_TRUE(passRan(f.stats, "transmission-copy"));
    EXPECT_GT(f.centre().r, 0.8f * kRed.r);
    EXPECT_LT(f.centre().g, 0.1f * f.centre().r);
}

// A wet floor at y = -1 below the glass: SSR calls for it.
void addWetFloor(Scene& s) {
    Material wet = emissive("wet floor", glm::vec3(0.0f));
    wet.baseColor = glm::vec4(0.3f, 0.3f, 0.3f, 1.0f);
    wet.roughness = 0.05f;
    addQuad(s, wet, {0.0f, -1.0f, 0.0f}, {4.0f, 4.0f, 1.0f},
            glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0)));
}

TEST_F(TransmissionRender, MirroredPassBlendsGlassOverWhatIsBehind) {
    // The planar reflection has no copy to refract: its glass is blended over the mirrored red
    // wall, which shows through it; an opaque pane there shows itself.
    Scene s;
    addBackdrop(s, kRed, kRed);
    addWetFloor(s);
    addQuad(s, glass(), {0, 0, 0}, {1, 1, 1});
    Settings planar;
    planar.set("ssr.method", "planar");
    // (0, -0.8, 0) on the pane, mirrored to (0, -1.2, 0): row 10 of 64 seen from (0, 0, 3).
    const glm::vec4 through = render(s, planar, "planar hdr colour").at(kSize / 2, 10);
    EXPECT_GT(through.r, 0.5f * kRed.r) << through.r;
    EXPECT_LT(through.g, 0.2f * through.r);
    s.materials.back().transmission.factor = 0.0f;
    const glm::vec4 opaque = render(s, planar, "planar hdr colour").at(kSize / 2, 10);
    EXPECT_LT(opaque.r, 1.5f * opaque.g) << opaque.r << " " << opaque.g;
}

TEST_F(TransmissionRender, TheGraphRunsThePlannedPassesWithGlassAndReflections) {
    // A wet floor below the glass: SSR and transmission in one frame, the mirrored planar pass
    // (which draws the glass blended, having no copy) and MSAA among the cases.
    Scene s;
    addBackdrop(s, kRed, kGreen);
    addWetFloor(s);
    addQuad(s, glass(0.5f), {0, 0, 0}, {1, 1, 1});
    for (const char* assignment :
         {"ssr.method=hiz", "ssr.method=planar", "render.msaa=4", "ssr.debug=difference"}) {
        Settings settings;
        settings.assign(assignment);
        Frame f = render(s, settings);
        std::vector<std::string> planned;
        for (const PassDecision& d : f.plan.decisions) {
            if (d.runs) {
                planned.push_back(d.pass);
            }
        }
        std::vector<std::string> ran;
        for (const PassRecord& p : f.stats.passes) {
            if (!p.culled && p.name != "readback") {
                ran.push_back(p.name);
            }
        }
        EXPECT_EQ(ran, planned) << assignment;
        EXPECT_TRUE(f.plan.ssr) << assignment;
        EXPECT_TRUE(f.plan.transmission) << assignment;
    }
}

} // namespace
} // namespace cliphud::test
