#include "app/tracking/tracked_objects.h"

#include "app/tracking/scene_tracks.h"

#include <cmath>

namespace cliphud {

std::vector<std::string> TrackedObjects::reset(const Scene& scene,
                                               const std::vector<TrackFileEntry>& file) {
    mObjects = sceneTrackedObjects(scene);
    mExtentFromNode.assign(mObjects.size(), 1);
    mMotion.assign(mObjects.size(), Motion{});
    mIndex.clear();
    mHasEgo = false;
    mEgo = TrackedObject{};
    mEgoMotion = Motion{};
    mFramed = false;
    for (std::size_t i = 0; i < mObjects.size(); ++i) {
        mIndex[mObjects[i].id] = i;
    }
    std::vector<std::string> errors;
    for (const TrackFileEntry& entry : file) {
        std::string error = apply(scene, entry.update);
        if (!error.empty()) {
            errors.push_back(entry.where + "." + error);
        }
    }
    return errors;
}

void TrackedObjects::removeAt(std::size_t i) {
    mIndex.erase(mObjects[i].id);
    if (i + 1 != mObjects.size()) {
        mObjects[i] = std::move(mObjects.back());
        mExtentFromNode[i] = mExtentFromNode.back();
        mMotion[i] = std::move(mMotion.back());
        mIndex[mObjects[i].id] = i;
    }
    mObjects.pop_back();
    mExtentFromNode.pop_back();
    mMotion.pop_back();
}

void TrackedObjects::addSample(TrackedObject& o, Motion& m, const TrackUpdate& u, double arrival) {
    MotionSample s;
    s.time = *u.time;
    const bool hasLast = !m.track.empty();
    s.position = u.position ? *u.position : hasLast ? m.track.last().position : o.position;
    s.orientation = u.orientation ? *u.orientation
                    : hasLast     ? m.track.last().orientation
                                  : o.orientation;
    if (u.velocity) {
        s.velocity = *u.velocity;
        s.hasVelocity = true;
    }
    m.track.add(s);
    // A sample can move the path at the time last shown (most often one for a time the object
    // was already continued past): keep the pose shown then and fade the difference out.
    if (mFramed && m.timed) {
        m.correction = o.position - m.track.at(mLastSenderTime, mLastMaxExtrapolation).position;
    }
    m.timed = true;
    m.lastArrival = arrival;
}

std::string TrackedObjects::apply(const Scene& scene, const TrackUpdate& u, double arrival) {
    if (u.ego) {
        if (u.position || u.orientation || u.velocity) {
            mHasEgo = true;
            mEgo.id = u.id;
            mEgo.label = u.label.value_or(mEgo.label.empty() ? u.id : mEgo.label);
            if (u.halfExtent) {
                mEgo.halfExtent = *u.halfExtent;
            }
            if (u.time && (u.position || !mEgoMotion.track.empty())) {
                addSample(mEgo, mEgoMotion, u, arrival);
            } else {
                mEgo.position = u.position.value_or(mEgo.position);
                mEgo.orientation = u.orientation.value_or(mEgo.orientation);
                mEgo.velocity = u.velocity.value_or(mEgo.velocity);
                mEgoMotion = Motion{};
            }
        }
        return "";
    }
    auto it = mIndex.find(u.id);
    if (u.remove && mHasEgo && mEgo.id.compare(0, u.id.size(), u.id) == 0 &&
        (u.removeAll || mEgo.id.size() == u.id.size())) {
        mHasEgo = false;
        mEgoMotion = Motion{};
    }
    if (u.remove && u.removeAll) {
        for (std::size_t i = mObjects.size(); i-- > 0;) {
            if (mObjects[i].id.compare(0, u.id.size(), u.id) == 0) {
                removeAt(i);
            }
        }
        return "";
    }
    if (u.remove) {
        if (it != mIndex.end()) {
            removeAt(it->second);
        }
        return "";
    }
    int node = -1;
    if (u.node) {
        std::string error;
        node = findNodeByName(scene, *u.node, error);
        if (node < 0) {
            return "node: " + error;
        }
    }
    if (it == mIndex.end()) {
        if (!u.position && !u.node) {
            return "position: a new object needs a position or a node";
        }
        TrackedObject fresh;
        fresh.id = u.id;
        fresh.label = u.id;
        it = mIndex.emplace(u.id, mObjects.size()).first;
        mObjects.push_back(std::move(fresh));
        mExtentFromNode.push_back(0);
        mMotion.emplace_back();
    }
    TrackedObject& o = mObjects[it->second];
    char& extentFromNode = mExtentFromNode[it->second];
    Motion& m = mMotion[it->second];
    if (u.label) {
        o.label = *u.label;
    }
    if (u.kind) {
        o.kind = *u.kind;
    }
    if (u.priority) {
        o.priority = *u.priority;
    }
    if (u.colour) {
        o.colour = *u.colour;
    }
    const bool timedMotion = u.time && !u.node && (u.position || !m.track.empty());
    if (timedMotion) {
        if (m.track.empty()) {
            o.position = *u.position; // shown here until the first frame samples it
            o.orientation = u.orientation.value_or(o.orientation);
        }
        o.node = -1;
        extentFromNode = 0;
        addSample(o, m, u, arrival);
    } else {
        if (u.position || u.node) {
            const double expiresAt = m.expiresAt;
            m = Motion{}; // placed by hand: no path to follow
            m.expiresAt = expiresAt;
        }
        if (u.position) {
            o.position = *u.position;
            o.node = -1;
            extentFromNode = 0;
        }
        if (u.orientation) {
            o.orientation = *u.orientation;
        }
        if (u.velocity) {
            o.velocity = *u.velocity;
        }
        if (u.time) {
            m.lastArrival = arrival; // a timed update without motion still counts as one
        }
    }
    if (u.lifetime) {
        m.expiresAt = arrival + *u.lifetime;
    }
    if (u.node) {
        o.node = node;
        extentFromNode = 1;
    }
    if (u.halfExtent) {
        o.halfExtent = *u.halfExtent;
        extentFromNode = 0;
    }
    followNode(scene, o, extentFromNode != 0);
    return "";
}

void TrackedObjects::place(TrackedObject& o, Motion& m, const TrackingFrame& f, double dt) {
    const MotionPose pose = m.track.at(f.senderTime, f.options.maxExtrapolation);
    if (dt > 0.0) {
        m.correction *= float(std::exp(-dt / kCorrectionSeconds));
    }
    if (!std::isfinite(m.correction.x + m.correction.y + m.correction.z)) {
        m.correction = glm::vec3(0.0f);
    }
    o.position = pose.position + m.correction;
    o.orientation = pose.orientation;
    o.velocity = pose.velocity;
    o.stale = f.now - m.lastArrival > double(f.options.staleAfter);
    // Samples older than any time still to be shown are not needed (the shown time only
    // advances, but keep a margin for a sender clock that is re-estimated slightly back).
    m.track.forgetBefore(f.senderTime - 1.0);
}

const std::vector<TrackedObject>& TrackedObjects::frame(const Scene& scene,
                                                        const TrackingFrame& f) {
    const double dt = mFramed ? f.senderTime - mLastSenderTime : 0.0;
    for (std::size_t i = 0; i < mObjects.size();) {
        Motion& m = mMotion[i];
        if ((m.timed && f.now - m.lastArrival > double(f.options.removeAfter)) ||
            f.now > m.expiresAt) {
            removeAt(i);
            continue;
        }
        if (mObjects[i].node >= 0) {
            followNode(scene, mObjects[i], mExtentFromNode[i] != 0);
        } else if (m.timed && !m.track.empty()) {
            place(mObjects[i], m, f, dt);
        }
        ++i;
    }
    if (mHasEgo && mEgoMotion.timed &&
        f.now - mEgoMotion.lastArrival > double(f.options.removeAfter)) {
        mHasEgo = false;
        mEgoMotion = Motion{};
    }
    if (mHasEgo && mEgoMotion.timed && !mEgoMotion.track.empty()) {
        place(mEgo, mEgoMotion, f, dt);
    }
    mLastSenderTime = f.senderTime;
    mLastMaxExtrapolation = f.options.maxExtrapolation;
    mFramed = true;
    return mObjects;
}

void TrackedObjects::clearMotion() {
    for (Motion& m : mMotion) {
        m.track.clear();
        m.correction = glm::vec3(0.0f);
    }
    mEgoMotion.track.clear();
    mEgoMotion.correction = glm::vec3(0.0f);
    mFramed = false;
}

const TrackedObject* TrackedObjects::find(const std::string& id) const {
    auto it = mIndex.find(id);
    return it == mIndex.end() ? nullptr : &mObjects[it->second];
}

} // namespace cliphud
