// Broken input files end to end: cliphud says what is wrong in its own words, on one line that
// names the file and, where one is known, the position (line and column, or byte offset); the
// wording of the JSON parser or the glTF loader inside it never reaches the user.

#include "tests/support/gltf_samples.h"
#include "tests/support/run_command.h"

#include <gtest/gtest.h>

#include <fstream>

namespace cliphud::test {
namespace {

const std::string kNoDisplay = "env -u DISPLAY -u WAYLAND_DISPLAY";

void write(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// Runs cliphud on a bad input and returns its one line of stderr without "cliphud: error: ".
std::string errorLine(const std::string& args) {
    CommandResult r = runCliphud(args, kNoDisplay);
    EXPECT_EQ(r.exitCode, 3) << args << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected: " << r.err;
    for (const char* library : {"json.exception", "parse error", "syntax error", "last read",
                                "JSON string too short", "Invalid magic", "literal"}) {
        EXPECT_EQ(r.err.find(library), std::string::npos) << library << " in " << r.err;
    }
    const std::string prefix = "cliphud: error: ";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    std::string line = r.err.substr(std::min(prefix.size(), r.err.size()));
    while (!line.empty() && line.back() == '\n') {
        line.pop_back();
    }
    return line;
}

std::string bytesOf(const std::vector<unsigned char>& b) {
    return std::string(b.begin(), b.end());
}

TEST(BadFileMessages, PathFiles) {
    std::string dir = freshDir("bad_path_files");
    std::string render = "render --frames 1 --size 32x18 --out " + dir + "/o --path ";
    write(dir + "/empty.json", "");
    EXPECT_EQ(errorLine(render + dir + "/empty.json"),
              dir + "/empty.json: not valid JSON: the file is empty");
    write(dir + "/cut.json", "{\n  \"keys\": [\n    {\"t\": 0, \"eye\": [0, 1");
    EXPECT_EQ(errorLine(render + dir + "/cut.json"),
              dir + "/cut.json: not valid JSON at line 3, column 26: the file ends before the "
                    "JSON is complete");
    write(dir + "/route.json", "{\n  \"keys\": [\n    {\"t\": 0 \"eye\": [0, 1, 5]}\n  ]\n}\n");
    EXPECT_EQ(errorLine(render + dir + "/route.json"),
              dir + "/route.json: not valid JSON at line 3, column 13: expected ',' or '}' after "
                    "an object member, found a string");
}

TEST(BadFileMessages, TracksFiles) {
    std::string dir = freshDir("bad_tracks_files");
    std::string render = "render --frames 1 --size 32x18 --out " + dir + "/o --tracks ";
    write(dir + "/empty.json", "  \n");
    EXPECT_EQ(errorLine(render + dir + "/empty.json"),
              dir + "/empty.json: not valid JSON: the file holds only spaces");
    write(dir + "/cut.json", "{\"objects\": [");
    EXPECT_EQ(errorLine(render + dir + "/cut.json"),
              dir + "/cut.json: not valid JSON at line 1, column 14: the file ends before the "
                    "JSON is complete");
    write(dir + "/cars.json", "{\"objects\": [\n  {\"id\": \"a\",}\n]}");
    EXPECT_EQ(errorLine(render + dir + "/cars.json"),
              dir + "/cars.json: not valid JSON at line 2, column 14: expected a member name in "
                    "double quotes, found '}' (JSON allows no ',' before '}')");
}

TEST(BadFileMessages, GltfFiles) {
    std::string dir = freshDir("bad_gltf_files");
    write(dir + "/empty.gltf", "");
    EXPECT_EQ(errorLine("info " + dir + "/empty.gltf"), dir + "/empty.gltf: file is empty");
    write(dir + "/tiny.gltf", "{}");
    EXPECT_EQ(errorLine("info " + dir + "/tiny.gltf"),
              dir + "/tiny.gltf: not a glTF file: under 4 bytes, too short for glTF JSON");
    write(dir + "/cut.gltf", "{\"asset\": {\"version\": \"2.0\"");
    EXPECT_EQ(errorLine("info " + dir + "/cut.gltf"),
              dir + "/cut.gltf: not valid JSON at line 1, column 28: the file ends before the "
                    "JSON is complete");
    write(dir + "/car.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [}\n}");
    EXPECT_EQ(errorLine("info " + dir + "/car.gltf"),
              dir + "/car.gltf: not valid JSON at line 3, column 13: expected a value (an "
                    "object, array, string, number, true, false or null)");
}

TEST(BadFileMessages, GlbFiles) {
    std::string dir = freshDir("bad_glb_files");
    const std::string json = R"({"asset": {"version": "2.0"}})";
    std::string good = bytesOf(makeGlb(json, {}));

    std::string magic = good;
    magic.replace(0, 4, "glTX");
    write(dir + "/magic.glb", magic);
    EXPECT_EQ(errorLine("info " + dir + "/magic.glb"),
              dir + "/magic.glb: not a GLB file: the first 4 bytes are not 'glTF'");

    std::string version = good;
    version[4] = 1;
    write(dir + "/v1.glb", version);
    EXPECT_EQ(errorLine("info " + dir + "/v1.glb"),
              dir + "/v1.glb: GLB header at byte offset 4: version 1; only glTF 2.0 is supported");

    std::string chunk = bytesOf(makeGlb(R"({"asset": {"version": "2.0"},})", {}));
    write(dir + "/chunk.glb", chunk);
    EXPECT_EQ(errorLine("info " + dir + "/chunk.glb"),
              dir + "/chunk.glb: GLB JSON chunk: not valid JSON at byte offset 49: expected a "
                    "member name in double quotes");
}

} // namespace
} // namespace cliphud::test
