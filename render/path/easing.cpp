#include "render/path/easing.h"

#include <algorithm>

namespace cliphud {

double ease(Easing easing, double u) {
    u = std::clamp(u, 0.0, 1.0);
    switch (easing) {
    case Easing::Linear:
        return u;
    case Easing::EaseIn:
        return u * u;
    case Easing::EaseOut:
        return u * (2.0 - u);
    case Easing::EaseInOut:
        return u * u * (3.0 - 2.0 * u);
    case Easing::Hold:
        return u < 1.0 ? 0.0 : 1.0;
    }
    return u;
}

namespace {
struct NamedEasing {
    Easing easing;
    const char* name;
};
constexpr NamedEasing kNames[] = {{Easing::Linear, "linear"},
                                  {Easing::EaseIn, "ease-in"},
                                  {Easing::EaseOut, "ease-out"},
                                  {Easing::EaseInOut, "ease-in-out"},
                                  {Easing::Hold, "hold"}};
} // namespace

std::optional<Easing> easingFromName(const std::string& name) {
    for (const NamedEasing& n : kNames) {
        if (name == n.name) {
            return n.easing;
        }
    }
    return std::nullopt;
}

const char* easingName(Easing easing) {
    for (const NamedEasing& n : kNames) {
        if (n.easing == easing) {
            return n.name;
        }
    }
    return "linear";
}

const char* easingNames() {
    return "linear, ease-in, ease-out, ease-in-out, hold";
}

} // namespace cliphud
