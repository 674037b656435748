// The material extensions that change shading, as the glTF import reads them
// (render/scene/gltf_material_extensions.h): KHR_materials_unlit, _clearcoat, _specular, _sheen
// and _pbrSpecularGlossiness. Every field and its default, their textures (KHR_texture_transform
// included), values that are refused or clamped, and files that require each extension.

#include "render/frame_plan.h"
#include "render/scene/gltf_import.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/import_doc.h"
#include "tests/support/log_capture.h"

#include <gtest/gtest.h>

namespace cliphud::test {
namespace {

using nlohmann::json;

const std::vector<std::uint8_t> kPixels2x2 = {255, 0, 0,   255, 0,   255, 0,   255,
                                              0,   0, 255, 255, 255, 255, 255, 128};

// A document with `textures` textures over one 2 x 2 image and one material with `extensions`,
// drawn on a quad.
json materialDoc(const json& extensions, int textures = 0) {
    GltfBuilder b;
    int image = b.addImage(encodePng(2, 2, 4, kPixels2x2), "image/png");
    for (int i = 0; i < textures; ++i) {
        b.add("textures", {{"source", image}});
    }
    json material = {{"name", "paint"}};
    if (!extensions.is_null()) {
        material["extensions"] = extensions;
    }
    int m = b.add("materials", material);
    b.addRootNode({{"mesh", b.addQuadMesh(m)}});
    json doc = b.gltf();
    for (const auto& [name, value] : extensions.items()) {
        (void)value;
        doc["extensionsUsed"].push_back(name);
    }
    return doc;
}

Material importMaterial(const json& extensions, int textures = 0) {
    Scene s = importJson(materialDoc(extensions, textures));
    EXPECT_EQ(s.materials.size(), 1u);
    return s.materials.empty() ? Material() : s.materials[0];
}

TEST(MaterialExtensionsImport, AbsentExtensionsLeaveEveryLayerOff) {
    Material m = importMaterial(json());
    EXPECT_FALSE(m.unlit);
    EXPECT_FALSE(m.clearcoat.enabled());
    EXPECT_FALSE(m.specular.present);
    EXPECT_FALSE(m.sheen.enabled());
    EXPECT_FALSE(m.specularGlossiness.present);
}

TEST(MaterialExtensionsImport, UnlitMarksTheMaterialAndNeverReflects) {
    Material m = importMaterial({{"KHR_materials_unlit", json::object()}});
    EXPECT_TRUE(m.unlit);
    m.roughness = 0.0f;
    EXPECT_FALSE(materialReflects(m, 0.5f));
    m.reflective = true; // not even when extras ask for it
    EXPECT_FALSE(materialReflects(m, 0.5f));
}

TEST(MaterialExtensionsImport, ClearcoatDefaultsAndEveryField) {
    Material defaults = importMaterial({{"KHR_materials_clearcoat", json::object()}});
    EXPECT_EQ(defaults.clearcoat.factor, 0.0f);
    EXPECT_EQ(defaults.clearcoat.roughness, 0.0f);
    EXPECT_FALSE(defaults.clearcoat.enabled());
    EXPECT_FALSE(defaults.clearcoat.texture.valid());
    EXPECT_FALSE(defaults.clearcoat.normalTexture.valid());

    Material m = importMaterial(
        {{"KHR_materials_clearcoat",
          {{"clearcoatFactor", 0.75},
           {"clearcoatTexture", {{"index", 0}}},
           {"clearcoatRoughnessFactor", 0.25},
           {"clearcoatRoughnessTexture", {{"index", 1}, {"texCoord", 1}}},
           {"clearcoatNormalTexture",
            {{"index", 2},
             {"scale", 0.5},
             {"extensions",
              {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"scale", {2, 3}}}}}}}}}}},
        3);
    const Clearcoat& c = m.clearcoat;
    EXPECT_TRUE(c.enabled());
    EXPECT_FLOAT_EQ(c.factor, 0.75f);
    EXPECT_FLOAT_EQ(c.roughness, 0.25f);
    EXPECT_EQ(c.texture.image, 0);
    EXPECT_EQ(c.roughnessTexture.texCoord, 1);
    ASSERT_TRUE(c.normalTexture.valid());
    EXPECT_FLOAT_EQ(c.normalScale, 0.5f);
    EXPECT_EQ(c.normalTexture.offset, glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(c.normalTexture.scale, glm::vec2(2.0f, 3.0f));
}

TEST(MaterialExtensionsImport, SpecularDefaultsAndEveryField) {
    Material defaults = importMaterial({{"KHR_materials_specular", json::object()}});
    EXPECT_TRUE(defaults.specular.present);
    EXPECT_EQ(defaults.specular.factor, 1.0f);
    EXPECT_EQ(defaults.specular.colour, glm::vec3(1.0f));

    Material m = importMaterial(
        {{"KHR_materials_specular",
          {{"specularFactor", 0.3},
           {"specularTexture", {{"index", 0}}},
           {"specularColorFactor", {2.0, 0.5, 0.0}},
           {"specularColorTexture",
            {{"index", 1},
             {"extensions", {{"KHR_texture_transform", {{"rotation", 0.5}, {"texCoord", 1}}}}}}}}}},
        2);
    EXPECT_FLOAT_EQ(m.specular.factor, 0.3f);
    EXPECT_EQ(m.specular.texture.image, 0);
    // Above 1 is allowed (the extension caps F0, not the colour).
    EXPECT_EQ(m.specular.colour, glm::vec3(2.0f, 0.5f, 0.0f));
    EXPECT_FLOAT_EQ(m.specular.colourTexture.rotation, 0.5f);
    EXPECT_EQ(m.specular.colourTexture.texCoord, 1);
}

TEST(MaterialExtensionsImport, SheenDefaultsAndEveryField) {
    Material defaults = importMaterial({{"KHR_materials_sheen", json::object()}});
    EXPECT_EQ(defaults.sheen.colour, glm::vec3(0.0f));
    EXPECT_EQ(defaults.sheen.roughness, 0.0f);
    EXPECT_FALSE(defaults.sheen.enabled()); // black sheen: no layer

    Material m = importMaterial({{"KHR_materials_sheen",
                                  {{"sheenColorFactor", {0.5, 0.25, 1.0}},
                                   {"sheenColorTexture", {{"index", 1}}},
                                   {"sheenRoughnessFactor", 0.6},
                                   {"sheenRoughnessTexture", {{"index", 0}}}}}},
                                2);
    EXPECT_TRUE(m.sheen.enabled());
    EXPECT_EQ(m.sheen.colour, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_FLOAT_EQ(m.sheen.roughness, 0.6f);
    EXPECT_EQ(m.sheen.colourTexture.image, 0);
    EXPECT_TRUE(m.sheen.roughnessTexture.valid());
}

TEST(MaterialExtensionsImport, SpecularGlossinessBecomesTheBaseAndItsOwnSpecular) {
    Material defaults = importMaterial({{"KHR_materials_pbrSpecularGlossiness", json::object()}});
    EXPECT_TRUE(defaults.specularGlossiness.present);
    EXPECT_EQ(defaults.baseColor, glm::vec4(1.0f));
    EXPECT_EQ(defaults.specularGlossiness.specular, glm::vec3(1.0f));
    EXPECT_EQ(defaults.specularGlossiness.glossiness, 1.0f);
    EXPECT_EQ(defaults.metallic, 0.0f);
    EXPECT_EQ(defaults.roughness, 0.0f);

    Material m = importMaterial({{"KHR_materials_pbrSpecularGlossiness",
                                  {{"diffuseFactor", {0.5, 0.4, 0.3, 0.9}},
                                   {"diffuseTexture", {{"index", 0}, {"texCoord", 1}}},
                                   {"specularFactor", {0.1, 0.2, 0.3}},
                                   {"glossinessFactor", 0.7},
                                   {"specularGlossinessTexture", {{"index", 1}}}}}},
                                2);
    EXPECT_EQ(m.baseColor, glm::vec4(0.5f, 0.4f, 0.3f, 0.9f));
    EXPECT_EQ(m.baseColorTexture.texCoord, 1);
    EXPECT_EQ(m.specularGlossiness.specular, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(m.specularGlossiness.glossiness, 0.7f);
    EXPECT_FLOAT_EQ(m.roughness, 0.3f); // the reflection plan sees 1 - glossiness
    EXPECT_TRUE(m.specularGlossiness.texture.valid());
}

TEST(MaterialExtensionsImport, OutOfRangeFactorsAreClampedWithAWarning) {
    LogCapture log;
    Material m =
        importMaterial({{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.5}}},
                        {"KHR_materials_sheen", {{"sheenRoughnessFactor", -2}}},
                        {"KHR_materials_specular", {{"specularColorFactor", {-1, 3, 1}}}}});
    EXPECT_EQ(m.clearcoat.factor, 1.0f);
    EXPECT_EQ(m.sheen.roughness, 0.0f);
    EXPECT_EQ(m.specular.colour, glm::vec3(0.0f, 3.0f, 1.0f));
    ASSERT_EQ(log.warnings.size(), 1u); // one kind of warning, counted
    EXPECT_NE(log.warnings[0].find("clearcoatFactor"), std::string::npos) << log.warnings[0];
    EXPECT_NE(log.warnings[0].find("clamped"), std::string::npos) << log.warnings[0];
}

TEST(MaterialExtensionsImport, WrongTypesAndNonFiniteValuesAreOneLineErrors) {
    // Written as JSON text: braces in C++ would make some of these arrays.
    const std::vector<std::pair<const char*, std::string>> cases = {
        {R"({"KHR_materials_clearcoat": 3})",
         "KHR_materials_clearcoat extension that is not a JSON object"},
        {R"({"KHR_materials_unlit": "yes"})",
         "KHR_materials_unlit extension that is not a JSON object"},
        {R"({"KHR_materials_clearcoat": {"clearcoatFactor": "high"}})", "clearcoatFactor"},
        {R"({"KHR_materials_sheen": {"sheenColorFactor": [1, 1]}})", "sheenColorFactor"},
        {R"({"KHR_materials_specular": {"specularColorFactor": [1, "x", 1]}})",
         "specularColorFactor"},
        {R"({"KHR_materials_pbrSpecularGlossiness": {"diffuseFactor": [1, 1, 1]}})",
         "diffuseFactor"},
        {R"({"KHR_materials_clearcoat": {"clearcoatTexture": 0}})", "clearcoatTexture"},
        {R"({"KHR_materials_clearcoat": {"clearcoatTexture": {"texCoord": 0}}})", "has no index"},
        {R"({"KHR_materials_sheen": {"sheenColorTexture": {"index": 1.5}}})", "integer"},
        {R"({"KHR_materials_clearcoat": {"clearcoatNormalTexture": {"index": 0, "scale": "x"}}})",
         "scale"},
        {R"({"KHR_materials_specular": {"specularTexture": {"index": 0, "texCoord": 2}}})",
         "TEXCOORD_2"},
    };
    for (const auto& [extensions, mentions] : cases) {
        std::string message = importFailure(materialDoc(json::parse(extensions), 1), "paint.gltf");
        expectOneLine(message, "paint.gltf", {"material 0 'paint'", mentions});
    }
    // A number too large for a float is as bad as infinity (JSON has no literal for that).
    json huge = materialDoc({{"KHR_materials_clearcoat", json::object()}});
    std::string text = huge.dump();
    std::string key = "\"KHR_materials_clearcoat\":{}";
    ASSERT_NE(text.find(key), std::string::npos);
    text.replace(text.find(key), key.size(),
                 "\"KHR_materials_clearcoat\":{\"clearcoatFactor\":1e300}");
    std::string message =
        importFailure(std::vector<unsigned char>(text.begin(), text.end()), "paint.gltf");
    expectOneLine(message, "paint.gltf", {"clearcoatFactor"});
}

TEST(MaterialExtensionsImport, MissingTexturesFailAsCoreTexturesDo) {
    for (const char* ext : {"KHR_materials_clearcoat", "KHR_materials_sheen"}) {
        json extensions = {
            {ext,
             {{std::string(ext) == "KHR_materials_sheen" ? "sheenColorTexture" : "clearcoatTexture",
               {{"index", 5}}}}}};
        expectOneLine(importFailure(materialDoc(extensions, 1), "paint.gltf"), "paint.gltf",
                      {"missing texture 5"});
    }
}

TEST(MaterialExtensionsImport, ExtensionTexturesAreDecodedAndDroppedLikeCoreOnes) {
    // The only texture is the clear coat's: its image must be decoded (imagesUsed) ...
    Scene s = importJson(
        materialDoc({{"KHR_materials_clearcoat", {{"clearcoatTexture", {{"index", 0}}}}}}, 1));
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_FALSE(s.images[0].rgba.empty());
    EXPECT_TRUE(s.materials[0].clearcoat.texture.valid());
    // ... and one that cannot be decoded leaves the layer without a texture, with a warning.
    LogCapture log;
    json doc =
        materialDoc({{"KHR_materials_sheen",
                      {{"sheenColorFactor", {1, 1, 1}}, {"sheenColorTexture", {{"index", 0}}}}}},
                    1);
    doc["images"][0] = {{"uri", dataUri("image/png", {1, 2, 3, 4})}}; // not a PNG
    Scene broken = importJson(doc);
    EXPECT_FALSE(broken.materials[0].sheen.colourTexture.valid());
    EXPECT_TRUE(broken.materials[0].sheen.enabled());
    EXPECT_FALSE(log.warnings.empty());
}

TEST(MaterialExtensionsImport, FilesRequiringEachExtensionLoad) {
    for (const char* ext :
         {"KHR_materials_unlit", "KHR_materials_clearcoat", "KHR_materials_specular",
          "KHR_materials_sheen", "KHR_materials_pbrSpecularGlossiness"}) {
        LogCapture log;
        json doc = materialDoc({{ext, json::object()}});
        doc["extensionsRequired"] = {ext};
        Scene s = importJson(doc);
        EXPECT_EQ(s.materials.size(), 1u) << ext;
        EXPECT_TRUE(log.warnings.empty()) << ext << ": " << log.warnings.front();
    }
}

} // namespace
} // namespace cliphud::test
