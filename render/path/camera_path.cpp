#include "render/path/camera_path.h"

#include "render/path/spline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cliphud {
namespace {

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

glm::dvec3 CameraPose::forward() const {
    return orientation * glm::dvec3(0.0, 0.0, -1.0);
}

glm::dvec3 CameraPose::up() const {
    return orientation * glm::dvec3(0.0, 1.0, 0.0);
}

Camera CameraPose::camera(const Camera& lens) const {
    Camera c = lens;
    c.eye = glm::vec3(eye);
    // The target is formed in double before rounding, so it stays 10 m ahead at 1e7 m too.
    c.target = glm::vec3(eye + forward() * 10.0);
    c.up = glm::vec3(up());
    c.fovY = float(fovY);
    return c;
}

glm::dquat lookRotation(const glm::dvec3& eye, const glm::dvec3& target) {
    glm::dvec3 f = target - eye;
    double length = glm::length(f);
    if (!(length > 0.0) || !std::isfinite(length) || samePoint(eye, target)) {
        return glm::dquat(1.0, 0.0, 0.0, 0.0);
    }
    f /= length;
    glm::dvec3 worldUp(0.0, 1.0, 0.0);
    if (glm::length(glm::cross(f, worldUp)) < 1e-9) {
        // Straight up or down: the top of the picture points along -Z, as after a pitch.
        worldUp = glm::dvec3(0.0, 0.0, f.y < 0.0 ? -1.0 : 1.0);
    }
    glm::dvec3 right = glm::normalize(glm::cross(f, worldUp));
    glm::dvec3 up = glm::cross(right, f);
    glm::dmat3 basis(right, up, -f);
    return glm::normalize(glm::quat_cast(basis));
}

PathKey keyFromCamera(const Camera& camera, double t) {
    PathKey key;
    key.t = t;
    key.eye = glm::dvec3(camera.eye);
    key.target = glm::dvec3(camera.target);
    key.fovDegrees = glm::degrees(double(camera.fovY));
    return key;
}

PathEvaluator::PathEvaluator(const CameraPath& path) : mLoop(path.loop) {
    if (path.keys.empty()) {
        throw std::invalid_argument("a camera path needs at least one key");
    }
    glm::dquat previous(1.0, 0.0, 0.0, 0.0);
    for (std::size_t i = 0; i < path.keys.size(); ++i) {
        const PathKey& k = path.keys[i];
        if (!std::isfinite(k.t) || !finite(k.eye) || !std::isfinite(k.fovDegrees)) {
            throw std::invalid_argument("camera path key " + std::to_string(i) + " is not finite");
        }
        if (i > 0 && k.t < path.keys[i - 1].t) {
            throw std::invalid_argument("camera path key " + std::to_string(i) +
                                        " comes before the previous one");
        }
        glm::dquat q = previous;
        if (k.orientation) {
            double n = glm::length(*k.orientation);
            if (!(n > 1e-12) || !std::isfinite(n)) {
                throw std::invalid_argument("camera path key " + std::to_string(i) +
                                            " has no valid orientation");
            }
            q = *k.orientation / n;
        } else if (k.target) {
            q = lookRotation(k.eye, *k.target);
        }
        // Each quaternion in its predecessor's hemisphere: q and -q are the same rotation.
        if (glm::dot(previous, q) < 0.0) {
            q = -q;
        }
        previous = q;
        mNodes.push_back({k.t, k.eye, q, q, glm::radians(k.fovDegrees), k.ease});
    }
    mStart = mNodes.front().t;
    mEnd = mNodes.back().t;
    mCycle = 0;
    if (mLoop) {
        const Node& first = mNodes.front();
        const Node& last = mNodes.back();
        bool closed = mNodes.size() > 1 && samePoint(first.eye, last.eye) &&
                      std::abs(glm::dot(first.q, last.q)) > 1.0 - 1e-12 &&
                      std::abs(first.fovY - last.fovY) < 1e-12;
        double duration = mEnd - mStart;
        double period = duration;
        if (path.period && std::isfinite(*path.period) && *path.period > 0.0) {
            period = std::max(*path.period, duration);
        } else if (!closed) {
            period = mNodes.size() > 1 ? duration + duration / double(mNodes.size() - 1) : 1.0;
        }
        if (!closed && period > duration) {
            Node back = first;
            back.t = mStart + period;
            back.ease = last.ease;
            if (glm::dot(last.q, back.q) < 0.0) {
                back.q = -back.q;
            }
            mNodes.push_back(back);
            closed = true;
        }
        mEnd = mStart + period;
        // Indices 0..mCycle-1 are the distinct nodes of the loop; a closing node aliases node 0.
        // A loop whose seam is a cut (too short a period) is spliced like an open path.
        mCycle = closed ? int(mNodes.size()) - 1 : 0;
    }

    int n = int(mNodes.size());
    for (int i = 0; i < n; ++i) {
        int before = i - 1;
        int after = i + 1;
        if (mLoop && mCycle > 1) {
            int c = i % mCycle;
            before = (c - 1 + mCycle) % mCycle;
            after = (c + 1) % mCycle;
        } else if (before < 0 || after >= n) {
            continue; // the ends of an open path: s = q
        }
        mNodes[std::size_t(i)].s = squadControl(
            mNodes[std::size_t(before)].q, mNodes[std::size_t(i)].q, mNodes[std::size_t(after)].q);
    }
}

double PathEvaluator::wrap(double t) const {
    if (!std::isfinite(t)) {
        return mStart;
    }
    if (!mLoop) {
        return std::clamp(t, mStart, mEnd);
    }
    double period = mEnd - mStart;
    if (!(period > 0.0)) {
        return mStart;
    }
    double r = std::fmod(t - mStart, period);
    if (r < 0.0) {
        r += period;
    }
    if (r >= period) {
        r = 0.0;
    }
    return mStart + r;
}

int PathEvaluator::distinctNeighbour(int i, int step) const {
    int n = int(mNodes.size());
    const glm::dvec3& from = mNodes[std::size_t(i)].eye;
    int j = i;
    for (int k = 0; k < n; ++k) {
        j += step;
        if (mLoop && mCycle > 1) {
            j = ((j % mCycle) + mCycle) % mCycle;
        } else if (j < 0 || j >= n) {
            return -1;
        }
        if (!samePoint(mNodes[std::size_t(j)].eye, from)) {
            return j;
        }
    }
    return -1;
}

CameraPose PathEvaluator::at(double t) const {
    const Node& first = mNodes.front();
    const Node& last = mNodes.back();
    t = wrap(t);
    if (mNodes.size() == 1 || t <= first.t) {
        return {first.eye, first.q, first.fovY};
    }
    if (t >= last.t) {
        return {last.eye, last.q, last.fovY};
    }
    auto it = std::upper_bound(mNodes.begin(), mNodes.end(), t,
                               [](double value, const Node& node) { return value < node.t; });
    int i = std::clamp(int(it - mNodes.begin()) - 1, 0, int(mNodes.size()) - 2);
    const Node& a = mNodes[std::size_t(i)];
    const Node& b = mNodes[std::size_t(i + 1)];
    double span = b.t - a.t;
    double u = span > 0.0 ? ease(a.ease, (t - a.t) / span) : 1.0;
    int before = distinctNeighbour(i, -1);
    int after = distinctNeighbour(i + 1, +1);
    const glm::dvec3& p0 = before >= 0 ? mNodes[std::size_t(before)].eye : a.eye;
    const glm::dvec3& p3 = after >= 0 ? mNodes[std::size_t(after)].eye : b.eye;
    CameraPose pose;
    pose.eye = centripetalCatmullRom(p0, a.eye, b.eye, p3, u);
    pose.orientation = squad(a.q, b.q, a.s, b.s, u);
    pose.fovY = a.fovY + (b.fovY - a.fovY) * u;
    return pose;
}

} // namespace cliphud
