#include "hsm/sim/Simulation.h"

#include "hsm/output/NumberFormat.h"
#include "hsm/sim/LimitMonitor.h"
#include "hsm/sim/MersonStepper.h"
#include "hsm/sim/StaticEquilibrium.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>

using namespace SimTK;

namespace hsm {
namespace {

/// Simbody reports "SimTK Exception thrown at File.cpp:N: Integrator step failed at time T
/// apparently because: <cause>"; users need T and the cause, not the source location.
std::string describeIntegratorFailure(const std::string& what, double lastGoodTime)
{
    const std::string atTime = "failed at time ", because = "apparently because:";
    const auto t = what.find(atTime), b = what.find(because);
    if (t == std::string::npos || b == std::string::npos)
        return "integration failed after t = " + formatSeconds(lastGoodTime) + ": " + what;
    const double when = std::strtod(what.c_str() + t + atTime.size(), nullptr);
    std::string cause = what.substr(b + because.size());
    const auto first = cause.find_first_not_of(" \n");
    cause = first == std::string::npos ? "" : cause.substr(first);
    while (!cause.empty() && (cause.back() == '\n' || cause.back() == ' ')) cause.pop_back();
    return "integration failed at t = " + formatSeconds(when) + ": " + cause;
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const BuildOptions& build)
    : spec_(scenario.simulation), basis_(scenario.settledStateBasis),
      scenarioFile_(scenario.files.empty() ? "" : scenario.files.front()), matter_(system_), forces_(system_)
{
    if (!spec_.present) throw std::invalid_argument("hsm: the scenario has no <simulation>");
    model_ = buildModel(scenario.model, system_, matter_, forces_, matter_.Ground(), Transform(), build);
    model_.clock().setStart(spec_.start);
    for (const SpringSpec& sp : scenario.model.springs) anatomicalSpring_.push_back(!sp.in_environment);
    if (static_cast<int>(anatomicalSpring_.size()) != model_.springs().size())
        throw std::logic_error("hsm: the builder's springs are not the scenario's");
    addGravity(forces_, matter_, spec_);
    state_ = system_.realizeTopology();
    system_.realizeModel(state_);
    state_.setTime(spec_.start);
    model_.applyInitialVelocities(state_);
    // A limit's or a corridor's channel is recorded whatever the selection: the monitor reads it from the rows.
    std::vector<OutputRequest> requests = spec_.outputs;
    if (!requests.empty()) {
        for (OutputRequest& r : limitRequests(scenario.model)) requests.push_back(std::move(r));
        for (const CorridorSpec& c : spec_.corridors) {  // the report draws a corridor over its channel
            OutputRequest r;
            r.kind = *elementKindOf(scenario.model, c.element);  // validated
            r.quantities = {c.quantity.substr(0, c.quantity.find('.'))};
            r.names = {c.element};
            r.loc = c.loc;
            requests.push_back(std::move(r));
        }
    }
    recorder_ = std::make_unique<Recorder>(makeChannels(model_, requests));
    if (!spec_.initial_state.empty()) startFrom(readStateFile(spec_.initial_state), spec_.initial_state);
}

Simulation::~Simulation() = default;

namespace {

/// The integrator, driven to a stop or one internal step at a time.
class Stepper {
public:
    virtual ~Stepper() = default;
    virtual void initialize(const State& s) = 0;
    /// Advances towards t (with oneStep, by one internal step only); true when state() is at t.
    /// `stepped`: whether a step was taken (an interpolated row may need none).
    virtual bool advance(double t, bool oneStep, bool& stepped) = 0;
    virtual const State& state() const = 0;
    virtual int steps() const = 0;
    virtual int realizations() const = 0;
};

class OwnMerson final : public Stepper {
public:
    /// lastStop: with interpolated rows, the time no step goes beyond (the last row's); none for exact stops.
    OwnMerson(const System& sys, const MersonStepperOptions& o, std::optional<double> lastStop) : m_(sys, o), lastStop_(lastStop) {}
    void initialize(const State& s) override { m_.initialize(s); }
    bool advance(double t, bool oneStep, bool& stepped) override
    {
        stepped = false;
        if (!lastStop_) {
            stepped = true;
            if (oneStep) return m_.step(t);
            m_.stepTo(t);
            return true;
        }
        // The steps do not depend on the rows, whether taken one at a time or not.
        for (;;) {
            if (t <= m_.time()) {
                m_.interpolate(t);
                return true;
            }
            if (!(m_.time() < *lastStop_)) throw std::logic_error("hsm: a row after the last stop");
            m_.step(*lastStop_);
            stepped = true;
            if (oneStep) return false;
        }
    }
    const State& state() const override { return m_.state(); }
    int steps() const override { return m_.numStepsTaken(); }
    int realizations() const override { return m_.numRealizations(); }

private:
    MersonStepper m_;
    std::optional<double> lastStop_;
};

class SimbodyIntegrator final : public Stepper {
public:
    SimbodyIntegrator(const System& sys, std::unique_ptr<Integrator> in, bool everyStep)
        : in_(std::move(in)), ts_(sys, *in_)
    {
        if (everyStep) {
            in_->setReturnEveryInternalStep(true);  // read at initialize()
            ts_.setReportAllSignificantStates(true);
        }
    }
    void initialize(const State& s) override { ts_.initialize(s); }
    bool advance(double t, bool, bool& stepped) override
    {
        stepped = true;
        return ts_.stepTo(t) == Integrator::ReachedReportTime;
    }
    const State& state() const override { return ts_.getState(); }
    int steps() const override { return in_->getNumStepsTaken(); }
    int realizations() const override { return in_->getNumRealizations(); }

private:
    std::unique_ptr<Integrator> in_;
    TimeStepper ts_;
};

/// The scenario's integrator. rk-merson is hsm's MersonStepper (Simbody's method with flat
/// arrays) unless the system has events, which only Simbody's integrators handle. lastRow: the
/// time of the last row when the rows may be interpolated (a run); none when each row is a stop.
std::unique_ptr<Stepper> makeStepper(const SimulationSpec& spec, const MultibodySystem& sys, const State& s,
                                     bool everyStep, std::optional<double> lastRow = std::nullopt)
{
    if (spec.integrator == IntegratorKind::RungeKuttaMerson && MersonStepper::supports(sys, s)) {
        MersonStepperOptions o;
        o.accuracy = spec.accuracy;
        if (spec.max_step) o.maxStep = *spec.max_step;
        if (spec.min_step) o.minStep = *spec.min_step;
        if (spec.step_control == StepControl::Simbody) o.control = MersonStepControl::Simbody;
        return std::make_unique<OwnMerson>(sys, o, spec.rows == RowTiming::Interpolated ? lastRow : std::nullopt);
    }
    std::unique_ptr<Integrator> in;
    switch (spec.integrator) {
    case IntegratorKind::RungeKuttaMerson:
    case IntegratorKind::RungeKuttaMersonSimbody: in = std::make_unique<RungeKuttaMersonIntegrator>(sys); break;
    case IntegratorKind::RungeKuttaFeldberg: in = std::make_unique<RungeKuttaFeldbergIntegrator>(sys); break;
    case IntegratorKind::RungeKutta3: in = std::make_unique<RungeKutta3Integrator>(sys); break;
    case IntegratorKind::CPodesBDF: in = std::make_unique<CPodesIntegrator>(sys, CPodes::BDF, CPodes::Newton); break;
    case IntegratorKind::Verlet: in = std::make_unique<VerletIntegrator>(sys); break;
    case IntegratorKind::SemiExplicitEuler2: in = std::make_unique<SemiExplicitEuler2Integrator>(sys); break;
    }
    in->setAccuracy(spec.accuracy);
    if (spec.max_step) in->setMaximumStepSize(*spec.max_step);
    if (spec.min_step) in->setMinimumStepSize(*spec.min_step);
    // Step exactly to each print time rather than interpolating: the rows are
    // then integrator solutions at the stated accuracy. (TimeStepper::stepTo(t) also
    // hands t to the integrator as an event time, which it never steps past, so this
    // matters only to a caller that drives the integrator itself.) Interpolating would not
    // be cheaper for the HCSM: each interpolated row still needs its own realisation to
    // Acceleration for the recorder, which costs more than the steps that exact stops add
    // (docs/performance.md, "The print interval and the steps"). MersonStepper always stops exactly.
    in->setAllowInterpolation(false);
    return std::make_unique<SimbodyIntegrator>(sys, std::move(in), everyStep);
}

}  // namespace

double Simulation::totalEnergy(const State& s) const
{
    system_.realize(s, Stage::Dynamics);
    return system_.calcEnergy(s);
}

std::string Simulation::findDivergence(const State& s) const
{
    // No part of a human body, or of a seat or sled carrying one, gets anywhere near these.
    constexpr double kMaxDistance = 1e6;        // m from the model origin
    constexpr double kMaxSpeed = 1e5;           // m/s
    constexpr double kMaxAngularSpeed = 1e7;    // rad/s
    for (int i = 0; i < model_.numBodies(); ++i) {
        const auto& mb = model_.body(i);
        const Vector& q = s.getQ();
        const Vector& u = s.getU();
        bool finite = true;
        for (int k = 0; k < mb.getNumQ(s); ++k) finite = finite && std::isfinite(q[mb.getFirstQIndex(s) + k]);
        for (int k = 0; k < mb.getNumU(s); ++k) finite = finite && std::isfinite(u[mb.getFirstUIndex(s) + k]);
        // The name is composed only for a message: this runs for every body at every print time.
        const auto who = [&] { return "body '" + model_.bodyName(i) + "'"; };
        if (!finite) return who() + " has a position or velocity that is not finite";
        system_.realize(s, Stage::Velocity);
        char buf[160];
        // Largest component rather than the norm, which overflows first.
        const auto big = [](const Vec3& x) { return std::max({std::abs(x[0]), std::abs(x[1]), std::abs(x[2])}); };
        const double d = big(mb.getBodyOriginLocation(s)), v = big(mb.getBodyOriginVelocity(s));
        const double w = big(mb.getBodyAngularVelocity(s));
        if (d > kMaxDistance || v > kMaxSpeed || w > kMaxAngularSpeed) {
            std::snprintf(buf, sizeof buf, " diverged (coordinates up to %.3g m, speed components up to %.3g m/s, %.3g rad/s)", d, v, w);
            return who() + buf;
        }
    }
    return "";
}

std::string Simulation::findImplausibleElement(const State& s) const
{
    // Far beyond anything tissue survives, so a run that gets there has gone wrong rather
    // than found an injury: the numbers after this are not worth writing.
    constexpr double kMaxSpringStretch = 10;      // length / rest length
    constexpr double kMaxMuscleStrain = 3;        // (l - l0) / l0
    constexpr double kMaxDiscRotation = 1.5707963267948966;  // rad
    constexpr double kMaxSpecificKineticEnergy = 5e5;         // J/kg: the whole model at 1000 m/s
    char buf[200];
    // Realised as far as the recorder will realise it next, the sets keep their statuses in the
    // state for it (the muscles' need Dynamics); a state whose forces cannot be evaluated is
    // looked at through its kinematics only.
    try {
        system_.realize(s, Stage::Acceleration);
    } catch (const std::exception&) {
        system_.realize(s, Stage::Velocity);
    }
    const CubicSpringSet& springs = model_.springs();
    std::vector<CubicSpringStatus> springStatus;
    springs.statuses(s, springStatus);
    for (int i = 0; i < springs.size(); ++i) {
        if (!anatomicalSpring_[i]) continue;  // a restraint may well have a short slack length
        const double L = springStatus[i].length, L0 = springs.params(i).L0;
        if (L > kMaxSpringStretch * L0) {
            std::snprintf(buf, sizeof buf, "' is stretched to %.3g times its rest length (%.3g m; rest length %.3g m)", L / L0, L, L0);
            return "spring '" + springs.params(i).name + buf;
        }
    }
    const DiscBeamSet& discs = model_.discs();
    std::vector<DiscBeamStatus> discStatus;
    discs.statuses(s, discStatus);
    for (int i = 0; i < discs.size(); ++i) {
        const double angle = discStatus[i].rotation.norm();
        if (angle > kMaxDiscRotation) {
            std::snprintf(buf, sizeof buf, "' is rotated by %.3g degrees (more than 90)", angle * 180 / Pi);
            return "disc '" + discs.params(i).name + buf;
        }
    }
    const MuscleSet& muscles = model_.muscles();
    std::vector<MuscleStatus> muscleStatus;
    muscles.statuses(s, muscleStatus);
    for (int i = 0; i < muscles.size(); ++i) {
        const double eps = muscleStatus[i].strain;
        if (eps > kMaxMuscleStrain) {
            std::snprintf(buf, sizeof buf, "' is at strain %.3g (more than %.0f)", eps, kMaxMuscleStrain);
            return "muscle '" + muscles.params(i).name + buf;
        }
    }
    const double KE = matter_.calcKineticEnergy(s);
    if (model_.totalMass() > 0 && KE > kMaxSpecificKineticEnergy * model_.totalMass()) {
        std::snprintf(buf, sizeof buf, "runaway energy: the kinetic energy is %.3g J, that of the whole model (%.3g kg) moving at %.3g m/s",
                      KE, model_.totalMass(), std::sqrt(2 * KE / model_.totalMass()));
        return buf;
    }
    return "";
}

std::string Simulation::largestSpringForce(const State& s) const
{
    const CubicSpringSet& springs = model_.springs();
    int worst = -1;
    double worstT = 0;
    for (int i = 0; i < springs.size(); ++i) {
        const double T = std::abs(springs.status(s, i).tension);
        if (worst < 0 || !(T <= worstT)) worst = i, worstT = T;  // a NaN counts as the largest
    }
    if (worst < 0 || worstT == 0) return "";
    char buf[80];
    if (std::isfinite(worstT)) std::snprintf(buf, sizeof buf, "%.3g N", worstT);
    else std::snprintf(buf, sizeof buf, "not finite");
    return "; the largest spring force is in spring '" + springs.params(worst).name + "' (" + buf + ")";
}

std::string Simulation::describeStepFailure(const MersonStepper::Failure& f) const
{
    std::string text = "integration failed at t = " + formatSeconds(f.time) + ": " + f.cause;
    if (f.worstKind == 'q' || f.worstKind == 'u') {
        for (int i = 0; i < model_.numBodies(); ++i) {
            const MobilizedBody& mb = model_.body(i);
            const int first = f.worstKind == 'q' ? mb.getFirstQIndex(state_) : mb.getFirstUIndex(state_);
            const int n = f.worstKind == 'q' ? mb.getNumQ(state_) : mb.getNumU(state_);
            if (f.worstIndex >= first && f.worstIndex < first + n) {
                text += std::string(", largest in the ") + (f.worstKind == 'q' ? "position" : "velocity") + " of body '" +
                        model_.bodyName(i) + "'";
                break;
            }
        }
    } else if (f.worstKind == 'z') {
        text += ", largest in element state variable z[" + std::to_string(f.worstIndex) + "] (a muscle's or a facet's)";
    }
    if (f.trial) {
        try {  // what the rejected trial state looked like: often the cause, named
            std::string seen = findDivergence(*f.trial);
            if (seen.empty()) seen = findImplausibleElement(*f.trial);
            if (!seen.empty()) text += "; in the last trial step (to t = " + formatSeconds(f.trial->getTime()) + ") " + seen;
            system_.realize(*f.trial, Stage::Velocity);
            text += largestSpringForce(*f.trial);
        } catch (const std::exception&) {
        }
    }
    return text;
}

std::string Simulation::fingerprint() const
{
    // The environment's pose at the start: every mobilizer that is not one of the model's
    // bodies is a prescribed frame (a sled, a seat, a node's driver) of this stand-alone system.
    State s = state_;
    s.setTime(spec_.start);
    system_.realize(s, Stage::Time);
    system_.prescribeQ(s);  // prescribed positions live in q, set only when asked
    system_.realize(s, Stage::Position);
    std::set<int> modelBodies;
    for (int i = 0; i < model_.numBodies(); ++i) modelBodies.insert(model_.body(i).getMobilizedBodyIndex());
    std::string text = basis_;
    char buf[64];
    const auto add = [&](double x) {
        std::snprintf(buf, sizeof buf, " %.12g", x == 0 ? 0.0 : x);  // 12 digits: immune to round-off, not to a change
        text += buf;
    };
    text += "\nframes at the start:";
    for (MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
        if (modelBodies.count(b)) continue;
        const Transform& X = matter_.getMobilizedBody(b).getBodyTransform(s);
        for (int i = 0; i < 3; ++i) add(X.p()[i]);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) add(X.R()[i][j]);
    }
    text += "\ngravity:";
    add(spec_.gravity_g);
    for (double d : spec_.gravity_direction) add(d);
    text += "\nstates: " + std::to_string(s.getNQ()) + " " + std::to_string(s.getNU()) + " " + std::to_string(s.getNZ());
    return fingerprintOf(text);
}

double Simulation::maxBodySpeed(const State& s, double* angular) const
{
    system_.realize(s, Stage::Velocity);
    double v = 0, w = 0;
    for (int i = 0; i < model_.numBodies(); ++i) {
        v = std::max(v, model_.body(i).getBodyOriginVelocity(s).norm());
        w = std::max(w, model_.body(i).getBodyAngularVelocity(s).norm());
    }
    if (angular) *angular = w;
    return v;
}

void Simulation::zeroVelocities(State& s) const
{
    s.updU() = 0;
    system_.project(s);  // prescribed speeds from their motions; speeds that constraints fix
}

SettleResult Simulation::settle()
{
    if (ran_ || settled_) throw std::logic_error("hsm: Simulation::settle() comes once, before run()");
    settled_ = true;
    const auto wall0 = std::chrono::steady_clock::now();
    const SettleSpec& o = spec_.settle;
    SettleResult res;
    res.method = "dynamic";
    ModelClock& clock = model_.clock();
    clock.setFrozen(state_, true);
    const MuscleSet& muscles = model_.muscles();
    std::vector<bool> userPassive(muscles.size());
    for (int i = 0; i < muscles.size(); ++i) {
        userPassive[i] = muscles.isPassive(state_, i);
        if (muscles.params(i).control == MuscleControl::Reflex) muscles.setPassive(state_, i, true);
    }
    zeroVelocities(state_);
    // Settling stands for sitting still for minutes: relaxing facets meet their drained modulus, and
    // end crept to their load (their branches carry nothing at the settled pose).
    const HydrodynamicFacetSet& facets = model_.facets();
    facets.setDrained(state_, true);
    if (o.method == SettleMethod::Static) {
        settleStatically(res);
    } else {
        settleDynamically(res);
    }

    // The settled state at the start time, at rest, each muscle holding its tension.
    state_.setTime(spec_.start);
    zeroVelocities(state_);
    system_.realize(state_, Stage::Velocity);
    facets.consolidate(state_);
    facets.setDrained(state_, false);
    system_.realize(state_, Stage::Velocity);
    res.maxStressRate = muscles.holdCurrentTension(state_);
    for (int i = 0; i < muscles.size(); ++i)
        if (userPassive[i]) muscles.setPassive(state_, i, true);
    clock.setFrozen(state_, false);
    zeroVelocities(state_);  // frames moving at the start carry what is welded to them
    res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return res;
}

void Simulation::settleStatically(SettleResult& res)
{
    StaticEquilibriumOptions opt;
    opt.fallbackTimeLimit = spec_.settle.max_time;
    opt.fallbackAccuracy = spec_.accuracy;
    const StaticEquilibriumResult r = solveStaticEquilibrium(system_, state_, opt);
    res.method = r.method == "newton" ? "static" : "static (" + r.method + ")";
    res.settled = r.converged;
    if (!r.converged) res.message = "the static solve did not converge: " + r.message;
    else if (r.stabilityChecked && !r.stable)
        res.message = "the equilibrium found is unstable (largest stiffness eigenvalue " +
                      formatNumber(r.maxStiffnessEigenvalue) + " 1/s^2)";
    res.settled = r.converged && res.message.empty();
    res.steps = r.integratorSteps;
    res.realizations = r.realizations;
    res.settleTime = 0;
    system_.realize(state_, Stage::Velocity);
    res.kineticEnergy = matter_.calcKineticEnergy(state_);
    res.maxSpeed = maxBodySpeed(state_);
}

void Simulation::settleDynamically(SettleResult& res)
{
    const SettleSpec& o = spec_.settle;
    const auto ts = makeStepper(spec_, system_, state_, false);
    ts->initialize(state_);
    const double dt = o.hold / 10;
    const double tEnd = spec_.start + o.max_time;
    double quietSince = std::numeric_limits<double>::quiet_NaN();
    try {
        for (long k = 1; !res.settled; ++k) {
            const double t = std::min(spec_.start + k * dt, tEnd);
            bool stepped;
            ts->advance(t, false, stepped);
            const State& st = ts->state();
            const std::string diverged = findDivergence(st);
            if (!diverged.empty()) {
                res.message = "unstable while settling, at t = " + formatSeconds(t) + ": " + diverged + largestSpringForce(st);
                break;
            }
            double w = 0;
            res.maxSpeed = maxBodySpeed(st, &w);
            res.kineticEnergy = matter_.calcKineticEnergy(st);
            const bool quiet = res.kineticEnergy <= o.kinetic_energy && res.maxSpeed <= o.speed && w <= 10 * o.speed;
            if (!quiet) quietSince = std::numeric_limits<double>::quiet_NaN();
            else if (std::isnan(quietSince)) quietSince = t;
            res.settled = quiet && t - quietSince >= o.hold * (1 - 1e-9);
            if (!res.settled && t >= tEnd) {
                char buf[200];
                std::snprintf(buf, sizeof buf,
                              "not settled after %s of settling (max_time): kinetic energy %.3g J (limit %.3g), "
                              "largest body speed %.3g m/s (limit %.3g)",
                              formatSeconds(o.max_time).c_str(), res.kineticEnergy, o.kinetic_energy, res.maxSpeed, o.speed);
                res.message = buf;
                break;
            }
        }
    } catch (const std::exception& e) {
        const auto* f = dynamic_cast<const MersonStepper::Failure*>(&e);
        res.message = "while settling: " + (f ? describeStepFailure(*f) : describeIntegratorFailure(e.what(), ts->state().getTime()));
    }
    state_ = ts->state();
    res.settleTime = state_.getTime() - spec_.start;
    res.steps = ts->steps();
    res.realizations = ts->realizations();
}

SavedState Simulation::savedState(const std::string& method, double settleSeconds) const
{
    SavedState s;
    s.fingerprint = fingerprint();
    s.time = state_.getTime();
    for (int i = 0; i < state_.getNQ(); ++i) s.q.push_back(state_.getQ()[i]);
    for (int i = 0; i < state_.getNU(); ++i) s.u.push_back(state_.getU()[i]);
    for (int i = 0; i < state_.getNZ(); ++i) s.z.push_back(state_.getZ()[i]);
    const MuscleSet& m = model_.muscles();
    for (int i = 0; i < m.size(); ++i)
        s.muscles.push_back({m.params(i).name, m.isPassive(state_, i), m.getHoldStimulus(state_, i), m.getControlLength(state_, i)});
    s.method = method;
    s.settleSeconds = settleSeconds;
    s.createdBy = scenarioFile_;
    return s;
}

void Simulation::startFrom(const SavedState& saved, const std::string& path)
{
    const std::string mine = fingerprint();
    if (saved.fingerprint != mine)
        throw std::runtime_error(path + ": error: this state file belongs to another model, environment or gravity "
                                 "(fingerprint " + saved.fingerprint + (saved.createdBy.empty() ? "" : ", written for '" + saved.createdBy + "'") +
                                 "; this scenario's is " + mine + "); settle this scenario with `hsm settle`");
    if (static_cast<int>(saved.q.size()) != state_.getNQ() || static_cast<int>(saved.u.size()) != state_.getNU() ||
        static_cast<int>(saved.z.size()) != state_.getNZ())
        throw std::runtime_error(path + ": error: the state file's sizes do not fit this system");
    const MuscleSet& m = model_.muscles();
    for (const MuscleStateRecord& r : saved.muscles)
        if (m.indexOf(r.name) < 0) throw std::runtime_error(path + ": error: muscle '" + r.name + "' is not in this model");
    state_.setTime(spec_.start);
    for (int i = 0; i < state_.getNQ(); ++i) state_.updQ()[i] = saved.q[i];
    for (int i = 0; i < state_.getNU(); ++i) state_.updU()[i] = saved.u[i];
    for (int i = 0; i < state_.getNZ(); ++i) state_.updZ()[i] = saved.z[i];
    for (const MuscleStateRecord& r : saved.muscles) {
        const int i = m.indexOf(r.name);
        m.setPassive(state_, i, r.passive);
        m.setHoldStimulus(state_, i, r.holdStimulus);
        m.setControlLength(state_, i, r.controlLength);
    }
}

RunResult Simulation::run(const std::function<void(const Recorder&)>& onRow)
{
    if (ran_) throw std::logic_error("hsm: Simulation::run() runs once; build a new Simulation for another run");
    ran_ = true;
    const auto t0 = std::chrono::steady_clock::now();
    RunResult res;
    const bool everyStep = stepObserver_ || wallTimeLimit_ > 0;  // return after every internal step
    const double span = spec_.end - spec_.start;
    const long n = static_cast<long>(std::floor(span / spec_.print_interval * (1 + 1e-12)));
    const auto ts = makeStepper(spec_, system_, state_, everyStep, spec_.start + n * spec_.print_interval);
    ts->initialize(state_);
    recorder_->record(system_, ts->state());
    res.endTime = ts->state().getTime();
    if (rowObserver_) rowObserver_(ts->state());
    if (onRow) onRow(*recorder_);

    try {
        for (long k = 1; k <= n; ++k) {
            const double tk = spec_.start + k * spec_.print_interval;
            if (everyStep) {
                // One integrator step at a time: for the spec's step-by-step print style, and to
                // look at the clock between steps.
                bool timedOut = false;
                for (;;) {
                    bool stepped;
                    const bool reached = ts->advance(tk, true, stepped);
                    if (stepObserver_ && stepped) stepObserver_(ts->state());
                    if (wallTimeLimit_ > 0 &&
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > wallTimeLimit_) {
                        res.failure = "wall-time limit " + formatNumber(wallTimeLimit_) + " s exceeded at t = " +
                                      formatSeconds(ts->state().getTime());
                        timedOut = true;
                        break;
                    }
                    if (reached) break;
                }
                if (timedOut) break;
            } else {
                bool stepped;
                ts->advance(tk, false, stepped);
            }
            const State& s = ts->state();
            std::string diverged = findDivergence(s);
            if (diverged.empty()) diverged = findImplausibleElement(s);
            if (!diverged.empty()) {
                res.failure = "unstable between t = " + formatSeconds(res.endTime) + " and t = " +
                              formatSeconds(tk) + ": " + diverged + largestSpringForce(s);
                break;
            }
            recorder_->record(system_, s);
            res.endTime = s.getTime();
            if (rowObserver_) rowObserver_(s);
            if (onRow) onRow(*recorder_);
        }
        res.completed = res.failure.empty();
    } catch (const std::exception& e) {
        std::string largest;
        try {  // the last state the integrator kept; it may be beyond repair
            system_.realize(ts->state(), Stage::Velocity);
            largest = largestSpringForce(ts->state());
        } catch (const std::exception&) {
        }
        const auto* f = dynamic_cast<const MersonStepper::Failure*>(&e);
        res.failure = (f ? describeStepFailure(*f) : describeIntegratorFailure(e.what(), res.endTime) + largest) +
                      ".\nHints: a model that goes unstable makes the steps shrink until they fail — look at the element "
                      "named, and at the rows just before; a pulse shorter than the steps needs `max_step` below its "
                      "duration; `accuracy` is the error tolerance (a smaller number is stricter and slower, a larger one "
                      "may let a stiff model drift); for stiff models try integrator=\"cpodes-bdf\"";
    }
    state_ = ts->state();
    res.steps = ts->steps();
    res.realizations = ts->realizations();
    res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

}  // namespace hsm
