// One small reference picture per material extension (KHR_materials_unlit, _clearcoat,
// _specular, _sheen, _pbrSpecularGlossiness): a sphere written as a glTF document, through the
// import and the renderer, displayed (tone mapped), compared with tests/golden/materials/.
//
// Tolerances as golden_render_test.cpp's (same renderer, Mesa llvmpipe; another build may round
// or rasterise an edge pixel differently): mean channel difference at most 0.5, at most 0.5% of
// pixels off by more than 8, none by more than 96. On failure the actual picture and a diff are
// written next to the test binary. CLIPHUD_UPDATE_GOLDEN=1 rewrites the references instead,
// after a person has looked at them.

#include "app/io/png_file.h"
#include "tests/support/gl_test.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/image_compare.h"
#include "tests/support/import_doc.h"
#include "tests/support/material_spheres.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace cliphud::test {
namespace {

using nlohmann::json;

class MaterialExtensionsGolden : public GlTest {};

constexpr int kSize = 96;

// A 16 x 16 tangent-space normal map of ridges running along v (a ribbed clear coat).
std::vector<unsigned char> ridgeNormals() {
    std::vector<std::uint8_t> px;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            float slope = 0.6f * std::sin(float(x) / 16.0f * 6.2831853f);
            glm::vec3 n = glm::normalize(glm::vec3(slope, 0.0f, 1.0f));
            px.insert(px.end(), {std::uint8_t(std::lround((n.x * 0.5f + 0.5f) * 255.0f)),
                                 std::uint8_t(std::lround((n.y * 0.5f + 0.5f) * 255.0f)),
                                 std::uint8_t(std::lround((n.z * 0.5f + 0.5f) * 255.0f)), 255});
        }
    }
    return encodePng(16, 16, 4, px);
}

std::vector<unsigned char> checker() {
    std::vector<std::uint8_t> px;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            bool on = (x + y) % 2 == 0;
            px.insert(px.end(), {std::uint8_t(on ? 255 : 40), std::uint8_t(on ? 200 : 40),
                                 std::uint8_t(on ? 80 : 160), 255});
        }
    }
    return encodePng(4, 4, 4, px);
}

// The sphere with `material`, plus `image` as texture 0 when given (nearest, repeating).
Scene sphereWith(json material, const std::vector<unsigned char>& image = {}) {
    json doc = sphereGltf(material);
    if (!image.empty()) {
        // The builder's buffer is a data: URI already; the image gets its own.
        doc["images"] = {{{"uri", dataUri("image/png", image)}}};
        doc["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9728}}};
        doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
    }
    return importJson(doc, "sphere.gltf");
}

void expectMaterialGolden(const char* name, Scene scene) {
    const std::filesystem::path golden =
        std::filesystem::path(CLIPHUD_GOLDEN_DIR) / "materials" / (std::string(name) + "_96.png");
    expectMatchesGolden(golden, renderDisplay(std::move(scene), kSize), name);
}

TEST_F(MaterialExtensionsGolden, Unlit) {
    expectMaterialGolden(
        "unlit", sphereWith({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                             {"extensions", {{"KHR_materials_unlit", json::object()}}}},
                            checker()));
}

TEST_F(MaterialExtensionsGolden, ClearcoatWithItsOwnNormalMap) {
    expectMaterialGolden(
        "clearcoat",
        sphereWith({{"pbrMetallicRoughness",
                     {{"baseColorFactor", {0.6, 0.03, 0.03, 1}},
                      {"metallicFactor", 0.0},
                      {"roughnessFactor", 0.6}}},
                    {"extensions",
                     {{"KHR_materials_clearcoat",
                       {{"clearcoatFactor", 1.0},
                        {"clearcoatRoughnessFactor", 0.05},
                        {"clearcoatNormalTexture",
                         {{"index", 0},
                          {"extensions", {{"KHR_texture_transform", {{"scale", {4, 1}}}}}}}}}}}}},
                   ridgeNormals()));
}

TEST_F(MaterialExtensionsGolden, SpecularColour) {
    expectMaterialGolden(
        "specular",
        sphereWith({{"pbrMetallicRoughness",
                     {{"baseColorFactor", {0.1, 0.1, 0.12, 1}},
                      {"metallicFactor", 0.0},
                      {"roughnessFactor", 0.3}}},
                    {"extensions",
                     {{"KHR_materials_specular",
                       {{"specularFactor", 1.0}, {"specularColorFactor", {2.0, 1.0, 0.2}}}}}}}));
}

TEST_F(MaterialExtensionsGolden, Sheen) {
    expectMaterialGolden(
        "sheen",
        sphereWith({{"pbrMetallicRoughness",
                     {{"baseColorFactor", {0.02, 0.02, 0.08, 1}},
                      {"metallicFactor", 0.0},
                      {"roughnessFactor", 1.0}}},
                    {"extensions",
                     {{"KHR_materials_sheen",
                       {{"sheenColorFactor", {1.0, 0.7, 0.9}}, {"sheenRoughnessFactor", 0.4}}}}}}));
}

TEST_F(MaterialExtensionsGolden, SpecularGlossiness) {
    expectMaterialGolden("specular_glossiness",
                         sphereWith({{"extensions",
                                      {{"KHR_materials_pbrSpecularGlossiness",
                                        {{"diffuseFactor", {0.2, 0.4, 0.8, 1}},
                                         {"diffuseTexture", {{"index", 0}}},
                                         {"specularFactor", {0.5, 0.5, 0.5}},
                                         {"glossinessFactor", 0.8}}}}}},
                                    checker()));
}

} // namespace
} // namespace cliphud::test
