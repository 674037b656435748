#include "app/tracking/osi/osi_options.h"

#include "render/printable.h"

#include <glm/mat3x3.hpp>

#include <cmath>

namespace cliphud {
namespace {

// "-z-x+y" -> columns; false unless it is three signed axes making a rotation.
bool parseAxes(const std::string& text, glm::mat3& out) {
    glm::mat3 m(0.0f);
    std::size_t at = 0;
    for (int column = 0; column < 3; ++column) {
        float sign = 1.0f;
        if (at < text.size() && (text[at] == '+' || text[at] == '-')) {
            sign = text[at] == '-' ? -1.0f : 1.0f;
            ++at;
        }
        if (at >= text.size() || text[at] < 'x' || text[at] > 'z') {
            return false;
        }
        m[column][text[at] - 'x'] = sign;
        ++at;
    }
    if (at != text.size()) {
        return false;
    }
    // Each scene axis used once, and no mirror.
    if (std::fabs(glm::determinant(m) - 1.0f) > 1e-6f) {
        return false;
    }
    out = m;
    return true;
}

} // namespace

std::string osiAxesText(const glm::mat3& toScene) {
    std::string out;
    for (int column = 0; column < 3; ++column) {
        for (int row = 0; row < 3; ++row) {
            if (toScene[column][row] != 0.0f) {
                out += toScene[column][row] < 0.0f ? '-' : '+';
                out += char('x' + row);
            }
        }
    }
    return out;
}

std::string setOsiOption(OsiOptions& options, const std::string& key, const std::string& value) {
    if (key == "axes") {
        if (!parseAxes(value, options.toScene)) {
            return "axes: expected the scene axes of OSI's x, y and z as three signed letters "
                   "making a rotation (default -z-x+y), got '" +
                   printable(value) + "'";
        }
        return "";
    }
    if (key == "message") {
        if (value == "auto") {
            options.message = OsiOptions::Message::Auto;
        } else if (value == "groundtruth" || value == "gt") {
            options.message = OsiOptions::Message::GroundTruth;
        } else if (value == "sensorview" || value == "sv") {
            options.message = OsiOptions::Message::SensorView;
        } else {
            return "message: expected groundtruth, sensorview or auto, got '" + printable(value) +
                   "'";
        }
        return "";
    }
    return "unknown OSI option '" + printable(key) + "' (expected axes=... or message=...)";
}

std::string osiOptionsSuffix(const OsiOptions& options) {
    std::string out;
    const OsiOptions defaults;
    if (options.toScene != defaults.toScene) {
        out += ",axes=" + osiAxesText(options.toScene);
    }
    if (options.message == OsiOptions::Message::GroundTruth) {
        out += ",message=groundtruth";
    } else if (options.message == OsiOptions::Message::SensorView) {
        out += ",message=sensorview";
    }
    return out;
}

} // namespace cliphud
