#include "overlay/motion_track.h"

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

glm::vec3 velocityAtEnd(const std::vector<MotionSample>& s) {
    const MotionSample& b = s.back();
    if (b.hasVelocity) {
        return b.velocity;
    }
    if (s.size() < 2) {
        return glm::vec3(0.0f);
    }
    const MotionSample& a = s[s.size() - 2];
    return (b.position - a.position) / float(b.time - a.time);
}

} // namespace

void MotionTrack::add(const MotionSample& sample) {
    if (!std::isfinite(sample.time)) {
        return;
    }
    auto it = std::lower_bound(mSamples.begin(), mSamples.end(), sample.time,
                               [](const MotionSample& s, double t) { return s.time < t; });
    if (it != mSamples.end() && it->time == sample.time) {
        *it = sample;
        return;
    }
    mSamples.insert(it, sample);
    if (mSamples.size() > kMaxMotionSamples) {
        mSamples.erase(mSamples.begin());
    }
}

MotionPose MotionTrack::at(double time, double maxExtrapolation) const {
    MotionPose pose;
    const MotionSample& first = mSamples.front();
    const MotionSample& last = mSamples.back();
    if (!(time > first.time)) { // also NaN
        pose.position = first.position;
        pose.orientation = first.orientation;
        pose.velocity = first.hasVelocity ? first.velocity : glm::vec3(0.0f);
        return pose;
    }
    if (time >= last.time) {
        const double ahead = std::min(time - last.time, std::max(0.0, maxExtrapolation));
        pose.velocity = velocityAtEnd(mSamples);
        pose.position = last.position + pose.velocity * float(ahead);
        pose.orientation = last.orientation;
        pose.extrapolated = ahead;
        return pose;
    }
    auto it = std::upper_bound(mSamples.begin(), mSamples.end(), time,
                               [](double t, const MotionSample& s) { return t < s.time; });
    const MotionSample& b = *it;
    const MotionSample& a = *(it - 1);
    const double span = b.time - a.time;
    const float u = float((time - a.time) / span);
    const glm::vec3 chord = (b.position - a.position) / float(span);
    if (a.hasVelocity && b.hasVelocity) {
        // Cubic Hermite: positions and velocities (scaled to the unit interval) at both ends.
        const float u2 = u * u, u3 = u2 * u;
        const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
        const float h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
        const float s = float(span);
        pose.position =
            h00 * a.position + h10 * s * a.velocity + h01 * b.position + h11 * s * b.velocity;
        const float d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1;
        const float d01 = -6 * u2 + 6 * u, d11 = 3 * u2 - 2 * u;
        pose.velocity =
            (d00 * a.position + d01 * b.position) / s + d10 * a.velocity + d11 * b.velocity;
    } else {
        pose.position = glm::mix(a.position, b.position, u);
        pose.velocity = chord;
    }
    pose.orientation = glm::slerp(a.orientation, b.orientation, u);
    return pose;
}

void MotionTrack::forgetBefore(double time) {
    auto it = std::upper_bound(mSamples.begin(), mSamples.end(), time,
                               [](double t, const MotionSample& s) { return t < s.time; });
    // Keep the sample at or before `time` (and one more, for a derived velocity).
    const std::ptrdiff_t keepFrom = std::max<std::ptrdiff_t>(0, (it - mSamples.begin()) - 2);
    mSamples.erase(mSamples.begin(), mSamples.begin() + keepFrom);
}

} // namespace cliphud
