#pragma once
// A progress bar on stderr for long commands (`cliphud bench`, `cliphud render --path`).
//
// Contract: on a terminal it redraws one line in place ("[#####.....]  12/40  label") and ends
// it with a newline in finish() (or the destructor); when stderr is not a terminal (CI logs,
// pipes) it prints one plain line per step instead, so logs stay readable. Never throws.

#include <cstdio>
#include <string>

namespace cliphud {

class ProgressBar {
public:
    ProgressBar(int total, std::string title, std::FILE* stream = stderr);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // Marks one more item done; `label` names it.
    void step(const std::string& label);
    void finish();

private:
    int mTotal;
    int mDone = 0;
    std::string mTitle;
    std::FILE* mStream;
    bool mTerminal;
    bool mFinished = false;
};

} // namespace cliphud
