#include "app/hud/hud_draw.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace cliphud {

namespace {

constexpr std::size_t kMaxLabelBytes = 64; // per label, so one marker never needs many vertices
// Vertices one marker can add at most: label glyphs and box, outline and fill of the shape.
constexpr unsigned kMarkerVertexBudget = 4 * (kMaxLabelBytes + 20) + 512;

std::size_t writeUnsigned(unsigned v, char* out) {
    char digits[12];
    std::size_t n = 0;
    do {
        digits[n++] = char('0' + v % 10);
        v /= 10;
    } while (v != 0);
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = digits[n - 1 - i];
    }
    return n;
}

// Tenths as "12.3".
std::size_t writeTenths(unsigned tenths, char* out) {
    std::size_t n = writeUnsigned(tenths / 10, out);
    out[n++] = '.';
    out[n++] = char('0' + tenths % 10);
    return n;
}

ImU32 colourOf(const glm::vec4& c, float alpha) {
    const float a = std::isfinite(c.a) ? std::clamp(c.a, 0.0f, 1.0f) : 1.0f;
    const float out = std::clamp(a * alpha, 0.0f, 1.0f);
    return IM_COL32(linearToSrgb8(c.r), linearToSrgb8(c.g), linearToSrgb8(c.b),
                    int(out * 255.0f + 0.5f));
}

ImU32 scaleAlpha(ImU32 colour, float alpha) {
    const unsigned a = (colour >> IM_COL32_A_SHIFT) & 0xffu;
    const unsigned scaled = unsigned(float(a) * std::clamp(alpha, 0.0f, 1.0f) + 0.5f);
    return (colour & ~IM_COL32_A_MASK) | (scaled << IM_COL32_A_SHIFT);
}

ImVec2 im(const glm::vec2& v) {
    return ImVec2(v.x, v.y);
}

// Rings from a unit circle computed once: ImGui's AddCircle with a segment count evaluates sin
// and cos for every point of every ring.
constexpr int kRingSegments = 16;

const std::array<ImVec2, kRingSegments>& unitCircle() {
    static const std::array<ImVec2, kRingSegments> points = [] {
        std::array<ImVec2, kRingSegments> p{};
        for (int k = 0; k < kRingSegments; ++k) {
            const double a = 2.0 * 3.14159265358979323846 * k / kRingSegments;
            p[std::size_t(k)] = ImVec2(float(std::cos(a)), float(std::sin(a)));
        }
        return p;
    }();
    return points;
}

void drawRing(ImDrawList& list, const glm::vec2& p, ImU32 colour, ImU32 outline,
              const HudStyle& style) {
    const auto& unit = unitCircle();
    ImVec2 points[kRingSegments];
    for (int k = 0; k < kRingSegments; ++k) {
        points[k] = ImVec2(p.x + style.markerSize * unit[std::size_t(k)].x,
                           p.y + style.markerSize * unit[std::size_t(k)].y);
    }
    list.AddPolyline(points, kRingSegments, outline, ImDrawFlags_Closed, style.thickness + 2.0f);
    list.AddPolyline(points, kRingSegments, colour, ImDrawFlags_Closed, style.thickness);
}

// Four corner brackets around the projected box, at least a ring's size so far objects stay
// visible.
void drawBrackets(ImDrawList& list, glm::vec2 lo, glm::vec2 hi, ImU32 colour, ImU32 outline,
                  const HudStyle& style) {
    const glm::vec2 centre = 0.5f * (lo + hi);
    const glm::vec2 half = glm::max(0.5f * (hi - lo), glm::vec2(style.markerSize));
    lo = centre - half;
    hi = centre + half;
    // A box framed at the screen edge (a vehicle beside the camera) has its bound on the edge:
    // pulled in by half the outline's width and ImGui's 1 px anti-aliasing fringe, so the legs
    // there are drawn whole.
    const float inset = 0.5f * (style.thickness + 2.0f) + 1.0f;
    const glm::vec2 clipLo(list.GetClipRectMin().x + inset, list.GetClipRectMin().y + inset);
    const glm::vec2 clipHi(list.GetClipRectMax().x - inset, list.GetClipRectMax().y - inset);
    for (int a = 0; a < 2; ++a) {
        if (clipLo[a] < clipHi[a] && lo[a] < clipHi[a] && hi[a] > clipLo[a]) {
            lo[a] = std::max(lo[a], clipLo[a]);
            hi[a] = std::min(hi[a], clipHi[a]);
        }
    }
    const float leg = std::min(0.35f * std::min(half.x, half.y) * 2.0f, 14.0f);
    const glm::vec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    const glm::vec2 along[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}; // toward the next corner
    for (int pass = 0; pass < 2; ++pass) {
        const ImU32 c = pass == 0 ? outline : colour;
        const float t = pass == 0 ? style.thickness + 2.0f : style.thickness;
        for (int k = 0; k < 4; ++k) {
            const glm::vec2 corner = corners[k];
            const ImVec2 points[3] = {im(corner - along[(k + 3) % 4] * leg), im(corner),
                                      im(corner + along[k] * leg)};
            list.AddPolyline(points, 3, c, 0, t);
        }
    }
}

void drawArrow(ImDrawList& list, const PlacedMarker& m, ImU32 colour, ImU32 outline,
               const HudStyle& style) {
    const glm::vec2 d = m.direction;
    const glm::vec2 n(-d.y, d.x);
    const glm::vec2 base = m.arrow - d * style.arrowSize;
    const ImVec2 tip = im(m.arrow);
    const ImVec2 a = im(base + n * (0.5f * style.arrowSize));
    const ImVec2 b = im(base - n * (0.5f * style.arrowSize));
    list.AddTriangleFilled(tip, a, b, colour);
    list.AddTriangle(tip, a, b, outline, 1.5f);
}

// A label's text and its box, decided before anything is drawn.
struct LabelPlan {
    ImVec2 pos{0.0f, 0.0f}, extent{0.0f, 0.0f}; // text origin and size
    std::uint32_t text = 0, length = 0;         // in the text arena
    bool shown = false;
};

LabelPlan planLabel(const ImDrawList& list, const ImFont* font, float size, const PlacedMarker& m,
                    const TrackedObject& o, std::vector<char>& arena) {
    LabelPlan plan;
    char text[kMaxLabelBytes + 24];
    const std::string& name = o.label.empty() ? o.id : o.label;
    std::size_t n = std::min(name.size(), kMaxLabelBytes);
    std::memcpy(text, name.data(), n);
    if (n > 0) {
        text[n++] = ' ';
        text[n++] = ' ';
    }
    n += formatDistance(m.distance, text + n);
    plan.text = std::uint32_t(arena.size());
    plan.length = std::uint32_t(n);
    arena.insert(arena.end(), text, text + n);
    plan.extent = font->CalcTextSizeA(size, 1e30f, 0.0f, text, text + n);
    const ImVec2 clipLo = list.GetClipRectMin(), clipHi = list.GetClipRectMax();
    constexpr float pad = kLabelPadding;
    ImVec2 pos(m.label.x - m.labelAlign.x * plan.extent.x,
               m.label.y - m.labelAlign.y * plan.extent.y);
    pos.x = std::max(clipLo.x + pad, std::min(pos.x, clipHi.x - pad - plan.extent.x));
    pos.y = std::max(clipLo.y + pad, std::min(pos.y, clipHi.y - pad - plan.extent.y));
    plan.pos = pos;
    plan.shown = true;
    return plan;
}

// Label boxes taken so far, bucketed in 32 px cells of the clip rectangle, so each new label is
// tested against its neighbours only: linear in the number of labels.
class LabelGrid {
public:
    void reset(ImVec2 lo, ImVec2 hi) {
        mLo = lo;
        mCols = cellCount(hi.x - lo.x);
        mRows = cellCount(hi.y - lo.y);
        mHeads.assign(std::size_t(mCols) * std::size_t(mRows), -1);
        mNodes.clear();
        mBoxes.clear();
    }
    // Takes the box unless it overlaps one taken before; says whether it did.
    bool take(ImVec2 lo, ImVec2 hi) {
        int c0, r0, c1, r1;
        cells(lo, hi, c0, r0, c1, r1);
        for (int r = r0; r <= r1; ++r) {
            for (int c = c0; c <= c1; ++c) {
                for (int k = mHeads[std::size_t(r * mCols + c)]; k >= 0;
                     k = mNodes[std::size_t(k)].next) {
                    const ImVec4& b = mBoxes[mNodes[std::size_t(k)].box];
                    if (lo.x < b.z && b.x < hi.x && lo.y < b.w && b.y < hi.y) {
                        return false;
                    }
                }
            }
        }
        const std::uint32_t box = std::uint32_t(mBoxes.size());
        mBoxes.push_back(ImVec4(lo.x, lo.y, hi.x, hi.y));
        for (int r = r0; r <= r1; ++r) {
            for (int c = c0; c <= c1; ++c) {
                int& head = mHeads[std::size_t(r * mCols + c)];
                mNodes.push_back({head, box});
                head = int(mNodes.size() - 1);
            }
        }
        return true;
    }

private:
    static constexpr float kCell = 32.0f;
    static int cellCount(float extent) {
        return std::clamp(int(std::isfinite(extent) ? extent / kCell : 0.0f) + 1, 1, 4096);
    }
    void cells(ImVec2 lo, ImVec2 hi, int& c0, int& r0, int& c1, int& r1) const {
        const auto cell = [](float v, int count) {
            return std::clamp(int(std::isfinite(v) ? v / kCell : 0.0f), 0, count - 1);
        };
        c0 = cell(lo.x - mLo.x, mCols);
        c1 = cell(hi.x - mLo.x, mCols);
        r0 = cell(lo.y - mLo.y, mRows);
        r1 = cell(hi.y - mLo.y, mRows);
    }
    struct Node {
        int next;
        std::uint32_t box;
    };
    ImVec2 mLo{0.0f, 0.0f};
    int mCols = 1, mRows = 1;
    std::vector<int> mHeads;
    std::vector<Node> mNodes;
    std::vector<ImVec4> mBoxes;
};

void drawLabel(ImDrawList& list, const ImFont* font, float size, const LabelPlan& plan,
               const std::vector<char>& arena, ImU32 colour, ImU32 back) {
    constexpr float pad = kLabelPadding;
    list.AddRectFilled(ImVec2(plan.pos.x - pad, plan.pos.y - pad),
                       ImVec2(plan.pos.x + plan.extent.x + pad, plan.pos.y + plan.extent.y + pad),
                       back);
    const char* text = arena.data() + plan.text;
    list.AddText(font, size, plan.pos, colour, text, text + plan.length);
}

} // namespace

std::size_t formatDistance(float metres, char* buf) {
    std::size_t n = 0;
    if (!(metres >= 0.0f) || !std::isfinite(metres)) {
        std::memcpy(buf, "? m", 3);
        return 3;
    }
    if (metres < 9.95f) {
        n = writeTenths(unsigned(metres * 10.0f + 0.5f), buf);
        buf[n++] = ' ';
    } else if (metres < 999.5f) {
        n = writeUnsigned(unsigned(metres + 0.5f), buf);
        buf[n++] = ' ';
    } else {
        const float km = metres / 1000.0f;
        n = km < 99.95f ? writeTenths(unsigned(km * 10.0f + 0.5f), buf)
                        : writeUnsigned(unsigned(std::min(km, 4.0e9f) + 0.5f), buf);
        buf[n++] = ' ';
        buf[n++] = 'k';
    }
    buf[n++] = 'm';
    return n;
}

unsigned char linearToSrgb8(float linear) {
    constexpr int kSize = 4096;
    static const std::array<unsigned char, kSize + 1> table = [] {
        std::array<unsigned char, kSize + 1> t{};
        for (int i = 0; i <= kSize; ++i) {
            const double l = double(i) / kSize;
            const double s = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
            t[std::size_t(i)] = static_cast<unsigned char>(std::lround(s * 255.0));
        }
        return t;
    }();
    if (!(linear > 0.0f)) {
        return 0;
    }
    if (!(linear < 1.0f)) {
        return 255;
    }
    return table[std::size_t(linear * float(kSize) + 0.5f)];
}

HudDrawCounts drawHud(ImDrawList& list, const std::vector<TrackedObject>& objects,
                      const MarkerLayout& layout, const HudStyle& style) {
    HudDrawCounts counts;
    const ImFont* font = style.font != nullptr ? style.font : ImGui::GetFont();
    const float fontSize = font->FontSize * style.textScale;
    const auto& markers = layout.markers();
    const auto& order = layout.visibleOrder();
    const bool wide = (list.Flags & ImDrawListFlags_AllowVtxOffset) != 0;
    const float opacity =
        std::clamp(std::isfinite(style.opacity) ? style.opacity : 1.0f, 0.0f, 1.0f);
    // Labels are decided best rank first, so where they would overlap the better one stays;
    // everything is then drawn best rank last, so it ends up on top.
    static thread_local std::vector<LabelPlan> plans;
    static thread_local std::vector<char> arena;
    static thread_local LabelGrid grid;
    plans.assign(order.size(), LabelPlan{});
    arena.clear();
    grid.reset(list.GetClipRectMin(), list.GetClipRectMax());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint32_t i = order[k];
        if (i >= markers.size() || i >= objects.size() || !markers[i].showLabel) {
            continue;
        }
        plans[k] = planLabel(list, font, fontSize, markers[i], objects[i], arena);
        if (style.declutterLabels) {
            const LabelPlan& p = plans[k];
            constexpr float pad = kLabelPadding;
            plans[k].shown =
                grid.take(ImVec2(p.pos.x - pad, p.pos.y - pad),
                          ImVec2(p.pos.x + p.extent.x + pad, p.pos.y + p.extent.y + pad));
            counts.labelsHidden += plans[k].shown ? 0 : 1;
        }
    }
    for (std::size_t k = order.size(); k-- > 0;) {
        if (!wide && list._VtxCurrentIdx > 65535u - kMarkerVertexBudget) {
            counts.truncated = true;
            break;
        }
        const std::uint32_t i = order[k];
        if (i >= markers.size() || i >= objects.size()) {
            continue;
        }
        const PlacedMarker& m = markers[i];
        const TrackedObject& o = objects[i];
        const float alpha = m.alpha * opacity;
        const ImU32 colour = colourOf(o.colour, alpha);
        const ImU32 outline = scaleAlpha(style.outline, alpha);
        if (m.hasBounds) {
            // Also a box whose centre is out of view but which shows (marker_layout.h).
            drawBrackets(list, m.boundsMin, m.boundsMax, colour, outline, style);
            ++counts.markers;
        } else if (m.state == MarkerState::Inside || m.state == MarkerState::Occluded) {
            drawRing(list, m.screen, colour, outline, style);
            ++counts.markers;
        } else {
            drawArrow(list, m, colour, outline, style);
            ++counts.arrows;
        }
        if (plans[k].shown) {
            drawLabel(list, font, fontSize, plans[k], arena, colour,
                      scaleAlpha(style.labelBack, alpha));
            ++counts.labels;
        }
    }
    return counts;
}

} // namespace cliphud
