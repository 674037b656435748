// KHR_materials_transmission and KHR_materials_volume import: every member is read (and the
// textures reach the image decoding), the defaults are the extensions', out-of-range factors
// are clamped with one warning, and impossible values are one-line errors naming the material.

#include "render/scene/gltf_import.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/import_doc.h"
#include "tests/support/log_capture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cliphud::test {
namespace {

using nlohmann::json;

// A material with these extensions (and two 2x2 textures, 0 and 1, to name), used by a quad.
GltfBuilder glassDocument(const json& extensions) {
    GltfBuilder b;
    const std::vector<std::uint8_t> pixels(2 * 2 * 4, 200);
    int image = b.addImage(encodePng(2, 2, 4, pixels), "image/png");
    b.add("textures", {{"source", image}});
    b.add("textures", {{"source", image}});
    int material = b.add("materials", {{"name", "glass"}, {"extensions", extensions}});
    b.addRootNode({{"mesh", b.addQuadMesh(material)}});
    b.doc()["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_volume"};
    return b;
}

TEST(TransmissionImport, EveryMemberIsRead) {
    LogCapture log;
    GltfBuilder b =
        glassDocument({{"KHR_materials_transmission",
                        {{"transmissionFactor", 0.75}, {"transmissionTexture", {{"index", 0}}}}},
                       {"KHR_materials_volume",
                        {{"thicknessFactor", 0.4},
                         {"thicknessTexture", {{"index", 1}, {"texCoord", 1}}},
                         {"attenuationDistance", 0.25},
                         {"attenuationColor", {0.9, 0.5, 0.125}}}}});
    Scene s = importJson(b.gltf());
    ASSERT_EQ(s.materials.size(), 1u);
    const Transmission& t = s.materials[0].transmission;
    EXPECT_FLOAT_EQ(t.factor, 0.75f);
    EXPECT_TRUE(t.transmits());
    EXPECT_EQ(t.texture.image, 0);
    EXPECT_EQ(t.texture.texCoord, 0);
    EXPECT_FLOAT_EQ(t.thickness, 0.4f);
    EXPECT_EQ(t.thicknessTexture.image, 0);
    EXPECT_EQ(t.thicknessTexture.texCoord, 1);
    EXPECT_FLOAT_EQ(t.attenuationDistance, 0.25f);
    EXPECT_EQ(t.attenuationColour, glm::vec3(0.9f, 0.5f, 0.125f));
    // Both extensions are understood, and the image both textures name was decoded for them.
    EXPECT_TRUE(log.warnings.empty()) << log.warnings.front();
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_FALSE(s.images[0].rgba.empty());
}

TEST(TransmissionImport, TextureTransformOnATransmissionTextureIsRead) {
    GltfBuilder b = glassDocument(
        {{"KHR_materials_transmission",
          {{"transmissionFactor", 1.0},
           {"transmissionTexture",
            {{"index", 1},
             {"extensions", {{"KHR_texture_transform", {{"scale", {2.0, 3.0}}}}}}}}}}});
    const Scene s = importJson(b.gltf()); // kept: the material must outlive the reference
    const Transmission& t = s.materials[0].transmission;
    EXPECT_EQ(t.texture.image, 0);
    EXPECT_EQ(t.texture.scale, glm::vec2(2.0f, 3.0f));
}

TEST(TransmissionImport, DefaultsAreTheExtensions) {
    // No extension: opaque, thin-walled, nothing absorbed.
    const Transmission none =
        importJson(glassDocument(json::object()).gltf()).materials[0].transmission;
    EXPECT_FLOAT_EQ(none.factor, 0.0f);
    EXPECT_FALSE(none.transmits());
    EXPECT_FALSE(none.texture.valid());
    EXPECT_FLOAT_EQ(none.thickness, 0.0f);
    EXPECT_FALSE(none.thicknessTexture.valid());
    EXPECT_TRUE(std::isinf(none.attenuationDistance));
    EXPECT_EQ(none.attenuationColour, glm::vec3(1.0f));
    // Empty extension objects: the same defaults (transmissionFactor 0 lets nothing through).
    const Transmission empty =
        importJson(glassDocument({{"KHR_materials_transmission", json::object()},
                                  {"KHR_materials_volume", json::object()}})
                       .gltf())
            .materials[0]
            .transmission;
    EXPECT_FLOAT_EQ(empty.factor, 0.0f);
    EXPECT_FALSE(empty.transmits());
    EXPECT_FLOAT_EQ(empty.thickness, 0.0f);
    EXPECT_TRUE(std::isinf(empty.attenuationDistance));
    EXPECT_EQ(empty.attenuationColour, glm::vec3(1.0f));
}

TEST(TransmissionImport, OutOfRangeFactorsAreClampedWithAWarning) {
    LogCapture log;
    GltfBuilder b =
        glassDocument({{"KHR_materials_transmission", {{"transmissionFactor", 1.5}}},
                       {"KHR_materials_volume", {{"attenuationColor", {2.0, -1.0, 0.5}}}}});
    const Transmission t = importJson(b.gltf()).materials[0].transmission;
    EXPECT_FLOAT_EQ(t.factor, 1.0f);
    EXPECT_EQ(t.attenuationColour, glm::vec3(1.0f, 0.0f, 0.5f));
    // One kind of warning, one line, naming the first member and the count of the others.
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("transmissionFactor"), std::string::npos) << log.warnings[0];
    EXPECT_NE(log.warnings[0].find("'glass'"), std::string::npos) << log.warnings[0];
}

TEST(TransmissionImport, ImpossibleValuesAreOneLineErrors) {
    struct Case {
        json extensions;
        std::vector<std::string> mentions;
    } cases[] = {
        {{{"KHR_materials_volume", {{"thicknessFactor", -0.1}}}},
         {"'glass'", "KHR_materials_volume", "negative thicknessFactor"}},
        {{{"KHR_materials_volume", {{"attenuationDistance", 0.0}}}},
         {"'glass'", "attenuationDistance", "greater than 0"}},
        {{{"KHR_materials_volume", {{"attenuationDistance", -2.0}}}}, {"attenuationDistance"}},
        {{{"KHR_materials_volume", {{"attenuationColor", {1.0, 1.0}}}}},
         {"attenuationColor", "three numbers"}},
        {{{"KHR_materials_volume", {{"attenuationColor", {1.0, "red", 1.0}}}}},
         {"attenuationColor", "finite"}},
        {{{"KHR_materials_transmission", {{"transmissionFactor", "half"}}}},
         {"KHR_materials_transmission", "transmissionFactor", "finite number"}},
        {{{"KHR_materials_transmission", {{"transmissionTexture", {{"texCoord", 0}}}}}},
         {"transmissionTexture", "texture index"}},
        {{{"KHR_materials_transmission", {{"transmissionTexture", {{"index", 9}}}}}},
         {"transmissionTexture", "missing texture 9"}},
        {{{"KHR_materials_volume", {{"thicknessTexture", {{"index", 0}, {"texCoord", 2}}}}}},
         {"thicknessTexture", "TEXCOORD_2"}},
        {{{"KHR_materials_volume", {{"thicknessTexture", {{"index", 0.5}}}}}},
         {"thicknessTexture", "texture index"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.extensions.dump());
        expectOneLine(importFailure(glassDocument(c.extensions).gltf()), "broken.gltf", c.mentions);
    }
}

TEST(TransmissionImport, RequiredExtensionsAreAccepted) {
    GltfBuilder b = glassDocument({{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}},
                                   {"KHR_materials_volume", {{"thicknessFactor", 1.0}}}});
    b.doc()["extensionsRequired"] = {"KHR_materials_transmission", "KHR_materials_volume"};
    EXPECT_FLOAT_EQ(importJson(b.gltf()).materials[0].transmission.thickness, 1.0f);
}

} // namespace
} // namespace cliphud::test
