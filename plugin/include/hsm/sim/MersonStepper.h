#pragma once
/// @file MersonStepper: the Runge–Kutta–Merson integrator of Simbody's RungeKuttaMersonIntegrator,
/// error estimate, error norm and step-size control included, with its stage arithmetic done in
/// place on flat arrays.
///
/// Why it exists: on the HCSM, Simbody 3.7's RungeKuttaMersonIntegrator spends about a fifth of a
/// run on its own vector arithmetic (each stage expression such as y0 + (h/3)·f0 builds heap
/// temporaries through SimTK's out-of-line, checked element access) and on its error norm. This
/// class takes the same steps for 18 % less CPU (docs/performance.md, "An own Merson stepper")
/// with Simbody's step-size rule, and by default uses a PI controller that rejects fewer steps.
/// `integrator="rk-merson-simbody"` selects Simbody's own, e.g. to compare.
///
/// Theory (docs/theory.md §15). y = (q, u, z), ẏ = f(t, y) from a realisation to Acceleration.
/// One step of size h from (t0, y0), f0 = f(t0, y0) (Hairer, Nørsett & Wanner, Solving ODEs I,
/// 2nd ed., Table 4.1, p. 167):
///
///     f1 = f(t0 + h/3, y0 + h/3 f0)
///     f2 = f(t0 + h/3, y0 + h/6 (f0 + f1))
///     f3 = f(t0 + h/2, y0 + h/8 (f0 + 3 f2))
///     ŷ  = y0 + h/2 (f0 − 3 f2 + 4 f3),    f4 = f(t0 + h, ŷ)
///     y1 = y0 + h/6 (f0 + 4 f3 + f4)                      (4th order, propagated)
///     e  = |y1 − ŷ| / 5                                    (the embedded 3rd-order solution's error)
///
/// y1 is then made consistent: prescribed q and u set, q projected onto the position constraints
/// (quaternions normalised) and u onto the velocity constraints, each to the constraint tolerance
/// 0.1·accuracy, with the constraint-normal part of e removed (System::projectQ/projectU). As in
/// Simbody, an attempt whose unprojected error norm exceeds 2^4 times the accuracy is rejected on
/// that norm without projection, and a constraint error beyond max(2 tol, √tol) is not projected
/// (the attempt fails). The initial state is projected as Simbody's Integrator::initialize does
/// (always, with full Newton).
/// The error norm is Simbody's: the largest of three RMS norms, ‖N W_u N⁺ e_q‖, ‖s_u ⊙ e_u‖ and
/// ‖s_z ⊙ e_z‖, where W_u are the state's u weights and s_i = 1 / max(|y_i(t0)|, 1/w_i) for u and z
/// (a relative error for large values, an absolute one in unit-weighted units for small).
///
/// Step-size control, after an attempt with error E at accuracy a, e = E/a (the attempt is accepted
/// when e ≤ 1). Two rules (MersonStepControl):
/// - **proportional–integral** (the default; Gustafsson's PI controller, ACM TOMS 17:533, 1991, in
///   the form of Hairer's DOPRI5 code, Solving ODEs I §II.4): after an accepted step
///   h' = 0.9 h e^(−α) e_prev^β with β = 0.08, α = 1/4 − 0.75 β, e_prev the previous accepted
///   step's e (at least 1e-4); no growth right after a rejection or after a step shortened to reach a
///   stop (whose e also does not become e_prev). After a rejection h' = max(0.1, 0.9 e^(−α)) h, h the
///   step tried. Near the stability limit of a stiff mode the elementary rule below lets h grow until
///   a step fails, every few steps; the e_prev term damps that cycle (theory.md §15).
/// - **Simbody** (as Simbody's, so that the two take the same steps): h' = 0.9 h (1/e)^(1/4)
///   (0.1 h for a non-finite E, 5 h for E = 0); h' is not taken if it would grow h by less than 1.2
///   times, or grow it after a step shortened to reach a stop; a step whose e ≤ 1 keeps at least h,
///   one whose e > 1 shrinks it by at least 0.9.
/// Either way h' stays within [0.1 h, 5 h] and [min step, max step].
/// A step ends exactly at the stop time when the stop is less than 0.95 h away (a shortened
/// step) or within 1.001 h; otherwise it is h long. The first step tries 0.1 × the system's
/// default time scale (0.01 s for Simbody's default 0.1 s), or max step if smaller.
///
/// Failures: an exception in a trial step (a force element refusing its state) counts as an
/// attempt with E = ∞. Where Simbody accepts an attempt at the minimum step size whatever its
/// error, this class throws a Failure, "Integrator step failed at time T apparently because: …"
/// (T the start of the step; the element's message, or the error test's result with the
/// component whose error was largest) — a step that misses the accuracy is not kept silently.
/// It throws the same when h can no longer advance the time. The state stays at the last
/// accepted step.
///
/// Scope: no event handling. supports() is false for a system with event triggers, time-advanced
/// events or scheduled events or reports; hsm::Simulation then uses Simbody's integrator.
#include <SimTKsimbody.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hsm {

/// How MersonStepper chooses the next step size (the file comment gives both rules).
enum class MersonStepControl {
    ProportionalIntegral,  ///< a PI controller: fewer rejected steps at the stability limit of stiff modes
    Simbody,               ///< Simbody 3.7's rule: RungeKuttaMersonIntegrator's steps, bit for bit
};

struct MersonStepperOptions {
    double accuracy = 1e-4;  ///< relative error tolerance
    double maxStep = 0;      ///< s; 0: none
    double minStep = 0;      ///< s; 0: none
    MersonStepControl control = MersonStepControl::ProportionalIntegral;
};

class MersonStepper {
public:
    /// Why a step could not be taken. what() is "Integrator step failed at time T apparently
    /// because: <cause>", as Simbody words its Integrator::StepFailed.
    struct Failure : std::runtime_error {
        Failure(double time, std::string cause, char worstKind, int worstIndex, std::shared_ptr<const SimTK::State> trial);
        double time;            ///< s, the start of the step that failed (the state is back there)
        std::string cause;      ///< an element's message, or the error test's result
        char worstKind;         ///< 'q', 'u' or 'z': where the error test's largest term was; 0 if none
        int worstIndex;         ///< index in q, u or z
        /// The last trial state at the minimum step size (time and y set, not necessarily realised), or null.
        std::shared_ptr<const SimTK::State> trial;
    };

    MersonStepper(const SimTK::System& system, const MersonStepperOptions& options);

    /// Whether this class can integrate `system` from `state` (no events of any kind).
    static bool supports(const SimTK::System& system, const SimTK::State& state);

    /// Starts from a copy of `initial`: prescribes and projects it (to the constraint
    /// tolerance) and realises it to Acceleration.
    void initialize(const SimTK::State& initial);
    /// Takes one accepted step towards tStop, never past it; true when the state is at tStop.
    /// Throws std::runtime_error as described in the file comment.
    bool step(double tStop);
    /// Steps until the state's time is exactly tStop.
    void stepTo(double tStop);
    /// Dense output: makes state() the state at t, tPrevious() < t <= time(), the cubic Hermite
    /// interpolant of the last step's ends (t_A, y_A, f_A) and (t_B, y_B, f_B), θ = (t − t_A)/h:
    ///     y(t) = (2θ³ − 3θ² + 1) y_A + h (θ³ − 2θ² + θ) f_A + (3θ² − 2θ³) y_B + h (θ³ − θ²) f_B
    /// (third order, as Simbody's own interpolation), with its prescribed q and u set, projected
    /// onto the constraints (quaternions normalised) and realised to Acceleration. The integrator's
    /// own state, y_B, is kept: the next step() starts from it. At t = time() it is the step's end.
    void interpolate(double t);

    /// The state reached (after interpolate(), the interpolated one), realised to Acceleration;
    /// after a Failure, the last accepted step's end realised to Velocity.
    const SimTK::State& state() const { return state_; }
    /// s: the integrator's time, the end of the last accepted step (of initialize() before any).
    double time() const { return t_; }
    /// s: the start of the last accepted step (time() before any).
    double tPrevious() const { return tA_; }
    int numStepsTaken() const { return stepsTaken_; }
    int numStepsAttempted() const { return stepsAttempted_; }
    int numErrorTestFailures() const { return errorTestFailures_; }
    /// Realisations to Acceleration this stepper made: the stages, each accepted step's end (the
    /// next step's f0, which a caller at a stop finds made) and each interpolated state.
    int numRealizations() const { return realizations_; }
    /// Step size the next attempt will try, s.
    double predictedNextStepSize() const { return h_; }

private:
    void prescribeAndRealizeVelocity(SimTK::State& s) const;
    /// Sets state_'s prescribed q and u and projects q and u onto the constraints (no error
    /// estimate), leaving it realised to Velocity.
    void prescribeAndProject(const SimTK::ProjectOptions& opt);
    /// Sets time and y, realises to Acceleration and copies ydot to `f`.
    void evaluate(double t, const std::vector<double>& y, std::vector<double>& f);
    /// Projects the state (time t1, y1 set, q and u prescribed, realised to Velocity) onto the
    /// constraints and removes the constraint-normal part of the error estimate; false if the
    /// projection failed or the constraint error was beyond Simbody's projection limit.
    bool project();
    /// Simbody's weighted RMS error norm of err_ (see the file comment).
    double errorNorm();
    /// Where the last errorNorm()'s largest term was: 'q', 'u' or 'z' and the index there.
    std::pair<char, int> worstComponent() const;
    /// The next step size after an attempt of size hTried (h_ or, for a step shortened to reach a
    /// stop, less) with error norm err; updates the PI controller's memory.
    double nextStepSize(double err, bool limited, double hTried);
    double simbodyStepSize(double err, bool limited) const;
    double piStepSize(double err, bool limited, double hTried);
    /// The accepted step's end (state_, realised to Velocity) made the next step's start: realised
    /// to Acceleration, discrete variables auto-updated, t_, y0_ and f0_ set from it.
    void finishStep();
    /// Puts the state back at the start of the step (t0, y0_).
    void restore(double t0);
    [[noreturn]] void fail(double t, const std::string& why, bool withWorst, std::shared_ptr<const SimTK::State> trial) const;

    const SimTK::System& system_;
    MersonStepperOptions options_;
    double consTol_;
    SimTK::State state_;
    double h_ = 0;
    double t_ = 0, tA_ = 0;      // the integrator's time (of y0_, f0_) and the last step's start (of yA_, fA_)
    bool atStepEnd_ = false;     // state_ shows y0_ at t_, realised
    double ePrev_ = 0;           // PI: the last accepted unshortened step's error ratio E/a (≥ 1e-4)
    bool lastRejected_ = false;  // PI: the last attempt failed
    int stepsTaken_ = 0, stepsAttempted_ = 0, errorTestFailures_ = 0, realizations_ = 0;
    std::vector<double> y0_, f0_, f1_, f2_, f3_, f4_, yhat_, y1_, ytmp_, err_, uScale_, zScale_, uTmp_, zTmp_, yA_, fA_;
    SimTK::Vector qErr_, uErr_, dqu_, dqw_;
    double norms_[3] = {0, 0, 0};  // the last errorNorm()'s q, u and z terms
};

}  // namespace hsm
