#pragma once
// The median of a bench's per-frame or per-run times (what every bench reports: it ignores the
// odd frame a shared machine or a driver hiccup makes slow). 0 for no values; the mean of the
// middle two for an even count.

#include <algorithm>
#include <vector>

namespace cliphud {

inline double median(std::vector<double> v) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace cliphud
