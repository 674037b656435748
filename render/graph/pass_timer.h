#pragma once
// Per-pass timing with the clock that means something on this driver: GL_TIME_ELAPSED timer
// queries on real GPUs, glFinish + std::chrono::steady_clock on Mesa's software rasterisers,
// whose timer queries return a fraction of the real time.

#include <epoxy/gl.h>

#include <chrono>
#include <string>
#include <vector>

namespace cliphud {

enum class TimerClock { GpuTimerQuery, CpuFinish };

// From GL_RENDERER of the current context; CLIPHUD_TIMER=gpu|cpu overrides.
TimerClock chooseTimerClock();
const char* timerClockName(TimerClock clock);

class PassTimer {
public:
    explicit PassTimer(TimerClock clock);
    ~PassTimer();
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;

    TimerClock clock() const { return mClock; }
    void begin(const std::string& name);
    void end();
    // Milliseconds of each begin/end pair since the last collect(), in order; waits for the GPU.
    std::vector<double> collect();

private:
    TimerClock mClock;
    std::vector<GLuint> mQueries; // reused across frames
    std::size_t mUsed = 0;
    std::vector<double> mCpuMs;
    std::chrono::steady_clock::time_point mStart;
};

} // namespace cliphud
