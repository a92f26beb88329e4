#pragma once
/// @file A progress line on a terminal, shown once a run has taken a second.

#include <chrono>

namespace hsm::cli {

class Progress {
public:
    Progress();
    /// A line only if `allowed` (a sweep's variants run on several threads at once: none).
    explicit Progress(bool allowed);
    /// Shows simulated time t of tEnd, if stderr is a terminal and a second has passed.
    void update(double t, double tEnd);
    /// Clears the line if one was shown.
    void finish();

private:
    bool enabled_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace hsm::cli
