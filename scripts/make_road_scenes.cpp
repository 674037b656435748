// Writes the road scenes cliphud ships, as glTF 2.0 anyone can open (Blender, the Khronos
// Sample Viewer, assimp):
//
//   wet_road.gltf  the default scene: a two-lane road at dusk after rain, its traffic on a 20 s
//                  loop, tracked objects in node extras, the driver's camera, the sun
//   dry_road.gltf  the same road dry: rough asphalt and no reflective material, so cliphud
//                  plans no screen-space reflection pass for it
//   road.bin       the geometry and keyframes both share, byte for byte
//   night_road.gltf  the wet road at night: a dark sky, a dim moon instead of the sun, 28
//                  street lamps (spot lights, half of them casting shadows), headlights (spot
//                  lights with shadows) and tail lights (emissive) on the moving vehicles, lit
//                  windows on the blocks, a driven camera ("night drive", the day drive's keys),
//                  bloom asked for in the scene's extras. It uses road.bin as the wet road does
//                  and adds what night brings in night_road.bin.
//
// usage: make_road_scenes DIR   (writes the five files into DIR; the build's
// `make_road_scenes` target, run as README's "Road scenes" says, regenerates assets/scenes/)
//
// The output is a pure function of this source: the road_scenes_reproducible CTest compares a
// fresh run with the checked-in files byte for byte. Every number below is the one the scene
// had when it was built in code (render/scene/default_scene.cpp before the files existed); the
// built-in drive (render/path/default_drive.cpp) is timed against the traffic here.
//
// Beyond what cliphud drew then, the vehicles carry clear-coat paint (KHR_materials_clearcoat)
// and glass (KHR_materials_transmission with KHR_materials_ior) in materials of their own. Each
// keeps the base material the code scene had, so a viewer that ignores those extensions draws
// exactly that scene. The glass stays the dark tint it had: the cabin is an empty box, which
// clear glass would show. It is thin-walled (no KHR_materials_volume): the box stands for a
// hollow cabin, not a solid block of glass.
//
// The sky (the gradient cliphud's built-in environment is made of) is in the glTF scene's
// extras: {"cliphud": {"sky": {"zenith": [r, g, b], "horizon": [r, g, b]}}}, linear RGB.

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Json = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Geometry, as the code scene built it: boxes with outward face normals and horizontal quads.

struct Shape {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint16_t> indices;

    void append(const Shape& other) {
        auto base = std::uint16_t(positions.size());
        positions.insert(positions.end(), other.positions.begin(), other.positions.end());
        normals.insert(normals.end(), other.normals.begin(), other.normals.end());
        for (std::uint16_t i : other.indices) {
            indices.push_back(std::uint16_t(base + i));
        }
    }
};

// An axis-aligned box from lo to hi (24 vertices, 12 triangles), counter-clockwise seen from
// outside as glTF expects.
Shape box(const glm::vec3& lo, const glm::vec3& hi) {
    Shape s;
    auto face = [&](glm::vec3 n, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        auto base = std::uint16_t(s.positions.size());
        for (const glm::vec3& corner : {a, b, c, d}) {
            s.positions.push_back(corner);
            s.normals.push_back(n);
        }
        for (std::uint16_t i : {0, 1, 2, 0, 2, 3}) {
            s.indices.push_back(std::uint16_t(base + i));
        }
    };
    face({1, 0, 0}, {hi.x, lo.y, hi.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z});
    face({-1, 0, 0}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z},
         {lo.x, hi.y, lo.z});
    face({0, 1, 0}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z});
    face({0, -1, 0}, {lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z},
         {lo.x, lo.y, hi.z});
    face({0, 0, 1}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z});
    face({0, 0, -1}, {hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z},
         {hi.x, hi.y, lo.z});
    return s;
}

// A horizontal quad at height y, facing up.
Shape quad(float x0, float z0, float x1, float z1, float y) {
    Shape s;
    s.positions = {{x0, y, z1}, {x1, y, z1}, {x1, y, z0}, {x0, y, z0}};
    s.normals.assign(4, glm::vec3(0, 1, 0));
    s.indices = {0, 1, 2, 0, 2, 3};
    return s;
}

// ---------------------------------------------------------------------------------------------
// The scene, independent of glTF: materials by name, meshes of (material, shape) parts.

enum MaterialId {
    kAsphalt,
    kLanePaint,
    kVerge,
    kRedPaint,
    kBluePaint,
    kWhitePaint,
    kGlass,
    kSteel,
    kLamp,
    kConcrete,
    kHazard,
    kMaterialCount
};

enum class Weather { Wet, Dry };

struct Part {
    int material;
    Shape shape;
};

struct MeshDesc {
    std::string name;
    std::vector<Part> parts; // one glTF primitive each
};

// A float for the JSON: the shortest decimal that reads back as exactly this float, so the file
// says 1.9 where the scene has 1.9f (not 1.899999976158142) and loses nothing.
double number(float f) {
    if (f == 0.0f) {
        return 0.0; // -0.0 too: a sign on nothing only puzzles a reader
    }
    char text[32];
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, double(f));
        if (std::strtof(text, nullptr) == f) {
            break;
        }
    }
    return std::strtod(text, nullptr);
}

Json rgb(double r, double g, double b) {
    return Json::array({r, g, b});
}
Json rgba(double r, double g, double b) {
    return Json::array({r, g, b, 1.0});
}

Json pbr(const Json& colour, double metallic, double roughness) {
    return Json{
        {"baseColorFactor", colour}, {"metallicFactor", metallic}, {"roughnessFactor", roughness}};
}

Json material(const std::string& name, const Json& colour, double metallic, double roughness) {
    return Json{{"name", name}, {"pbrMetallicRoughness", pbr(colour, metallic, roughness)}};
}

// Car paint: the code scene's base coat under a glossy clear coat.
Json carPaint(const std::string& name, const Json& colour) {
    Json m = material(name, colour, 0.0, 0.35);
    m["extensions"]["KHR_materials_clearcoat"] = {{"clearcoatFactor", 1.0},
                                                  {"clearcoatRoughnessFactor", 0.03}};
    return m;
}

std::vector<Json> materials(Weather weather) {
    std::vector<Json> m(kMaterialCount);
    if (weather == Weather::Wet) {
        // Smooth enough (roughness under ssr.roughnessCutoff) that cliphud reflects it.
        m[kAsphalt] = material("wet asphalt", rgba(0.05, 0.05, 0.055), 0.0, 0.12);
    } else {
        m[kAsphalt] = material("dry asphalt", rgba(0.11, 0.11, 0.115), 0.0, 0.85);
    }
    m[kLanePaint] = material("lane paint", rgba(0.8, 0.8, 0.75), 0.0, 0.4);
    m[kVerge] = material("verge", rgba(0.09, 0.14, 0.05), 0.0, 0.9);
    m[kRedPaint] = carPaint("red car paint (clearcoat)", rgba(0.6, 0.05, 0.04));
    m[kBluePaint] = carPaint("blue car paint (clearcoat)", rgba(0.05, 0.15, 0.5));
    m[kWhitePaint] = carPaint("white car paint (clearcoat)", rgba(0.75, 0.75, 0.72));
    m[kGlass] = material("car glass (transmission)", rgba(0.02, 0.02, 0.03), 0.0, 0.05);
    m[kGlass]["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", 1.0}};
    m[kGlass]["extensions"]["KHR_materials_ior"] = {{"ior", 1.5}};
    if (weather == Weather::Dry) {
        // Glass is smooth too; on a dry road the windows are not worth a reflection pass.
        m[kGlass]["extras"] = {{"cliphud", {{"reflective", false}}}};
    }
    m[kSteel] = material("steel", rgba(0.6, 0.6, 0.62), 1.0, 0.4);
    // Emission (8, 6, 3): glTF keeps emissiveFactor in [0, 1], the strength carries the rest.
    m[kLamp] = material("lamp", rgba(1.0, 0.8, 0.5), 0.0, 0.5);
    m[kLamp]["emissiveFactor"] = rgb(1.0, 0.75, 0.375);
    m[kLamp]["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", 8.0}};
    m[kConcrete] = material("concrete", rgba(0.35, 0.33, 0.3), 0.0, 0.8);
    m[kHazard] = material("hazard orange", rgba(0.9, 0.25, 0.02), 0.0, 0.5);
    m[kHazard]["emissiveFactor"] = rgb(0.4, 0.08, 0.0);
    return m;
}

const float kRoadStart = 30.0f;
const float kRoadEnd = -600.0f;

MeshDesc vehicle(const std::string& name, int body, float length) {
    return {name,
            {{body, box({-0.9f, 0.3f, -length * 0.5f}, {0.9f, 1.1f, length * 0.5f})},
             {kGlass, box({-0.8f, 1.1f, -length * 0.25f}, {0.8f, 1.6f, length * 0.2f})}}};
}

MeshDesc laneMarkings() {
    Shape s;
    for (float z = kRoadStart; z > kRoadEnd; z -= 9.0f) { // dashed centre line
        s.append(quad(-0.08f, z - 3.0f, 0.08f, z, 0.005f));
    }
    s.append(quad(-3.85f, kRoadEnd, -3.7f, kRoadStart, 0.005f));
    s.append(quad(3.7f, kRoadEnd, 3.85f, kRoadStart, 0.005f));
    return {"lane markings", {{kLanePaint, s}}};
}

MeshDesc lampPost() {
    Shape steel = box({-0.08f, 0.0f, -0.08f}, {0.08f, 7.0f, 0.08f});
    steel.append(box({-1.6f, 6.9f, -0.1f}, {0.0f, 7.05f, 0.1f}));
    return {"lamp post",
            {{kSteel, steel}, {kLamp, box({-1.6f, 6.75f, -0.25f}, {-0.9f, 6.9f, 0.25f})}}};
}

int blockHeight(int i) {
    return 6 + ((i * 7) % 5) * 3;
}

// ---------------------------------------------------------------------------------------------
// glTF writing: one buffer (road.bin) shared by both files, one buffer view per accessor.

class Writer {
public:
    // Accessors and views go into buffer `buffer`; their indices count on from `accessorBase`
    // and `viewBase`, the entries of the documents they join that come before them.
    explicit Writer(int buffer = 0, std::size_t accessorBase = 0, std::size_t viewBase = 0)
        : mBuffer(buffer), mAccessorBase(accessorBase), mViewBase(viewBase) {}

    Json accessors = Json::array();
    Json bufferViews = Json::array();
    std::vector<std::uint8_t> bin;

    int vec3s(const std::vector<glm::vec3>& v, bool withBounds, int target) {
        glm::vec3 lo(v.front()), hi(v.front());
        for (const glm::vec3& p : v) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        Json a =
            accessor(view(v.data(), v.size() * sizeof(glm::vec3), target), 5126, v.size(), "VEC3");
        if (withBounds) {
            a["min"] = floats(&lo.x, 3);
            a["max"] = floats(&hi.x, 3);
        }
        return add(a);
    }

    int vec4s(const std::vector<glm::vec4>& v) {
        return add(
            accessor(view(v.data(), v.size() * sizeof(glm::vec4), 0), 5126, v.size(), "VEC4"));
    }

    int indices(const std::vector<std::uint16_t>& v) {
        return add(accessor(view(v.data(), v.size() * 2, 34963), 5123, v.size(), "SCALAR"));
    }

    int times(const std::vector<float>& t) {
        Json a = accessor(view(t.data(), t.size() * 4, 0), 5126, t.size(), "SCALAR");
        a["min"] = floats(&t.front(), 1);
        a["max"] = floats(&t.back(), 1);
        return add(a);
    }

private:
    static Json floats(const float* f, int n) {
        Json a = Json::array();
        for (int i = 0; i < n; ++i) {
            a.push_back(number(f[i]));
        }
        return a;
    }

    int view(const void* data, std::size_t bytes, int target) {
        while (bin.size() % 4 != 0) { // every view starts 4-byte aligned, as floats need
            bin.push_back(0);
        }
        Json v{{"buffer", mBuffer}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
        if (target != 0) {
            v["target"] = target;
        }
        const auto* p = static_cast<const std::uint8_t*>(data);
        bin.insert(bin.end(), p, p + bytes); // little-endian hosts only, as glTF's byte order
        bufferViews.push_back(v);
        return int(mViewBase + bufferViews.size()) - 1;
    }

    static Json accessor(int view, int componentType, std::size_t count, const char* type) {
        return Json{{"bufferView", view},
                    {"componentType", componentType},
                    {"count", count},
                    {"type", type}};
    }

    int add(const Json& a) {
        accessors.push_back(a);
        return int(mAccessorBase + accessors.size()) - 1;
    }

    int mBuffer;
    std::size_t mAccessorBase;
    std::size_t mViewBase;
};

Json vec3Json(const glm::vec3& v) {
    return Json::array({number(v.x), number(v.y), number(v.z)});
}

Json quatJson(const glm::quat& q) {
    return Json::array({number(q.x), number(q.y), number(q.z), number(q.w)});
}

Json trackExtras(const char* label, const char* kind, int priority) {
    return {{"cliphud", {{"track", {{"label", label}, {"kind", kind}, {"priority", priority}}}}}};
}

// The scene graph and binary data, the same for both weathers; only the materials differ.
struct Built {
    Json meshes = Json::array();
    Json nodes = Json::array();
    Json animation;
    Json camera;
    Json cameras = Json::array(); // the night road's: the driver's, then the night drive's
    Json light;
    Writer writer;
};

Built build() {
    Built b;
    auto addMesh = [&](const MeshDesc& d) {
        Json primitives = Json::array();
        for (const Part& part : d.parts) {
            Json attributes;
            attributes["POSITION"] = b.writer.vec3s(part.shape.positions, true, 34962);
            attributes["NORMAL"] = b.writer.vec3s(part.shape.normals, false, 34962);
            primitives.push_back({{"attributes", attributes},
                                  {"indices", b.writer.indices(part.shape.indices)},
                                  {"material", part.material}});
        }
        b.meshes.push_back({{"name", d.name}, {"primitives", primitives}});
        return int(b.meshes.size()) - 1;
    };
    auto addNode = [&](const std::string& name, int mesh, const glm::vec3& t) {
        Json n{{"name", name}};
        if (mesh >= 0) {
            n["mesh"] = mesh;
        }
        if (t != glm::vec3(0.0f)) {
            n["translation"] = vec3Json(t);
        }
        b.nodes.push_back(n);
        return int(b.nodes.size()) - 1;
    };
    auto at = [](float x, float z) { return glm::vec3(x, 0.0f, z); };

    addNode("ground",
            addMesh({"ground", {{kVerge, quad(-400.0f, kRoadEnd, 400.0f, kRoadStart, -0.02f)}}}),
            glm::vec3(0.0f));
    addNode("road", addMesh({"road", {{kAsphalt, quad(-4.0f, kRoadEnd, 4.0f, kRoadStart, 0.0f)}}}),
            glm::vec3(0.0f));
    addNode("lane markings", addMesh(laneMarkings()), glm::vec3(0.0f));

    const int carRed =
        addNode("car red", addMesh(vehicle("car red", kRedPaint, 4.4f)), at(1.9f, -22.0f));
    const int carBlue =
        addNode("car blue", addMesh(vehicle("car blue", kBluePaint, 4.2f)), at(-1.9f, -160.0f));
    const int van =
        addNode("van white", addMesh(vehicle("van white", kWhitePaint, 5.5f)), at(1.9f, -75.0f));
    // The oncoming car faces +Z: half a turn about Y.
    b.nodes[std::size_t(carBlue)]["rotation"] = Json::array({0.0, 1.0, 0.0, 0.0});
    b.nodes[std::size_t(carRed)]["extras"] = trackExtras("Car 12", "vehicle", 2);
    b.nodes[std::size_t(carBlue)]["extras"] = trackExtras("Oncoming 7", "vehicle", 1);
    b.nodes[std::size_t(van)]["extras"] = trackExtras("Van 3", "vehicle", 1);

    // The waypoint ahead and the hazard behind the driver: what the HUD's edge arrows are for.
    const int hazard = addNode(
        "hazard cone",
        addMesh({"hazard cone", {{kHazard, box({-0.25f, 0.0f, -0.25f}, {0.25f, 0.7f, 0.25f})}}}),
        at(-1.6f, 24.0f));
    b.nodes[std::size_t(hazard)]["extras"] = trackExtras("Debris", "hazard", 3);
    const int waypoint = addNode("waypoint exit 4", -1, glm::vec3(1.9f, 0.0f, -320.0f));
    b.nodes[std::size_t(waypoint)]["extras"] = trackExtras("Exit 4", "waypoint", 2);

    const int post = addMesh(lampPost());
    for (int i = 0; i < 14; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "lamp post %02d", i + 1);
        addNode(name, post, at(5.5f, 10.0f - 30.0f * float(i)));
    }
    // Ten blocks of five heights: one mesh per height.
    std::vector<int> blockMesh(16, -1);
    for (int i = 0; i < 10; ++i) {
        int h = blockHeight(i);
        if (blockMesh[std::size_t(h) % 16] < 0) {
            char name[32];
            std::snprintf(name, sizeof name, "roadside block %d m", h);
            blockMesh[std::size_t(h) % 16] =
                addMesh({name, {{kConcrete, box({-6.0f, 0.0f, -10.0f}, {6.0f, float(h), 10.0f})}}});
        }
        char name[32];
        std::snprintf(name, sizeof name, "roadside block %02d", i + 1);
        addNode(name, blockMesh[std::size_t(h) % 16],
                at(i % 2 == 0 ? -18.0f : 20.0f, -20.0f - 55.0f * float(i)));
    }

    // The driver's seat, looking down the right lane.
    const glm::vec3 eye{1.9f, 1.5f, 6.0f};
    const glm::mat4 seat = glm::inverse(glm::lookAt(eye, glm::vec3(0.8f, 0.6f, -60.0f), {0, 1, 0}));
    b.camera = {
        {"name", "driver"},
        {"type", "perspective"},
        {"perspective", {{"yfov", number(glm::radians(55.0f))}, {"znear", 0.1}, {"zfar", 1000.0}}}};
    Json cam{{"name", "driver camera"},
             {"camera", 0},
             {"rotation", quatJson(glm::normalize(glm::quat_cast(glm::mat3(seat))))},
             {"translation", vec3Json(eye)}};
    b.nodes.push_back(cam);
    b.cameras.push_back(b.camera);

    // A low sun ahead and to the right; its light travels along -Z of its node.
    const glm::vec3 sunTravels = glm::normalize(glm::vec3(0.25f, -0.35f, 1.0f));
    b.light = {{"name", "sun"},
               {"type", "directional"},
               {"color", rgb(1.0, 0.78, 0.55)},
               {"intensity", 3.0}};
    b.nodes.push_back(
        {{"name", "sun"},
         {"rotation", quatJson(glm::normalize(glm::quat(glm::vec3(0, 0, -1), sunTravels)))},
         {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});

    // Traffic on a 20 s loop: the red car pulls away (12 m/s), the oncoming car passes the
    // driver and ends behind (11 m/s), the van creeps (2 m/s).
    const int keys = b.writer.times({0.0f, 20.0f});
    Json samplers = Json::array();
    Json channels = Json::array();
    auto drive = [&](int node, glm::vec3 from, glm::vec3 to) {
        samplers.push_back({{"input", keys},
                            {"interpolation", "LINEAR"},
                            {"output", b.writer.vec3s({from, to}, false, 0)}});
        channels.push_back({{"sampler", int(samplers.size()) - 1},
                            {"target", {{"node", node}, {"path", "translation"}}}});
    };
    drive(carRed, at(1.9f, -22.0f), at(1.9f, -262.0f));
    drive(carBlue, at(-1.9f, -160.0f), at(-1.9f, 60.0f));
    drive(van, at(1.9f, -75.0f), at(1.9f, -115.0f));
    b.animation = {{"name", "traffic"}, {"channels", channels}, {"samplers", samplers}};
    return b;
}

// ---------------------------------------------------------------------------------------------
// The road at night: the wet road's graph and road.bin as they are, with what night adds in
// night_road.bin (buffer 1): lamp heads and spot lights on both sides of the road, headlights
// and tail lights on the moving vehicles, lit windows on the blocks, the driven camera.

enum NightMaterialId {
    kTailLight = kMaterialCount,
    kHeadLamp,
    kWindowWarm,
    kWindowCool,
    kNightMaterialCount
};

Json emissive(const std::string& name, const Json& colour, const Json& emission, double strength) {
    Json m = material(name, colour, 0.0, 0.5);
    m["emissiveFactor"] = emission;
    m["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", strength}};
    return m;
}

std::vector<Json> nightMaterials() {
    std::vector<Json> m = materials(Weather::Wet);
    // The lamp heads are what lights the street: far brighter than at dusk, for the bloom.
    m[kLamp]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = 60.0;
    // Wet grass by night: darker than the day's verge, so the lamp pools on it do not outshine
    // the road's.
    m[kVerge]["pbrMetallicRoughness"]["baseColorFactor"] = rgba(0.04, 0.06, 0.03);
    m.push_back(emissive("tail light", rgba(0.5, 0.02, 0.02), rgb(1.0, 0.03, 0.02), 30.0));
    m.push_back(emissive("head lamp", rgba(0.9, 0.9, 0.9), rgb(1.0, 0.95, 0.85), 15.0));
    m.push_back(emissive("lit window (warm)", rgba(0.3, 0.25, 0.2), rgb(1.0, 0.72, 0.38), 4.0));
    m.push_back(emissive("lit window (cool)", rgba(0.2, 0.22, 0.25), rgb(0.6, 0.72, 1.0), 2.5));
    return m;
}

// A vertical quad in the plane x = x0 from (z0, y0) to (z1, y1), facing +X or -X.
Shape wallQuad(float x0, float z0, float y0, float z1, float y1, bool facingPlusX) {
    Shape s;
    const glm::vec3 n(facingPlusX ? 1.0f : -1.0f, 0.0f, 0.0f);
    if (facingPlusX) {
        s.positions = {{x0, y0, z1}, {x0, y0, z0}, {x0, y1, z0}, {x0, y1, z1}};
    } else {
        s.positions = {{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}};
    }
    s.normals.assign(4, n);
    s.indices = {0, 1, 2, 0, 2, 3};
    return s;
}

// Whether window (block, floor, column) is lit, and warm or cool: a fixed hash, so the file is
// the same on every run.
int windowLight(int block, int floor, int column) {
    std::uint32_t h = std::uint32_t(block * 73856093) ^ std::uint32_t(floor * 19349663) ^
                      std::uint32_t(column * 83492791);
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    const std::uint32_t v = h % 100u;
    return v < 40u ? 1 : v < 52u ? 2 : 0; // 0: dark, 1: warm, 2: cool
}

struct NightVehicle {
    const char* name;
    float length;
};
const NightVehicle kNightVehicles[] = {{"car red", 4.4f}, {"van white", 5.5f}, {"car blue", 4.2f}};

struct Night {
    Built day; // the wet road's graph, with children added to its vehicles and lamp posts
    Json meshes = Json::array();
    Json nodes = Json::array();
    Json lights = Json::array();
    Json driveAnimation;
    Writer writer;
    std::vector<bool> isChild;
};

Json spotLight(const std::string& name, const Json& colour, double intensity, double range,
               double inner, double outer, bool castShadows) {
    Json l{{"name", name},    {"type", "spot"},
           {"color", colour}, {"intensity", intensity},
           {"range", range},  {"spot", {{"innerConeAngle", inner}, {"outerConeAngle", outer}}}};
    if (castShadows) {
        l["extras"] = {{"cliphud", {{"castShadows", true}}}};
    }
    return l;
}

Night buildNight() {
    Night night{build(), Json::array(), Json::array(), Json::array(), Json(), Writer(), {}};
    Built& day = night.day;
    night.writer = Writer(1, day.writer.accessors.size(), day.writer.bufferViews.size());
    const std::size_t meshBase = day.meshes.size();
    const std::size_t nodeBase = day.nodes.size();

    auto addMesh = [&](const MeshDesc& d) {
        Json primitives = Json::array();
        for (const Part& part : d.parts) {
            Json attributes;
            attributes["POSITION"] = night.writer.vec3s(part.shape.positions, true, 34962);
            attributes["NORMAL"] = night.writer.vec3s(part.shape.normals, false, 34962);
            primitives.push_back({{"attributes", attributes},
                                  {"indices", night.writer.indices(part.shape.indices)},
                                  {"material", part.material}});
        }
        night.meshes.push_back({{"name", d.name}, {"primitives", primitives}});
        return int(meshBase + night.meshes.size()) - 1;
    };
    auto nodeAt = [&](int index) -> Json& {
        return std::size_t(index) < nodeBase ? day.nodes[std::size_t(index)]
                                             : night.nodes[std::size_t(index) - nodeBase];
    };
    auto addNode = [&](Json n, int parent) {
        night.nodes.push_back(std::move(n));
        const int index = int(nodeBase + night.nodes.size()) - 1;
        if (parent >= 0) {
            nodeAt(parent)["children"].push_back(index);
        }
        return index;
    };
    auto dayNode = [&](const std::string& name) {
        for (std::size_t i = 0; i < day.nodes.size(); ++i) {
            if (day.nodes[i]["name"] == name) {
                return int(i);
            }
        }
        std::cerr << "make_road_scenes: no node '" << name << "'\n";
        std::exit(1);
    };
    auto lightNode = [&](const std::string& name, const glm::vec3& t, const glm::quat& r,
                         int parent, Json light) {
        night.lights.push_back(std::move(light));
        Json n{{"name", name}, {"translation", vec3Json(t)}, {"rotation", quatJson(r)}};
        n["extensions"]["KHR_lights_punctual"] = {{"light", int(night.lights.size()) - 1}};
        return addNode(n, parent);
    };

    // The sun becomes a dim, cold moon, high behind on the left (light 0: the day's sun node).
    const glm::vec3 moonTravels = glm::normalize(glm::vec3(0.4f, -0.8f, -0.45f));
    day.nodes[std::size_t(dayNode("sun"))]["name"] = "moon";
    day.nodes[std::size_t(dayNode("moon"))]["rotation"] =
        quatJson(glm::normalize(glm::quat(glm::vec3(0, 0, -1), moonTravels)));
    night.lights.push_back({{"name", "moonlight"},
                            {"type", "directional"},
                            {"color", rgb(0.55, 0.65, 1.0)},
                            {"intensity", 0.08}});

    // Every moving vehicle: head lamps and two headlights (pointing ahead and 4 degrees down,
    // casting shadows) at its front, tail lights at its back; children, so they move with it.
    const int headLamps =
        addMesh({"head lamps", {{kHeadLamp, [] {
                                     Shape s = box({-0.8f, 0.62f, -0.03f}, {-0.45f, 0.78f, 0.03f});
                                     s.append(box({0.45f, 0.62f, -0.03f}, {0.8f, 0.78f, 0.03f}));
                                     return s;
                                 }()}}});
    const int tailLights =
        addMesh({"tail lights", {{kTailLight, [] {
                                      Shape s = box({-0.85f, 0.8f, -0.03f}, {-0.5f, 0.95f, 0.03f});
                                      s.append(box({0.5f, 0.8f, -0.03f}, {0.85f, 0.95f, 0.03f}));
                                      return s;
                                  }()}}});
    const glm::quat ahead = glm::angleAxis(glm::radians(-4.0f), glm::vec3(1, 0, 0));
    for (const NightVehicle& v : kNightVehicles) {
        const int vehicle = dayNode(v.name);
        const std::string name = v.name;
        const int front = addNode({{"name", name + " head lamps"},
                                   {"mesh", headLamps},
                                   {"translation", vec3Json({0.0f, 0.0f, -v.length * 0.5f})}},
                                  vehicle);
        addNode({{"name", name + " tail lights"},
                 {"mesh", tailLights},
                 {"translation", vec3Json({0.0f, 0.0f, v.length * 0.5f})}},
                vehicle);
        for (float side : {-1.0f, 1.0f}) {
            const std::string which = side < 0.0f ? " left" : " right";
            lightNode(name + which + " headlight", {side * 0.62f, 0.7f, -0.05f}, ahead, front,
                      spotLight(name + which + " headlight", rgb(1.0, 0.93, 0.8), 1000.0, 60.0, 0.2,
                                0.45, true));
        }
    }

    // Street lamps: the wet road's 14 posts on the right (x = 5.5, every 30 m from z = 10), and
    // 14 more on the left half-way between them; each head a warm spot light pointing down.
    // Every other one casts shadows. Nearest the start come first, as a renderer that draws
    // only the first lights of a file should see the ones the drive passes first.
    const int post = day.nodes[std::size_t(dayNode("lamp post 01"))]["mesh"];
    // Down and 20 degrees toward the road (the post's -X, on either side), so the pool of light
    // lies on the asphalt rather than the verge.
    const glm::quat down(glm::vec3(0, 0, -1),
                         glm::normalize(glm::vec3(-std::sin(glm::radians(20.0f)),
                                                  -std::cos(glm::radians(20.0f)), 0.0f)));
    for (int i = 0; i < 14; ++i) {
        for (int side = 0; side < 2; ++side) {
            char name[32];
            int parent = -1;
            if (side == 0) {
                std::snprintf(name, sizeof name, "lamp post %02d", i + 1);
                parent = dayNode(name);
            } else {
                std::snprintf(name, sizeof name, "lamp post %02d", 15 + i);
                parent =
                    addNode({{"name", name},
                             {"mesh", post},
                             {"translation", vec3Json({-5.5f, 0.0f, -5.0f - 30.0f * float(i)})},
                             {"rotation", Json::array({0.0, 1.0, 0.0, 0.0})}},
                            -1);
            }
            const int lamp = side == 0 ? i + 1 : 15 + i;
            char lightName[32];
            std::snprintf(lightName, sizeof lightName, "street lamp %02d", lamp);
            lightNode(lightName, {-1.25f, 6.7f, 0.0f}, down, parent,
                      spotLight(lightName, rgb(1.0, 0.72, 0.4), 700.0, 16.0, 0.4, 0.9,
                                (i + side) % 2 == 0));
        }
    }

    // Lit windows on each block's face toward the road: 3 m floors, 2.8 m bays, a few lit.
    for (int i = 0; i < 10; ++i) {
        const int h = blockHeight(i);
        const bool left = i % 2 == 0; // its road-facing wall is its +X side
        const float x = left ? 6.02f : -6.02f;
        Shape warm;
        Shape cool;
        for (int floor = 0; floor < h / 3; ++floor) {
            for (int column = 0; column < 7; ++column) {
                const int light = windowLight(i, floor, column);
                if (light == 0) {
                    continue;
                }
                const float z = -8.4f + 2.8f * float(column);
                const float y = 3.0f * float(floor) + 1.0f;
                (light == 1 ? warm : cool)
                    .append(wallQuad(x, z - 0.6f, y, z + 0.6f, y + 1.4f, left));
            }
        }
        MeshDesc windows;
        char name[40];
        std::snprintf(name, sizeof name, "roadside block %02d windows", i + 1);
        windows.name = name;
        if (!warm.positions.empty()) {
            windows.parts.push_back({kWindowWarm, warm});
        }
        if (!cool.positions.empty()) {
            windows.parts.push_back({kWindowCool, cool});
        }
        std::snprintf(name, sizeof name, "roadside block %02d", i + 1);
        const int block = dayNode(name);
        addNode({{"name", windows.name}, {"mesh", addMesh(windows)}}, block);
    }

    // The night drive: a camera moved along the built-in day drive's keys (default_drive.cpp),
    // timed against the same traffic, on the same 20 s loop.
    struct Key {
        float t;
        glm::vec3 eye;
        glm::vec3 target;
    };
    const Key keys[] = {
        {0.0f, {1.9f, 1.5f, 6.0f}, {1.6f, 1.0f, -60.0f}},
        {4.0f, {1.9f, 1.5f, -34.0f}, {1.6f, 1.0f, -100.0f}},
        {8.0f, {1.9f, 1.5f, -74.0f}, {1.0f, 1.0f, -140.0f}},
        {9.5f, {-1.9f, 1.5f, -89.0f}, {-1.6f, 1.0f, -150.0f}},
        {10.8f, {-1.9f, 1.5f, -102.0f}, {0.0f, 1.0f, -170.0f}},
        {12.0f, {1.9f, 1.5f, -114.0f}, {1.9f, 1.0f, -180.0f}},
        {14.0f, {1.9f, 6.0f, -130.0f}, {1.9f, 0.0f, -190.0f}},
        {17.0f, {0.0f, 14.0f, -60.0f}, {0.0f, 0.0f, -130.0f}},
        {19.0f, {1.9f, 4.0f, 14.0f}, {1.6f, 0.5f, -50.0f}},
        {20.0f, {1.9f, 1.5f, 6.0f}, {1.6f, 1.0f, -60.0f}},
    };
    std::vector<float> times;
    std::vector<glm::vec3> eyes;
    std::vector<glm::vec4> turns;
    glm::quat previous(1.0f, 0.0f, 0.0f, 0.0f);
    for (const Key& k : keys) {
        glm::quat q = glm::normalize(
            glm::quat_cast(glm::mat3(glm::inverse(glm::lookAt(k.eye, k.target, {0, 1, 0})))));
        if (glm::dot(q, previous) < 0.0f) {
            q = -q; // the short way round, as the slerp between keys goes
        }
        previous = q;
        times.push_back(k.t);
        eyes.push_back(k.eye);
        turns.emplace_back(q.x, q.y, q.z, q.w);
    }
    day.cameras.push_back({{"name", "night drive"},
                           {"type", "perspective"},
                           {"perspective", day.camera["perspective"]}});
    const int driveCamera =
        addNode({{"name", "night drive camera"},
                 {"camera", 1},
                 {"translation", vec3Json(eyes.front())},
                 {"rotation", Json::array({turns[0].x, turns[0].y, turns[0].z, turns[0].w})}},
                -1);
    const int input = night.writer.times(times);
    const int translations = night.writer.vec3s(eyes, false, 0);
    const int rotations = night.writer.vec4s(turns);
    night.driveAnimation = {
        {"name", "night drive"},
        {"channels",
         Json::array(
             {{{"sampler", 0}, {"target", {{"node", driveCamera}, {"path", "translation"}}}},
              {{"sampler", 1}, {"target", {{"node", driveCamera}, {"path", "rotation"}}}}})},
        {"samplers",
         Json::array({{{"input", input}, {"interpolation", "LINEAR"}, {"output", translations}},
                      {{"input", input}, {"interpolation", "LINEAR"}, {"output", rotations}}})}};

    const std::size_t total = nodeBase + night.nodes.size();
    night.isChild.assign(total, false);
    for (std::size_t i = 0; i < total; ++i) {
        const Json& n = i < nodeBase ? day.nodes[i] : night.nodes[i - nodeBase];
        if (n.contains("children")) {
            for (const Json& c : n["children"]) {
                night.isChild[c.get<std::size_t>()] = true;
            }
        }
    }
    return night;
}

Json nightDocument(const Night& night) {
    const Built& day = night.day;
    Json doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", "cliphud scripts/make_road_scenes.cpp"}};
    doc["extensionsUsed"] = Json::array({"KHR_lights_punctual", "KHR_materials_clearcoat",
                                         "KHR_materials_emissive_strength", "KHR_materials_ior",
                                         "KHR_materials_transmission"});
    doc["scene"] = 0;
    Json roots = Json::array();
    for (std::size_t i = 0; i < night.isChild.size(); ++i) {
        if (!night.isChild[i]) {
            roots.push_back(i);
        }
    }
    // A moonless blue-black sky with a faint glow of the town at the horizon; bloom on.
    doc["scenes"] = Json::array(
        {{{"name", "night road"},
          {"nodes", roots},
          {"extras",
           {{"cliphud",
             {{"sky", {{"zenith", rgb(0.002, 0.003, 0.008)}, {"horizon", rgb(0.02, 0.016, 0.014)}}},
              {"bloom", true}}}}}}});
    Json nodes = day.nodes;
    for (const Json& n : night.nodes) {
        nodes.push_back(n);
    }
    doc["nodes"] = nodes;
    doc["cameras"] = day.cameras;
    Json meshes = day.meshes;
    for (const Json& m : night.meshes) {
        meshes.push_back(m);
    }
    doc["meshes"] = meshes;
    doc["materials"] = nightMaterials();
    doc["animations"] = Json::array({day.animation, night.driveAnimation});
    Json accessors = day.writer.accessors;
    for (const Json& a : night.writer.accessors) {
        accessors.push_back(a);
    }
    doc["accessors"] = accessors;
    Json views = day.writer.bufferViews;
    for (const Json& v : night.writer.bufferViews) {
        views.push_back(v);
    }
    doc["bufferViews"] = views;
    doc["buffers"] =
        Json::array({{{"uri", "road.bin"}, {"byteLength", day.writer.bin.size()}},
                     {{"uri", "night_road.bin"}, {"byteLength", night.writer.bin.size()}}});
    doc["extensions"] = {{"KHR_lights_punctual", {{"lights", night.lights}}}};
    return doc;
}

Json document(const Built& b, Weather weather) {
    const bool wet = weather == Weather::Wet;
    Json doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", "cliphud scripts/make_road_scenes.cpp"}};
    doc["extensionsUsed"] = Json::array({"KHR_lights_punctual", "KHR_materials_clearcoat",
                                         "KHR_materials_emissive_strength", "KHR_materials_ior",
                                         "KHR_materials_transmission"});
    doc["scene"] = 0;
    Json roots = Json::array();
    for (std::size_t i = 0; i < b.nodes.size(); ++i) {
        roots.push_back(i);
    }
    doc["scenes"] = Json::array(
        {{{"name", wet ? "wet road" : "dry road"},
          {"nodes", roots},
          {"extras",
           {{"cliphud",
             {{"sky", {{"zenith", rgb(0.07, 0.13, 0.34)}, {"horizon", rgb(0.6, 0.4, 0.28)}}}}}}}}});
    doc["nodes"] = b.nodes;
    doc["cameras"] = Json::array({b.camera});
    doc["meshes"] = b.meshes;
    doc["materials"] = materials(weather);
    doc["animations"] = Json::array({b.animation});
    doc["accessors"] = b.writer.accessors;
    doc["bufferViews"] = b.writer.bufferViews;
    doc["buffers"] = Json::array({{{"uri", "road.bin"}, {"byteLength", b.writer.bin.size()}}});
    doc["extensions"] = {{"KHR_lights_punctual", {{"lights", Json::array({b.light})}}}};
    return doc;
}

// Objects indented one key a line, arrays of numbers or strings on one line: the file reads
// and diffs well, and nlohmann's number format (shortest that reads back) keeps it exact.
void print(std::string& out, const Json& j, int depth) {
    const std::string indent(std::size_t(depth) * 2, ' ');
    const std::string inner(std::size_t(depth + 1) * 2, ' ');
    if (j.is_object()) {
        if (j.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        bool first = true;
        for (const auto& item : j.items()) {
            out += first ? "" : ",\n";
            first = false;
            out += inner + Json(item.key()).dump() + ": ";
            print(out, item.value(), depth + 1);
        }
        out += "\n" + indent + "}";
    } else if (j.is_array()) {
        bool flat = true;
        for (const Json& e : j) {
            flat = flat && e.is_primitive();
        }
        if (flat) {
            out += "[";
            for (std::size_t i = 0; i < j.size(); ++i) {
                out += (i ? ", " : "") + j[i].dump();
            }
            out += "]";
            return;
        }
        out += "[\n";
        for (std::size_t i = 0; i < j.size(); ++i) {
            out += (i ? ",\n" : "") + inner;
            print(out, j[i], depth + 1);
        }
        out += "\n" + indent + "]";
    } else {
        out += j.dump();
    }
}

bool writeFile(const std::string& path, const void* data, std::size_t size) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(static_cast<const char*>(data), std::streamsize(size));
    f.close();
    if (!f) {
        std::cerr << "make_road_scenes: cannot write " << path << "\n";
        return false;
    }
    return true;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2 || argv[1][0] == '-') {
        std::cerr << "usage: make_road_scenes DIR  (writes wet_road.gltf, dry_road.gltf, "
                     "night_road.gltf, road.bin and night_road.bin into DIR)\n";
        return 2;
    }
    const std::string dir = argv[1];
    const Built b = build();
    bool ok = writeFile(dir + "/road.bin", b.writer.bin.data(), b.writer.bin.size());
    for (Weather w : {Weather::Wet, Weather::Dry}) {
        std::string text;
        print(text, document(b, w), 0);
        text += "\n";
        ok = writeFile(dir + (w == Weather::Wet ? "/wet_road.gltf" : "/dry_road.gltf"), text.data(),
                       text.size()) &&
             ok;
    }
    const Night night = buildNight();
    ok = writeFile(dir + "/night_road.bin", night.writer.bin.data(), night.writer.bin.size()) && ok;
    std::string text;
    print(text, nightDocument(night), 0);
    text += "\n";
    ok = writeFile(dir + "/night_road.gltf", text.data(), text.size()) && ok;
    return ok ? 0 : 1;
}
