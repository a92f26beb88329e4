#pragma once
/// @file Simulation: builds a stand-alone Simbody system from a Scenario (the
/// model on Ground, gravity, the chosen integrator) and runs it from start to
/// end, recording every channel at exactly each print interval.

#include "hsm/analysis/StandardGravity.h"
#include "hsm/model/Builder.h"
#include "hsm/model/Spec.h"
#include "hsm/output/Recorder.h"
#include "hsm/sim/MersonStepper.h"
#include "hsm/sim/StateFile.h"

#include <SimTKsimbody.h>

#include <functional>
#include <memory>
#include <string>

namespace hsm {

struct RunResult {
    bool completed = false;  ///< false: the rows recorded are partial
    double endTime = 0;      ///< s, time of the last recorded row
    std::string failure;     ///< what went wrong, when not completed
    int steps = 0;           ///< integrator steps taken
    int realizations = 0;    ///< force-and-acceleration evaluations
    double wallSeconds = 0;
};

struct SettleResult {
    bool settled = false;      ///< false: the time limit was reached, or the motion diverged
    std::string method;        ///< "dynamic", "static", "static+dynamic"
    std::string message;       ///< why it did not settle, when it did not
    double settleTime = 0;     ///< s of simulated settling (dynamic)
    double kineticEnergy = 0;  ///< J, at the end (before velocities are zeroed)
    double maxSpeed = 0;       ///< m/s, largest body speed at the end
    double maxStressRate = 0;  ///< 1/s, largest |dsigma/dt| / sigmaRef of a muscle at the end
    int steps = 0, realizations = 0;
    double wallSeconds = 0;
};

class Simulation {
public:
    /// Builds the system. `scenario` must have passed validation and have a <simulation>.
    /// `build` chooses how welds are built (tests compare the two ways; see BuildOptions).
    explicit Simulation(const Scenario& scenario, const BuildOptions& build = BuildOptions());
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// Integrates from start to end. `onRow(recorder)` is called after each row
    /// is recorded, the first at the start time (to write rows as they come, or
    /// show progress). Never throws for a failed integration: the result says
    /// where and why, and the recorder keeps the rows up to then. Runs once: a
    /// second call throws std::logic_error.
    RunResult run(const std::function<void(const Recorder&)>& onRow = {});

    /// Brings the model to rest under gravity (spec 4.2.3, 5.2; docs/theory.md §13)
    /// as the scenario's <settle> says: the environment's clock stands still at the
    /// start time, reflex muscles are passive (c = 0), postural ones keep their
    /// control. At the end every velocity is zeroed, each muscle is set to hold its
    /// tension (MuscleSet::holdCurrentTension), the clock runs again and the
    /// time is the start time. Before run() only; the state is then the settled one.
    SettleResult settle();

    /// The current state as an initialization file's contents (spec Appendix D).
    SavedState savedState(const std::string& method, double settleSeconds) const;
    /// Starts from a saved state instead of the initial pose. Throws
    /// std::runtime_error naming `path` if it was made for another model,
    /// environment or gravity, or does not fit this system.
    void startFrom(const SavedState& saved, const std::string& path);
    /// What a settled state depends on, hashed: the model, its environment (with each
    /// frame's pose at the start time) and gravity.
    std::string fingerprint() const;

    /// Called at every integrator step (not only at print times) during run():
    /// the spec's step-by-step print style, for debugging.
    void setStepObserver(std::function<void(const SimTK::State&)> observer) { stepObserver_ = std::move(observer); }
    /// A wall-clock budget for run(), in seconds (0, the default: none). run() checks the clock
    /// after every integrator step (it then has the integrator return after each internal step,
    /// which takes the same steps) and, past the budget, stops as a failed run does, with
    /// "wall-time limit S s exceeded at t = T s" (T the time reached) and the rows up to then.
    /// For a variant that creeps: a model going unstable can make the steps shrink for minutes
    /// before the integrator gives up. Settling is not covered (<settle max_time> bounds it).
    void setWallTimeLimit(double seconds) { wallTimeLimit_ = seconds; }

    /// Called during run() with the state of each recorded row, after the recorder took it
    /// and before `onRow` (e.g. to sample the poses for an animation, SceneRecorder).
    void setRowObserver(std::function<void(const SimTK::State&)> observer) { rowObserver_ = std::move(observer); }

    const Recorder& recorder() const { return *recorder_; }
    const BuiltModel& model() const { return model_; }
    const SimTK::MultibodySystem& system() const { return system_; }
    const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
    /// The initial state (before run()) or the last state reached (after).
    const SimTK::State& state() const { return state_; }
    /// Total energy (kinetic + potential, gravity included) of `s`, J.
    double totalEnergy(const SimTK::State& s) const;

private:
    /// Which body left the physically possible (non-finite, or absurdly far or fast), or "".
    std::string findDivergence(const SimTK::State& s) const;
    std::string largestSpringForce(const SimTK::State& s) const;
    /// A MersonStepper failure in words: time, cause, the body (or state) whose error was largest,
    /// and what the last rejected trial state shows (a diverged body, the largest spring force).
    std::string describeStepFailure(const MersonStepper::Failure& f) const;
    /// Which element is past what a human body can do (a spring stretched tenfold, ...), or "".
    std::string findImplausibleElement(const SimTK::State& s) const;
    /// Zeroes every free velocity and makes the prescribed ones and the constraints consistent.
    void zeroVelocities(SimTK::State& s) const;
    void settleDynamically(SettleResult& res);
    void settleStatically(SettleResult& res);
    double maxBodySpeed(const SimTK::State& s, double* angular = nullptr) const;

    SimulationSpec spec_;
    std::string basis_;  // Scenario::settledStateBasis
    std::string scenarioFile_;
    std::vector<bool> anatomicalSpring_;  // per spring: a ligament (true) or an environment restraint
    std::function<void(const SimTK::State&)> stepObserver_;
    std::function<void(const SimTK::State&)> rowObserver_;
    bool settled_ = false;
    double wallTimeLimit_ = 0;  // s; 0: none
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    BuiltModel model_;
    SimTK::State state_;
    std::unique_ptr<Recorder> recorder_;
    bool ran_ = false;
};

}  // namespace hsm
