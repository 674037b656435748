#pragma once
// The Pareto front of configurations that trade time for accuracy: the ones no other
// configuration beats on both. Used by the benches to mark their tables and plots.
//
// Contract: element i is true when no j has cost[j] <= cost[i] and quality[j] >= quality[i]
// with at least one of them strict. Ties (equal cost and quality) are all on the front. Vectors
// must have equal length; NaN entries are never on the front and never dominate.

#include <vector>

namespace cliphud {

std::vector<bool> paretoFront(const std::vector<double>& cost, const std::vector<double>& quality);

// Sets each row's `pareto` from its cost(row) and quality(row).
template <class Row, class Cost, class Quality>
void markParetoFront(std::vector<Row>& rows, Cost cost, Quality quality) {
    std::vector<double> c, q;
    for (const Row& r : rows) {
        c.push_back(cost(r));
        q.push_back(quality(r));
    }
    const std::vector<bool> front = paretoFront(c, q);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        rows[i].pareto = front[i];
    }
}

} // namespace cliphud
