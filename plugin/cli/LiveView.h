#pragma once
/// @file LiveView: `hsm run --visualize`, the run shown as it is computed in Simbody's
/// Visualizer (a separate program that needs an X display), bodies as spheres at their
/// centres of mass and every element as a line through its nodes.

#include <hsm/model/Builder.h>

#include <SimTKsimbody.h>

#include <chrono>
#include <iosfwd>
#include <memory>
#include <string>

namespace hsm::cli {

/// Why the Visualizer cannot be shown here ("" if it can): no display, or no visualizer program.
std::string liveViewUnavailableReason();

class LiveView {
public:
    /// `slowMotion`: wall seconds per simulated second (e.g. 10: a 0.3 s run plays in 3 s).
    LiveView(const SimTK::MultibodySystem& system, const BuiltModel& model, double slowMotion);
    ~LiveView();
    /// Draws `state` (paced to the slow-motion time).
    void show(const SimTK::State& state);
    /// On a terminal, keeps the window until the user presses Enter (saying so on `out`);
    /// otherwise returns at once. The window closes when the LiveView is destroyed.
    void holdIfInteractive(std::ostream& out) const;

private:
    std::unique_ptr<SimTK::Visualizer> viz_;
    const SimTK::MobilizedBody* followed_ = nullptr;  // the camera stays beside it
    double slowMotion_ = 1;
    bool started_ = false;
    std::chrono::steady_clock::time_point wall0_;
    double t0_ = 0;
};

}  // namespace hsm::cli
