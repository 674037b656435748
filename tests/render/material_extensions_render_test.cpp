// What the material extensions' lobes do to a picture (forward.frag, material_lobes.glsl): a unit
// sphere seen from (0, 0, 3), read back as linear HDR, with and without each extension.
// Unlit shows its base colour whatever the light; a clear coat adds a sharp highlight and dims
// the base at grazing angles; specularFactor 0 leaves only the diffuse; specularColor tints the
// highlight; sheen brightens a rough dark sphere's rim; specular-glossiness renders as its
// metallic-roughness equivalent; an extension at its neutral values changes nothing.

#include "tests/support/gl_test.h"
#include "tests/support/material_spheres.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace cliphud::test {
namespace {

class MaterialExtensionsRender : public GlTest {};

constexpr int kSize = 64;

// Lit by the sun alone, from over the camera's shoulder (travelling -z), no environment.
Scene litSphere(const Material& m, float sunIntensity = 3.0f) {
    Scene s = sphereScene(m);
    s.sun.direction = glm::normalize(glm::vec3(0.0f, 0.0f, -1.0f));
    s.sun.colour = glm::vec3(1.0f);
    s.sun.intensity = sunIntensity;
    s.skyZenith = glm::vec3(0.0f);
    s.skyHorizon = glm::vec3(0.0f);
    return s;
}

float luminance(const glm::vec4& c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

// The mean colour of the pixels on the sphere whose normal is at least `minCos` and at most
// `maxCos` toward the eye (the sphere covers a known disc of the picture).
glm::vec4 ringMean(const HdrImage& img, float minCos, float maxCos) {
    glm::vec4 sum(0.0f);
    int count = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            SpherePoint p = spherePoint(img, x, y);
            if (p.hit && p.nDotV >= minCos && p.nDotV <= maxCos) {
                sum += img.at(x, y);
                ++count;
            }
        }
    }
    EXPECT_GT(count, 0) << "no pixel with n.v in [" << minCos << ", " << maxCos << "]";
    return count ? sum / float(count) : sum;
}

float brightest(const HdrImage& img) {
    float best = 0.0f;
    for (const glm::vec4& p : img.pixels) {
        best = std::max(best, luminance(p));
    }
    return best;
}

TEST_F(MaterialExtensionsRender, UnlitShowsExactlyItsBaseColourWhateverTheLight) {
    Material m;
    m.unlit = true;
    m.baseColor = glm::vec4(0.3f, 0.5f, 0.7f, 1.0f);
    m.emissive = glm::vec3(1.0f); // a fallback for viewers without the extension: not drawn
    m.metallic = 0.0f;
    m.roughness = 0.1f;
    for (float sun : {0.0f, 3.0f, 50.0f}) {
        Scene s = litSphere(m, sun);
        s.skyZenith = glm::vec3(sun); // the environment does not reach it either
        HdrImage img = renderHdr(std::move(s), kSize);
        for (float c : {0.99f, 0.6f, 0.3f}) { // the rim pixels are blended by MSAA
            glm::vec4 p = ringMean(img, c - 0.05f, std::min(c + 0.05f, 1.0f));
            // Exactly, but for the half floats of the HDR target (11 bits of mantissa).
            EXPECT_NEAR(p.r, 0.3f, 5e-4f) << "sun " << sun << " n.v " << c;
            EXPECT_NEAR(p.g, 0.5f, 5e-4f) << "sun " << sun << " n.v " << c;
            EXPECT_NEAR(p.b, 0.7f, 5e-4f) << "sun " << sun << " n.v " << c;
        }
    }
}

TEST_F(MaterialExtensionsRender, ClearcoatAddsAHighlightAndDimsTheBaseAtGrazingAngles) {
    Material base;
    base.baseColor = glm::vec4(0.5f, 0.05f, 0.05f, 1.0f);
    base.metallic = 0.0f;
    base.roughness = 0.7f;
    Material coated = base;
    coated.clearcoat.factor = 1.0f;
    coated.clearcoat.roughness = 0.15f;
    HdrImage plain = renderHdr(litSphere(base), kSize);
    HdrImage coat = renderHdr(litSphere(coated), kSize);
    // The sun straight behind the eye: the sharp coat highlight sits at the centre.
    EXPECT_GT(brightest(coat), 2.0f * brightest(plain));
    // At grazing angles the coat's Fresnel takes light from the base (its own highlight is
    // elsewhere): darker than the bare base, in red where the base is red.
    glm::vec4 rimPlain = ringMean(plain, 0.05f, 0.2f);
    glm::vec4 rimCoat = ringMean(coat, 0.05f, 0.2f);
    EXPECT_LT(rimCoat.r, 0.9f * rimPlain.r);
    EXPECT_GT(rimCoat.r, 0.2f * rimPlain.r);
    // A factor of 0 is no coat at all.
    Material off = coated;
    off.clearcoat.factor = 0.0f;
    HdrImage none = renderHdr(litSphere(off), kSize);
    EXPECT_EQ(none.pixels, plain.pixels);
}

TEST_F(MaterialExtensionsRender, SpecularFactorZeroLeavesOnlyTheDiffuse) {
    Material m;
    m.baseColor = glm::vec4(0.4f, 0.4f, 0.4f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 0.3f;
    m.specular.present = true;
    HdrImage withHighlight = renderHdr(litSphere(m), kSize);
    m.specular.factor = 0.0f;
    HdrImage diffuseOnly = renderHdr(litSphere(m), kSize);
    EXPECT_GT(brightest(withHighlight), 2.0f * brightest(diffuseOnly));
    // What is left is Lambert: base / pi x radiance x n.l, the sun travelling -z.
    int checked = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            SpherePoint p = spherePoint(diffuseOnly, x, y);
            if (p.hit && p.nDotV > 0.2f) {
                float lambert = 0.4f / 3.14159265f * 3.0f * std::max(p.normal.z, 0.0f);
                ASSERT_NEAR(diffuseOnly.at(x, y).g, lambert, 0.01f + 0.03f * lambert)
                    << x << " " << y;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 500);
}

TEST_F(MaterialExtensionsRender, SpecularColourTintsTheHighlight) {
    Material m;
    m.baseColor = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 0.25f;
    m.specular.present = true;
    glm::vec4 white = ringMean(renderHdr(litSphere(m), kSize), 0.97f, 1.0f);
    m.specular.colour = glm::vec3(1.0f, 0.2f, 0.2f);
    glm::vec4 red = ringMean(renderHdr(litSphere(m), kSize), 0.97f, 1.0f);
    EXPECT_NEAR(white.r, white.g, 0.01f * white.r);
    EXPECT_GT(red.r, 2.0f * red.g);
    EXPECT_NEAR(red.r, white.r, 0.05f * white.r); // red F0 unchanged
}

TEST_F(MaterialExtensionsRender, SheenBrightensTheRimOfARoughDarkMaterial) {
    Material m;
    m.baseColor = glm::vec4(0.03f, 0.03f, 0.05f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    // The default sky as environment, the sun behind the eye.
    auto render = [](const Material& material) {
        Scene s = sphereScene(material);
        s.sun.direction = glm::vec3(0.0f, 0.0f, -1.0f);
        return renderHdr(std::move(s), kSize);
    };
    HdrImage plain = render(m);
    m.sheen.colour = glm::vec3(1.0f, 0.9f, 0.8f);
    m.sheen.roughness = 0.4f;
    HdrImage velvet = render(m);
    glm::vec4 rimPlain = ringMean(plain, 0.05f, 0.3f);
    glm::vec4 rimVelvet = ringMean(velvet, 0.05f, 0.3f);
    EXPECT_GT(luminance(rimVelvet), 2.0f * luminance(rimPlain));
    // Facing the eye, the sheen adds little.
    glm::vec4 centrePlain = ringMean(plain, 0.95f, 1.0f);
    glm::vec4 centreVelvet = ringMean(velvet, 0.95f, 1.0f);
    EXPECT_LT(luminance(centreVelvet), luminance(centrePlain) + 0.5f * luminance(rimVelvet));
}

TEST_F(MaterialExtensionsRender, SpecularGlossinessRendersLikeItsMetallicRoughnessEquivalent) {
    struct Case {
        const char* name;
        glm::vec3 base;
        float metallic, roughness;
        glm::vec3 diffuse, specular;
    };
    // A metal: no diffuse, F0 the colour. A dielectric: F0 0.04 (ior 1.5), and the diffuse the
    // spec-gloss way, divided by 1 - max(specular) to come out the same.
    const Case cases[] = {
        {"metal", {0.9f, 0.6f, 0.2f}, 1.0f, 0.35f, glm::vec3(0.0f), {0.9f, 0.6f, 0.2f}},
        {"dielectric",
         {0.5f, 0.3f, 0.2f},
         0.0f,
         0.5f,
         glm::vec3(0.5f, 0.3f, 0.2f) / 0.96f,
         glm::vec3(0.04f)},
    };
    for (const Case& c : cases) {
        Material mr;
        mr.baseColor = glm::vec4(c.base, 1.0f);
        mr.metallic = c.metallic;
        mr.roughness = c.roughness;
        Material sg;
        sg.baseColor = glm::vec4(c.diffuse, 1.0f);
        sg.metallic = 0.0f;
        sg.roughness = c.roughness;
        sg.specularGlossiness.present = true;
        sg.specularGlossiness.specular = c.specular;
        sg.specularGlossiness.glossiness = 1.0f - c.roughness;
        HdrImage a = renderHdr(sphereScene(mr), kSize);
        HdrImage b = renderHdr(sphereScene(sg), kSize);
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        float worst = 0.0f;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) {
            glm::vec4 d = glm::abs(a.pixels[i] - b.pixels[i]);
            worst = std::max({worst, d.r, d.g, d.b});
        }
        EXPECT_LT(worst, 2e-3f) << c.name;
        EXPECT_GT(brightest(b), 0.05f) << c.name; // something was drawn
    }
}

TEST_F(MaterialExtensionsRender, ExtensionsAtTheirNeutralValuesChangeNothing) {
    Material m;
    m.baseColor = glm::vec4(0.6f, 0.4f, 0.3f, 1.0f);
    m.metallic = 0.3f;
    m.roughness = 0.4f;
    HdrImage plain = renderHdr(sphereScene(m), kSize);
    Material neutral = m;
    neutral.specular.present = true; // factor 1, colour 1: F0 from ior, F90 1
    HdrImage same = renderHdr(sphereScene(neutral), kSize);
    ASSERT_EQ(plain.pixels.size(), same.pixels.size());
    for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
        ASSERT_NEAR(plain.pixels[i].r, same.pixels[i].r, 1e-6f) << i;
        ASSERT_NEAR(plain.pixels[i].g, same.pixels[i].g, 1e-6f) << i;
    }
}

} // namespace
} // namespace cliphud::test
