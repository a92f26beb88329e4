#include "Progress.h"

#include <cstdio>
#include <unistd.h>

namespace hsm::cli {

Progress::Progress() : Progress(true) {}

Progress::Progress(bool allowed)
    : enabled_(allowed && isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()), last_(start_)
{
}

void Progress::update(double t, double tEnd)
{
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\rhsm: t = %.4f of %.4f s (%3.0f%%), %.1f s elapsed ", t, tEnd, 100 * t / tEnd, elapsed);
    std::fflush(stderr);
    shown_ = true;
}

void Progress::finish()
{
    if (shown_) std::fprintf(stderr, "\r%*s\r", 70, "");
    shown_ = false;
}

}  // namespace hsm::cli
