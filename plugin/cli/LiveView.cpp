#include "LiveView.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>
#include <thread>
#include <stdexcept>

using namespace SimTK;

namespace hsm::cli {

namespace {

/// Every element as lines through its nodes, drawn afresh for each frame.
class ElementLines : public DecorationGenerator {
public:
    ElementLines(const MultibodySystem& system, const BuiltModel& model) : system_(system), model_(model) {}

    void generateDecorations(const State& s, Array_<DecorativeGeometry>& out) override
    {
        const SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
        const auto at = [&](MobilizedBodyIndex b, const Vec3& p) { return matter.getMobilizedBody(b).findStationLocationInGround(s, p); };
        const auto line = [&](const Vec3& a, const Vec3& b, const Vec3& colour, Real width) {
            out.push_back(DecorativeLine(a, b).setColor(colour).setLineThickness(width));
        };
        for (int i = 0; i < model_.numBodies(); ++i)
            out.push_back(DecorativeSphere(0.006).setTransform(model_.body(i).getBodyTransform(s)).setColor(Gray));
        for (int i = 0; i < model_.springs().size(); ++i) {
            const CubicSpringParams& p = model_.springs().params(i);
            line(at(p.bodyA, p.p_AS), at(p.bodyB, p.p_BS), White, 1);
        }
        for (int i = 0; i < model_.discs().size(); ++i) {
            const DiscBeamParams& p = model_.discs().params(i);
            line(at(p.bodyI, p.X_IF.p()), at(p.bodyJ, p.X_JF.p()), Blue, 4);
        }
        for (int i = 0; i < model_.facets().size(); ++i) {
            const HydrodynamicFacetParams& p = model_.facets().params(i);
            for (int k = 0; k < 3; ++k) {
                line(at(p.lowerBody, p.p_lower[k]), at(p.lowerBody, p.p_lower[(k + 1) % 3]), Yellow, 1);
                line(at(p.upperBody, p.p_upper[k]), at(p.upperBody, p.p_upper[(k + 1) % 3]), Yellow, 1);
                line(at(p.lowerBody, p.p_lower[k]), at(p.upperBody, p.p_upper[k]), Yellow, 1);
            }
        }
        for (int i = 0; i < model_.muscles().size(); ++i) {
            const MuscleParams& p = model_.muscles().params(i);
            for (size_t k = 0; k + 1 < p.path.size(); ++k)
                line(at(p.path[k].body, p.path[k].p_BS), at(p.path[k + 1].body, p.path[k + 1].p_BS), Red, 2);
        }
    }

private:
    const MultibodySystem& system_;
    const BuiltModel& model_;
};

}  // namespace

std::string liveViewUnavailableReason()
{
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        return "--visualize needs an X display and DISPLAY is not set (on a machine without one, use --report for an "
               "animation that opens in a browser, or run under xvfb-run)";
    return "";
}

LiveView::LiveView(const MultibodySystem& system, const BuiltModel& model, double slowMotion)
    : slowMotion_(slowMotion)
{
    // Debian's Simbody looks for the debug program name in this configuration (SIMBODY-NOTES.md).
    setenv("SIMBODY_VISUALIZER_NAME", "simbody-visualizer", 0);
    try {
        viz_ = std::make_unique<Visualizer>(system);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("cannot start Simbody's Visualizer: ") + e.what());
    }
    // Simbody's default frame axes and labels on every body would hide the model's own lines; the
    // flag only changes what is drawn (the matter subsystem is the Simulation's own, not const).
    const_cast<SimbodyMatterSubsystem&>(system.getMatterSubsystem()).setShowDefaultGeometry(false);
    viz_->setShutdownWhenDestructed(true);
    // PassThrough, paced here: the camera is moved with each frame as it is sent (a frame
    // controller that moves the camera deadlocks the Visualizer's drawing thread).
    viz_->setMode(Visualizer::PassThrough);
    viz_->setBackgroundType(Visualizer::SolidColor);
    viz_->setBackgroundColor(Vec3(0.12, 0.13, 0.16));  // dark: the ligaments are drawn white
    viz_->setCameraClippingPlanes(0.01, 10);            // a neck seen from 0.8 m
    viz_->setSystemUpDirection(CoordinateDirection(ZAxis, -1));  // the model frame has z down (SAE J211)
    viz_->addDecorationGenerator(new ElementLines(system, model));  // the Visualizer owns it
    // A sled carries the model out of a fixed camera's view: follow the body nearest the bodies'
    // centroid at the start, seen from the right side (x forward to the right, z down).
    if (model.numBodies() > 0) {
        const State& s0 = system.getDefaultState();
        system.realize(s0, Stage::Position);
        Vec3 centroid(0);
        for (int i = 0; i < model.numBodies(); ++i) centroid += model.body(i).getBodyOriginLocation(s0) / model.numBodies();
        int nearest = 0;
        for (int i = 1; i < model.numBodies(); ++i)
            if ((model.body(i).getBodyOriginLocation(s0) - centroid).norm() <
                (model.body(nearest).getBodyOriginLocation(s0) - centroid).norm())
                nearest = i;
        followed_ = &model.body(nearest);
    }
}

LiveView::~LiveView()
{
    // The Visualizer program would otherwise outlive hsm (setShutdownWhenDestructed is not enough
    // in Simbody 3.7: the window stays).
    viz_->shutdown();
    // ... nor is shutdown(): the program ignores it under some X servers. End our own child
    // Visualizer processes after a moment's grace.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
        std::ifstream stat(e.path() / "stat");
        std::string pid, comm, state;
        long ppid = 0;
        if (!(stat >> pid >> comm >> state >> ppid)) continue;
        if (ppid == static_cast<long>(getpid()) && comm.find("simbody-visual") != std::string::npos)
            kill(static_cast<pid_t>(std::stol(pid)), SIGTERM);
    }
}

void LiveView::holdIfInteractive(std::ostream& out) const
{
    if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) return;
    out << "hsm: the Visualizer shows the last frame; press Enter to close it\n" << std::flush;
    std::string line;
    std::getline(std::cin, line);
}

void LiveView::show(const State& state)
{
    // Sent when its slow-motion time has come, so that the run plays at one speed however long
    // each row took to compute.
    const auto now = std::chrono::steady_clock::now();
    if (!started_) {
        started_ = true;
        wall0_ = now;
        t0_ = state.getTime();
    }
    std::this_thread::sleep_until(wall0_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>((state.getTime() - t0_) * slowMotion_)));
    if (followed_) {
        // 0.8 m to the body's right, looking at it along -y with -z up: x forward points right.
        const Rotation R_GC(Mat33(1, 0, 0, 0, 0, 1, 0, -1, 0), true);
        viz_->setCameraTransform(Transform(R_GC, followed_->getBodyOriginLocation(state) + Vec3(0, 0.8, 0)));
    }
    viz_->report(state);
}

}  // namespace hsm::cli
