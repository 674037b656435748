#include "app/tracking/track_json.h"

#include "render/printable.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace cliphud {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxTextBytes = 1024; // ids, labels and kinds are names, not documents

// A JSON number that survives the trip to float as a finite value.
bool finiteFloat(const json& v, float& out) {
    if (!v.is_number()) {
        return false;
    }
    double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max())) {
        return false;
    }
    out = float(d);
    return true;
}

template <int N> bool readFloats(const json& v, glm::vec<N, float>& out) {
    if (!v.is_array() || v.size() != std::size_t(N)) {
        return false;
    }
    for (int i = 0; i < N; ++i) {
        if (!finiteFloat(v[std::size_t(i)], out[i])) {
            return false;
        }
    }
    return true;
}

bool readText(const json& v, bool allowEmpty, std::string& out) {
    if (!v.is_string()) {
        return false;
    }
    const std::string& s = v.get_ref<const std::string&>();
    if ((!allowEmpty && s.empty()) || s.size() > kMaxTextBytes) {
        return false;
    }
    out = s;
    return true;
}

} // namespace

std::string readTrackUpdate(const json& object, bool allowRemove, TrackUpdate& out) {
    out = TrackUpdate{};
    if (!object.is_object()) {
        return "expected a JSON object";
    }
    static const char* const kFields[] = {
        "id",   "label",       "kind",    "priority", "colour", "position", "halfExtent", "size",
        "node", "orientation", "heading", "pitch",    "roll",   "velocity", "t",          "remove"};
    for (const auto& item : object.items()) {
        bool known = false;
        for (const char* f : kFields) {
            bool feedOnly = item.key() == "remove" || item.key() == "t";
            known = known || (item.key() == f && (allowRemove || !feedOnly));
        }
        if (!known) {
            return printable(item.key()) +
                   ": unknown field (known: id, label, kind, priority, colour, position, " +
                   "halfExtent, size, node, orientation, heading, pitch, roll, velocity" +
                   (allowRemove ? ", t, remove)" : ")");
        }
    }
    auto it = object.find("id");
    if (it == object.end()) {
        return "id: missing";
    }
    if (!readText(*it, false, out.id)) {
        return "id: expected a non-empty string of at most 1024 bytes";
    }
    if (allowRemove && (it = object.find("remove")) != object.end()) {
        if (!it->is_boolean()) {
            return "remove: expected true or false";
        }
        out.remove = it->get<bool>();
        if (out.remove && object.size() > 2) {
            return "remove: a removal carries only the id";
        }
        if (out.remove) {
            return "";
        }
    }
    if ((it = object.find("label")) != object.end()) {
        std::string s;
        if (!readText(*it, true, s)) {
            return "label: expected a string of at most 1024 bytes";
        }
        out.label = s;
    }
    if ((it = object.find("kind")) != object.end()) {
        std::string s;
        if (!readText(*it, false, s)) {
            return "kind: expected a non-empty string (vehicle, waypoint, hazard, ...)";
        }
        out.kind = s;
    }
    if ((it = object.find("priority")) != object.end()) {
        // 2.0 is as good an integer as 2 in JSON; 2.5 is not.
        double p = it->is_number() ? it->get<double>() : 0.5;
        if (!std::isfinite(p) || p != std::floor(p) || std::fabs(p) > 1e9) {
            return "priority: expected an integer between -1e9 and 1e9";
        }
        out.priority = int(p);
    }
    if ((it = object.find("colour")) != object.end()) {
        glm::vec4 c(1.0f);
        glm::vec3 rgb;
        if (readFloats(*it, c)) {
            out.colour = c;
        } else if (readFloats(*it, rgb)) {
            out.colour = glm::vec4(rgb, 1.0f);
        } else {
            return "colour: expected an array of 3 or 4 finite numbers (r, g, b[, a])";
        }
    }
    if ((it = object.find("position")) != object.end()) {
        glm::vec3 p;
        if (!readFloats(*it, p)) {
            return "position: expected an array of 3 finite numbers";
        }
        out.position = p;
    }
    if ((it = object.find("halfExtent")) != object.end()) {
        glm::vec3 e;
        if (!readFloats(*it, e) || e.x < 0.0f || e.y < 0.0f || e.z < 0.0f) {
            return "halfExtent: expected an array of 3 finite numbers >= 0";
        }
        out.halfExtent = e;
    }
    if ((it = object.find("node")) != object.end()) {
        std::string s;
        if (!readText(*it, false, s)) {
            return "node: expected the non-empty name of a scene node";
        }
        if (out.position) {
            return "node: give a position or a node, not both";
        }
        out.node = s;
    }
    if ((it = object.find("size")) != object.end()) {
        glm::vec3 e;
        if (out.halfExtent) {
            return "size: give a size or a halfExtent, not both";
        }
        if (!readFloats(*it, e) || e.x < 0.0f || e.y < 0.0f || e.z < 0.0f) {
            return "size: expected an array of 3 finite numbers >= 0 (the box's full extent)";
        }
        out.halfExtent = 0.5f * e;
    }
    if ((it = object.find("orientation")) != object.end()) {
        glm::vec4 q;
        if (!readFloats(*it, q) || !(glm::length(q) > 1e-6f)) {
            return "orientation: expected a quaternion [x, y, z, w] of finite numbers, not all 0";
        }
        q = glm::normalize(q);
        out.orientation = glm::quat(q.w, q.x, q.y, q.z);
    }
    const bool angles =
        object.contains("heading") || object.contains("pitch") || object.contains("roll");
    if (angles) {
        if (out.orientation) {
            return "heading: give an orientation or heading/pitch/roll, not both";
        }
        float hpr[3] = {0.0f, 0.0f, 0.0f};
        const char* const names[3] = {"heading", "pitch", "roll"};
        for (int k = 0; k < 3; ++k) {
            if ((it = object.find(names[k])) != object.end() &&
                (!finiteFloat(*it, hpr[k]) || std::fabs(hpr[k]) > 1e6f)) {
                return std::string(names[k]) + ": expected a finite number of degrees";
            }
        }
        out.orientation = orientationFromHeadingPitchRoll(hpr[0], hpr[1], hpr[2]);
    }
    if ((it = object.find("velocity")) != object.end()) {
        glm::vec3 v;
        if (!readFloats(*it, v)) {
            return "velocity: expected an array of 3 finite numbers (metres per second)";
        }
        out.velocity = v;
    }
    if ((it = object.find("t")) != object.end()) {
        double t = it->is_number() ? it->get<double>() : NAN;
        if (!std::isfinite(t) || std::fabs(t) > 1e12) {
            return "t: expected a finite number of seconds on the sender's clock";
        }
        out.time = t;
    }
    return "";
}

glm::quat orientationFromHeadingPitchRoll(float headingDeg, float pitchDeg, float rollDeg) {
    const glm::quat h = glm::angleAxis(glm::radians(headingDeg), glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::quat p = glm::angleAxis(glm::radians(pitchDeg), glm::vec3(1.0f, 0.0f, 0.0f));
    const glm::quat r = glm::angleAxis(glm::radians(rollDeg), glm::vec3(0.0f, 0.0f, 1.0f));
    return glm::normalize(h * p * r);
}

} // namespace cliphud
