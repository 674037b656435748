#include "app/io/markers_file.h"

#include "app/exit_codes.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace cliphud {

std::string markersLine(int frame, double seconds, const std::vector<TrackedObject>& objects,
                        const std::vector<PlacedMarker>& markers) {
    nlohmann::json line;
    line["frame"] = frame;
    line["t"] = seconds;
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < objects.size() && i < markers.size(); ++i) {
        const TrackedObject& o = objects[i];
        const PlacedMarker& m = markers[i];
        list.push_back(
            {{"id", o.id},
             {"label", o.label},
             {"kind", o.kind},
             {"state", markerStateName(m.state)},
             {"wasInside", m.state == MarkerState::Inside || m.state == MarkerState::Occluded},
             {"behind", m.state == MarkerState::Behind},
             {"occluded", m.occluded},
             {"visible", m.visible},
             {"valid", m.valid},
             {"screen", {m.screen.x, m.screen.y}},
             {"arrow", {m.arrow.x, m.arrow.y}},
             {"edge", borderEdgeName(m.edge)},
             {"angle", m.angle},
             {"distance", m.distance},
             {"stale", m.stale}});
        // The bracket's rectangle, only for a box drawn framed: an absent key reads as "no
        // bracket" more plainly than a null or a zero rectangle.
        if (m.hasBounds && m.visible) {
            list.back()["bounds"] = {m.boundsMin.x, m.boundsMin.y, m.boundsMax.x, m.boundsMax.y};
        }
    }
    line["objects"] = std::move(list);
    return line.dump();
}

namespace {

// A stream does not keep errno; right after the failed write it still holds the system's reason.
std::string failure() {
    return std::strerror(errno != 0 ? errno : EIO);
}

} // namespace

MarkersFile::MarkersFile(std::string path)
    : mPath(std::move(path)), mPartial(mPath + ".partial"),
      mOut(mPartial, std::ios::binary | std::ios::trunc) {
    if (!mOut) {
        throw OutputError(mPath + ": cannot write: " + failure());
    }
}

MarkersFile::~MarkersFile() {
    if (!mFinished) {
        mOut.close();
        std::remove(mPartial.c_str());
    }
}

void MarkersFile::write(int frame, double seconds, const std::vector<TrackedObject>& objects,
                        const std::vector<PlacedMarker>& markers) {
    mOut << markersLine(frame, seconds, objects, markers) << '\n';
    if (!mOut) {
        throw OutputError(mPath + ": cannot write: " + failure());
    }
}

void MarkersFile::finish() {
    mOut.flush();
    bool ok = bool(mOut);
    std::string why = ok ? "" : failure();
    mOut.close();
    if (ok && !mOut) {
        ok = false;
        why = failure();
    }
    std::error_code ec;
    if (ok) {
        std::filesystem::rename(mPartial, mPath, ec);
    }
    if (!ok || ec) {
        std::remove(mPartial.c_str());
        throw OutputError(mPath + ": cannot write: " + (ec ? ec.message() : why));
    }
    mFinished = true;
}

} // namespace cliphud
