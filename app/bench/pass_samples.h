#pragma once
// Each pass's times over a bench's timed frames, in the order the passes first ran, and their
// medians: what the benches report as "where the time goes".

#include "app/bench/median.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace cliphud {

class PassSamples {
public:
    void add(const std::string& pass, double ms) {
        auto it = std::find_if(mSamples.begin(), mSamples.end(),
                               [&](const auto& e) { return e.first == pass; });
        if (it == mSamples.end()) {
            mSamples.push_back({pass, {}});
            it = mSamples.end() - 1;
        }
        it->second.push_back(ms);
    }
    std::vector<std::pair<std::string, double>> medians() const {
        std::vector<std::pair<std::string, double>> out;
        for (const auto& [name, values] : mSamples) {
            out.emplace_back(name, median(values));
        }
        return out;
    }

private:
    std::vector<std::pair<std::string, std::vector<double>>> mSamples;
};

} // namespace cliphud
