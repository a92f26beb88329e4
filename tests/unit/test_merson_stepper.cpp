// MersonStepper: Simbody's Runge-Kutta-Merson method on flat arrays. It must give closed-form
// answers, keep quaternions and constraints, stop exactly, fail with the element's message, and
// take the steps Simbody's RungeKuttaMersonIntegrator takes.

#include <hsm/hsm.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

using namespace SimTK;

namespace {

// A block of `mass` on a slider, a spring k from x = 0 and, if c > 0, a damper c; it starts at
// x = 0.1 m, at rest.
struct SliderBlock {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Slider block;
    Force::MobilityLinearSpring spring;
    std::optional<Force::MobilityLinearDamper> damper;
    State state;
    SliderBlock(double mass, double k, double c)
        : block(matter.Ground(), Transform(), Body::Rigid(MassProperties(mass, Vec3(0), UnitInertia(1))), Transform()),
          spring(forces, block, MobilizerQIndex(0), k, 0)
    {
        if (c > 0) damper.emplace(forces, block, MobilizerUIndex(0), c);
        state = system.realizeTopology();
        block.setQ(state, 0.1);
    }
};

// A torque-free asymmetric free body (principal moments 1, 2, 3 kg m^2) spinning at w (Ground).
struct SpinningBody {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    MobilizedBody::Free body;
    State state;
    explicit SpinningBody(const Vec3& w)
        : body(matter.Ground(), Transform(), Body::Rigid(MassProperties(1, Vec3(0), Inertia(1, 2, 3))), Transform())
    {
        state = system.realizeTopology();
        body.setUToFitAngularVelocity(state, w);
    }
};

// 2 kg and 800 N/m: x(t) = x0 cos(w t), w = 20 rad/s.
struct Oscillator : SliderBlock {
    Oscillator() : SliderBlock(2, 800, 0) {}
};

// A force element that refuses states past a time, as a collapsed facet does.
class RefusesAfter : public Force::Custom::Implementation {
public:
    explicit RefusesAfter(double t) : t_(t) {}
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector&) const override
    {
        if (s.getTime() > t_) throw std::runtime_error("element 'Wall': refuses t = " + std::to_string(s.getTime()));
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    double t_;
};

hsm::MersonStepperOptions accuracy(double a)
{
    hsm::MersonStepperOptions o;
    o.accuracy = a;
    return o;
}

}  // namespace

TEST(MersonStepper, HarmonicOscillatorFollowsTheClosedForm)
{
    // Over 3.2 periods, against x0 cos(w t), and against Simbody's RungeKuttaMersonIntegrator at
    // the same accuracy: with Simbody's step control the same method and steps, so the same error;
    // with the PI controller (the default) an error of the same order; 100 times tighter, less.
    enum Kind { Simbody, OwnSimbodyRule, OwnPi };
    const auto worstError = [](double acc, Kind kind) {
        Oscillator o;
        hsm::MersonStepperOptions opt = accuracy(acc);
        if (kind == OwnSimbodyRule) opt.control = hsm::MersonStepControl::Simbody;
        hsm::MersonStepper m(o.system, opt);
        RungeKuttaMersonIntegrator in(o.system);
        in.setAccuracy(acc);
        TimeStepper ts(o.system, in);
        if (kind == Simbody) ts.initialize(o.state);
        else m.initialize(o.state);
        double worst = 0;
        for (int k = 1; k <= 100; ++k) {
            const double t = 0.01 * k;
            if (kind == Simbody) ts.stepTo(t);
            else m.stepTo(t);
            const State& s = kind == Simbody ? ts.getState() : m.state();
            EXPECT_EQ(s.getTime(), t);  // exact stops, not interpolation
            worst = std::max(worst, std::abs(o.block.getQ(s) - 0.1 * std::cos(20 * t)));
        }
        return worst;
    };
    const double simbody = worstError(1e-7, Simbody), own = worstError(1e-7, OwnSimbodyRule);
    const double pi = worstError(1e-7, OwnPi), tight = worstError(1e-9, OwnPi);
    std::printf("worst |x - x0 cos(wt)|: %.3g m (Simbody, 1e-7), %.3g m (ours with Simbody's rule), %.3g m (ours, PI), %.3g m (PI, 1e-9)\n",
                simbody, own, pi, tight);
    EXPECT_LT(simbody, 1e-5);  // 1e-4 of the amplitude
    EXPECT_NEAR(own, simbody, 0.01 * simbody);
    EXPECT_LT(pi, 1e-5);
    EXPECT_LT(tight, pi / 10);
}

// A 1 kg block on a 1000 N/m spring and a 1000 N s/m damper: overdamped, with a slow mode
// lambda1 = -1.001 1/s and a stiff one lambda2 = -999 1/s. Once the fast mode has died out the
// accuracy would allow long steps, and the step is held at the stiff mode's stability limit.
struct StiffBlock : SliderBlock {
    StiffBlock() : SliderBlock(1, 1000, 1000) {}
    // x(t) = A e^(l1 t) + B e^(l2 t) with x(0) = 0.1 m, v(0) = 0.
    static double x(double t)
    {
        const double d = std::sqrt(1000.0 * 1000.0 - 4 * 1000.0), l1 = (-1000 + d) / 2, l2 = (-1000 - d) / 2;
        const double A = 0.1 / (1 - l1 / l2), B = 0.1 - A;
        return A * std::exp(l1 * t) + B * std::exp(l2 * t);
    }
};

TEST(MersonStepper, PiControlRejectsFewerStepsAtTheStabilityLimit)
{
    // Both rules keep every accepted step within the accuracy; Simbody's lets h grow until an
    // attempt fails at the stiff mode's stability limit, every few steps, and the PI controller
    // damps that cycle (docs/theory.md par. 15).
    struct Run { int steps, failures, evaluations; double worst; };
    const auto run = [](hsm::MersonStepControl control) {
        StiffBlock b;
        hsm::MersonStepperOptions o = accuracy(1e-4);
        o.control = control;
        hsm::MersonStepper m(b.system, o);
        m.initialize(b.state);
        double worst = 0;
        for (int k = 1; k <= 30; ++k) {
            m.stepTo(0.1 * k);
            worst = std::max(worst, std::abs(b.block.getQ(m.state()) - StiffBlock::x(0.1 * k)));
        }
        return Run{m.numStepsTaken(), m.numErrorTestFailures(), m.numRealizations(), worst};
    };
    const Run pi = run(hsm::MersonStepControl::ProportionalIntegral);
    const Run simbody = run(hsm::MersonStepControl::Simbody);
    std::printf("PI: %d steps, %d failures, %d evaluations, worst %.3g m; Simbody's: %d, %d, %d, %.3g m\n", pi.steps,
                pi.failures, pi.evaluations, pi.worst, simbody.steps, simbody.failures, simbody.evaluations, simbody.worst);
    // The stiff mode holds the step: Merson's stability interval on the negative real axis is
    // h |lambda2| <= 3.548 (|R(z)| <= 1, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 + z^5/144), where the
    // accuracy alone would allow steps of the order of 0.1 s. The PI controller's steps stay inside
    // it on average; Simbody's rule keeps overshooting it and failing.
    EXPECT_GT(pi.steps, 3.0 / (3.548 / 999));
    EXPECT_GT(simbody.steps, 3.0 / (4.0 / 999));
    EXPECT_LT(pi.failures, simbody.failures / 4);
    EXPECT_LT(pi.evaluations, simbody.evaluations);
    // Accuracy 1e-4 on a 0.1 m amplitude: errors of the order of 1e-5 m.
    EXPECT_LT(pi.worst, 2e-5);
    EXPECT_LT(simbody.worst, 2e-5);
}

TEST(MersonStepper, InterpolatedRowsMeetTheHermiteErrorBound)
{
    // Rows every 1 ms between steps of several ms. The cubic Hermite interpolant of a function g
    // on a step of length h errs by at most h^4/384 max|d4g/dt4|; interpolating the ends' errors
    // (eps in g, delta in dg/dt) adds at most max|eps| + h/4 max|delta| (the basis: h00 + h01 = 1,
    // |h10| + |h11| = theta (1 - theta) <= 1/4). For x = x0 cos(w t), d4x/dt4 = w^4 x, and the
    // ends' errors are the integrator's, measured at every step's end.
    const double x0 = 0.1, w = 20;
    Oscillator o;
    hsm::MersonStepper m(o.system, accuracy(1e-6));
    m.initialize(o.state);
    double epsX = 0, epsV = 0, hMax = 0, worstX = 0, worstV = 0, boundX = 0, boundV = 0;
    int inside = 0;
    const auto ends = [&] {
        const double t = m.time();
        epsX = std::max(epsX, std::abs(o.block.getQ(m.state()) - x0 * std::cos(w * t)));
        epsV = std::max(epsV, std::abs(o.block.getU(m.state()) + x0 * w * std::sin(w * t)));
        hMax = std::max(hMax, m.time() - m.tPrevious());
    };
    for (int k = 1; k <= 500; ++k) {
        const double t = 0.001 * k;
        while (m.time() < t) {
            m.step(0.5);
            ends();
        }
        inside += t < m.time();
        m.interpolate(t);
        EXPECT_EQ(m.state().getTime(), t);
        worstX = std::max(worstX, std::abs(o.block.getQ(m.state()) - x0 * std::cos(w * t)));
        worstV = std::max(worstV, std::abs(o.block.getU(m.state()) + x0 * w * std::sin(w * t)));
        const double h = m.time() - m.tPrevious(), h4 = h * h * h * h / 384;
        boundX = std::max(boundX, h4 * std::pow(w, 4) * x0 + epsX + h / 4 * epsV);
        boundV = std::max(boundV, h4 * std::pow(w, 5) * x0 + epsV + h / 4 * w * w * epsX);
    }
    std::printf("%d steps (longest %.3g ms), %d of 500 rows inside a step; worst x error %.3g m (bound %.3g), "
                "v error %.3g m/s (bound %.3g); at the steps' ends %.3g m, %.3g m/s\n",
                m.numStepsTaken(), 1e3 * hMax, inside, worstX, boundX, worstV, boundV, epsX, epsV);
    EXPECT_LT(m.numStepsTaken(), 250);  // the rows did not shorten the steps
    EXPECT_GT(inside, 400);
    EXPECT_LE(worstX, boundX);
    EXPECT_LE(worstV, boundV);
    // At a step's end the row is the step's state itself.
    EXPECT_EQ(m.state().getTime(), m.time());
}

TEST(MersonStepper, InterpolatedStateOfAFreeBodyIsProjected)
{
    // Between two unit quaternions the interpolant is not of unit length; the row is projected
    // (normalised) as a step's end is, whenever it is off by more than the constraint tolerance
    // (0.1 x accuracy).
    SpinningBody b(Vec3(30, 2, 10));
    hsm::MersonStepper m(b.system, accuracy(1e-4));
    m.initialize(b.state);
    m.step(1);
    m.step(1);
    const double tA = m.tPrevious(), tB = m.time();
    ASSERT_GT(tB - tA, 1e-3);
    m.interpolate(0.5 * (tA + tB));
    const Vec4 q = Vec4::getAs(&m.state().getQ()[0]);
    EXPECT_NEAR(q.norm(), 1, 1e-5);
    EXPECT_GE(m.state().getSystemStage(), Stage::Acceleration);
    // The integrator's own state is kept: the next step starts at tB.
    m.step(1);
    EXPECT_EQ(m.tPrevious(), tB);
    EXPECT_THROW(m.interpolate(tA), std::logic_error);
}

TEST(MersonStepper, ErrorScalesWithTheFourthPowerOfTheStep)
{
    // Fixed steps (min = max): the 4th-order method's global error falls 16-fold when h halves.
    const auto errorAt = [](double h) {
        Oscillator o;
        hsm::MersonStepperOptions opt = accuracy(1e3);  // never rejects
        opt.maxStep = opt.minStep = h;
        hsm::MersonStepper m(o.system, opt);
        m.initialize(o.state);
        m.stepTo(0.5);
        return std::abs(o.block.getQ(m.state()) - 0.1 * std::cos(20 * 0.5));
    };
    const double ratio = errorAt(0.01) / errorAt(0.005);
    EXPECT_NEAR(ratio, 16, 1.5);
}

TEST(MersonStepper, FreeBodyKeepsItsQuaternionAndItsAngularMomentum)
{
    // A torque-free asymmetric body spinning about a tilted axis: |quaternion| stays 1 (projectQ),
    // and the angular momentum in Ground is conserved to the accuracy.
    SpinningBody b(Vec3(3, 0.2, 1));
    MultibodySystem& system = b.system;
    SimbodyMatterSubsystem& matter = b.matter;
    State& s = b.state;
    system.realize(s, Stage::Velocity);
    const Vec3 L0 = matter.calcSystemCentralMomentum(s)[0];
    hsm::MersonStepper m(system, accuracy(1e-8));
    m.initialize(s);
    m.stepTo(5);
    system.realize(m.state(), Stage::Velocity);
    const Vec4 q = Vec4::getAs(&m.state().getQ()[0]);
    EXPECT_NEAR(q.norm(), 1, 1e-9);  // projected whenever it is off by more than the constraint tolerance, 1e-9
    EXPECT_LT((matter.calcSystemCentralMomentum(m.state())[0] - L0).norm(), 1e-6 * L0.norm());
}

TEST(MersonStepper, ConstraintIsHeldWhileThePendulumSwings)
{
    // A point of a free body held on a Ground point (Constraint::Ball): a spherical pendulum,
    // 1 m long. The constraint error stays within the tolerance (0.1 x accuracy); energy is kept.
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::UniformGravity gravity(forces, matter, Vec3(0, -9.80665, 0));
    MobilizedBody::Free bob(matter.Ground(), Transform(), Body::Rigid(MassProperties(1, Vec3(0), UnitInertia(0.01))),
                            Transform());
    Constraint::Ball pin(matter.Ground(), Vec3(0), bob, Vec3(0, 1, 0));
    State s = system.realizeTopology();
    bob.setQToFitTranslation(s, Vec3(0, -1, 0));
    bob.setUToFitLinearVelocity(s, Vec3(2, 0, 1));
    bob.setUToFitAngularVelocity(s, Vec3(-1, 0, 2));  // v of the pin point (0,1,0) in the body = v + w x r = 0
    system.realize(s, Stage::Dynamics);
    const double E0 = system.calcEnergy(s);
    hsm::MersonStepper m(system, accuracy(1e-7));
    m.initialize(s);
    double worstPos = 0;
    for (int k = 1; k <= 40; ++k) {
        m.stepTo(0.05 * k);
        system.realize(m.state(), Stage::Position);
        worstPos = std::max(worstPos, m.state().getQErr().normRMS());
    }
    EXPECT_LT(worstPos, 1e-8);
    system.realize(m.state(), Stage::Dynamics);
    EXPECT_NEAR(system.calcEnergy(m.state()), E0, 1e-5 * std::abs(E0) + 1e-6);
}

TEST(MersonStepper, MaximumStepIsNeverExceeded)
{
    Oscillator o;
    hsm::MersonStepperOptions opt = accuracy(1e-3);
    opt.maxStep = 0.004;
    hsm::MersonStepper m(o.system, opt);
    m.initialize(o.state);
    double t = 0, longest = 0;
    while (!m.step(0.1)) {
        longest = std::max(longest, m.state().getTime() - t);
        t = m.state().getTime();
    }
    longest = std::max(longest, m.state().getTime() - t);
    EXPECT_EQ(m.state().getTime(), 0.1);
    EXPECT_LE(longest, 0.004 * (1 + 1e-12));
    EXPECT_GE(m.numStepsTaken(), 25);
}

TEST(MersonStepper, AnElementThatRefusesItsStateStopsTheRunWithItsMessage)
{
    Oscillator o;
    Force::Custom wall(o.forces, new RefusesAfter(0.0301));
    o.state = o.system.realizeTopology();
    o.block.setQ(o.state, 0.1);
    hsm::MersonStepperOptions opt = accuracy(1e-6);
    opt.minStep = 1e-9;
    hsm::MersonStepper m(o.system, opt);
    m.initialize(o.state);
    try {
        m.stepTo(0.1);
        FAIL() << "no failure";
    } catch (const hsm::MersonStepper::Failure& f) {
        EXPECT_EQ(std::string(f.what()).rfind("Integrator step failed at time ", 0), 0u) << f.what();
        EXPECT_NE(f.cause.find("element 'Wall': refuses t = 0.0301"), std::string::npos) << f.cause;
        EXPECT_NE(f.cause.find(" at the minimum step size (1e-09 s)"), std::string::npos) << f.cause;
        EXPECT_EQ(f.worstKind, 0);  // an exception, not the error test
        // The state is back at the last accepted step, within a minimum step of the wall.
        EXPECT_EQ(m.state().getTime(), f.time);
        EXPECT_LE(f.time, 0.0301);
        EXPECT_GT(f.time, 0.0301 - 2e-9);
    }
}

TEST(MersonStepper, RefusesSystemsWithEvents)
{
    Oscillator plain;
    plain.system.realize(plain.state, Stage::Instance);
    EXPECT_TRUE(hsm::MersonStepper::supports(plain.system, plain.state));
    Oscillator reported;
    class Print : public PeriodicEventReporter {
    public:
        Print() : PeriodicEventReporter(0.01) {}
        void handleEvent(const State&) const override {}
    };
    reported.system.addEventReporter(new Print);
    reported.state = reported.system.realizeTopology();
    EXPECT_FALSE(hsm::MersonStepper::supports(reported.system, reported.state));
}

TEST(MersonStepper, TakesTheStepsOfSimbodysIntegratorOnTheHcsm)
{
    // The whole NBDL run, rows every 0.5 ms, step_control="simbody": the same method, error norm, controller and roundings as
    // Simbody's RungeKuttaMersonIntegrator (docs/theory.md par. 15), so the same steps and the same rows,
    // bit for bit. (Before Simbody's roundings the two parted at round-off within a few steps, and a
    // lighter neck made them take 395 and 398 steps to 0.1 s.)
    hsm::Scenario sc = hsm::loadScenario(std::string(HSM_SOURCE_DIR) + "/examples/scenarios/nbdl-frontal-15g.xml");
    const auto run = [&](hsm::IntegratorKind kind) {
        sc.simulation.integrator = kind;
        // Simbody's rule in the own stepper (rk-merson's default is a PI controller).
        if (kind == hsm::IntegratorKind::RungeKuttaMerson) {
            sc.simulation.step_control = hsm::StepControl::Simbody;
            sc.simulation.rows = hsm::RowTiming::Exact;  // Simbody's integrator stops at every row
        } else {
            sc.simulation.step_control.reset();
            sc.simulation.rows.reset();
        }
        auto sim = std::make_unique<hsm::Simulation>(sc);
        const hsm::RunResult r = sim->run();
        EXPECT_TRUE(r.completed) << r.failure;
        return std::make_pair(std::move(sim), r);
    };
    const auto [own, ownRun] = run(hsm::IntegratorKind::RungeKuttaMerson);
    const auto [simbody, simbodyRun] = run(hsm::IntegratorKind::RungeKuttaMersonSimbody);
    EXPECT_EQ(ownRun.steps, simbodyRun.steps);
    const hsm::Recorder& a = own->recorder();
    const hsm::Recorder& b = simbody->recorder();
    // The same realisations, counted differently: the own stepper realises each step's end itself
    // (the next step's f0) and counts it; with Simbody's, the recorder makes that realisation at
    // each row after the first, and Simbody does not count it.
    EXPECT_NEAR(ownRun.realizations, simbodyRun.realizations + (b.numRows() - 1), 2)
        << ownRun.realizations << " against " << simbodyRun.realizations << " and " << b.numRows() << " rows";
    ASSERT_EQ(a.numRows(), b.numRows());
    int differing = 0;
    for (int r = 0; r < a.numRows(); ++r)
        for (size_t c = 0; c < a.row(r).size(); ++c) differing += a.row(r)[c] != b.row(r)[c];
    EXPECT_EQ(differing, 0) << "of " << a.numRows() << " rows x " << a.row(0).size() << " channels";
}
