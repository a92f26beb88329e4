#include "hsm/sim/StaticEquilibrium.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

namespace hsm {

// Not `using namespace SimTK`: its operator templates for enums collide with Eigen's.
using SimTK::Matrix;
using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::Motion;
using SimTK::MultibodySystem;
using SimTK::ProjectOptions;
using SimTK::ProjectResults;
using SimTK::RungeKuttaMersonIntegrator;
using SimTK::SimbodyMatterSubsystem;
using SimTK::Stage;
using SimTK::State;
using SimTK::Vector;

namespace {

using Clock = std::chrono::steady_clock;
using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string fmt(const char* f, double a, double b = 0, double c = 0)
{
    char buf[200];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}

void appendMessage(StaticEquilibriumResult& r, const std::string& m)
{
    if (!r.message.empty()) r.message += "; ";
    r.message += m;
}

void appendPhase(StaticEquilibriumResult& r, const char* phase)
{
    if (!r.method.empty()) r.method += "+";
    r.method += phase;
}

// Copying States (Simbody 3.7). A State copy keeps the cache entries allocated
// through Instance stage, lazy ones included (Force::Gravity's forces depend on
// Position), together with the stage version each was computed at; but the
// destination's stage versions above the source's current stage are not taken
// from the source (SimTKcommon State.cpp, PerSubsystemInfo::copyFrom: a new
// State has 1 there). A copy of a source that is not realized far can thus hold
// a gravity cache stamped, say, version 5 while its own Position version is 1;
// four q changes later the stale forces are taken as valid and udot is wrong.
// Seen here as a finite-difference column of zeros. Two rules avoid it: copy
// only from a source realized through Acceleration (the destination's versions
// then exceed every copied stamp), and move between long-lived working States
// by assigning variables (time, q, u, z), never whole States.

/// A copy of `src` safe to modify (see above).
State safeCopy(const MultibodySystem& sys, const State& src)
{
    try {
        sys.realize(src, Stage::Acceleration);
    } catch (const std::exception&) {
        // The copy may then inherit stale lazy caches; the solver only copies
        // realized states after its own first evaluation.
    }
    return State(src);
}

/// dst takes src's time and continuous variables (same system, same discrete variables).
void assignVariables(State& dst, const State& src)
{
    dst.setTime(src.getTime());
    dst.updQ() = src.getQ();
    dst.updU() = src.getU();
    if (src.getNZ() > 0) dst.updZ() = src.getZ();
}

/// The problem: which unknowns there are, how to build a state from them and
/// how to evaluate the residual. Unknowns are x = [xi ; dz] where the position
/// perturbation in free-u space is delta = B xi (B: an orthonormal basis of
/// the free motions that satisfy the position and velocity constraints to
/// first order) and dz is added to every z.
class Problem {
public:
    Problem(const MultibodySystem& sys, const State& s, const StaticEquilibriumOptions& opt)
        : sys_(sys), matter_(sys.getMatterSubsystem()), opt_(opt), t0_(s.getTime())
    {
        for (MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
            const MobilizedBody& mb = matter_.getMobilizedBody(b);
            if (mb.getQMotionMethod(s) != Motion::Free || mb.getUMotionMethod(s) != Motion::Free ||
                mb.getUDotMotionMethod(s) != Motion::Free)
                continue;  // prescribed, locked or driven: not an unknown
            const int u0 = mb.getFirstUIndex(s);
            for (int k = 0; k < mb.getNumU(s); ++k) freeU_.push_back(u0 + k);
        }
        nz_ = s.getNZ();
        nu_ = s.getNU();
        nConstraintRows_ = s.getNUErr();  // holonomic (mp) + nonholonomic (mv) equations
    }

    int nf() const { return static_cast<int>(freeU_.size()); }
    int nz() const { return nz_; }
    int nResidual() const { return nf() + nz_; }
    double t0() const { return t0_; }
    const std::vector<int>& freeU() const { return freeU_; }

    void zeroFreeU(State& s) const
    {
        Vector& u = s.updU();
        for (int i : freeU_) u[i] = 0;
    }

    /// Time t0, quaternions normalised, prescribed q and u applied, position
    /// constraints projected, free u = 0. False if the projection failed.
    bool consolidate(State& s) const
    {
        try {
            s.setTime(t0_);
            zeroFreeU(s);
            sys_.realize(s, Stage::Time);  // normalizeQuaternions needs Time in 3.7
            matter_.normalizeQuaternions(s);
            sys_.prescribeQ(s);
            sys_.realize(s, Stage::Position);
            ProjectOptions po(opt_.projectionAccuracy);
            po.setOption(ProjectOptions::DontThrow);
            ProjectResults pr;
            Vector noErrorEstimate;
            sys_.projectQ(s, noErrorEstimate, po, pr);
            if (pr.getExitStatus() != ProjectResults::Succeeded) return false;
            sys_.prescribeU(s);
            zeroFreeU(s);
            sys_.realize(s, Stage::Velocity);
            return true;
        } catch (const std::exception&) {
            return false;
        }
    }

    /// Realizes Acceleration and fills the scaled residual. False if an
    /// element threw or a value is not finite.
    bool residual(const State& s, VectorXd& r) const
    {
        r.resize(nResidual());
        try {
            sys_.realize(s, Stage::Acceleration);
        } catch (const std::exception&) {
            return false;
        }
        const Vector& udot = s.getUDot();
        for (int i = 0; i < nf(); ++i) r[i] = udot[freeU_[i]] / opt_.accelerationScale;
        if (nz_ > 0) {
            const Vector& zdot = s.getZDot();
            for (int j = 0; j < nz_; ++j) r[nf() + j] = zdot[j] * opt_.zRateScale;
        }
        return r.allFinite();
    }

    /// Orthonormal basis (nf x nB) of the free-u directions allowed by the
    /// constraints: the null space of the position and velocity constraint
    /// rows of G restricted to the free columns. Identity without constraints.
    MatrixXd motionBasis(const State& s) const
    {
        if (nConstraintRows_ == 0 || nf() == 0) return MatrixXd::Identity(nf(), nf());
        sys_.realize(s, Stage::Velocity);
        Matrix G;
        matter_.calcG(s, G);
        MatrixXd Gf(nConstraintRows_, nf());
        for (int i = 0; i < nConstraintRows_; ++i)
            for (int j = 0; j < nf(); ++j) Gf(i, j) = G(i, freeU_[j]);
        if (Gf.cwiseAbs().maxCoeff() == 0) return MatrixXd::Identity(nf(), nf());
        Eigen::JacobiSVD<MatrixXd> svd(Gf, Eigen::ComputeFullV);
        const VectorXd& sv = svd.singularValues();
        int rank = 0;
        for (int k = 0; k < sv.size(); ++k)
            if (sv[k] > 1e-10 * sv[0]) ++rank;
        return svd.matrixV().rightCols(nf() - rank);
    }

    /// out = s0 moved by x = [xi ; dz]: q = q0 + N(q0) B xi, z = z0 + dz, then consolidated.
    bool displaced(const State& s0, const MatrixXd& B, const VectorXd& x, State& out) const
    {
        const int nB = static_cast<int>(B.cols());
        Vector d(nu_, 0.0);
        if (nB > 0) {
            const VectorXd delta = B * x.head(nB);
            for (int i = 0; i < nf(); ++i) d[freeU_[i]] = delta[i];
        }
        Vector dq;
        sys_.realize(s0, Stage::Position);
        matter_.multiplyByN(s0, false, d, dq);
        out.updQ() = s0.getQ() + dq;
        if (nz_ > 0) {
            Vector z = s0.getZ();
            for (int j = 0; j < nz_; ++j) z[j] += x[nB + j];
            out.updZ() = z;
        }
        return consolidate(out);
    }

    /// Forward-difference Jacobian of the scaled residual in x at s (r = residual there).
    /// One-sided differences of step fdStep * stepFactor, forward first (firstSign
    /// +1) or backward first (-1); the other direction if the first point fails.
    bool jacobian(const State& s, const MatrixXd& B, const VectorXd& r, State& work, MatrixXd& J,
                  double stepFactor = 1, double firstSign = 1) const
    {
        const int nB = static_cast<int>(B.cols());
        const int n = nB + nz_;
        J.resize(nResidual(), n);
        VectorXd x = VectorXd::Zero(n), rj;
        for (int j = 0; j < n; ++j) {
            double h = opt_.fdStep * stepFactor;
            if (j >= nB) h *= std::max(1.0, std::abs(s.getZ()[j - nB]));
            bool ok = false;
            for (double sign : {firstSign, -firstSign}) {
                x[j] = sign * h;
                if (displaced(s, B, x, work) && residual(work, rj)) {
                    J.col(j) = (rj - r) / (sign * h);
                    ok = true;
                    break;
                }
            }
            x[j] = 0;
            if (!ok) return false;
        }
        return true;
    }

    const MultibodySystem& sys() const { return sys_; }
    const SimbodyMatterSubsystem& matter() const { return matter_; }

private:
    const MultibodySystem& sys_;
    const SimbodyMatterSubsystem& matter_;
    const StaticEquilibriumOptions& opt_;
    double t0_;
    std::vector<int> freeU_;
    int nz_ = 0, nu_ = 0, nConstraintRows_ = 0;
};

struct Linearization {
    MatrixXd J;  // scaled residual Jacobian
    MatrixXd B;  // motion basis it was taken with
    bool valid = false;
};

/// Most unstable mode, as a step x = [xi ; dz] (not normalised); empty if none.
struct Stability {
    bool stable = true;
    double maxStiffness = 0, minStiffness = 0, maxZRate = 0;
    int neutral = 0;
    VectorXd unstableMode;
};

Stability classify(const Problem& P, const Linearization& L, const StaticEquilibriumOptions& opt)
{
    Stability st;
    const int nB = static_cast<int>(L.B.cols()), nf = P.nf(), nz = P.nz();
    // Undo the residual scaling: rows of udot in m/s^2 (rad/s^2), rows of zdot in 1/s.
    const MatrixXd Juq = L.J.topLeftCorner(nf, nB) * opt.accelerationScale;
    const MatrixXd Juz = L.J.topRightCorner(nf, nz) * opt.accelerationScale;
    const MatrixXd Jzq = L.J.bottomLeftCorner(nz, nB) / opt.zRateScale;
    const MatrixXd Jzz = L.J.bottomRightCorner(nz, nz) / opt.zRateScale;
    const double band = opt.neutralBand;

    MatrixXd S = L.B.transpose() * Juq;  // tangent stiffness d(udot)/d(xi), z held
    MatrixXd zOfXi = MatrixXd::Zero(nz, nB);
    if (nz > 0) {
        Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod;
        cod.setThreshold(opt.rankThreshold);
        cod.compute(Jzz);
        zOfXi = -cod.solve(Jzq);  // the z's relaxed to zdot = 0 at a displaced configuration
        S += L.B.transpose() * Juz * zOfXi;
        Eigen::EigenSolver<MatrixXd> ez(Jzz, false);
        const auto lz = ez.eigenvalues();
        double maxAbs = 0;
        st.maxZRate = -INFINITY;
        for (int k = 0; k < lz.size(); ++k) {
            maxAbs = std::max(maxAbs, std::abs(lz[k]));
            st.maxZRate = std::max(st.maxZRate, lz[k].real());
        }
        if (st.maxZRate > band * maxAbs) st.stable = false;
    }
    if (nB == 0) return st;
    Eigen::EigenSolver<MatrixXd> es(S, true);
    const auto lam = es.eigenvalues();
    double maxAbs = 0;
    int worst = 0;
    st.minStiffness = INFINITY;
    for (int k = 0; k < lam.size(); ++k) {
        maxAbs = std::max(maxAbs, std::abs(lam[k]));
        if (lam[k].real() > lam[worst].real()) worst = k;
        st.minStiffness = std::min(st.minStiffness, lam[k].real());
    }
    st.maxStiffness = lam[worst].real();
    const double tol = band * maxAbs;
    for (int k = 0; k < lam.size(); ++k)
        if (std::abs(lam[k].real()) <= tol) ++st.neutral;
    if (st.maxStiffness > tol) {
        st.stable = false;
        VectorXd v = es.eigenvectors().col(worst).real();
        if (v.cwiseAbs().maxCoeff() == 0) v = es.eigenvectors().col(worst).imag();
        st.unstableMode.resize(nB + nz);
        st.unstableMode.head(nB) = v;
        if (nz > 0) st.unstableMode.tail(nz) = zOfXi * v;
    }
    return st;
}

enum class NewtonEnd { Converged, Stalled, Failed };

/// Newton with backtracking from s (consolidated). Leaves the best point in s.
NewtonEnd newtonPhase(const Problem& P, State& s, const StaticEquilibriumOptions& opt, StaticEquilibriumResult& res,
                      Linearization& lin)
{
    VectorXd r, rt;
    lin.valid = false;
    if (!P.residual(s, r)) {
        appendMessage(res, "Newton: the residual at the start point is not finite (or an element threw)");
        return NewtonEnd::Failed;
    }
    State work = safeCopy(P.sys(), s), trial = safeCopy(P.sys(), s);
    double norm = r.norm();
    res.residualNorm = norm;
    res.residualHistory.push_back(norm);
    for (int it = 0; it < opt.maxIterations; ++it) {
        if (norm <= opt.tolerance) return NewtonEnd::Converged;
        lin.B = P.motionBasis(s);
        if (!P.jacobian(s, lin.B, r, work, lin.J)) {
            appendMessage(res, "Newton: a finite-difference point could not be evaluated");
            return NewtonEnd::Failed;
        }
        lin.valid = true;
        ++res.iterations;
        if (lin.J.cols() == 0) {
            appendMessage(res, "Newton: no unknowns (every mobility is prescribed or locked and there are no z's)");
            return NewtonEnd::Stalled;
        }
        // The first try uses the Jacobian above; the retries (opt.kinkRetryStepFactor) a shorter
        // one-sided difference, forward then backward, in case a kink lies within fdStep.
        const int tries = opt.kinkRetryStepFactor > 0 ? 3 : 1;
        double alpha = 1;
        bool accepted = false;
        for (int attempt = 0; attempt < tries && !accepted; ++attempt) {
            if (attempt > 0) {
                if (!P.jacobian(s, lin.B, r, work, lin.J, opt.kinkRetryStepFactor, attempt == 1 ? 1.0 : -1.0)) break;
                ++res.iterations;
            }
            Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod;
            cod.setThreshold(opt.rankThreshold);
            cod.compute(lin.J);
            const VectorXd dx = cod.solve(-r);
            if (!dx.allFinite()) {
                appendMessage(res, "Newton: the step is not finite");
                return NewtonEnd::Failed;
            }
            alpha = 1;
            for (int k = 0; k <= opt.maxBacktracks; ++k, alpha *= 0.5) {
                if (P.displaced(s, lin.B, alpha * dx, trial) && P.residual(trial, rt) &&
                    rt.norm() <= (1 - 1e-4 * alpha) * norm) {
                    accepted = true;
                    break;
                }
            }
            if (accepted) res.lastStepNorm = alpha * dx.norm();
        }
        if (!accepted) {
            appendMessage(res, fmt("Newton: line search failed at iteration %.0f (scaled residual %.3g)",
                                   res.iterations, norm));
            return NewtonEnd::Stalled;
        }
        assignVariables(s, trial);
        r = rt;
        norm = rt.norm();
        res.residualNorm = norm;
        res.residualHistory.push_back(norm);
    }
    if (norm <= opt.tolerance) return NewtonEnd::Converged;
    appendMessage(res, fmt("Newton: %.0f iterations without reaching the tolerance (scaled residual %.3g)",
                           opt.maxIterations, norm));
    return NewtonEnd::Stalled;
}

/// Kinetic damping from s (consolidated) until the scaled residual at a u = 0
/// point is <= target. Leaves the last u = 0 point in s (time restored to t0).
bool kineticDampingPhase(const Problem& P, State& s, double target, const StaticEquilibriumOptions& opt,
                         StaticEquilibriumResult& res)
{
    const MultibodySystem& sys = P.sys();
    const SimbodyMatterSubsystem& matter = P.matter();
    State probe = safeCopy(sys, s);
    struct Sample {
        double t = 0;
        Vector q, u, z;
    } prev;  // the highest-kinetic-energy point since the last reset
    const auto remember = [&prev](const State& a) {
        prev.t = a.getTime();
        prev.q = a.getQ();
        prev.u = a.getU();
        prev.z = a.getZ();
    };
    const auto recall = [&prev, &P](State& d) {
        d.setTime(prev.t);
        d.updQ() = prev.q;
        d.updU() = prev.u;
        if (prev.z.size() > 0) d.updZ() = prev.z;
        P.zeroFreeU(d);
    };
    VectorXd r;
    bool reached = false;
    double norm = INFINITY;
    const int checkEvery = 50;      // steps between residual checks while the kinetic energy keeps rising
    const int minStepsPerRise = 8;  // steps wanted from a reset (u = 0) to the next kinetic-energy peak
    try {
        RungeKuttaMersonIntegrator integ(sys);
        integ.setAccuracy(opt.fallbackAccuracy);
        integ.setReturnEveryInternalStep(true);
        sys.realize(s, Stage::Acceleration);  // the integrator copies s: a safe source (see safeCopy)
        integ.initialize(s);
        remember(s);
        const double tEnd = s.getTime() + opt.fallbackTimeLimit;
        double kePrev = 0, tReset = s.getTime();
        int sinceCheck = 0, sinceReset = 0;
        while (integ.getTime() < tEnd) {
            integ.stepTo(tEnd);
            ++res.integratorSteps;
            ++sinceReset;
            const State& a = integ.getAdvancedState();
            sys.realize(a, Stage::Velocity);
            const double ke = matter.calcKineticEnergy(a);
            if (ke >= kePrev) {  // still rising
                remember(a);
                kePrev = ke;
                if (++sinceCheck < checkEvery) continue;
                sinceCheck = 0;
                recall(probe);
                if (P.residual(probe, r) && (norm = r.norm()) <= target) {
                    reached = true;
                    break;
                }
                continue;
            }
            // The kinetic energy fell: the peak was at (or just after) the
            // remembered step. Restart from there with every free u = 0.
            sinceCheck = 0;
            recall(probe);
            if (P.residual(probe, r) && (norm = r.norm()) <= target) {
                reached = true;
                break;
            }
            // A rise resolved by only a few steps leaves much energy behind (the
            // reset point is far from the true peak): cap the step size.
            const double rise = prev.t - tReset;
            if (sinceReset - 1 < minStepsPerRise && rise > 0) integ.setMaximumStepSize(rise / minStepsPerRise);
            integ.initialize(probe);  // probe is realized (residual): a safe source
            ++res.velocityResets;
            kePrev = 0;
            tReset = prev.t;
            sinceReset = 0;
        }
        if (!reached) {
            remember(integ.getAdvancedState());
            recall(probe);
        }
    } catch (const std::exception& e) {
        appendMessage(res, std::string("kinetic damping: the integration failed: ") + e.what());
        return false;
    }
    if (!reached)
        appendMessage(res, fmt("kinetic damping: %.3g s simulated without reaching the scaled residual %.3g "
                               "(last %.3g)", opt.fallbackTimeLimit, target, norm));
    if (!P.consolidate(probe)) {
        appendMessage(res, "kinetic damping: the end point could not be projected onto the constraints");
        return false;
    }
    assignVariables(s, probe);
    return reached;
}

class Session {
public:
    Session(const MultibodySystem& sys, State& state, const StaticEquilibriumOptions& opt)
        : sys_(sys), state_(state), opt_(opt), start_(Clock::now())
    {
        if (state.getSystemStage() < Stage::Topology)
            throw std::invalid_argument("hsm::solveStaticEquilibrium: the state is not realized to Topology");
        if (state.getSystemStage() < Stage::Model) sys.realizeModel(state);
        sys.realize(state, Stage::Instance);
        count0_ = sys.getNumRealizationsOfThisStage(Stage::Acceleration);
        problem_.reset(new Problem(sys, state, opt));
        res_.freeMobilities = problem_->nf();
        res_.zUnknowns = problem_->nz();
    }

    const Problem& P() const { return *problem_; }
    StaticEquilibriumResult& res() { return res_; }
    /// The working copy to start from.
    State start() const { return safeCopy(sys_, state_); }

    StaticEquilibriumResult finish(const State& best, double tolerance)
    {
        assignVariables(state_, best);
        VectorXd r;
        if (!P().consolidate(state_) || !P().residual(state_, r)) res_.residualNorm = NAN;
        else res_.residualNorm = r.norm();
        res_.converged = res_.converged && res_.residualNorm <= tolerance;
        res_.realizations = sys_.getNumRealizationsOfThisStage(Stage::Acceleration) - count0_;
        res_.wallSeconds = std::chrono::duration<double>(Clock::now() - start_).count();
        return res_;
    }

private:
    const MultibodySystem& sys_;
    State& state_;
    const StaticEquilibriumOptions& opt_;
    Clock::time_point start_;
    int count0_ = 0;
    std::unique_ptr<Problem> problem_;
    StaticEquilibriumResult res_;
};

}  // namespace

StaticEquilibriumResult solveStaticEquilibrium(const MultibodySystem& system, State& state,
                                               const StaticEquilibriumOptions& opt)
{
    Session session(system, state, opt);
    const Problem& P = session.P();
    StaticEquilibriumResult& res = session.res();
    State s = session.start();
    if (!P.consolidate(s)) {
        appendMessage(res, "the start point could not be projected onto the position constraints");
        res.method = "none";
        return session.finish(s, opt.tolerance);
    }
    int fallbacks = 0;
    Linearization lin;
    for (;;) {
        appendPhase(res, "newton");
        const NewtonEnd end = newtonPhase(P, s, opt, res, lin);
        res.positionUnknowns = lin.valid ? static_cast<int>(lin.B.cols()) : static_cast<int>(P.motionBasis(s).cols());
        if (end == NewtonEnd::Converged) {
            res.converged = true;
            if (!opt.checkStability) break;
            if (!lin.valid) {  // converged without a Jacobian (the start was already in equilibrium)
                VectorXd r;
                if (P.residual(s, r)) {
                    State work = safeCopy(system, s);
                    lin.B = P.motionBasis(s);
                    lin.valid = P.jacobian(s, lin.B, r, work, lin.J);
                }
            }
            if (!lin.valid) {
                appendMessage(res, "stability not checked: a finite-difference point could not be evaluated");
                break;
            }
            const Stability st = classify(P, lin, opt);
            res.stabilityChecked = true;
            res.stable = st.stable;
            res.maxStiffnessEigenvalue = st.maxStiffness;
            res.minStiffnessEigenvalue = st.minStiffness;
            res.maxZRateEigenvalue = st.maxZRate;
            res.neutralModes = st.neutral;
            if (st.stable) break;
            appendMessage(res, fmt("the equilibrium found is unstable (largest stiffness eigenvalue %.6g 1/s^2, "
                                   "largest z-rate eigenvalue %.6g 1/s)", st.maxStiffness, st.maxZRate));
            if (!opt.allowDynamicFallback || fallbacks >= opt.maxFallbacks || st.unstableMode.size() == 0) break;
            // Leave it along its most unstable mode and let the dynamics find a stable one.
            double largest = st.unstableMode.head(lin.B.cols()).cwiseAbs().maxCoeff();
            if (largest == 0) largest = st.unstableMode.cwiseAbs().maxCoeff();
            State kicked = safeCopy(system, s);
            if (!P.displaced(s, lin.B, (opt.unstableKick / largest) * st.unstableMode, kicked)) {
                appendMessage(res, "could not displace the state along the unstable mode");
                break;
            }
            assignVariables(s, kicked);
            res.converged = false;
        } else if (!opt.allowDynamicFallback || fallbacks >= opt.maxFallbacks) {
            break;
        }
        ++fallbacks;
        appendPhase(res, "kinetic-damping");
        kineticDampingPhase(P, s, std::max(opt.fallbackHandoffResidual, opt.tolerance), opt, res);
        res.stabilityChecked = false;  // then Newton again, from wherever the dynamics got to
    }
    return session.finish(s, opt.tolerance);
}

StaticEquilibriumResult settleByKineticDamping(const MultibodySystem& system, State& state, double targetResidual,
                                               const StaticEquilibriumOptions& opt)
{
    Session session(system, state, opt);
    const Problem& P = session.P();
    StaticEquilibriumResult& res = session.res();
    res.method = "kinetic-damping";
    State s = session.start();
    if (!P.consolidate(s)) {
        appendMessage(res, "the start point could not be projected onto the position constraints");
        return session.finish(s, targetResidual);
    }
    res.converged = kineticDampingPhase(P, s, targetResidual, opt, res);
    return session.finish(s, targetResidual);
}

}  // namespace hsm
