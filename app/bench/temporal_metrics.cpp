#include "app/bench/temporal_metrics.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace cliphud {
namespace {

std::size_t glTexel(int x, int y, int width, int height) {
    return (std::size_t(height - 1 - y) * std::size_t(width) + std::size_t(x)) * 4;
}

glm::vec3 unproject(const glm::mat4& inverse, float x, float y, float depth, int width,
                    int height) {
    const glm::vec4 ndc{x / float(width) * 2.0f - 1.0f, 1.0f - y / float(height) * 2.0f,
                        depth * 2.0f - 1.0f, 1.0f};
    const glm::vec4 w = inverse * ndc;
    return glm::vec3(w) / w.w;
}

// Bilinear RGB at a position in pixel units (pixel centres at +0.5), 0..1.
glm::vec3 sample(const Image& image, float px, float py) {
    const float fx = std::clamp(px - 0.5f, 0.0f, float(image.width - 1));
    const float fy = std::clamp(py - 0.5f, 0.0f, float(image.height - 1));
    const int x0 = int(fx), y0 = int(fy);
    const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
    const float tx = fx - float(x0), ty = fy - float(y0);
    auto rgb = [&](int x, int y) {
        const std::uint8_t* p = image.at(x, y);
        return glm::vec3(p[0], p[1], p[2]) / 255.0f;
    };
    return glm::mix(glm::mix(rgb(x0, y0), rgb(x1, y0), tx), glm::mix(rgb(x0, y1), rgb(x1, y1), tx),
                    ty);
}

} // namespace

double quantile(std::vector<double>& values, double q) {
    if (values.empty()) {
        return 0.0;
    }
    const double nearest = std::ceil(std::clamp(q, 0.0, 1.0) * double(values.size())) - 1.0;
    const std::size_t rank = std::min(values.size() - 1, std::size_t(std::max(0.0, nearest)));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(rank), values.end());
    return values[rank];
}

double stillFlicker(const std::vector<Image>& frames, const PixelMask& mask) {
    if (frames.size() < 2) {
        return 0.0;
    }
    const std::size_t n = frames.size();
    std::vector<double> deviations;
    deviations.reserve(mask.count());
    for (int y = 0; y < mask.height; ++y) {
        for (int x = 0; x < mask.width; ++x) {
            if (!mask.on[std::size_t(y) * std::size_t(mask.width) + std::size_t(x)]) {
                continue;
            }
            double largest = 0.0;
            for (int c = 0; c < 3; ++c) {
                double sum = 0.0, squares = 0.0;
                for (const Image& f : frames) {
                    const double v = f.at(x, y)[c] / 255.0;
                    sum += v;
                    squares += v * v;
                }
                const double mean = sum / double(n);
                largest =
                    std::max(largest, std::sqrt(std::max(0.0, squares / double(n) - mean * mean)));
            }
            deviations.push_back(largest);
        }
    }
    return quantile(deviations, 0.99);
}

ReprojectedChange reprojectedChange(const ReprojectionFrame& earlier,
                                    const ReprojectionFrame& later) {
    const Image& now = *later.image;
    const int width = now.width, height = now.height;
    const glm::mat4 invLater = glm::inverse(later.viewProj);
    const glm::mat4 invEarlier = glm::inverse(earlier.viewProj);
    std::vector<double> changes;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            if (!later.mask->on[std::size_t(y) * std::size_t(width) + std::size_t(x)]) {
                continue;
            }
            const float d = (*later.depth)[glTexel(x, y, width, height)];
            if (d >= 1.0f) {
                continue;
            }
            const glm::vec3 world =
                unproject(invLater, float(x) + 0.5f, float(y) + 0.5f, d, width, height);
            const glm::vec4 clip = earlier.viewProj * glm::vec4(world, 1.0f);
            if (clip.w <= 0.0f) {
                continue;
            }
            const float px = (clip.x / clip.w * 0.5f + 0.5f) * float(width);
            const float py = (0.5f - clip.y / clip.w * 0.5f) * float(height);
            if (px < 0.5f || py < 0.5f || px > float(width) - 0.5f || py > float(height) - 0.5f) {
                continue; // came into view
            }
            const int ex = std::min(width - 1, int(px)), ey = std::min(height - 1, int(py));
            if (!earlier.mask->on[std::size_t(ey) * std::size_t(width) + std::size_t(ex)]) {
                continue;
            }
            const float ed = (*earlier.depth)[glTexel(ex, ey, width, height)];
            const glm::vec3 seen =
                unproject(invEarlier, float(ex) + 0.5f, float(ey) + 0.5f, ed, width, height);
            const float tolerance = 0.02f + 0.002f * glm::length(world - earlier.eye);
            if (ed >= 1.0f || glm::length(world - seen) > tolerance) {
                continue; // the earlier frame shows something else there (disocclusion)
            }
            const glm::vec3 a = sample(*earlier.image, px, py);
            const std::uint8_t* b = now.at(x, y);
            const glm::vec3 delta = glm::abs(glm::vec3(b[0], b[1], b[2]) / 255.0f - a);
            changes.push_back(double(delta.x + delta.y + delta.z) / 3.0);
        }
    }
    ReprojectedChange result;
    result.pixels = changes.size();
    if (changes.empty()) {
        return result;
    }
    double sum = 0.0;
    for (double c : changes) {
        sum += c;
    }
    result.mean = sum / double(changes.size());
    result.p99 = quantile(changes, 0.99);
    return result;
}

} // namespace cliphud
