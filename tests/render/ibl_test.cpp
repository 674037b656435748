// Image-based lighting (render/environment/): the prefilter against what a uniform environment
// must give, the BRDF table against a CPU quadrature, the furnace test through the forward pass,
// rotation, and the env-prefilter pass running only on the frames whose environment changed.
//
// Tolerances: the maps are RGBA16F (a relative step of 1/1024) and the table RG16F; a uniform
// environment must come back within 1% at every texel. The table is compared with a 2048-step
// quadrature within 0.01 (its 1024 importance samples per texel, and half floats). The furnace
// tests read the forward pass's HDR colour: within 3%, the table's and the multiple-scattering
// approximation's error (Fdez-Aguera 2019 is exact for a white metal only up to the table).

#include "render/environment/brdf_lut.h"
#include "render/environment/brdf_reference.h"
#include "render/environment/environment_prefilter.h"
#include "tests/support/gl_test.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>
#include <map>

namespace cliphud::test {
namespace {

class IblTest : public GlTest {};

// An equirectangular image of `width` x width/2 with radiance f(direction): rows from +Y down,
// columns from -Z at the centre toward +X to the right (ibl_common.glsl's equirectUv).
std::shared_ptr<const FloatImage> environmentImage(int width,
                                                   const std::function<glm::vec3(glm::vec3)>& f) {
    auto image = std::make_shared<FloatImage>();
    image->name = "test.hdr";
    image->width = width;
    image->height = width / 2;
    image->rgb.resize(std::size_t(width) * std::size_t(width / 2) * 3);
    const float pi = 3.14159265f;
    for (int y = 0; y < image->height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float phi = ((float(x) + 0.5f) / float(width) - 0.5f) * 2.0f * pi;
            const float theta = (float(y) + 0.5f) / float(image->height) * pi;
            const glm::vec3 d(std::sin(theta) * std::sin(phi), std::cos(theta),
                              -std::sin(theta) * std::cos(phi));
            const glm::vec3 c = f(d);
            float* p = image->at(x, y);
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
        }
    }
    return image;
}

std::shared_ptr<const FloatImage> whiteImage() {
    return environmentImage(64, [](glm::vec3) { return glm::vec3(1.0f); });
}

EnvironmentRequest fileRequest(std::shared_ptr<const FloatImage> image, IrradianceMethod method) {
    EnvironmentOptions options;
    options.source = EnvironmentSource::File;
    options.irradiance = method;
    return environmentRequest(options, Scene(), std::move(image));
}

// Irradiance / pi at n from the 9 coefficients, as environment.glsl evaluates them.
glm::vec3 evaluateSh(const std::vector<float>& c, glm::vec3 d) {
    const float y[9] = {0.282095f,
                        0.488603f * d.y,
                        0.488603f * d.z,
                        0.488603f * d.x,
                        1.092548f * d.x * d.y,
                        1.092548f * d.y * d.z,
                        0.315392f * (3.0f * d.z * d.z - 1.0f),
                        1.092548f * d.x * d.z,
                        0.546274f * (d.x * d.x - d.y * d.y)};
    glm::vec3 e(0.0f);
    for (int k = 0; k < 9; ++k) {
        e +=
            glm::vec3(c[std::size_t(k) * 4], c[std::size_t(k) * 4 + 1], c[std::size_t(k) * 4 + 2]) *
            y[k];
    }
    return e;
}

void expectAllNear(const std::vector<float>& rgba, float value, float tolerance,
                   const std::string& what) {
    ASSERT_FALSE(rgba.empty()) << what;
    float worst = 0.0f;
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(rgba[i + c] - value));
        }
    }
    EXPECT_LE(worst, tolerance) << what;
}

TEST_F(IblTest, UniformWhiteEnvironmentGivesOneAtEveryMipAndIrradianceOne) {
    EnvironmentPrefilter prefilter;
    for (IrradianceMethod method : {IrradianceMethod::Sh, IrradianceMethod::Map}) {
        PrefilteredEnvironment env = prefilter.prefilter(fileRequest(whiteImage(), method));
        ASSERT_TRUE(env);
        ASSERT_EQ(env.radiance.levels(), 6);
        for (int mip = 0; mip < env.radiance.levels(); ++mip) {
            expectAllNear(env.radiance.readLevel(mip), 1.0f, 0.01f,
                          "radiance mip " + std::to_string(mip));
        }
        if (method == IrradianceMethod::Sh) {
            std::vector<float> c(9 * 4);
            glGetTextureImage(env.irradianceSh.name(), 0, GL_RGBA, GL_FLOAT,
                              GLsizei(c.size() * sizeof(float)), c.data());
            for (glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0),
                                glm::normalize(glm::vec3(1, 2, -3))}) {
                glm::vec3 e = evaluateSh(c, n);
                EXPECT_NEAR(e.r, 1.0f, 0.01f);
                EXPECT_NEAR(e.g, 1.0f, 0.01f);
                EXPECT_NEAR(e.b, 1.0f, 0.01f);
            }
            EXPECT_FALSE(env.irradianceMap);
        } else {
            expectAllNear(env.irradianceMap.readLevel(0), 1.0f, 0.01f, "irradiance map");
            EXPECT_FALSE(env.irradianceSh);
        }
    }
}

TEST_F(IblTest, TheSkyIsBrighterAboveThanBelowAndHasNoSun) {
    // The sky's irradiance: bluish from above, the dim ground from below; and nowhere the sun's
    // disc (its radiance would be far above the gradient's).
    EnvironmentPrefilter prefilter;
    Scene scene;
    EnvironmentOptions options;
    options.irradiance = IrradianceMethod::Sh; // the coefficients are read below
    EnvironmentRequest r = environmentRequest(options, scene, nullptr);
    ASSERT_EQ(r.source, EnvironmentSource::Sky);
    PrefilteredEnvironment env = prefilter.prefilter(r);
    std::vector<float> c(9 * 4);
    glGetTextureImage(env.irradianceSh.name(), 0, GL_RGBA, GL_FLOAT,
                      GLsizei(c.size() * sizeof(float)), c.data());
    glm::vec3 up = evaluateSh(c, {0, 1, 0});
    glm::vec3 down = evaluateSh(c, {0, -1, 0});
    EXPECT_GT(up.b, 2.0f * down.b);
    EXPECT_GT(up.b, up.r);
    float brightest = 0.0f;
    for (float v : env.source.readLevel(0)) {
        brightest = std::max(brightest, v);
    }
    EXPECT_LE(brightest, 1.01f); // the gradient's colours are at most 1; the sun is 3
}

TEST_F(IblTest, BrdfTableMatchesCpuQuadrature) {
    gl::Texture lut = makeBrdfLut();
    std::vector<float> rg(std::size_t(kBrdfLutSize) * kBrdfLutSize * 2);
    glGetTextureImage(lut.name(), 0, GL_RG, GL_FLOAT, GLsizei(rg.size() * sizeof(float)),
                      rg.data());
    for (auto [x, y] : {std::pair{8, 20}, {32, 32}, {60, 16}, {4, 60}, {48, 63}, {20, 44}}) {
        const double nDotV = (x + 0.5) / kBrdfLutSize;
        const double roughness = (y + 0.5) / kBrdfLutSize;
        const glm::dvec2 expected = brdfScaleBias(nDotV, roughness);
        const std::size_t i = (std::size_t(y) * kBrdfLutSize + std::size_t(x)) * 2;
        EXPECT_NEAR(rg[i], expected.x, 0.01)
            << "A at nDotV " << nDotV << ", roughness " << roughness;
        EXPECT_NEAR(rg[i + 1], expected.y, 0.01)
            << "B at nDotV " << nDotV << ", roughness " << roughness;
    }
    // Sanity of the reference itself: at normal incidence a mirror reflects f0 (A = 1, B = 0).
    const glm::dvec2 mirror = brdfScaleBias(1.0, 0.2, 4096);
    EXPECT_NEAR(mirror.x + mirror.y, 1.0, 0.02);
}

// The centre of a 32x32 view of a quad facing the camera, with no lights (the built-in sun off),
// lit by `image` only.
glm::vec3 litCentre(const Material& material, std::shared_ptr<const FloatImage> image,
                    const std::vector<std::string>& settings = {}) {
    Scene scene = quadScene(glm::vec3(1.0f), glm::vec4(1.0f), &material);
    scene.sun.intensity = 0.0f;
    sharedContext().resize(32, 32);
    auto session = testSession(std::move(scene));
    session->setEnvironmentFile(std::move(image));
    Settings s;
    s.assign("env.source=file");
    for (const std::string& a : settings) {
        s.assign(a);
    }
    Camera c;
    c.eye = {0.0f, 0.0f, 3.0f};
    c.target = {0.0f, 0.0f, 0.0f};
    std::map<std::string, std::vector<float>> rb{{"hdr colour", {}}};
    session->draw({c, sharedContext().target(), &s.options(), {}, &rb});
    const std::vector<float>& px = rb["hdr colour"];
    const std::size_t i = (std::size_t(16) * 32 + 16) * 4;
    return px.size() > i + 3 ? glm::vec3(px[i], px[i + 1], px[i + 2]) : glm::vec3(-1.0f);
}

TEST_F(IblTest, FurnaceWhiteSurfacesInAWhiteEnvironmentReflectAllOfIt) {
    const auto white = whiteImage();
    for (float roughness : {1.0f, 0.5f}) {
        Material metal;
        metal.metallic = 1.0f;
        metal.roughness = roughness;
        glm::vec3 m = litCentre(metal, white);
        EXPECT_NEAR(m.g, 1.0f, 0.03f) << "white metal, roughness " << roughness;
        Material dielectric;
        dielectric.metallic = 0.0f;
        dielectric.roughness = roughness;
        glm::vec3 d = litCentre(dielectric, white);
        EXPECT_NEAR(d.g, 1.0f, 0.03f) << "white dielectric, roughness " << roughness;
    }
    Material grey;
    grey.metallic = 0.0f;
    grey.roughness = 1.0f;
    grey.baseColor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    // A grey Lambertian-like surface: albedo times intensity, plus its small specular share.
    glm::vec3 g1 = litCentre(grey, white);
    glm::vec3 g2 = litCentre(grey, white, {"env.intensity=2"});
    EXPECT_GT(g1.g, 0.5f);
    EXPECT_LT(g1.g, 0.56f);
    EXPECT_NEAR(g2.g, 2.0f * g1.g, 0.02f);
}

TEST_F(IblTest, RotationTurnsTheEnvironmentRoundY) {
    // Bright where z > 0 (behind the camera, which the quad faces), dark elsewhere.
    const auto halfBright =
        environmentImage(128, [](glm::vec3 d) { return glm::vec3(d.z > 0.0f ? 2.0f : 0.0f); });
    Material matte;
    matte.metallic = 0.0f;
    matte.roughness = 1.0f;
    const float facing = litCentre(matte, halfBright).g;
    const float side = litCentre(matte, halfBright, {"env.rotation=90"}).g;
    const float away = litCentre(matte, halfBright, {"env.rotation=180"}).g;
    EXPECT_GT(facing, 1.2f); // about 2 * (1 - the specular share) from the bright half
    EXPECT_LT(away, 0.1f);   // turned half round: the quad faces the dark half
    EXPECT_NEAR(side, 0.5f * (facing + away), 0.1f); // a quarter: half bright, half dark
}

TEST_F(IblTest, PrefilterRunsOnTheFramesWhoseEnvironmentChanged) {
    sharedContext().resize(32, 32);
    auto session = testSession(quadScene());
    Settings s;
    auto frame = [&]() {
        session->draw(defaultView(*session, s));
        const FramePlan& plan = session->plan();
        bool ran = false;
        for (const PassRecord& p : session->stats().passes) {
            ran = ran || (p.name == "env-prefilter" && !p.culled);
        }
        EXPECT_EQ(ran, plan.runs("env-prefilter"));
        return std::pair{plan.runs("env-prefilter"), plan.reason("env-prefilter")};
    };
    auto [first, firstWhy] = frame();
    EXPECT_TRUE(first);
    EXPECT_NE(firstWhy.find("environment 'sky' changed: prefiltered 6x128^2, 6 mips, 256 samples"),
              std::string::npos)
        << firstWhy;
    EXPECT_GT(session->stats().environmentBytes, 0u);
    auto [second, secondWhy] = frame();
    EXPECT_FALSE(second);
    EXPECT_EQ(secondWhy, "environment 'sky' unchanged");
    s.assign("env.rotation=90"); // applied at lookup
    s.assign("env.intensity=2");
    EXPECT_FALSE(frame().first);
    s.assign("env.specularSamples=16");
    EXPECT_TRUE(frame().first);
    EXPECT_FALSE(frame().first);
    s.assign("env.irradiance=sh"); // the default is map
    EXPECT_TRUE(frame().first);
    s.assign("env.source=none");
    auto [none, noneWhy] = frame();
    EXPECT_FALSE(none);
    EXPECT_NE(noneWhy.find("env.source=none"), std::string::npos) << noneWhy;
    EXPECT_EQ(session->stats().environmentBytes, 0u);
    EXPECT_EQ(session->renderer().environment().maps(), nullptr);
    s.assign("env.source=file"); // without an image: none, and says why
    auto [noFile, noFileWhy] = frame();
    EXPECT_FALSE(noFile);
    EXPECT_NE(noFileWhy.find("without --env"), std::string::npos) << noFileWhy;
    session->setEnvironmentFile(whiteImage());
    auto [file, fileWhy] = frame();
    EXPECT_TRUE(file);
    EXPECT_NE(fileWhy.find("'test.hdr'"), std::string::npos) << fileWhy;
    s.assign("env.source=sky");
    EXPECT_TRUE(frame().first);
}

TEST_F(IblTest, NoEnvironmentMeansNoAmbientOnlyLights) {
    Material matte;
    matte.metallic = 0.0f;
    matte.roughness = 1.0f;
    glm::vec3 dark = litCentre(matte, whiteImage(), {"env.source=none"});
    EXPECT_EQ(dark, glm::vec3(0.0f)); // the sun is off in litCentre: nothing lights it
}

} // namespace
} // namespace cliphud::test
