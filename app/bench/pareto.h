#pragma once
// The Pareto front of configurations that trade time for accuracy: the ones no other
// configuration beats on both. Used by `cliphud bench ssr` to mark its table and plot.
//
// Contract: element i is true when no j has cost[j] <= cost[i] and quality[j] >= quality[i]
// with at least one of them strict. Ties (equal cost and quality) are all on the front. Vectors
// must have equal length; NaN entries are never on the front and never dominate.

#include <vector>

namespace cliphud {

std::vector<bool> paretoFront(const std::vector<double>& cost, const std::vector<double>& quality);

} // namespace cliphud
