#include "app/bench/pareto.h"

#include <cmath>
#include <stdexcept>

namespace cliphud {

std::vector<bool> paretoFront(const std::vector<double>& cost, const std::vector<double>& quality) {
    if (cost.size() != quality.size()) {
        throw std::invalid_argument("paretoFront: cost and quality differ in length");
    }
    const std::size_t n = cost.size();
    std::vector<bool> front(n, false);
    // Quadratic, but the bench has under a hundred rows.
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isnan(cost[i]) || std::isnan(quality[i])) {
            continue;
        }
        bool dominated = false;
        for (std::size_t j = 0; j < n && !dominated; ++j) {
            if (j == i || std::isnan(cost[j]) || std::isnan(quality[j])) {
                continue;
            }
            dominated = cost[j] <= cost[i] && quality[j] >= quality[i] &&
                        (cost[j] < cost[i] || quality[j] > quality[i]);
        }
        front[i] = !dominated;
    }
    return front;
}

} // namespace cliphud
