// `cliphud info` names the material extensions each material uses, and none for a plain one.

#include "tests/support/gltf_samples.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <fstream>

namespace cliphud::test {
namespace {

TEST(MaterialExtensionsInfo, InfoNamesEachMaterialsExtensions) {
    GltfBuilder b;
    b.add("materials", {{"name", "plain"}});
    b.add("materials", {{"name", "car paint"},
                        {"extensions",
                         {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.0}}},
                          {"KHR_materials_sheen", {{"sheenColorFactor", {1, 1, 1}}}}}}});
    b.add("materials", {{"name", "sticker"},
                        {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}});
    b.add("materials", {{"name", "old file"},
                        {"extensions",
                         {{"KHR_materials_pbrSpecularGlossiness", {{"glossinessFactor", 0.25}}},
                          {"KHR_materials_specular", {{"specularFactor", 0.5}}}}}});
    nlohmann::json doc = b.gltf();
    doc["extensionsUsed"] = {"KHR_materials_clearcoat", "KHR_materials_sheen",
                             "KHR_materials_unlit", "KHR_materials_pbrSpecularGlossiness",
                             "KHR_materials_specular"};
    doc["extensionsRequired"] = {"KHR_materials_unlit"};
    std::string path = freshDir("material_extensions_info") + "/materials.gltf";
    std::ofstream(path) << doc.dump();
    CommandResult r = runCliphud("info " + path, "env -u DISPLAY -u WAYLAND_DISPLAY");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("roughness 1.00\n"), std::string::npos) << r.out; // plain: nothing
    EXPECT_NE(r.out.find("; KHR_materials_clearcoat, KHR_materials_sheen\n"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("; KHR_materials_unlit\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("metallic 0.00 roughness 0.75; KHR_materials_pbrSpecularGlossiness, "
                         "KHR_materials_specular\n"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.err.find("ignored"), std::string::npos) << r.err;
}

} // namespace
} // namespace cliphud::test
