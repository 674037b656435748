#include "app/cli/progress_bar.h"

#include <algorithm>
#include <unistd.h>

namespace cliphud {

ProgressBar::ProgressBar(int total, std::string title, std::FILE* stream)
    : mTotal(std::max(total, 1)), mTitle(std::move(title)), mStream(stream),
      mTerminal(isatty(fileno(stream)) != 0) {}

ProgressBar::~ProgressBar() {
    finish();
}

void ProgressBar::step(const std::string& label) {
    mDone = std::min(mDone + 1, mTotal);
    if (!mTerminal) {
        std::fprintf(mStream, "%s: %d/%d %s\n", mTitle.c_str(), mDone, mTotal, label.c_str());
        return;
    }
    constexpr int kWidth = 30;
    const int filled = mDone * kWidth / mTotal;
    std::string bar(std::size_t(filled), '#');
    bar.append(std::size_t(kWidth - filled), '.');
    // \033[K clears what a longer label left on the line.
    std::fprintf(mStream, "\r%s [%s] %d/%d %s\033[K", mTitle.c_str(), bar.c_str(), mDone, mTotal,
                 label.c_str());
    std::fflush(mStream);
}

void ProgressBar::finish() {
    if (mFinished) {
        return;
    }
    mFinished = true;
    if (mTerminal && mDone > 0) {
        std::fputc('\n', mStream);
    }
}

} // namespace cliphud
