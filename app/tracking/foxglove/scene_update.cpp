#include "app/tracking/foxglove/scene_update.h"

#include "app/io/file_bytes.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace cliphud {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxTextBytes = 1024; // ids, labels and kinds are names, not documents
constexpr double kMaxLength = 1e5;          // metres: a size or arrow longer than 100 km is a bug
constexpr std::size_t kMaxMetadata = 1000;

// Errors are built only on failure: every reader returns "" or the message relative to what it
// read, and the caller puts its own field name in front.
std::string within(const std::string& where, const std::string& error) {
    return error.empty() ? error : where + "." + error;
}

std::string item(const char* name, std::size_t index) {
    return std::string(name) + "[" + std::to_string(index) + "]";
}

// A member that must be a finite number that fits a float; a missing one is `fallback`.
bool number(const json& object, const char* key, double fallback, double& out) {
    auto it = object.find(key);
    if (it == object.end()) {
        out = fallback;
        return true;
    }
    if (!it->is_number()) {
        return false;
    }
    out = it->get<double>();
    return std::isfinite(out) && std::fabs(out) <= double(std::numeric_limits<float>::max());
}

// Lengths: finite, >= 0 and at most kMaxLength.
bool length(const json& object, const char* key, double& out) {
    return number(object, key, 0.0, out) && out >= 0.0 && out <= kMaxLength;
}

std::string readVector3(const json& v, bool isSize, glm::dvec3& out) {
    const char* what = isSize ? "expected {x, y, z} of finite numbers >= 0 (at most 1e5)"
                              : "expected {x, y, z} of finite numbers";
    if (!v.is_object()) {
        return what;
    }
    const char* const keys[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        if (isSize ? !length(v, keys[k], out[k]) : !number(v, keys[k], 0.0, out[k])) {
            return what;
        }
    }
    return "";
}

std::string readQuaternion(const json& v, glm::dquat& out) {
    const char* what = "expected {x, y, z, w} of finite numbers, not all 0";
    double q[4];
    const char* const keys[4] = {"x", "y", "z", "w"};
    if (!v.is_object()) {
        return what;
    }
    for (int k = 0; k < 4; ++k) {
        if (!number(v, keys[k], 0.0, q[k])) {
            return what;
        }
    }
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(norm > 1e-9) || !std::isfinite(norm)) {
        return what;
    }
    out = glm::dquat(q[3] / norm, q[0] / norm, q[1] / norm, q[2] / norm);
    return "";
}

struct Pose {
    glm::dvec3 position{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
};

// A missing pose, position or orientation is the identity, as in Foxglove's protobuf encoding.
std::string readPose(const json& object, Pose& out) {
    auto it = object.find("pose");
    if (it == object.end()) {
        return "";
    }
    if (!it->is_object()) {
        return "pose: expected {position, orientation}";
    }
    auto p = it->find("position");
    if (p != it->end()) {
        std::string e = readVector3(*p, false, out.position);
        if (!e.empty()) {
            return "pose.position: " + e;
        }
    }
    auto q = it->find("orientation");
    if (q != it->end()) {
        std::string e = readQuaternion(*q, out.orientation);
        if (!e.empty()) {
            return "pose.orientation: " + e;
        }
    }
    return "";
}

std::string readColour(const json& object, std::optional<glm::vec4>& out) {
    auto it = object.find("color");
    if (it == object.end()) {
        return "";
    }
    const char* what = "color: expected {r, g, b, a} of numbers from 0 to 1";
    if (!it->is_object()) {
        return what;
    }
    double c[4];
    const char* const keys[4] = {"r", "g", "b", "a"};
    for (int k = 0; k < 4; ++k) {
        if (!number(*it, keys[k], k == 3 ? 1.0 : 0.0, c[k]) || c[k] < 0.0 || c[k] > 1.0) {
            return what;
        }
    }
    out = glm::vec4(float(c[0]), float(c[1]), float(c[2]), float(c[3]));
    return "";
}

// JSON integers, or numbers with an integral value (2.0 is as good as 2).
bool integer(const json& object, const char* key, double lo, double hi, double& out) {
    return number(object, key, 0.0, out) && out == std::floor(out) && out >= lo && out <= hi;
}

// A time or duration {sec, nsec}, in seconds.
std::string readStamp(const json& v, double& seconds) {
    const char* what = "expected {sec, nsec}: integers, sec >= 0 and 0 <= nsec <= 999999999";
    double sec = 0.0, nsec = 0.0;
    if (!v.is_object() || !integer(v, "sec", 0.0, 4294967295.0, sec) ||
        !integer(v, "nsec", 0.0, 999999999.0, nsec)) {
        return what;
    }
    seconds = sec + nsec * 1e-9;
    return "";
}

bool readName(const json& v, std::string& out) {
    if (!v.is_string() || v.get_ref<const std::string&>().size() > kMaxTextBytes) {
        return false;
    }
    out = v.get_ref<const std::string&>();
    return true;
}

// Where the object is and how big: the first placing primitive's box, in Foxglove's axes.
struct Placement {
    Pose pose;
    std::optional<glm::dvec3> size; // full extent along the pose's axes
    std::optional<glm::vec4> colour;
};

enum class Shape { Box, Arrow, Model, Text };

// Reads every primitive of one kind (so a bad second cube is found too) and keeps the first.
std::string readPrimitives(const json& entity, const char* key, Shape shape,
                           std::optional<Placement>& first, std::optional<std::string>& text) {
    auto it = entity.find(key);
    if (it == entity.end()) {
        return "";
    }
    if (!it->is_array()) {
        return std::string(key) + ": expected an array";
    }
    if (it->size() > kMaxScenePrimitives) {
        return std::string(key) + ": " + std::to_string(it->size()) + " primitives, at most " +
               std::to_string(kMaxScenePrimitives);
    }
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& p = (*it)[i];
        const std::string where = item(key, i);
        if (!p.is_object()) {
            return where + ": expected an object";
        }
        Placement placed;
        std::string e = readPose(p, placed.pose);
        if (e.empty() && shape != Shape::Model) {
            e = readColour(p, placed.colour); // a model's colour only overrides its materials
        }
        if (!e.empty()) {
            return within(where, e);
        }
        if (shape == Shape::Box) {
            auto s = p.find("size");
            glm::dvec3 size(0.0);
            if (s != p.end() && !(e = readVector3(*s, true, size)).empty()) {
                return where + ".size: " + e;
            }
            placed.size = size;
        } else if (shape == Shape::Arrow) {
            double shaft = 0, shaftDiameter = 0, head = 0, headDiameter = 0;
            const char* const names[4] = {"shaft_length", "shaft_diameter", "head_length",
                                          "head_diameter"};
            double* const values[4] = {&shaft, &shaftDiameter, &head, &headDiameter};
            for (int k = 0; k < 4; ++k) {
                if (!length(p, names[k], *values[k])) {
                    return where + "." + names[k] + ": expected a finite number >= 0 (at most 1e5)";
                }
            }
            // The pose is the tail, pointing along its x: the box is centred halfway along.
            const double along = shaft + head;
            const double across = std::max(shaftDiameter, headDiameter);
            placed.pose.position += placed.pose.orientation * glm::dvec3(0.5 * along, 0.0, 0.0);
            placed.size = glm::dvec3(along, across, across);
        } else if (shape == Shape::Text) {
            auto t = p.find("text");
            std::string s;
            if (t != p.end() && !readName(*t, s)) {
                return where + ".text: expected a string of at most 1024 bytes";
            }
            if (i == 0 && t != p.end()) {
                text = s;
            }
        }
        if (!first) {
            first = placed;
        }
    }
    return "";
}

std::string readMetadata(const json& entity, TrackUpdate& out) {
    auto it = entity.find("metadata");
    if (it == entity.end()) {
        return "";
    }
    if (!it->is_array() || it->size() > kMaxMetadata) {
        return "metadata: expected an array of at most 1000 {key, value} pairs";
    }
    std::optional<std::string> label, name;
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& kv = (*it)[i];
        std::string key, value;
        auto k = kv.is_object() ? kv.find("key") : kv.end();
        auto v = kv.is_object() ? kv.find("value") : kv.end();
        if (!kv.is_object() || k == kv.end() || v == kv.end() || !readName(*k, key) ||
            !readName(*v, value)) {
            return item("metadata", i) +
                   ": expected {key, value}: strings of at most 1024 bytes each";
        }
        if (key == "label") {
            label = value;
        } else if (key == "name") {
            name = value;
        } else if (key == "kind" && !value.empty()) {
            out.kind = value;
        }
    }
    if (!out.label) {
        out.label = label ? label : name;
    }
    return "";
}

// One entity into `out`; false in `placed` when it has nothing to place it.
std::string readEntity(const json& entity, const glm::mat3& toScene, TrackUpdate& out,
                       bool& placed) {
    std::string id;
    auto it = entity.find("id");
    if (it != entity.end() && !readName(*it, id)) {
        return "id: expected a string of at most 1024 bytes";
    }
    out.id = kFoxgloveIdPrefix + id;
    if ((it = entity.find("frame_id")) != entity.end() && !it->is_string()) {
        return "frame_id: expected a string";
    }
    if ((it = entity.find("frame_locked")) != entity.end() && !it->is_boolean()) {
        return "frame_locked: expected true or false";
    }
    if ((it = entity.find("timestamp")) != entity.end()) {
        double t = 0.0;
        std::string e = readStamp(*it, t);
        if (!e.empty()) {
            return "timestamp: " + e;
        }
        if (t > 0.0) {
            out.time = t;
        }
    }
    if ((it = entity.find("lifetime")) != entity.end()) {
        double life = 0.0;
        std::string e = readStamp(*it, life);
        if (!e.empty()) {
            return "lifetime: " + e;
        }
        if (life > 0.0) {
            out.lifetime = life;
        }
    }
    std::optional<Placement> first;
    std::optional<std::string> text;
    struct Kind {
        const char* key;
        Shape shape;
    };
    static const Kind kKinds[] = {{"cubes", Shape::Box},     {"spheres", Shape::Box},
                                  {"cylinders", Shape::Box}, {"arrows", Shape::Arrow},
                                  {"models", Shape::Model},  {"texts", Shape::Text}};
    for (const Kind& k : kKinds) {
        std::string e = readPrimitives(entity, k.key, k.shape, first, text);
        if (!e.empty()) {
            return e;
        }
    }
    for (const char* unread : {"lines", "triangles"}) {
        if ((it = entity.find(unread)) != entity.end() && !it->is_array()) {
            return std::string(unread) + ": expected an array";
        }
    }
    if (text) {
        out.label = *text;
    }
    std::string e = readMetadata(entity, out);
    if (!e.empty()) {
        return e;
    }
    placed = first.has_value();
    if (!placed) {
        return "";
    }
    const glm::dmat3 m(toScene);
    out.position = glm::vec3(m * first->pose.position);
    // Conjugation turns a rotation in Foxglove's axes into the same rotation in the scene's.
    const glm::dmat3 turn = m * glm::mat3_cast(first->pose.orientation) * glm::transpose(m);
    out.orientation = glm::quat(glm::normalize(glm::quat_cast(turn)));
    if (first->size) {
        glm::dmat3 a = m;
        for (int c = 0; c < 3; ++c) {
            a[c] = glm::abs(a[c]);
        }
        out.halfExtent = glm::vec3(a * (0.5 * *first->size));
    }
    out.colour = first->colour;
    return "";
}

} // namespace

std::string readSceneUpdate(const json& message, std::vector<TrackUpdate>& out,
                            const glm::mat3& toScene) {
    if (!message.is_object()) {
        return "expected a foxglove.SceneUpdate object {entities, deletions}";
    }
    const std::size_t start = out.size();
    auto fail = [&](std::string error) {
        out.resize(start);
        return error;
    };
    auto deletions = message.find("deletions");
    if (deletions != message.end()) {
        if (!deletions->is_array() || deletions->size() > kMaxSceneDeletions) {
            return fail("deletions: expected an array of at most " +
                        std::to_string(kMaxSceneDeletions) + " deletions");
        }
        for (std::size_t i = 0; i < deletions->size(); ++i) {
            const json& d = (*deletions)[i];
            const std::string where = item("deletions", i);
            if (!d.is_object()) {
                return fail(where + ": expected an object {timestamp, type, id}");
            }
            double type = 0.0, stamp = 0.0;
            if (!integer(d, "type", 0.0, 1.0, type)) {
                return fail(where + ".type: expected 0 (MATCHING_ID) or 1 (ALL)");
            }
            auto ts = d.find("timestamp");
            std::string e = ts == d.end() ? "" : readStamp(*ts, stamp);
            if (!e.empty()) {
                return fail(where + ".timestamp: " + e);
            }
            std::string id;
            auto it = d.find("id");
            if (it != d.end() && !readName(*it, id)) {
                return fail(where + ".id: expected a string of at most 1024 bytes");
            }
            TrackUpdate u;
            u.remove = true;
            if (type == 0.0) {
                u.id = kFoxgloveIdPrefix + id;
            } else { // ALL: every entity this feed created, whatever its id
                u.id = kFoxgloveIdPrefix;
                u.removeAll = true;
            }
            out.push_back(std::move(u));
        }
    }
    auto entities = message.find("entities");
    if (entities != message.end()) {
        if (!entities->is_array() || entities->size() > kMaxSceneEntities) {
            return fail("entities: expected an array of at most " +
                        std::to_string(kMaxSceneEntities) + " entities");
        }
        out.reserve(out.size() + entities->size());
        for (std::size_t i = 0; i < entities->size(); ++i) {
            if (!(*entities)[i].is_object()) {
                return fail(item("entities", i) + ": expected an object");
            }
            TrackUpdate u;
            bool placed = false;
            std::string e = readEntity((*entities)[i], toScene, u, placed);
            if (!e.empty()) {
                return fail(within(item("entities", i), e));
            }
            if (placed) {
                out.push_back(std::move(u));
            }
        }
    }
    return "";
}

std::string readSceneUpdateText(std::string_view text, std::vector<TrackUpdate>& out,
                                const glm::mat3& toScene) {
    if (text.size() > kMaxSceneUpdateBytes) {
        return "message too long (" + std::to_string(text.size()) + " bytes, at most " +
               std::to_string(kMaxSceneUpdateBytes) + ")";
    }
    json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded()) {
        return describeJsonError(text, JsonText::File);
    }
    return readSceneUpdate(doc, out, toScene);
}

} // namespace cliphud
