#include "LiveView.h"

#include <cstdlib>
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
{
    // Debian's Simbody looks for the debug program name in this configuration (SIMBODY-NOTES.md).
    setenv("SIMBODY_VISUALIZER_NAME", "simbody-visualizer", 0);
    try {
        viz_ = std::make_unique<Visualizer>(system);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("cannot start Simbody's Visualizer: ") + e.what());
    }
    viz_->setShutdownWhenDestructed(true);
    viz_->setMode(Visualizer::RealTime);
    viz_->setRealTimeScale(1.0 / slowMotion);
    viz_->setBackgroundType(Visualizer::SolidColor);
    viz_->setSystemUpDirection(CoordinateDirection(ZAxis, -1));  // the model frame has z down (SAE J211)
    viz_->addDecorationGenerator(new ElementLines(system, model));  // the Visualizer owns it
}

LiveView::~LiveView() = default;

void LiveView::show(const State& state) { viz_->report(state); }

}  // namespace hsm::cli
