#pragma once
// How long feed updates take from their arrival (the reader's steady-clock stamp) to the first
// presented frame that shows them: the viewer calls framePresented() right after the buffer
// swap with the arrivals that frame applied. The deliberate tracking.delay of timed updates is
// not in it (it is a choice, added on top); this is the pipeline's own latency: the queue, the
// wait for the next frame, drawing and the swap.

#include <string>
#include <vector>

namespace cliphud {

class FeedLatency {
public:
    // `presented`: steady seconds after the swap; `arrivals`: of the updates the frame applied.
    void framePresented(double presented, const std::vector<double>& arrivals);
    std::size_t count() const { return mCount; }
    // Milliseconds at quantile q (0..1) of the kept latencies; 0 when there are none.
    double quantileMs(double q) const;
    double maxMs() const { return mMax * 1e3; }
    // "latency from arrival to the presented frame: median 9.1 ms, p99 17.0 ms, max 18.2 ms
    // over 1,204 updates", or "" when none were shown.
    std::string summary() const;

private:
    static constexpr std::size_t kKept = 1 << 20; // a minute at 1,000 objects x 16 Hz
    std::vector<float> mSeconds;
    std::size_t mCount = 0;
    double mMax = 0.0;
};

} // namespace cliphud
