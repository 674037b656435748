// Camera path files: what is saved loads back the same, the example in assets/paths is the
// built-in drive, every bad field gets one line naming the file and the field, and a glTF camera
// animation becomes a path that follows the animated camera.

#include "app/exit_codes.h"
#include "app/io/path_file.h"
#include "app/io/png_file.h"
#include "render/camera.h"
#include "render/path/default_drive.h"
#include "render/path/scene_camera_path.h"
#include "render/scene/animation.h"
#include "render/scene/road_scenes.h"
#include "render/scene/gltf_import.h"
#include "tests/support/gltf_samples.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace cliphud::test {
namespace {

void expectSamePath(const CameraPath& a, const CameraPath& b) {
    ASSERT_EQ(a.keys.size(), b.keys.size());
    for (std::size_t i = 0; i < a.keys.size(); ++i) {
        const PathKey& x = a.keys[i];
        const PathKey& y = b.keys[i];
        EXPECT_EQ(x.t, y.t) << i;
        EXPECT_EQ(x.eye, y.eye) << i;
        EXPECT_EQ(x.target.has_value(), y.target.has_value()) << i;
        if (x.target && y.target) {
            EXPECT_EQ(*x.target, *y.target) << i;
        }
        EXPECT_EQ(x.orientation.has_value(), y.orientation.has_value()) << i;
        if (x.orientation && y.orientation) {
            EXPECT_LT(glm::length(glm::dvec4(x.orientation->x, x.orientation->y, x.orientation->z,
                                             x.orientation->w) -
                                  glm::dvec4(y.orientation->x, y.orientation->y, y.orientation->z,
                                             y.orientation->w)),
                      1e-15)
                << i;
        }
        EXPECT_EQ(x.fovDegrees, y.fovDegrees) << i;
        EXPECT_EQ(x.ease, y.ease) << i;
    }
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
        EXPECT_EQ(a.events[i].t, b.events[i].t);
        EXPECT_EQ(a.events[i].set, b.events[i].set);
    }
    EXPECT_EQ(a.loop, b.loop);
    EXPECT_EQ(a.period, b.period);
    EXPECT_EQ(a.speed, b.speed);
}

TEST(PathFile, SavedPathLoadsBackTheSame) {
    CameraPath p = defaultDrivePath();
    p.keys[2].ease = Easing::EaseInOut;
    p.keys[3].target.reset();
    p.keys[3].orientation = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.05));
    p.keys[4].t = 10.123456789012345;
    p.speed = 1.5;
    p.events = {{1.0, {{"ssr.enabled", "false"}, {"ssr.method", "dda"}}},
                {2.5, {{"render.exposure", "1.25"}, {"ssr.maxSteps", "32"}}}};
    std::string file = freshDir("path_file_round_trip") + "/path.json";
    savePathFile(file, p);
    expectSamePath(p, loadPathFile(file));
}

TEST(PathFile, ExampleFileIsTheBuiltInDrive) {
    CameraPath example =
        loadPathFile(std::string(CLIPHUD_GOLDEN_DIR) + "/../../assets/paths/default_drive.json");
    expectSamePath(defaultDrivePath(), example);
    EXPECT_LT(glm::length(PathEvaluator(example).at(0.0).eye - glm::dvec3(1.9, 1.5, 6.0)), 1e-12);
}

TEST(PathFile, BadFieldsAreNamedInOneLine) {
    const std::string key0 = R"({"t": 0, "eye": [0, 1, 2], "target": [0, 1, 0]})";
    struct Case {
        std::string json;
        std::string message;
    };
    const Case cases[] = {
        {"{",
         "p.json: not valid JSON at line 1, column 2: the file ends before the JSON is complete"},
        // Found by fuzz_path_file: nlohmann reports this as out_of_range, not parse_error.
        {R"({"keys": [{"t": 1e400, "eye": [0, 0, 0]}]})",
         "p.json: not valid JSON at line 1, column 17: the number 1e400 is too large (beyond "
         "1.8e308)"},
        {"[1]", "p.json: expected a JSON object with \"keys\""},
        {"{}", "p.json: keys: expected a non-empty array of keys"},
        {R"({"keys": [], "lop": true})", "p.json: lop: unknown field"},
        {R"({"keys": [)" + key0 + R"(, 5]})", "p.json: keys[1]: expected an object"},
        {R"({"keys": [{"eye": [0, 0, 0]}]})", "p.json: keys[0].t: missing"},
        {R"({"keys": [)" + key0 + "," + key0 + R"(, {"t": 1, "eye": [0, 1]}]})",
         "p.json: keys[2].eye: expected an array of 3 numbers"},
        {R"({"keys": [{"t": 0, "eye": [0, "a", 0]}]})",
         "p.json: keys[0].eye: expected an array of 3 numbers"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 1.2e33]}]})",
         "p.json: keys[0].eye: expected an array of 3 numbers, each within +-1e12 m"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0], "target": [-1e13, 0, 0]}]})",
         "p.json: keys[0].target: expected an array of 3 numbers, each within +-1e12 m"},
        {R"({"keys": [{"t": 2, "eye": [0, 0, 0]}, {"t": 1, "eye": [0, 0, 0]}]})",
         "p.json: keys[1].t: goes back in time"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0], "orientation": [0, 0, 0]}]})",
         "p.json: keys[0].orientation: expected an array of 4 numbers [x, y, z, w]"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0], "orientation": [0, 0, 0, 0]}]})",
         "p.json: keys[0].orientation: is zero"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0], "target": [1, 0, 0], "orientation": [0, 0, 0, 1]}]})",
         "p.json: keys[0]: give target or orientation, not both"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0], "fov": 0}]})",
         "p.json: keys[0].fov: expected a vertical angle from 1 to 170 degrees"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0], "ease": "bouncy"}]})",
         "p.json: keys[0].ease: expected one of linear, ease-in"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0], "up": [0, 1, 0]}]})",
         "p.json: keys[0].up: unknown field"},
        {R"({"keys": [)" + key0 + R"(], "events": [{"t": 1, "set": {"ssr.enabled": "maybe"}}]})",
         "p.json: events[0].set.ssr.enabled: expected true or false, got 'maybe'"},
        {R"({"keys": [)" + key0 + R"(], "events": [{"t": 1, "set": {"ssr.bogus": 1}}]})",
         "p.json: events[0].set: unknown setting 'ssr.bogus'"},
        {R"({"keys": [)" + key0 + R"(], "events": [{"t": 1, "set": {"render.msaa": 3}}]})",
         "p.json: events[0].set.render.msaa: expected one of 1 2 4 8, got '3'"},
        {R"({"keys": [)" + key0 + R"(], "events": [{"t": 1}]})",
         "p.json: events[0].set: expected an object of settings"},
        {R"({"keys": [)" + key0 + R"(], "events": [{"t": 2, "set": {"ssr.enabled": true}},
             {"t": 1, "set": {"ssr.enabled": true}}]})",
         "p.json: events[1].t: goes back in time"},
        {R"({"keys": [)" + key0 + R"(], "loop": "yes"})", "p.json: loop: expected true or false"},
        {R"({"keys": [)" + key0 + R"(], "period": 3})", "p.json: period: only a looping path"},
        {R"({"keys": [{"t": 0, "eye": [0, 0, 0]}, {"t": 5, "eye": [1, 0, 0]}], "loop": true,
             "period": 3})",
         "p.json: period: expected at least the keys' duration"},
        {R"({"keys": [)" + key0 + R"(], "speed": 0})", "p.json: speed: expected a playback speed"},
        {R"({"keys": [)" + key0 + R"(], "version": 2})", "p.json: version: expected 1"},
        // Found by fuzz_path_file: a key holding a line break split the message in two.
        {R"({"k\nx": [{"lye": [1, 2]}]})", "p.json: k\\x0ax: unknown field"},
        {R"({"keys": [)" + key0 + R"(], "events": [{"t": 1, "set": {"ssr.method": "a\u001bb"}}]})",
         "p.json: events[0].set.ssr.method: expected one of linear, refine, dda, hiz, planar, got "
         "'a\\x1bb'"},
    };
    for (const Case& c : cases) {
        try {
            parsePathJson(c.json, "p.json");
            ADD_FAILURE() << "accepted: " << c.json;
        } catch (const BadInputError& e) {
            std::string what = e.what();
            EXPECT_EQ(what.rfind(c.message, 0), 0u) << what;
            for (char ch : what) {
                EXPECT_GE(static_cast<unsigned char>(ch), 0x20) << "control byte in: " << what;
            }
        }
    }
}

TEST(PathFile, BadFileExitsWithCode3AndNamesTheField) {
    std::string dir = freshDir("path_file_bad");
    std::string file = dir + "/path.json";
    runShell("printf '%s' '{\"keys\": [{\"t\": 0, \"eye\": [0, 1, 2]}, {\"t\": 1, \"eye\": [0, "
             "1, 2]}, {\"t\": 2, \"eye\": [1, 2]}]}' > " +
             file);
    CommandResult r = runCliphud("render --path " + file + " --out " + dir + "/frames");
    EXPECT_EQ(r.exitCode, kExitBadInput);
    EXPECT_EQ(r.err, "cliphud: error: " + file +
                         ": keys[2].eye: expected an array of 3 numbers, each within +-1e12 m\n");
    r = runCliphud("render --path " + dir + "/missing.json --out " + dir + "/frames");
    EXPECT_EQ(r.exitCode, kExitBadInput);
    EXPECT_NE(r.err.find("missing.json: cannot open"), std::string::npos) << r.err;
}

// A camera on a parent node that a glTF animation moves and turns, as Blender exports a
// camera move: translation (linear) and rotation (linear quaternions) over 2 s.
Scene animatedCameraScene() {
    GltfBuilder b;
    int times = b.addFloats({0.0f, 1.0f, 2.0f}, "SCALAR");
    int moves = b.addFloats({0, 1, 10, 4, 2, 0, 0, 1, -10}, "VEC3");
    glm::quat r1 = glm::angleAxis(glm::radians(40.0f), glm::vec3(0, 1, 0));
    glm::quat r2 = glm::angleAxis(glm::radians(-30.0f), glm::vec3(0, 1, 0));
    int turns = b.addFloats({0, 0, 0, 1, r1.x, r1.y, r1.z, r1.w, r2.x, r2.y, r2.z, r2.w}, "VEC4");
    b.add("cameras", {{"type", "perspective"},
                      {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 500.0}}}});
    b.add("nodes", {{"name", "camera"}, {"camera", 0}, {"translation", {0, 0.5, 0}}});
    b.addRootNode({{"name", "rig"}, {"children", {0}}});
    b.add("animations",
          {{"samplers",
            {{{"input", times}, {"output", moves}}, {{"input", times}, {"output", turns}}}},
           {"channels",
            {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}},
             {{"sampler", 1}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}});
    std::string text = b.gltf().dump();
    GltfSource src;
    src.displayName = "camera_move.gltf";
    src.bytes.assign(text.begin(), text.end());
    return importGltf(src);
}

TEST(SceneCameraPath, FollowsTheAnimatedCamera) {
    Scene scene = animatedCameraScene();
    ASSERT_EQ(firstAnimatedCamera(scene), 0);
    CameraPath path = resolvePath("scene", scene);
    EXPECT_TRUE(path.loop);
    ASSERT_TRUE(path.period.has_value());
    EXPECT_NEAR(*path.period, 2.0, 1e-6);
    PathEvaluator e(path);
    for (double t : {0.0, 0.25, 0.5, 1.0, 1.3, 1.77, 1.99}) {
        animateScene(scene, float(t));
        Camera expected = cameraFromScene(scene, 0);
        Camera actual = e.at(t).camera();
        EXPECT_LT(glm::distance(expected.eye, actual.eye), 0.02f) << t;
        glm::vec3 fe = glm::normalize(expected.target - expected.eye);
        glm::vec3 fa = glm::normalize(actual.target - actual.eye);
        EXPECT_GT(glm::dot(fe, fa), std::cos(glm::radians(0.5f))) << t;
        EXPECT_NEAR(actual.fovY, 0.8f, 1e-6f);
    }
    EXPECT_EQ(resolvePath("scene:0", scene).keys.size(), path.keys.size());
}

TEST(SceneCameraPath, StillCamerasAndBadIndicesAreBadInput) {
    Scene road = wetRoadScene(); // its driver camera does not move
    EXPECT_EQ(firstAnimatedCamera(road), -1);
    EXPECT_THROW(resolvePath("scene", road), BadInputError);
    EXPECT_THROW(resolvePath("scene:0", road), BadInputError);
    EXPECT_THROW(resolvePath("scene:7", road), BadInputError);
    EXPECT_THROW(resolvePath("scene:x", road), BadInputError);
    EXPECT_EQ(resolvePath("default", road).keys.size(), defaultDrivePath().keys.size());
}

// A still perspective camera 0 and an orthographic camera 1 on a node that an animation moves
// (sideways over 2 s), both looking down -Z at a 1 m quad; "scene:1" must play camera 1's lens.
std::string twoCameraGltf() {
    GltfBuilder b;
    int quad = b.addQuadMesh(
        b.add("materials", {{"emissiveFactor", {0, 1, 0}},
                            {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}}}}));
    b.addRootNode({{"mesh", quad}, {"translation", {-0.5, -0.5, 0}}});
    b.add("cameras", {{"type", "perspective"},
                      {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100.0}}}});
    b.add("cameras",
          {{"type", "orthographic"},
           {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 100.0}}}});
    b.addRootNode({{"name", "still"}, {"camera", 0}, {"translation", {0, 0, 1.5}}});
    int moving = b.addRootNode({{"name", "moving"}, {"camera", 1}, {"translation", {0, 0, 5}}});
    int times = b.addFloats({0.0f, 2.0f}, "SCALAR");
    int moves = b.addFloats({0, 0, 5, 1, 0, 5}, "VEC3");
    b.add("animations",
          {{"samplers", {{{"input", times}, {"output", moves}}}},
           {"channels",
            {{{"sampler", 0}, {"target", {{"node", moving}, {"path", "translation"}}}}}}});
    return b.gltf().dump();
}

TEST(SceneCameraPath, TheCameraASceneSpecPlays) {
    std::string text = twoCameraGltf();
    GltfSource src;
    src.displayName = "two_cameras.gltf";
    src.bytes.assign(text.begin(), text.end());
    Scene scene = importGltf(src);
    EXPECT_EQ(pathSceneCamera("scene", scene), 1); // the first animated one
    EXPECT_EQ(pathSceneCamera("scene:1", scene), 1);
    EXPECT_EQ(pathSceneCamera("scene:0", scene), 0);
    EXPECT_EQ(pathSceneCamera("scene:9", scene), -1);
    EXPECT_EQ(pathSceneCamera("default", scene), -1);
    EXPECT_EQ(pathSceneCamera("path.json", scene), -1);
}

TEST(SceneCameraPath, AnOrthographicSceneCameraPlaysOrthographic) {
    std::string dir = freshDir("scene_camera_ortho");
    std::ofstream(dir + "/two_cameras.gltf") << twoCameraGltf();
    const std::string scene = dir + "/two_cameras.gltf";
    CommandResult still =
        runCliphud("render " + scene + " --camera 1 --size 64x64 --out " + dir + "/still");
    ASSERT_EQ(still.exitCode, 0) << still.err;
    CommandResult played = runCliphud(
        "render " + scene + " --path scene:1 --frames 1 --size 64x64 --out " + dir + "/played");
    ASSERT_EQ(played.exitCode, 0) << played.err;
    Image a = readPng(dir + "/still/frame_00000.png");
    Image b = readPng(dir + "/played/frame_00000.png");
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    // At t = 0 the path stands where camera 1 stands; through camera 0's perspective lens the
    // 1 m quad at 5 m would cover about 15 x 15 pixels instead of half the picture's height.
    auto green = [](const Image& im) {
        int n = 0;
        for (int y = 0; y < im.height; ++y) {
            for (int x = 0; x < im.width; ++x) {
                const std::uint8_t* p = im.at(x, y);
                n += p[1] > 128 && p[0] < 100 ? 1 : 0;
            }
        }
        return n;
    };
    EXPECT_NEAR(green(a), 32 * 32, 100);
    EXPECT_NEAR(green(b), green(a), 40);
}

} // namespace
} // namespace cliphud::test
