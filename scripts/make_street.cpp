// Writes a street of the size simulator users have, as one binary glTF file (.glb) anyone can
// open: a straight boulevard of LENGTH metres, eight lanes of queued traffic (VEHICLES cars),
// blocks of buildings with windows on both sides (BUILDINGS), street lamps on both pavements
// (LAMPS spot and point lights with KHR_lights_punctual ranges), a low sun, a wet road
// (roughness 0.12: cliphud plans its screen-space reflection), a driver's camera animated down
// the road (`--path scene`) and a few tracked cars in node extras. The defaults, one kilometre,
// 400 buildings, 2,000 vehicles and 1,000 lamps, make about 2.6 million triangles in a file of
// a few megabytes: the cars, buildings and lamp posts are instanced (EXT_mesh_gpu_instancing),
// so the file holds each shape once, and the cars and buildings have two coarser levels of
// detail each (MSFT_lod, with MSFT_screencoverage thresholds). The triangle count printed is
// the finest levels'.
//
// usage: make_street [--length M] [--buildings N] [--vehicles N] [--lamps N] OUT.glb
//
// The output is a pure function of the arguments (no randomness that is not seeded here).

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

using Json = nlohmann::ordered_json;

struct Shape {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<std::uint32_t> indices;

    void quad(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
              const glm::vec3& n) {
        const auto base = std::uint32_t(positions.size());
        for (const glm::vec3& p : {a, b, c, d}) {
            positions.push_back(p);
            normals.push_back(n);
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) {
            indices.push_back(base + i);
        }
    }
    // An axis-aligned box, faces counter-clockwise seen from outside.
    void box(const glm::vec3& lo, const glm::vec3& hi) {
        const glm::vec3 l = lo, h = hi;
        quad({h.x, l.y, l.z}, {h.x, h.y, l.z}, {h.x, h.y, h.z}, {h.x, l.y, h.z}, {1, 0, 0});
        quad({l.x, l.y, h.z}, {l.x, h.y, h.z}, {l.x, h.y, l.z}, {l.x, l.y, l.z}, {-1, 0, 0});
        quad({l.x, h.y, l.z}, {l.x, h.y, h.z}, {h.x, h.y, h.z}, {h.x, h.y, l.z}, {0, 1, 0});
        quad({l.x, l.y, h.z}, {l.x, l.y, l.z}, {h.x, l.y, l.z}, {h.x, l.y, h.z}, {0, -1, 0});
        quad({h.x, l.y, h.z}, {h.x, h.y, h.z}, {l.x, h.y, h.z}, {l.x, l.y, h.z}, {0, 0, 1});
        quad({l.x, l.y, l.z}, {l.x, h.y, l.z}, {h.x, h.y, l.z}, {h.x, l.y, l.z}, {0, 0, -1});
    }
    // A cylinder along x (a wheel) of `segments` sides, capped.
    void wheel(const glm::vec3& centre, float radius, float width, int segments) {
        const float x0 = centre.x - width * 0.5f, x1 = centre.x + width * 0.5f;
        for (int s = 0; s < segments; ++s) {
            const float a0 = glm::two_pi<float>() * float(s) / float(segments);
            const float a1 = glm::two_pi<float>() * float(s + 1) / float(segments);
            const glm::vec3 d0{0.0f, std::cos(a0), std::sin(a0)};
            const glm::vec3 d1{0.0f, std::cos(a1), std::sin(a1)};
            const glm::vec3 p0 = centre + d0 * radius, p1 = centre + d1 * radius;
            const glm::vec3 n = glm::normalize(d0 + d1);
            quad({x0, p0.y, p0.z}, {x0, p1.y, p1.z}, {x1, p1.y, p1.z}, {x1, p0.y, p0.z}, n);
            for (const float x : {x0, x1}) {
                const glm::vec3 axis{x == x0 ? -1.0f : 1.0f, 0.0f, 0.0f};
                const auto base = std::uint32_t(positions.size());
                for (const glm::vec3& p : {glm::vec3(x, centre.y, centre.z),
                                           glm::vec3(x, p0.y, p0.z), glm::vec3(x, p1.y, p1.z)}) {
                    positions.push_back(p);
                    normals.push_back(axis);
                }
                const bool flip = x == x1;
                indices.insert(indices.end(),
                               {base, flip ? base + 1 : base + 2, flip ? base + 2 : base + 1});
            }
        }
    }
};

// One primitive per material of a mesh.
struct MeshDesc {
    std::string name;
    std::vector<std::pair<Shape, int>> parts; // shape, material
};

// The binary chunk: one buffer view per accessor, 4-byte aligned.
struct Writer {
    std::vector<std::uint8_t> bin;
    Json views = Json::array();
    Json accessors = Json::array();

    int add(const void* data, std::size_t bytes, int componentType, std::size_t count,
            const char* type, int target, const Json& min = {}, const Json& max = {}) {
        while (bin.size() % 4 != 0) {
            bin.push_back(0);
        }
        Json view{{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
        if (target != 0) {
            view["target"] = target;
        }
        const auto* p = static_cast<const std::uint8_t*>(data);
        bin.insert(bin.end(), p, p + bytes);
        views.push_back(view);
        Json accessor{{"bufferView", int(views.size()) - 1},
                      {"componentType", componentType},
                      {"count", count},
                      {"type", type}};
        if (!min.is_null()) {
            accessor["min"] = min;
            accessor["max"] = max;
        }
        accessors.push_back(accessor);
        return int(accessors.size()) - 1;
    }
    int vec3s(const std::vector<glm::vec3>& v, bool bounds, int target = 34962) {
        Json min, max;
        if (bounds && !v.empty()) {
            glm::vec3 lo = v[0], hi = v[0];
            for (const glm::vec3& p : v) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            min = {lo.x, lo.y, lo.z};
            max = {hi.x, hi.y, hi.z};
        }
        return add(v.data(), v.size() * sizeof(glm::vec3), 5126, v.size(), "VEC3", target, min,
                   max);
    }
};

Json material(const std::string& name, const glm::vec3& colour, float metallic, float roughness,
              const glm::vec3& emissive = glm::vec3(0.0f), float strength = 1.0f) {
    Json m{{"name", name},
           {"pbrMetallicRoughness",
            {{"baseColorFactor", {colour.r, colour.g, colour.b, 1.0}},
             {"metallicFactor", metallic},
             {"roughnessFactor", roughness}}}};
    if (emissive != glm::vec3(0.0f)) {
        m["emissiveFactor"] = {emissive.r, emissive.g, emissive.b};
        if (strength != 1.0f) {
            m["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", strength}};
        }
    }
    return m;
}

enum Materials {
    kAsphalt,
    kPaint,
    kPavement,
    kFacadeA,
    kFacadeB,
    kFacadeC,
    kWindow,
    kCarRed,
    kCarBlue,
    kCarWhite,
    kCarGrey,
    kTyre,
    kPole,
    kLampHead,
};

// A building of w x h x d metres (x across, z along the road) with a grid of lit windows on its
// four walls, each pane just proud of the wall with a sill under it, so the facade has depth.
// Coarser levels of detail (MSFT_lod): 1 drops the sills, 2 lights each floor with one band
// of glass per wall.
MeshDesc building(const std::string& name, float w, float h, float d, int facade, int detail) {
    MeshDesc m{name, {}};
    Shape walls, glass;
    walls.box({-w * 0.5f, 0.0f, -d * 0.5f}, {w * 0.5f, h, d * 0.5f});
    const int floors = std::max(1, int(h / 3.2f));
    auto windows = [&](float along, bool alongZ, float outward) {
        const int count = std::max(1, int(along / 2.6f));
        const float wall = outward * (alongZ ? w * 0.5f : d * 0.5f);
        auto at = [&](float u, float y, float out) {
            return alongZ ? glm::vec3(wall + outward * out, y, u)
                          : glm::vec3(u, y, wall + outward * out);
        };
        const glm::vec3 n = alongZ ? glm::vec3(outward, 0, 0) : glm::vec3(0, 0, outward);
        const bool ccw = (outward > 0) != alongZ;
        // One pane of glass from u0 to u1 along the wall, y0 to y1 up it, facing out.
        auto pane = [&](float u0, float u1, float y0, float y1) {
            if (ccw) {
                glass.quad(at(u0, y0, 0.02f), at(u1, y0, 0.02f), at(u1, y1, 0.02f),
                           at(u0, y1, 0.02f), n);
            } else {
                glass.quad(at(u1, y0, 0.02f), at(u0, y0, 0.02f), at(u0, y1, 0.02f),
                           at(u1, y1, 0.02f), n);
            }
        };
        for (int f = 0; f < floors; ++f) {
            const float y0 = float(f) * 3.2f + 0.9f, y1 = y0 + 1.6f;
            if (detail >= 2) {
                pane(-along * 0.5f + 0.2f * along / float(count),
                     along * 0.5f - 0.2f * along / float(count), y0, y1);
                continue;
            }
            for (int i = 0; i < count; ++i) {
                const float u0 = -along * 0.5f + (float(i) + 0.2f) * along / float(count);
                const float u1 = -along * 0.5f + (float(i) + 0.8f) * along / float(count);
                pane(u0, u1, y0, y1);
                if (detail == 0) {
                    const glm::vec3 a = at(u0 - 0.1f, y0 - 0.12f, 0.0f);
                    const glm::vec3 b = at(u1 + 0.1f, y0, 0.15f);
                    walls.box(glm::min(a, b), glm::max(a, b)); // the sill
                }
            }
        }
    };
    windows(d, true, 1.0f);
    windows(d, true, -1.0f);
    windows(w, false, 1.0f);
    windows(w, false, -1.0f);
    m.parts.push_back({walls, facade});
    m.parts.push_back({glass, kWindow});
    return m;
}

// A small car, 3.6 m long, facing -z: body, cabin, four 48-sided wheels, lamps. Coarser levels
// of detail (MSFT_lod): 1 has 10-sided wheels, 2 none (the body reaches the road).
MeshDesc car(const std::string& name, int paint, int detail) {
    MeshDesc m{name, {}};
    Shape body, tyres, lamps;
    body.box({-0.85f, detail >= 2 ? 0.0f : 0.3f, -1.8f}, {0.85f, 0.95f, 1.8f});
    body.box({-0.75f, 0.95f, -0.9f}, {0.75f, 1.45f, 1.0f});
    for (const float x : {-0.8f, 0.8f}) {
        for (const float z : {-1.2f, 1.2f}) {
            if (detail < 2) {
                tyres.wheel({x, 0.32f, z}, 0.32f, 0.22f, detail == 0 ? 48 : 10);
            }
        }
    }
    for (const float x : {-0.6f, 0.6f}) {
        lamps.box({x - 0.15f, 0.65f, -1.82f}, {x + 0.15f, 0.8f, -1.8f});
    }
    m.parts.push_back({body, paint});
    if (detail < 2) {
        m.parts.push_back({tyres, kTyre});
    }
    m.parts.push_back({lamps, kLampHead});
    return m;
}

MeshDesc lampPost() {
    MeshDesc m{"lamp post", {}};
    Shape pole, head;
    pole.box({-0.08f, 0.0f, -0.08f}, {0.08f, 7.0f, 0.08f});
    pole.box({-0.05f, 6.9f, -0.05f}, {1.3f, 7.0f, 0.05f});
    head.box({1.0f, 6.8f, -0.2f}, {1.5f, 6.9f, 0.2f});
    m.parts.push_back({pole, kPole});
    m.parts.push_back({head, kLampHead});
    return m;
}

struct Options {
    float length = 1000.0f;
    int buildings = 400;
    int vehicles = 2000;
    int lamps = 1000;
    std::string out;
};

[[noreturn]] void usage(const std::string& problem) {
    std::fprintf(stderr,
                 "make_street: %s\nusage: make_street [--length M] [--buildings N] "
                 "[--vehicles N] [--lamps N] OUT.glb\n",
                 problem.c_str());
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto number = [&](double lo, double hi) {
            if (i + 1 >= argc) {
                usage(a + " needs a value");
            }
            char* end = nullptr;
            const double v = std::strtod(argv[++i], &end);
            if (end == argv[i] || *end != '\0' || !(v >= lo && v <= hi)) {
                usage(a + ": expected a number from " + std::to_string(int(lo)) + " to " +
                      std::to_string(int(hi)) + ", got '" + argv[i] + "'");
            }
            return v;
        };
        if (a == "--length") {
            o.length = float(number(50, 20000));
        } else if (a == "--buildings") {
            o.buildings = int(number(0, 20000));
        } else if (a == "--vehicles") {
            o.vehicles = int(number(0, 200000));
        } else if (a == "--lamps") {
            o.lamps = int(number(0, 20000));
        } else if (!a.empty() && a[0] == '-') {
            usage("unknown option " + a);
        } else if (o.out.empty()) {
            o.out = a;
        } else {
            usage("one output file, got '" + o.out + "' and '" + a + "'");
        }
    }
    if (o.out.empty()) {
        usage("no output file");
    }
    return o;
}

// Rotation about y as a quaternion [x, y, z, w].
std::vector<float> yaw(float radians) {
    return {0.0f, std::sin(radians * 0.5f), 0.0f, std::cos(radians * 0.5f)};
}

} // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    constexpr float kRoadHalf = 14.0f;     // eight 3.5 m lanes
    constexpr float kPavementWidth = 5.0f; // from the kerb to the building line
    constexpr float kStart = 30.0f;        // the road begins behind the camera's start
    const float end = -o.length;

    Json materials = Json::array({
        material("wet asphalt", glm::vec3(0.05f), 0.0f, 0.12f),
        material("lane paint", glm::vec3(0.8f, 0.8f, 0.75f), 0.0f, 0.4f),
        material("pavement", glm::vec3(0.3f, 0.29f, 0.27f), 0.0f, 0.8f),
        material("facade brick", glm::vec3(0.42f, 0.22f, 0.16f), 0.0f, 0.9f),
        material("facade stone", glm::vec3(0.55f, 0.52f, 0.47f), 0.0f, 0.85f),
        material("facade concrete", glm::vec3(0.36f, 0.37f, 0.38f), 0.0f, 0.8f),
        material("lit window", glm::vec3(0.05f), 0.0f, 0.1f, glm::vec3(1.0f, 0.78f, 0.5f), 2.0f),
        material("red paint", glm::vec3(0.6f, 0.05f, 0.04f), 0.0f, 0.35f),
        material("blue paint", glm::vec3(0.05f, 0.15f, 0.5f), 0.0f, 0.35f),
        material("white paint", glm::vec3(0.75f, 0.75f, 0.72f), 0.0f, 0.35f),
        material("grey paint", glm::vec3(0.3f, 0.31f, 0.33f), 0.6f, 0.4f),
        material("tyre", glm::vec3(0.03f), 0.0f, 0.9f),
        material("steel", glm::vec3(0.6f, 0.6f, 0.62f), 1.0f, 0.4f),
        material("lamp", glm::vec3(1.0f, 0.9f, 0.7f), 0.0f, 0.5f, glm::vec3(1.0f, 0.85f, 0.6f),
                 4.0f),
    });

    std::vector<MeshDesc> meshes;
    {
        MeshDesc road{"road", {}};
        Shape asphalt, paint, pavement;
        asphalt.quad({-kRoadHalf, 0, kStart}, {kRoadHalf, 0, kStart}, {kRoadHalf, 0, end},
                     {-kRoadHalf, 0, end}, {0, 1, 0});
        for (int lane = 1; lane < 8; ++lane) {
            const float x = -kRoadHalf + 3.5f * float(lane);
            for (float z = kStart; z > end; z -= 12.0f) {
                const float z1 = std::max(end, z - (lane == 4 ? 12.0f : 4.0f));
                paint.quad({x - 0.08f, 0.005f, z}, {x + 0.08f, 0.005f, z}, {x + 0.08f, 0.005f, z1},
                           {x - 0.08f, 0.005f, z1}, {0, 1, 0});
            }
        }
        for (const float side : {-1.0f, 1.0f}) {
            const float a = side * kRoadHalf, b = side * (kRoadHalf + kPavementWidth);
            pavement.box({std::min(a, b), 0.0f, end}, {std::max(a, b), 0.15f, kStart});
        }
        road.parts = {{asphalt, kAsphalt}, {paint, kPaint}, {pavement, kPavement}};
        meshes.push_back(road);
    }
    // Each building and car shape at three levels of detail, finest first: mesh first + 3k + l.
    const int firstBuilding = int(meshes.size());
    for (int detail = 0; detail < 3; ++detail) {
        const std::string level = detail == 0 ? "" : " lod" + std::to_string(detail);
        meshes.push_back(building("building low" + level, 18.0f, 12.8f, 22.0f, kFacadeA, detail));
        meshes.push_back(building("building mid" + level, 20.0f, 22.4f, 26.0f, kFacadeB, detail));
        meshes.push_back(building("building tall" + level, 22.0f, 38.4f, 24.0f, kFacadeC, detail));
    }
    const int firstCar = int(meshes.size());
    for (int detail = 0; detail < 3; ++detail) {
        const std::string level = detail == 0 ? "" : " lod" + std::to_string(detail);
        for (const auto& [name, paint] :
             {std::pair{"car red", kCarRed}, std::pair{"car blue", kCarBlue},
              std::pair{"car white", kCarWhite}, std::pair{"car grey", kCarGrey}}) {
            meshes.push_back(car(name + level, paint, detail));
        }
    }
    const int lampMesh = int(meshes.size());
    meshes.push_back(lampPost());

    Writer writer;
    Json meshJson = Json::array();
    std::vector<std::size_t> triangles(meshes.size(), 0);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        Json prims = Json::array();
        for (const auto& [shape, mat] : meshes[i].parts) {
            const int pos = writer.vec3s(shape.positions, true);
            const int nrm = writer.vec3s(shape.normals, false);
            const int idx = writer.add(shape.indices.data(), shape.indices.size() * 4, 5125,
                                       shape.indices.size(), "SCALAR", 34963);
            prims.push_back({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}},
                             {"indices", idx},
                             {"material", mat}});
            triangles[i] += shape.indices.size() / 3;
        }
        meshJson.push_back({{"name", meshes[i].name}, {"primitives", prims}});
    }

    Json nodes = Json::array();
    Json children = Json::array();
    std::size_t total = 0;
    auto addNode = [&](Json node) {
        nodes.push_back(std::move(node));
        children.push_back(int(nodes.size()) - 1);
        return int(nodes.size()) - 1;
    };
    // MSFT_lod: `node` (mesh `finest`) gets the two coarser meshes finest + stride and
    // finest + 2 * stride as level nodes outside the scene, each a copy of `node` (the same
    // transform and instance accessors), switched at the screen coverages given.
    auto withLevels = [&](Json node, int finest, int stride, float coarse, float coarsest) {
        Json ids = Json::array();
        for (int level = 1; level <= 2; ++level) {
            Json copy = node;
            copy["name"] = node["name"].get<std::string>() + " lod" + std::to_string(level);
            copy["mesh"] = finest + level * stride;
            copy.erase("extras");
            nodes.push_back(std::move(copy));
            ids.push_back(int(nodes.size()) - 1);
        }
        node["extensions"]["MSFT_lod"] = {{"ids", ids}};
        node["extras"]["MSFT_screencoverage"] = {coarse, coarsest};
        return node;
    };
    // Thresholds where a coarser level is about one pixel off at 1080 rows: a car (2.1 m
    // sphere) switches at about 50 and 130 m, a building (20 m) at 80 and 180 m.
    constexpr float kCarCoverage[2] = {0.003f, 0.0004f};
    constexpr float kBuildingCoverage[2] = {0.1f, 0.02f};
    addNode({{"name", "road"}, {"mesh", 0}});
    total += triangles[0];
    // Instanced nodes: TRANSLATION, ROTATION and SCALE accessors of the instances.
    // With `lodStride`, the mesh has coarser levels (withLevels).
    auto instanced = [&](const std::string& name, int mesh, const std::vector<glm::vec3>& at,
                         const std::vector<std::vector<float>>& rotation,
                         const std::vector<glm::vec3>& scale, int lodStride = 0,
                         const float* coverage = nullptr) {
        if (at.empty()) {
            return;
        }
        std::vector<float> rot;
        for (const auto& q : rotation) {
            rot.insert(rot.end(), q.begin(), q.end());
        }
        Json attributes{
            {"TRANSLATION", writer.vec3s(at, false, 0)},
            {"ROTATION", writer.add(rot.data(), rot.size() * 4, 5126, rotation.size(), "VEC4", 0)}};
        if (!scale.empty()) {
            attributes["SCALE"] = writer.vec3s(scale, false, 0);
        }
        Json node{{"name", name},
                  {"mesh", mesh},
                  {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", attributes}}}}}};
        if (lodStride > 0) {
            node = withLevels(std::move(node), mesh, lodStride, coverage[0], coverage[1]);
        }
        addNode(std::move(node));
        total += triangles[std::size_t(mesh)] * at.size();
    };

    // Buildings: along both building lines, in blocks with a cross street every 120 m.
    {
        std::vector<glm::vec3> at[3], scale[3];
        std::vector<std::vector<float>> rot[3];
        const int perSide = (o.buildings + 1) / 2;
        const float pitch = perSide > 0 ? (o.length + kStart) / float(perSide) : 1.0f;
        for (int i = 0; i < o.buildings; ++i) {
            const int side = i % 2 ? 1 : -1;
            const int k = i / 2;
            const int kind = (k * 7 + side + 3) % 3;
            const float depth = std::min(pitch * 0.9f, 26.0f);
            const float z = kStart - pitch * (float(k) + 0.5f);
            const float x = float(side) * (kRoadHalf + kPavementWidth + 12.0f);
            at[kind].push_back({x, 0.0f, z});
            rot[kind].push_back(yaw(0.0f));
            const float nominal = kind == 0 ? 22.0f : kind == 1 ? 26.0f : 24.0f;
            scale[kind].push_back({1.0f, 1.0f, depth / nominal});
        }
        const char* names[3] = {"buildings low", "buildings mid", "buildings tall"};
        for (int kind = 0; kind < 3; ++kind) {
            instanced(names[kind], firstBuilding + kind, at[kind], rot[kind], scale[kind], 3,
                      kBuildingCoverage);
        }
    }
    // Vehicles: eight lanes of queued traffic, the four on the left oncoming. The first cars of
    // the four lanes ahead (and two behind those) are nodes of their own, tracked objects in the
    // nodes' extras, which the HUD marks; the rest are instances.
    {
        int tracked = 0;
        std::vector<glm::vec3> at[4];
        std::vector<std::vector<float>> rot[4];
        const int perLane = (o.vehicles + 7) / 8;
        const float pitch = perLane > 0 ? std::max(4.0f, o.length / float(perLane)) : 1.0f;
        for (int i = 0; i < o.vehicles; ++i) {
            const int lane = i % 8;
            const int k = i / 8;
            const float x = -kRoadHalf + 1.75f + 3.5f * float(lane);
            const float z = -8.0f - pitch * float(k) - 1.3f * float(lane % 3);
            const int paint = (k * 3 + lane) % 4;
            if (lane >= 4 && (k == 0 || (k == 1 && lane < 6))) {
                ++tracked;
                addNode(withLevels({{"name", "tracked car " + std::to_string(tracked)},
                                    {"mesh", firstCar + paint},
                                    {"translation", {x, 0.0f, z}},
                                    {"extras",
                                     {{"cliphud",
                                       {{"track",
                                         {{"label", "Car " + std::to_string(tracked)},
                                          {"kind", "vehicle"},
                                          {"priority", 6 - tracked}}}}}}}},
                                   firstCar + paint, 4, kCarCoverage[0], kCarCoverage[1]));
                total += triangles[std::size_t(firstCar + paint)];
                continue;
            }
            at[paint].push_back({x, 0.0f, z});
            rot[paint].push_back(yaw(lane < 4 ? glm::pi<float>() : 0.0f));
        }
        const char* names[4] = {"traffic red", "traffic blue", "traffic white", "traffic grey"};
        for (int paint = 0; paint < 4; ++paint) {
            instanced(names[paint], firstCar + paint, at[paint], rot[paint], {}, 4, kCarCoverage);
        }
    }
    // Lamps: posts along both kerbs, a spot light (even) or a point light (odd) at each head.
    Json lights = Json::array();
    {
        std::vector<glm::vec3> at;
        std::vector<std::vector<float>> rot;
        const int perSide = (o.lamps + 1) / 2;
        const float pitch = perSide > 0 ? (o.length + kStart) / float(perSide) : 1.0f;
        for (int i = 0; i < o.lamps; ++i) {
            const float side = i % 2 ? 1.0f : -1.0f;
            const float z = kStart - pitch * (float(i / 2) + (side > 0 ? 0.75f : 0.25f));
            const float x = side * (kRoadHalf + 0.5f);
            at.push_back({x, 0.15f, z});
            rot.push_back(yaw(side > 0 ? glm::pi<float>() : 0.0f)); // the arm over the road
            const bool spot = i % 2 == 0;
            Json light{{"name", "lamp " + std::to_string(i)},
                       {"type", spot ? "spot" : "point"},
                       {"color", {1.0, 0.8, 0.55}},
                       {"intensity", spot ? 60.0 : 30.0},
                       {"range", 28.0}};
            if (spot) {
                light["spot"] = {{"innerConeAngle", 0.5}, {"outerConeAngle", 1.0}};
            }
            lights.push_back(light);
            // Spot lights shine down their node's -z: turned to face the ground.
            addNode({{"name", "lamp light " + std::to_string(i)},
                     {"translation", {x - side * 1.25f, 6.75, z}},
                     {"rotation", {-0.7071068, 0.0, 0.0, 0.7071068}},
                     {"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}});
        }
        instanced("lamp posts", lampMesh, at, rot, {});
    }
    lights.push_back({{"name", "sun"},
                      {"type", "directional"},
                      {"color", {1.0, 0.85, 0.7}},
                      {"intensity", 1.2}});
    addNode({{"name", "sun"},
             {"rotation", {-0.2588190, 0.3535534, 0.0947343, 0.8944272}},
             {"extensions", {{"KHR_lights_punctual", {{"light", int(lights.size()) - 1}}}}}});

    // The driver's camera, driving down the right lanes at 15 m/s for the length of the road.
    const int cameraNode =
        addNode({{"name", "driver"}, {"camera", 0}, {"translation", {5.25, 1.4, 10.0}}});
    const float seconds = std::max(1.0f, (o.length - 40.0f) / 15.0f);
    const float times[2] = {0.0f, seconds};
    const glm::vec3 path[2] = {{5.25f, 1.4f, 10.0f}, {5.25f, 1.4f, 10.0f - 15.0f * seconds}};
    const int timeAccessor = writer.add(times, sizeof times, 5126, 2, "SCALAR", 0,
                                        Json::array({0.0}), Json::array({seconds}));
    const int pathAccessor = writer.add(path, sizeof path, 5126, 2, "VEC3", 0);
    Json animation{
        {"name", "drive"},
        {"samplers",
         {{{"input", timeAccessor}, {"output", pathAccessor}, {"interpolation", "LINEAR"}}}},
        {"channels",
         {{{"sampler", 0}, {"target", {{"node", cameraNode}, {"path", "translation"}}}}}}};

    Json doc;
    doc["asset"] = {
        {"version", "2.0"},
        {"generator", "cliphud scripts/make_street (" + std::to_string(total) + " triangles)"}};
    doc["extensionsUsed"] = Json::array({"EXT_mesh_gpu_instancing", "KHR_lights_punctual",
                                         "KHR_materials_emissive_strength", "MSFT_lod"});
    doc["extensionsRequired"] = Json::array({"EXT_mesh_gpu_instancing"});
    doc["scene"] = 0;
    doc["scenes"] = Json::array(
        {{{"name", "street"},
          {"nodes", children},
          {"extras",
           {{"cliphud",
             {{"sky", {{"zenith", {0.05, 0.09, 0.2}}, {"horizon", {0.5, 0.35, 0.25}}}}}}}}}});
    doc["nodes"] = nodes;
    doc["cameras"] =
        Json::array({{{"name", "driver"},
                      {"type", "perspective"},
                      {"perspective", {{"yfov", 0.9599311}, {"znear", 0.1}, {"zfar", 2000.0}}}}});
    doc["meshes"] = meshJson;
    doc["materials"] = materials;
    doc["animations"] = Json::array({animation});
    doc["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
    while (writer.bin.size() % 4 != 0) {
        writer.bin.push_back(0);
    }
    doc["buffers"] = Json::array({{{"byteLength", writer.bin.size()}}});
    doc["bufferViews"] = writer.views;
    doc["accessors"] = writer.accessors;

    std::string json = doc.dump();
    while (json.size() % 4 != 0) {
        json += ' ';
    }
    auto u32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
        for (int b = 0; b < 4; ++b) {
            out.push_back(std::uint8_t(v >> (8 * b)));
        }
    };
    std::vector<std::uint8_t> glb;
    u32(glb, 0x46546C67); // "glTF"
    u32(glb, 2);
    u32(glb, std::uint32_t(12 + 8 + json.size() + 8 + writer.bin.size()));
    u32(glb, std::uint32_t(json.size()));
    u32(glb, 0x4E4F534A); // "JSON"
    glb.insert(glb.end(), json.begin(), json.end());
    u32(glb, std::uint32_t(writer.bin.size()));
    u32(glb, 0x004E4942); // "BIN"
    glb.insert(glb.end(), writer.bin.begin(), writer.bin.end());
    std::ofstream out(o.out, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
    out.close();
    if (!out) {
        std::fprintf(stderr, "make_street: %s: cannot write the file\n", o.out.c_str());
        return 1;
    }
    std::printf("wrote %s: %.0f m, %d buildings, %d vehicles, %d lamps, %zu triangles, %zu "
                "bytes\n",
                o.out.c_str(), double(o.length), o.buildings, o.vehicles, o.lamps, total,
                glb.size());
    return 0;
}
