#include "app/bench/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cliphud {
namespace {

void checkSizes(const Image& a, const Image& b, const PixelMask& mask) {
    if (a.width != b.width || a.height != b.height || a.width != mask.width ||
        a.height != mask.height ||
        a.pixels.size() != std::size_t(a.width) * std::size_t(a.height) * 4 ||
        b.pixels.size() != a.pixels.size() || mask.on.size() * 4 != a.pixels.size()) {
        throw std::invalid_argument("image metrics: images and mask differ in size");
    }
}

std::vector<double> luma(const Image& image) {
    std::vector<double> y(std::size_t(image.width) * std::size_t(image.height));
    for (std::size_t i = 0; i < y.size(); ++i) {
        const std::uint8_t* p = image.pixels.data() + i * 4;
        y[i] = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    }
    return y;
}

// Summed-area table with a zero row and column in front: box sums in four lookups.
class Integral {
public:
    Integral(const std::vector<double>& v, int w, int h)
        : mW(w + 1), mSum(std::size_t(w + 1) * (h + 1)) {
        for (int y = 0; y < h; ++y) {
            double row = 0.0;
            for (int x = 0; x < w; ++x) {
                row += v[std::size_t(y) * w + x];
                mSum[std::size_t(y + 1) * mW + x + 1] = mSum[std::size_t(y) * mW + x + 1] + row;
            }
        }
    }
    // Sum over [x0, x1) x [y0, y1).
    double box(int x0, int y0, int x1, int y1) const {
        return mSum[std::size_t(y1) * mW + x1] - mSum[std::size_t(y0) * mW + x1] -
               mSum[std::size_t(y1) * mW + x0] + mSum[std::size_t(y0) * mW + x0];
    }

private:
    int mW;
    std::vector<double> mSum;
};

} // namespace

std::size_t PixelMask::count() const {
    return std::size_t(std::count_if(on.begin(), on.end(), [](std::uint8_t m) { return m != 0; }));
}

double psnr(const Image& result, const Image& reference, const PixelMask& mask) {
    checkSizes(result, reference, mask);
    double squares = 0.0;
    std::size_t samples = 0;
    for (std::size_t i = 0; i < mask.on.size(); ++i) {
        if (!mask.on[i]) {
            continue;
        }
        for (int c = 0; c < 3; ++c) {
            const double d = double(result.pixels[i * 4 + c]) - reference.pixels[i * 4 + c];
            squares += d * d;
        }
        samples += 3;
    }
    if (samples == 0) {
        return 0.0;
    }
    if (squares == 0.0) {
        return kPsnrIdentical;
    }
    return std::min(kPsnrIdentical, 10.0 * std::log10(255.0 * 255.0 * double(samples) / squares));
}

double ssim(const Image& result, const Image& reference, const PixelMask& mask) {
    checkSizes(result, reference, mask);
    const int w = result.width;
    const int h = result.height;
    const std::vector<double> x = luma(result);
    const std::vector<double> y = luma(reference);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const Integral sx(x, w, h), sy(y, w, h), sxx(xx, w, h), syy(yy, w, h), sxy(xy, w, h);
    constexpr double c1 = (0.01 * 255.0) * (0.01 * 255.0);
    constexpr double c2 = (0.03 * 255.0) * (0.03 * 255.0);
    constexpr int r = 3;
    double total = 0.0;
    std::size_t n = 0;
    for (int py = 0; py < h; ++py) {
        for (int px = 0; px < w; ++px) {
            if (!mask.on[std::size_t(py) * w + px]) {
                continue;
            }
            const int x0 = std::max(0, px - r), x1 = std::min(w, px + r + 1);
            const int y0 = std::max(0, py - r), y1 = std::min(h, py + r + 1);
            const double count = double(x1 - x0) * double(y1 - y0);
            const double mx = sx.box(x0, y0, x1, y1) / count;
            const double my = sy.box(x0, y0, x1, y1) / count;
            const double vx = std::max(0.0, sxx.box(x0, y0, x1, y1) / count - mx * mx);
            const double vy = std::max(0.0, syy.box(x0, y0, x1, y1) / count - my * my);
            const double cxy = sxy.box(x0, y0, x1, y1) / count - mx * my;
            total += ((2.0 * mx * my + c1) * (2.0 * cxy + c2)) /
                     ((mx * mx + my * my + c1) * (vx + vy + c2));
            ++n;
        }
    }
    return n ? total / double(n) : 0.0;
}

double meanAbsError(const Image& result, const Image& reference, const PixelMask& mask) {
    checkSizes(result, reference, mask);
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < mask.on.size(); ++i) {
        if (!mask.on[i]) {
            continue;
        }
        int e = 0;
        for (int c = 0; c < 3; ++c) {
            e += std::abs(int(result.pixels[i * 4 + c]) - int(reference.pixels[i * 4 + c]));
        }
        sum += e / 3.0;
        ++n;
    }
    return n ? sum / double(n) : 0.0;
}

} // namespace cliphud
