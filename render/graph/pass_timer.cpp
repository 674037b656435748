#include "render/graph/pass_timer.h"

#include <cstdlib>
#include <cstring>

namespace cliphud {

TimerClock chooseTimerClock() {
    if (const char* forced = std::getenv("CLIPHUD_TIMER")) {
        if (std::strcmp(forced, "cpu") == 0) {
            return TimerClock::CpuFinish;
        }
        if (std::strcmp(forced, "gpu") == 0) {
            return TimerClock::GpuTimerQuery;
        }
    }
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer == nullptr || std::strstr(renderer, "llvmpipe") ||
        std::strstr(renderer, "softpipe") || std::strstr(renderer, "lavapipe")) {
        return TimerClock::CpuFinish;
    }
    return TimerClock::GpuTimerQuery;
}

const char* timerClockName(TimerClock clock) {
    return clock == TimerClock::GpuTimerQuery ? "gl-timer-query" : "glfinish-steady-clock";
}

PassTimer::PassTimer(TimerClock clock) : mClock(clock) {}

PassTimer::~PassTimer() {
    if (!mQueries.empty()) {
        glDeleteQueries(GLsizei(mQueries.size()), mQueries.data());
    }
}

void PassTimer::begin(const std::string& /*name*/) {
    if (mClock == TimerClock::GpuTimerQuery) {
        if (mUsed == mQueries.size()) {
            GLuint q = 0;
            glGenQueries(1, &q);
            mQueries.push_back(q);
        }
        glBeginQuery(GL_TIME_ELAPSED, mQueries[mUsed]);
    } else {
        glFinish(); // exclude work queued by earlier passes
        mStart = std::chrono::steady_clock::now();
    }
}

void PassTimer::end() {
    if (mClock == TimerClock::GpuTimerQuery) {
        glEndQuery(GL_TIME_ELAPSED);
        ++mUsed;
    } else {
        glFinish();
        mCpuMs.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - mStart)
                .count());
    }
}

std::vector<double> PassTimer::collect() {
    std::vector<double> out;
    if (mClock == TimerClock::GpuTimerQuery) {
        for (std::size_t i = 0; i < mUsed; ++i) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(mQueries[i], GL_QUERY_RESULT, &ns);
            out.push_back(double(ns) * 1e-6);
        }
        mUsed = 0;
    } else {
        out.swap(mCpuMs);
    }
    return out;
}

} // namespace cliphud
