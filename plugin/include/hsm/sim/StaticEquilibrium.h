#pragma once
/// @file StaticEquilibrium: a static-equilibrium (settling) solver for any
/// Simbody MultibodySystem, the fast alternative to dynamic settling. The
/// method and its choices are in docs/static-equilibrium.md.

#include <SimTKsimbody.h>

#include <string>
#include <vector>

namespace hsm {

struct StaticEquilibriumOptions {
    /// Convergence: the scaled residual norm (below) must fall to this.
    double tolerance = 1e-8;
    /// Newton iterations per Newton phase (each costs one Jacobian).
    int maxIterations = 50;
    /// Forward-difference step: m or rad for position perturbations, and
    /// fdStep * max(1, |z|) for a z.
    double fdStep = 1e-7;

    /// Residual scaling: r = [udot / accelerationScale ; zdot * zRateScale],
    /// udot of the free mobilities (m/s^2 or rad/s^2), zdot of every z (z units/s).
    /// The default makes the acceleration part a multiple of standard gravity.
    double accelerationScale = 9.80665;  ///< m/s^2 (rad/s^2 counted alike)
    double zRateScale = 1.0;             ///< s

    /// Accuracy asked of Simbody's projection onto the position constraints
    /// (its scaled RMS norm); far below fdStep so that finite differences of
    /// constrained systems are not polluted.
    double projectionAccuracy = 1e-12;
    /// Relative rank threshold of the least-squares (complete orthogonal
    /// decomposition) solve of the Newton step.
    double rankThreshold = 1e-10;
    /// Backtracking halvings of the Newton step before the phase is declared stalled.
    int maxBacktracks = 12;
    /// When the line search fails, the Jacobian is taken again with the step
    /// fdStep * kinkRetryStepFactor, forward and then backward, before the phase is
    /// declared stalled. An element law with a kink (a facet's contact onset, a
    /// one-sided spring's slack point) that lies within fdStep of the point makes
    /// a difference straddle both of its pieces, and that Jacobian gives no
    /// descent direction; a much shorter one-sided difference stays on one piece.
    /// 0 disables the retry.
    double kinkRetryStepFactor = 1e-2;

    /// At convergence, classify the equilibrium from the last Jacobian (one
    /// more Jacobian if the start already satisfied the tolerance).
    bool checkStability = true;
    /// Eigenvalues whose real part is within neutralBand * (largest |eigenvalue|)
    /// of zero count as neutral, neither stable nor unstable. Forward differences
    /// carry relative errors of about fdStep / (shortest element length), so
    /// this must stay well above that.
    double neutralBand = 1e-5;

    /// When Newton stalls or fails, or (with checkStability) finds an unstable
    /// equilibrium: settle by kinetic damping (dynamic relaxation) and resume Newton.
    bool allowDynamicFallback = true;
    /// How many times the fallback may run in one solve.
    int maxFallbacks = 2;
    /// Fallback hands over to Newton once the scaled residual at a u = 0 point is below this.
    double fallbackHandoffResidual = 1e-3;
    /// Simulated time allowed to one kinetic-damping run, s.
    double fallbackTimeLimit = 20.0;
    /// Accuracy of the RungeKuttaMerson integrator used by kinetic damping.
    double fallbackAccuracy = 1e-6;
    /// Leaving an unstable equilibrium: the displacement along the most unstable
    /// mode (largest component, m or rad) given before kinetic damping.
    double unstableKick = 1e-3;
};

struct StaticEquilibriumResult {
    bool converged = false;   ///< the scaled residual norm reached the tolerance
    int iterations = 0;       ///< Newton iterations (Jacobians), all phases
    int realizations = 0;     ///< realizations of Stage::Acceleration (force evaluations), everything included
    int integratorSteps = 0;  ///< steps of kinetic damping, if it ran
    int velocityResets = 0;   ///< kinetic-damping u = 0 resets (kinetic-energy peaks)
    double residualNorm = 0;  ///< scaled residual norm of the returned state
    double lastStepNorm = 0;  ///< norm of the last Newton correction (m, rad, z units mixed): an estimate of the remaining error
    /// The phases run, in order, joined by '+': "newton", "newton+kinetic-damping+newton",
    /// "kinetic-damping" (settleByKineticDamping), ...
    std::string method;
    std::string message;      ///< what happened, in words (why a fallback ran, why it failed)
    /// Scaled residual norm at the start of each Newton phase and after each Newton iteration.
    std::vector<double> residualHistory;
    double wallSeconds = 0;

    int freeMobilities = 0;   ///< mobilities whose q, u and udot are all Motion::Free
    int positionUnknowns = 0; ///< dimension of the free motions compatible with the constraints
    int zUnknowns = 0;

    /// Stability (with checkStability, when converged): eigenvalues of the
    /// tangent stiffness  d(udot)/d(delta)  with the z's relaxed to their own
    /// equilibrium (1/s^2; -omega^2 for a stable mode), and of  d(zdot)/dz  (1/s).
    bool stabilityChecked = false;
    bool stable = false;             ///< no eigenvalue above the neutral band
    double maxStiffnessEigenvalue = 0;  ///< 1/s^2, largest real part
    double minStiffnessEigenvalue = 0;  ///< 1/s^2, smallest real part (-omega^2 of the stiffest mode)
    double maxZRateEigenvalue = 0;      ///< 1/s, largest real part (0 if there are no z's)
    int neutralModes = 0;            ///< eigenvalues inside the neutral band (e.g. free rotations)
};

/**
 * Finds a static equilibrium of `system` near `state`: udot = 0 for every free
 * mobility and zdot = 0 for every z, with u = 0 for the free mobilities.
 *
 * `state` must be realized to at least Stage::Topology (Model is realized if
 * it is not yet); its time,
 * discrete variables (e.g. a muscle's passive flag), prescribed motion and
 * locks are held. On return it holds the last point reached (the equilibrium
 * when converged), realized to Acceleration, with u = 0 on the free
 * mobilities, position constraints satisfied and the time unchanged. Only its
 * time and continuous variables (q, u, z) are written.
 *
 * Never throws for a failed solve: the result says what happened. Throws
 * std::invalid_argument for a state not realized to Topology.
 */
StaticEquilibriumResult solveStaticEquilibrium(const SimTK::MultibodySystem& system, SimTK::State& state,
                                               const StaticEquilibriumOptions& options = {});

/**
 * Dynamic settling by kinetic damping alone (the fallback of
 * solveStaticEquilibrium, exposed for comparison and for systems where Newton
 * is not wanted): integrate with RungeKuttaMerson (options.fallbackAccuracy)
 * and set the free u's to zero at every peak of kinetic energy, until the
 * scaled residual at a u = 0 point is at most `targetResidual` or
 * options.fallbackTimeLimit of simulated time has passed. The system needs no
 * damping of its own and gets no extra force element. Time advances during
 * the run; on return the state's time is restored to its start value (the
 * residual reported is evaluated there). method = "kinetic-damping".
 */
StaticEquilibriumResult settleByKineticDamping(const SimTK::MultibodySystem& system, SimTK::State& state,
                                               double targetResidual,
                                               const StaticEquilibriumOptions& options = {});

}  // namespace hsm
