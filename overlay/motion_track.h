#pragma once
// One tracked object's motion as timed samples from its feed, and its pose at any time on the
// sender's clock: interpolated between the samples around that time, held before the first,
// and continued from the last with its velocity for at most a given time.
//
// Between two samples the position follows the cubic Hermite curve through both positions
// with their velocities when both samples carry one (so a 20 Hz feed of a car on a curve
// draws the curve, not a polygon), else the straight line; the orientation is slerped. Past
// the last sample the velocity is the sample's own, or the one derived from the last two
// samples. Samples may arrive out of order (inserted by time; a repeated time replaces the
// sample). At most kMaxMotionSamples are kept: the oldest go first. Plain math, no clock.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace cliphud {

inline constexpr std::size_t kMaxMotionSamples = 64;

struct MotionSample {
    double time = 0.0; // seconds on the sender's clock
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 velocity{0.0f};
    bool hasVelocity = false;
};

struct MotionPose {
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 velocity{0.0f};
    // Seconds past the last sample that the pose was continued (0 when interpolated or held).
    double extrapolated = 0.0;
};

class MotionTrack {
public:
    void add(const MotionSample& sample);
    // The pose at `time`; continues past the last sample for at most maxExtrapolation seconds
    // (then holds). Requires !empty().
    MotionPose at(double time, double maxExtrapolation) const;
    // Drops samples no longer needed to answer at(t) for any t >= `time` (keeps the last one
    // at or before it).
    void forgetBefore(double time);
    void clear() { mSamples.clear(); }

    bool empty() const { return mSamples.empty(); }
    std::size_t size() const { return mSamples.size(); }
    const MotionSample& last() const { return mSamples.back(); }

private:
    std::vector<MotionSample> mSamples; // by time, strictly increasing
};

} // namespace cliphud
