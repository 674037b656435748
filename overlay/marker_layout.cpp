#include "overlay/marker_layout.h"

#include "overlay/box_bounds.h"
#include "overlay/projection_batch.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <map>

namespace cliphud {

const char* markerStateName(MarkerState state) {
    switch (state) {
    case MarkerState::Inside:
        return "inside";
    case MarkerState::Outside:
        return "outside";
    case MarkerState::Behind:
        return "behind";
    case MarkerState::Occluded:
        return "occluded";
    }
    return "outside";
}

const char* borderEdgeName(BorderEdge edge) {
    switch (edge) {
    case BorderEdge::None:
        return "none";
    case BorderEdge::Left:
        return "left";
    case BorderEdge::Top:
        return "top";
    case BorderEdge::Right:
        return "right";
    case BorderEdge::Bottom:
        return "bottom";
    }
    return "none";
}

namespace {

float finiteOr(float v, float fallback) {
    return std::isfinite(v) ? v : fallback;
}

// Ids are compared for every object every frame: inline, 8 bytes at a time, no libc call.
bool sameId(const std::string& a, const std::string& b) {
    const std::size_t n = a.size();
    if (n != b.size()) {
        return false;
    }
    const char* pa = a.data();
    const char* pb = b.data();
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        std::uint64_t wa, wb;
        std::memcpy(&wa, pa + i, 8);
        std::memcpy(&wb, pb + i, 8);
        if (wa != wb) {
            return false;
        }
    }
    for (; i < n; ++i) {
        if (pa[i] != pb[i]) {
            return false;
        }
    }
    return true;
}

// Alpha from the distance: 1 up to fadeStart, linear down to fadeMinAlpha at fadeEnd.
float fadeAlpha(float distance, const MarkerLayoutOptions& o) {
    const float minAlpha = std::clamp(finiteOr(o.fadeMinAlpha, 1.0f), 0.0f, 1.0f);
    const float start = finiteOr(o.fadeStart, 0.0f);
    const float end = finiteOr(o.fadeEnd, start);
    if (distance <= start) {
        return 1.0f;
    }
    if (distance >= end) {
        return minAlpha;
    }
    const float t = (distance - start) / (end - start);
    return 1.0f + (minAlpha - 1.0f) * t;
}

// atan2(d.y, d.x) within 1.2e-5 rad (Abramowitz and Stegun 4.4.49 on [0, 1], then the octant):
// a fifth of libm's time, and the angle is wanted for every object every frame.
float angleOf(const glm::vec2& d) {
    const float ax = std::fabs(d.x), ay = std::fabs(d.y);
    const float hi = std::max(ax, ay), lo = std::min(ax, ay);
    if (!(hi > 0.0f)) {
        return 0.0f;
    }
    const float t = lo / hi;
    const float t2 = t * t;
    float a = t * (0.9998660f +
                   t2 * (-0.3302995f + t2 * (0.1801410f + t2 * (-0.0851330f + t2 * 0.0208351f))));
    if (ay > ax) {
        a = 1.57079633f - a;
    }
    if (d.x < 0.0f) {
        a = 3.14159265f - a;
    }
    return d.y < 0.0f ? -a : a;
}

// stabilise() (hysteresis.h) changes a result only where the inside state would flip or the
// target is nearly straight behind; everywhere else it returns the raw result and records it.
// Most markers are such, and skipping the call for them halves the layout's time. The cone test
// repeats hysteresis.cpp's arithmetic exactly (same double expressions), so the outcome is
// identical; tests/overlay checks it frame by frame against projectAndClipStable.
struct BehindCone {
    glm::dmat4 m;
    double halfW, halfH, radius;
    bool orthographic;
    BehindCone(const HudCamera& camera, const HysteresisOptions& h)
        : m(glm::dmat4(camera.viewProj)), halfW(0.5 * double(camera.viewport.width)),
          halfH(0.5 * double(camera.viewport.height)),
          radius(double(h.behindCone) * std::min(halfW, halfH)),
          orthographic(orthographicProjection(camera.viewProj)) {}
    bool contains(const glm::vec3& world) const {
        const glm::dvec4 c = m * glm::dvec4(glm::dvec3(world), 1.0);
        if (!(c.w < 0.0) && !orthographic) {
            return false;
        }
        const double px = c.x * halfW;
        const double py = c.y * halfH;
        return px * px + py * py <= (radius * c.w) * (radius * c.w);
    }
};

bool needsHysteresis(const MarkerHysteresis& state, const ClipResult& raw, const glm::vec3& world,
                     const BehindCone& cone) {
    if (!state.primed || state.holding || !raw.valid || raw.wasInside != state.inside) {
        return true;
    }
    return raw.behind && !raw.wasInside && cone.contains(world);
}

// Sort key: higher priority first, then nearer. Non-negative floats order like their bits.
std::uint64_t rankKey(int priority, float distance) {
    const std::uint32_t biased = std::uint32_t(priority) ^ 0x80000000u;
    std::uint32_t bits;
    const float d = distance > 0.0f ? distance : 0.0f; // also turns -0 into +0
    std::memcpy(&bits, &d, sizeof bits);
    return (std::uint64_t(~biased) << 32) | bits;
}

// The safe rectangle's border as one coordinate s, clockwise from the top-left corner.
struct Perimeter {
    float left, top, right, bottom, width, height, length;

    explicit Perimeter(const SafeRect& r)
        : left(r.left), top(r.top), right(r.right), bottom(r.bottom),
          width(std::max(0.0f, r.right - r.left)), height(std::max(0.0f, r.bottom - r.top)),
          length(2.0f * (width + height)) {}

    BorderEdge edgeOf(const glm::vec2& p) const {
        const float dl = std::fabs(p.x - left), dr = std::fabs(p.x - right);
        const float dt = std::fabs(p.y - top), db = std::fabs(p.y - bottom);
        const float m = std::min(std::min(dl, dr), std::min(dt, db));
        if (m == dt) {
            return BorderEdge::Top;
        }
        if (m == dr) {
            return BorderEdge::Right;
        }
        if (m == db) {
            return BorderEdge::Bottom;
        }
        return BorderEdge::Left;
    }

    float coordinate(const glm::vec2& p) const {
        switch (edgeOf(p)) {
        case BorderEdge::Top:
            return std::clamp(p.x - left, 0.0f, width);
        case BorderEdge::Right:
            return width + std::clamp(p.y - top, 0.0f, height);
        case BorderEdge::Bottom:
            return width + height + std::clamp(right - p.x, 0.0f, width);
        default:
            return 2.0f * width + height + std::clamp(bottom - p.y, 0.0f, height);
        }
    }

    glm::vec2 point(float s, BorderEdge& edge) const {
        if (s <= width) {
            edge = BorderEdge::Top;
            return {left + s, top};
        }
        s -= width;
        if (s <= height) {
            edge = BorderEdge::Right;
            return {right, top + s};
        }
        s -= height;
        if (s <= width) {
            edge = BorderEdge::Bottom;
            return {right - s, bottom};
        }
        s -= width;
        edge = BorderEdge::Left;
        return {left, bottom - std::min(s, height)};
    }
};

// Taken stretches of the border: disjoint open intervals (start, end), each the union of
// (p - spacing, p + spacing) of the arrows placed so far. A point is free when it lies in none.
class BorderCover {
public:
    BorderCover(float length, float spacing) : mLength(length), mSpacing(spacing) {}

    // The free point nearest s, or false when the border is full there.
    bool nearestFree(float s, float& out) const {
        auto it = mTaken.upper_bound(s);
        if (it == mTaken.begin()) {
            out = s;
            return true;
        }
        --it;
        if (!(it->first < s && s < it->second)) {
            out = s;
            return true;
        }
        const bool before = it->first >= 0.0f;
        const bool after = it->second <= mLength;
        if (before && after) {
            out = (s - it->first < it->second - s) ? it->first : it->second;
        } else if (before || after) {
            out = before ? it->first : it->second;
        } else {
            return false;
        }
        return true;
    }

    void take(float p) {
        float lo = p - mSpacing, hi = p + mSpacing;
        auto it = mTaken.upper_bound(lo);
        if (it != mTaken.begin() && std::prev(it)->second > lo) {
            --it;
        }
        while (it != mTaken.end() && it->first < hi) {
            lo = std::min(lo, it->first);
            hi = std::max(hi, it->second);
            it = mTaken.erase(it);
        }
        mTaken.emplace(lo, hi);
    }

private:
    float mLength, mSpacing;
    std::map<float, float> mTaken;
};

} // namespace

void MarkerLayout::reset() {
    mStates.clear();
    mIds.clear();
    mIdIndex.clear();
}

// One pass over the objects (the only one: they are large and far apart in memory) gathers what
// the layout needs and moves last frame's hysteresis onto them by id. The usual case (same objects
// in the same order) costs one inline compare per object; only a frame whose ids moved builds the
// hash index.
void MarkerLayout::gather(const std::vector<TrackedObject>& objects, const glm::vec3& eye) {
    const std::size_t n = objects.size();
    const std::size_t previous = mIds.size();
    mPositions.resize(n);
    mDistances.resize(n);
    mPriorities.resize(n);
    mTraits.resize(n);
    mRadii.resize(n);
    mNextStates.resize(n);
    mMoved.clear();
    for (std::size_t i = 0; i < n; ++i) {
        const TrackedObject& o = objects[i];
        mPositions[i] = o.position;
        const float d = glm::length(o.position - eye);
        mDistances[i] = std::isfinite(d) ? d : 0.0f;
        mPriorities[i] = o.priority;
        const bool boxed = o.halfExtent.x > 0.0f || o.halfExtent.y > 0.0f || o.halfExtent.z > 0.0f;
        mTraits[i] = std::uint8_t((o.stale ? kStale : 0u) | (boxed ? kBoxed : 0u));
        mRadii[i] = boxed ? glm::length(o.halfExtent) : 0.0f;
        if (i < previous && sameId(mIds[i], o.id)) {
            mNextStates[i] = mStates[i];
        } else {
            mNextStates[i] = MarkerHysteresis{};
            mMoved.push_back(std::uint32_t(i));
        }
    }
    if (mMoved.empty() && n == previous) {
        return;
    }
    mIdIndex.clear();
    for (std::size_t j = 0; j < previous; ++j) {
        mIdIndex.emplace(mIds[j], std::uint32_t(j));
    }
    for (std::uint32_t i : mMoved) {
        const auto it = mIdIndex.find(objects[i].id);
        if (it != mIdIndex.end()) {
            mNextStates[i] = mStates[it->second];
        }
    }
    mIds.resize(n);
    for (std::uint32_t i : mMoved) {
        mIds[i] = objects[i].id;
    }
}

void MarkerLayout::rank(const std::vector<TrackedObject>& objects,
                        const MarkerLayoutOptions& options) {
    const auto better = [&objects](const RankKey& a, const RankKey& b) {
        if (a.key != b.key) {
            return a.key < b.key;
        }
        const int c = objects[a.index].id.compare(objects[b.index].id);
        return c != 0 ? c < 0 : a.index < b.index;
    };
    const std::size_t keep = std::min(mKeys.size(), std::size_t(std::max(options.maxMarkers, 0)));
    if (keep == 0) {
        mKeys.clear();
        return;
    }
    if (keep < mKeys.size()) {
        // Select on the bare 64-bit keys (cheap compares), keep everything up to the keep-th
        // key (ties included), and let the full order settle the ties below.
        mKeyOnly.resize(mKeys.size());
        for (std::size_t k = 0; k < mKeys.size(); ++k) {
            mKeyOnly[k] = mKeys[k].key;
        }
        const auto nth = mKeyOnly.begin() + std::ptrdiff_t(keep - 1);
        std::nth_element(mKeyOnly.begin(), nth, mKeyOnly.end());
        const std::uint64_t last = *nth;
        const auto end = std::partition(mKeys.begin(), mKeys.end(),
                                        [last](const RankKey& k) { return k.key <= last; });
        mKeys.erase(end, mKeys.end());
    }
    if (mKeys.size() < 64) {
        std::sort(mKeys.begin(), mKeys.end(), better);
    } else {
        // Thousands of candidates when maxMarkers is large: a stable radix sort on the keys
        // (passes whose byte is the same everywhere skipped), then equal keys by id.
        radixSort(mKeys, mKeysScratch);
        for (std::size_t a = 0; a < mKeys.size();) {
            std::size_t b = a + 1;
            while (b < mKeys.size() && mKeys[b].key == mKeys[a].key) {
                ++b;
            }
            if (b - a > 1) {
                std::sort(mKeys.begin() + std::ptrdiff_t(a), mKeys.begin() + std::ptrdiff_t(b),
                          better);
            }
            a = b;
        }
    }
    mKeys.resize(keep);
}

void MarkerLayout::radixSort(std::vector<RankKey>& keys, std::vector<RankKey>& scratch) {
    const std::size_t n = keys.size();
    scratch.resize(n);
    for (unsigned shift = 0; shift < 64; shift += 8) {
        std::size_t count[256] = {};
        for (const RankKey& k : keys) {
            ++count[(k.key >> shift) & 0xffu];
        }
        if (count[(keys[0].key >> shift) & 0xffu] == n) {
            continue;
        }
        std::size_t offset = 0;
        for (std::size_t& c : count) {
            const std::size_t here = c;
            c = offset;
            offset += here;
        }
        for (const RankKey& k : keys) {
            scratch[count[(k.key >> shift) & 0xffu]++] = k;
        }
        keys.swap(scratch);
    }
}

void MarkerLayout::stack(const SafeRect& safe, const MarkerLayoutOptions& options) {
    const Perimeter border(safe);
    const float spacing = std::max(finiteOr(options.arrowSize, 0.0f),
                                   options.labels ? finiteOr(options.labelHeight, 0.0f) : 0.0f);
    if (!options.stacking || !(spacing > 0.0f) || !(border.length > 0.0f)) {
        for (std::uint32_t i : mArrows) {
            PlacedMarker& m = mMarkers[i];
            m.arrow = m.screen;
            m.edge = border.edgeOf(m.screen);
        }
        return;
    }
    BorderCover cover(border.length, spacing);
    for (std::uint32_t i : mArrows) {
        PlacedMarker& m = mMarkers[i];
        float s = 0.0f;
        if (!cover.nearestFree(border.coordinate(m.screen), s)) {
            m.visible = false;
            m.crowded = true;
            continue;
        }
        cover.take(s);
        m.arrow = border.point(s, m.edge);
    }
}

const std::vector<PlacedMarker>& MarkerLayout::update(const std::vector<TrackedObject>& objects,
                                                      const HudCamera& camera,
                                                      const MarkerLayoutOptions& options,
                                                      const std::vector<std::uint8_t>& occluded) {
    const std::size_t n = objects.size();
    mMarkers.resize(n); // every element is overwritten below
    mVisible.clear();
    mKeys.clear();
    mArrows.clear();

    ClipOptions clip;
    clip.depth = camera.depth;
    clip.infiniteFarPlane = camera.infiniteFarPlane;
    clip.safeArea = options.safeArea;
    const Insets& in = options.safeArea;
    const float smallestInset = std::min(std::min(in.left, in.right), std::min(in.top, in.bottom));
    // Inside means inside the safe rectangle (exactly so for equal insets): see the header.
    clip.insideMarginPx = std::isfinite(smallestInset) ? -std::max(smallestInset, 0.0f) : 0.0f;

    gather(objects, camera.eye);
    mScreenX.resize(n);
    mScreenY.resize(n);
    mDirX.resize(n);
    mDirY.resize(n);
    mDepth.resize(n);
    mFlags.resize(n);
    const ClipBatchOutput out{mScreenX.data(), mScreenY.data(), mDirX.data(),
                              mDirY.data(),    mDepth.data(),   mFlags.data()};
    projectAndClipBatch(mPositions.data(), n, camera.viewProj, camera.viewport, clip, out);

    const BehindCone cone(camera, options.hysteresis);
    const BoxProjector boxes(camera.viewProj, camera.viewport, camera.depth);
    const SafeRect safe = safeRectangle(camera.viewport, options.safeArea);
    const bool haveOcclusion = occluded.size() == n;
    const float dim = std::clamp(finiteOr(options.occludedAlpha, 1.0f), 0.0f, 1.0f);
    const float staleDim = std::clamp(finiteOr(options.staleAlpha, 1.0f), 0.0f, 1.0f);
    constexpr float kInvisible = 1.0f / 512.0f; // rounds to alpha 0 in 8 bits
    for (std::size_t i = 0; i < n; ++i) {
        PlacedMarker m; // built here and stored once
        const ClipResult raw = clipResultAt(out, i);
        MarkerHysteresis& state = mNextStates[i];
        ClipResult r = raw;
        if (needsHysteresis(state, raw, mPositions[i], cone)) {
            r = stabilise(state, raw, mPositions[i], camera.viewProj, camera.viewport, clip,
                          options.hysteresis);
        } else {
            state.inside = raw.wasInside;
            state.lastDirection = raw.direction;
        }
        m.valid = r.valid;
        m.stale = (mTraits[i] & kStale) != 0;
        m.screen = {finiteOr(r.screen.x, 0.0f), finiteOr(r.screen.y, 0.0f)};
        m.arrow = m.screen;
        if (!r.valid) {
            mMarkers[i] = m;
            continue;
        }
        m.direction = r.direction;
        m.depth = r.depth;
        m.distance = mDistances[i];
        m.alpha = fadeAlpha(m.distance, options) * (m.stale ? staleDim : 1.0f);
        bool hidden = false;
        if (r.wasInside) {
            m.occluded = haveOcclusion && occluded[i] != 0;
            m.state = m.occluded ? MarkerState::Occluded : MarkerState::Inside;
            if (m.occluded) {
                hidden = options.occlusion == OcclusionMode::Hide;
                m.alpha *= options.occlusion == OcclusionMode::Dim ? dim : 1.0f;
            }
        } else {
            m.state = r.behind ? MarkerState::Behind : MarkerState::Outside;
            m.angle = angleOf(r.direction);
            // A box whose centre is out of view may still reach into the safe rectangle (a
            // truck beside the camera): it is framed where it shows, not an arrow. The sphere
            // test on the gathered centre and radius keeps this cheap for the many boxes far
            // out of view: their objects are not even read.
            BoxBounds b;
            if ((mTraits[i] & kBoxed) && boxes.sphereMayShow(mPositions[i], mRadii[i]) &&
                boxes.bound(objects[i].position, objects[i].orientation, objects[i].halfExtent,
                            b) &&
                b.min.x <= safe.right && b.max.x >= safe.left && b.min.y <= safe.bottom &&
                b.max.y >= safe.top) {
                m.hasBounds = true;
                m.boundsMin = b.min;
                m.boundsMax = b.max;
            }
            hidden = !options.arrows && !m.hasBounds;
        }
        if (!hidden && m.alpha >= kInvisible) {
            mKeys.push_back({rankKey(mPriorities[i], m.distance), std::uint32_t(i)});
        }
        mMarkers[i] = m;
    }
    mStates.swap(mNextStates);

    rank(objects, options);
    for (std::size_t k = 0; k < mKeys.size(); ++k) {
        const std::uint32_t i = mKeys[k].index;
        PlacedMarker& m = mMarkers[i];
        m.rank = std::uint32_t(k);
        m.visible = true;
        if (m.state == MarkerState::Inside || m.state == MarkerState::Occluded) {
            BoxBounds b;
            if ((mTraits[i] & kBoxed) && boxes.bound(objects[i].position, objects[i].orientation,
                                                     objects[i].halfExtent, b)) {
                m.hasBounds = true;
                m.boundsMin = b.min;
                m.boundsMax = b.max;
            }
        } else if (!m.hasBounds) {
            mArrows.push_back(i);
        }
    }
    stack(safe, options);

    const float gap = std::max(finiteOr(options.labelGap, 0.0f), 0.0f);
    const float arrowSize = std::max(finiteOr(options.arrowSize, 0.0f), 0.0f);
    const float markerSize = std::max(finiteOr(options.markerSize, 0.0f), 0.0f);
    for (const RankKey& key : mKeys) {
        PlacedMarker& m = mMarkers[key.index];
        if (!m.visible) {
            continue;
        }
        mVisible.push_back(key.index);
        m.showLabel = options.labels;
        if (m.hasBounds || m.state == MarkerState::Inside || m.state == MarkerState::Occluded) {
            // Centred below the marker.
            const float below = m.hasBounds ? m.boundsMax.y : m.screen.y + markerSize;
            const float x = m.hasBounds ? 0.5f * (m.boundsMin.x + m.boundsMax.x) : m.screen.x;
            m.label = {x, below + gap};
            m.labelAlign = {0.5f, 0.0f};
        } else {
            // Inward from the arrow's base, the text on the side away from the border.
            m.label = m.arrow - m.direction * (arrowSize + gap);
            m.labelAlign = 0.5f + 0.5f * m.direction;
        }
    }
    return mMarkers;
}

} // namespace cliphud
