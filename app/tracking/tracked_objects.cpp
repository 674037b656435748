#include "app/tracking/tracked_objects.h"

#include "app/tracking/scene_tracks.h"

namespace cliphud {

std::vector<std::string> TrackedObjects::reset(const Scene& scene,
                                               const std::vector<TrackFileEntry>& file) {
    mObjects = sceneTrackedObjects(scene);
    mExtentFromNode.assign(mObjects.size(), 1);
    mIndex.clear();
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

std::string TrackedObjects::apply(const Scene& scene, const TrackUpdate& u) {
    auto it = mIndex.find(u.id);
    if (u.remove) {
        if (it != mIndex.end()) {
            std::size_t i = it->second;
            mIndex.erase(it);
            if (i + 1 != mObjects.size()) {
                mObjects[i] = std::move(mObjects.back());
                mExtentFromNode[i] = mExtentFromNode.back();
                mIndex[mObjects[i].id] = i;
            }
            mObjects.pop_back();
            mExtentFromNode.pop_back();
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
    }
    TrackedObject& o = mObjects[it->second];
    char& extentFromNode = mExtentFromNode[it->second];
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
    if (u.position) {
        o.position = *u.position;
        o.node = -1;
        extentFromNode = 0;
    }
    if (u.node) {
        o.node = node;
        extentFromNode = 1;
    }
    if (u.halfExtent) {
        o.halfExtent = *u.halfExtent;
        extentFromNode = 0;
    }
    keepPose(u, o);
    followNode(scene, o, extentFromNode != 0);
    return "";
}

void TrackedObjects::keepPose(const TrackUpdate& u, TrackedObject& o) {
    if (u.ego) {
        mEgoId = u.id;
    }
    if (u.orientation) {
        o.orientation = *u.orientation;
    }
    if (u.velocity) {
        o.velocity = *u.velocity;
    }
}

const std::vector<TrackedObject>& TrackedObjects::frame(const Scene& scene) {
    for (std::size_t i = 0; i < mObjects.size(); ++i) {
        if (mObjects[i].node >= 0) {
            followNode(scene, mObjects[i], mExtentFromNode[i] != 0);
        }
    }
    return mObjects;
}

const TrackedObject* TrackedObjects::find(const std::string& id) const {
    auto it = mIndex.find(id);
    return it == mIndex.end() ? nullptr : &mObjects[it->second];
}

} // namespace cliphud
