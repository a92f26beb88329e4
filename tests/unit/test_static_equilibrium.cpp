// The static-equilibrium solver (hsm/sim/StaticEquilibrium.h): every test
// compares the equilibrium found with a value computed by hand (closed form or
// a scalar root found here, independently of the solver).

#include <hsm/elements/MuscleSet.h>
#include <hsm/elements/CubicSpringSet.h>
#include <hsm/sim/Simulation.h>
#include <hsm/sim/StaticEquilibrium.h>
#include <hsm/model/XmlReader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>

using namespace SimTK;

namespace {

constexpr double g = 9.81;

struct Rig {
    MultibodySystem sys;
    SimbodyMatterSubsystem matter{sys};
    GeneralForceSubsystem forces{sys};
    Force::Gravity gravity{forces, matter, -YAxis, g};
};

// A body of mass m with its centre of mass at `com` (body frame) and central
// gyration radius k (unit inertia k^2 about every axis through the centre of mass).
Body::Rigid body(double m, Vec3 com = Vec3(0), double k = 0.05)
{
    return Body::Rigid(MassProperties(m, com, Inertia(m * k * k).shiftFromMassCenter(com, m)));
}

// Root of f on [a, b] (f(a), f(b) of opposite signs) by bisection, to machine precision.
double bisect(const std::function<double(double)>& f, double a, double b)
{
    double fa = f(a);
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (a + b);
        const double fm = f(m);
        if ((fm < 0) == (fa < 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return 0.5 * (a + b);
}

double rotationAngleBetween(const Rotation& A, const Rotation& B)
{
    return std::abs((~A * B).convertRotationToAngleAxis()[0]);
}

void report(const char* what, const hsm::StaticEquilibriumResult& r)
{
    std::cout << "[" << what << "] method " << r.method << ", converged " << r.converged << ", iterations "
              << r.iterations << ", realizations " << r.realizations << ", steps " << r.integratorSteps
              << ", resets " << r.velocityResets << ", residual " << r.residualNorm << ", wall " << r.wallSeconds
              << " s" << (r.message.empty() ? "" : ", message: ") << r.message << "\n  residuals:";
    for (double x : r.residualHistory) std::cout << " " << x;
    std::cout << "\n";
}

}  // namespace

// (1a) A free body hanging from ground by Simbody's linear spring: static deflection m g / k.
TEST(StaticEquilibrium, LinearSpringHangingFreeBody)
{
    const double m = 2.0, k = 1000, L0 = 0.5;
    Rig rig;
    MobilizedBody::Free b(rig.matter.Ground(), Transform(), body(m), Transform());
    Force::TwoPointLinearSpring(rig.forces, rig.matter.Ground(), Vec3(0), b, Vec3(0), k, L0);
    State s = rig.sys.realizeTopology();
    rig.sys.realizeModel(s);
    const Rotation R0(BodyRotationSequence, 0.3, XAxis, -0.2, YAxis, 0.7, ZAxis);
    b.setQToFitTransform(s, Transform(R0, Vec3(0.05, -0.45, 0.02)));

    const auto r = hsm::solveStaticEquilibrium(rig.sys, s);
    report("linear spring", r);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_EQ(r.method, "newton");
    EXPECT_LE(r.residualNorm, 1e-8);
    const Vec3 p = b.getBodyOriginLocation(s);
    EXPECT_NEAR(p[0], 0, 1e-9);
    EXPECT_NEAR(p[1], -(L0 + m * g / k), 1e-9);
    EXPECT_NEAR(p[2], 0, 1e-9);
    EXPECT_EQ(b.getBodyVelocity(s), SpatialVec(Vec3(0), Vec3(0)));
    // The spring acts at the centre of mass: the rotations have no stiffness at
    // all, and the minimum-norm Newton step leaves them alone.
    EXPECT_LT(rotationAngleBetween(b.getBodyRotation(s), R0), 1e-12);
    EXPECT_TRUE(r.stabilityChecked);
    EXPECT_TRUE(r.stable);
    EXPECT_EQ(r.neutralModes, 3);
    EXPECT_EQ(r.freeMobilities, 6);
    EXPECT_NEAR(r.maxStiffnessEigenvalue, 0, 1e-6);           // the free rotations
    EXPECT_NEAR(r.minStiffnessEigenvalue, -k / m, 1e-4 * k / m);  // the vertical mode, -omega^2
}

// (1b) The same with our cubic spring: k1 d + k2 d^3 = m g.
TEST(StaticEquilibrium, CubicSpringHangingFreeBody)
{
    const double m = 2.0, k1 = 1000, k2 = 2.0e6, L0 = 0.5;
    Rig rig;
    MobilizedBody::Free b(rig.matter.Ground(), Transform(), body(m), Transform());
    hsm::CubicSpringParams p;
    p.name = "hanger";
    p.type = hsm::SpringType::Dual;
    p.bodyA = GroundIndex;
    p.bodyB = b.getMobilizedBodyIndex();
    p.k1 = k1;
    p.k2 = k2;
    p.c = 5;  // no effect at u = 0
    p.L0 = L0;
    hsm::CubicSpringSet springs(rig.forces, rig.matter, {p});
    State s = rig.sys.realizeTopology();
    rig.sys.realizeModel(s);
    b.setQToFitTranslation(s, Vec3(-0.03, -0.5, 0.04));

    const auto r = hsm::solveStaticEquilibrium(rig.sys, s);
    report("cubic spring", r);
    ASSERT_TRUE(r.converged) << r.message;
    const double d = bisect([&](double x) { return k1 * x + k2 * x * x * x - m * g; }, 0, m * g / k1);
    EXPECT_GT(k2 * d * d * d, 0.25 * m * g);  // well inside the cubic regime
    const Vec3 q = b.getBodyOriginLocation(s);
    EXPECT_NEAR(q[0], 0, 1e-9);
    EXPECT_NEAR(q[1], -(L0 + d), 1e-10);
    EXPECT_NEAR(q[2], 0, 1e-9);
    rig.sys.realize(s, Stage::Velocity);
    EXPECT_NEAR(springs.status(s, 0).tension, m * g, 1e-7);
}

namespace {

// Ground -k1- body 1 -k2- body 2, vertical, on Translation mobilizers.
struct Chain {
    static constexpr double m1 = 1.5, m2 = 0.7, k1 = 800, k2 = 300, L1 = 0.3, L2 = 0.2;
    Rig rig;
    MobilizedBody::Translation b1{rig.matter.Ground(), Transform(), body(m1), Transform()};
    MobilizedBody::Translation b2{rig.matter.Ground(), Transform(), body(m2), Transform()};
    Chain()
    {
        Force::TwoPointLinearSpring(rig.forces, rig.matter.Ground(), Vec3(0), b1, Vec3(0), k1, L1);
        Force::TwoPointLinearSpring(rig.forces, b1, Vec3(0), b2, Vec3(0), k2, L2);
    }
    State start()
    {
        State s = rig.sys.realizeTopology();
        rig.sys.realizeModel(s);
        b1.setQToFitTranslation(s, Vec3(0.01, -L1, 0));
        b2.setQToFitTranslation(s, Vec3(-0.02, -L1 - L2, 0.01));
        return s;
    }
    static double y1() { return -(L1 + (m1 + m2) * g / k1); }
    static double y2() { return y1() - (L2 + m2 * g / k2); }
};

void expectChainEquilibrium(const Chain& c, const State& s, double tol)
{
    const Vec3 p1 = c.b1.getBodyOriginLocation(s), p2 = c.b2.getBodyOriginLocation(s);
    EXPECT_NEAR(p1[0], 0, tol);
    EXPECT_NEAR(p1[1], Chain::y1(), tol);
    EXPECT_NEAR(p1[2], 0, tol);
    EXPECT_NEAR(p2[0], 0, tol);
    EXPECT_NEAR(p2[1], Chain::y2(), tol);
    EXPECT_NEAR(p2[2], 0, tol);
}

}  // namespace

// (2) Two-body chain: spring 1 carries both weights, spring 2 the lower one.
TEST(StaticEquilibrium, TwoBodyChain)
{
    Chain c;
    State s = c.start();
    const auto r = hsm::solveStaticEquilibrium(c.rig.sys, s);
    report("chain", r);
    ASSERT_TRUE(r.converged) << r.message;
    expectChainEquilibrium(c, s, 1e-9);
    EXPECT_TRUE(r.stable);
    EXPECT_EQ(r.neutralModes, 0);
    EXPECT_EQ(r.positionUnknowns, 6);
    EXPECT_EQ(r.zUnknowns, 0);
}

// (3) A free body (quaternion) on a 6-DOF bushing to ground with its centre of
// mass a distance l along its x axis: it rotates about z until the bushing
// torque kr*theta balances the gravity moment, kr theta = -m g l cos(theta),
// and sags m g / kt. The start is tilted about x and y as well.
TEST(StaticEquilibrium, BushingPendulumRotatesThroughLargeAngle)
{
    const double m = 1.2, l = 0.25, kr = 2.0, kt = 5000;
    Rig rig;
    MobilizedBody::Free b(rig.matter.Ground(), Transform(), body(m, Vec3(l, 0, 0)), Transform());
    Force::LinearBushing(rig.forces, rig.matter.Ground(), b, Vec6(kr, kr, kr, kt, kt, kt), Vec6(0.1));
    State s = rig.sys.realizeTopology();
    rig.sys.realizeModel(s);
    b.setQToFitTransform(s, Transform(Rotation(BodyRotationSequence, 0.2, XAxis, -0.15, YAxis, 0.0, ZAxis),
                                      Vec3(0.001, 0, -0.002)));

    const auto r = hsm::solveStaticEquilibrium(rig.sys, s);
    report("bushing pendulum", r);
    ASSERT_TRUE(r.converged) << r.message;
    const double theta = bisect([&](double t) { return kr * t + m * g * l * std::cos(t); }, -Pi / 2, 0);
    EXPECT_NEAR(theta, -0.905, 5e-3);  // ~52 degrees: far from the start
    EXPECT_LT(rotationAngleBetween(b.getBodyRotation(s), Rotation(theta, ZAxis)), 1e-9);
    const Vec3 p = b.getBodyOriginLocation(s);
    EXPECT_NEAR(p[0], 0, 1e-11);
    EXPECT_NEAR(p[1], -m * g / kt, 1e-11);
    EXPECT_NEAR(p[2], 0, 1e-11);
    EXPECT_TRUE(r.stable);
    // The bushing's dissipated-energy z has zdot = c qdot^2 = 0 at u = 0 and acts on
    // nothing: a zero row and column, which the minimum-norm solve leaves alone.
    EXPECT_EQ(r.zUnknowns, 1);
}

// (4) A passive Apter muscle holding a body: zdot = 0 gives sigma = E1 eps, and
// the force balance sigma A = m g, so eps = m g / (E1 A) and l = l0 (1 + eps).
TEST(StaticEquilibrium, PassiveMuscleHoldsABody)
{
    const double m = 0.2, l0 = 0.1, A = 1e-3;
    Rig rig;
    MobilizedBody::Translation b(rig.matter.Ground(), Transform(), body(m), Transform());
    hsm::MuscleParams p;
    p.name = "holder";
    p.area = A;
    p.l0Relaxed = l0;
    p.path = {{GroundIndex, Vec3(0)}, {b.getMobilizedBodyIndex(), Vec3(0)}};
    p.c0 = 0.3;  // stored but not used while passive
    hsm::MuscleSet muscles(rig.forces, rig.matter, {p});
    State s = rig.sys.realizeTopology();
    rig.sys.realizeModel(s);
    muscles.setPassive(s, 0, true);
    b.setQToFitTranslation(s, Vec3(0.003, -l0, 0));  // unstrained, sigma = 0: the muscle pulls nothing yet

    const auto r = hsm::solveStaticEquilibrium(rig.sys, s);
    report("passive muscle", r);
    ASSERT_TRUE(r.converged) << r.message;
    const double E1 = p.E1Relaxed;
    const double eps = m * g / (E1 * A);
    EXPECT_NEAR(eps, 0.0981, 1e-12);
    rig.sys.realize(s, Stage::Velocity);
    const auto st = muscles.status(s, 0);
    EXPECT_NEAR(st.stress, m * g / A, 1e-6);  // Pa (1962)
    EXPECT_NEAR(st.length, l0 * (1 + eps), 1e-10);
    EXPECT_NEAR(st.strain, eps, 1e-9);
    EXPECT_NEAR(st.force, m * g, 1e-9);
    const Vec3 q = b.getBodyOriginLocation(s);
    EXPECT_NEAR(q[0], 0, 1e-9);
    EXPECT_NEAR(q[1], -l0 * (1 + eps), 1e-10);
    EXPECT_DOUBLE_EQ(muscles.getActivator(s, 0), 0.3);  // c: a zero row and column
    EXPECT_EQ(r.zUnknowns, 2);
    EXPECT_TRUE(r.stable);
    EXPECT_NEAR(r.maxZRateEigenvalue, 0, 1e-9);  // c's zero eigenvalue (sigma's is -E2/eta)
    // With the stress held the vertical stiffness is zero (T = sigma A); with the
    // stress relaxed to E1 eps it is E1 A / l0: the stiffest mode, -E1 A / (l0 m).
    const double relaxed = -E1 * A / (l0 * m);
    EXPECT_NEAR(r.minStiffnessEigenvalue, relaxed, 1e-4 * std::abs(relaxed));
}

// (5) Newton against dynamic settling (RungeKuttaMerson with kinetic damping) of
// the same system to the same scaled residual: count realizations.
TEST(StaticEquilibrium, NewtonNeedsFarFewerRealizationsThanDynamicSettling)
{
    Chain c1, c2;
    State s1 = c1.start(), s2 = c2.start();
    const auto newton = hsm::solveStaticEquilibrium(c1.rig.sys, s1);
    const auto dynamic = hsm::settleByKineticDamping(c2.rig.sys, s2, 1e-8);
    report("chain, Newton", newton);
    report("chain, kinetic damping", dynamic);
    ASSERT_TRUE(newton.converged);
    ASSERT_TRUE(dynamic.converged) << dynamic.message;
    RecordProperty("newton_realizations", newton.realizations);
    RecordProperty("dynamic_realizations", dynamic.realizations);
    EXPECT_GT(newton.realizations, 0);
    EXPECT_LT(10 * newton.realizations, dynamic.realizations);
}

// (6) Kinetic damping alone reaches the same states (to 1e-7 m / 1e-7 rad from a
// scaled residual of 1e-8: the softest modes here have omega^2 >= ~20 1/s^2).
TEST(StaticEquilibrium, KineticDampingAloneReachesTheSameState)
{
    {
        Chain c;
        State s = c.start();
        const auto r = hsm::settleByKineticDamping(c.rig.sys, s, 1e-8);
        report("chain, kinetic damping", r);
        ASSERT_TRUE(r.converged) << r.message;
        EXPECT_EQ(r.method, "kinetic-damping");
        EXPECT_GT(r.velocityResets, 0);
        EXPECT_EQ(s.getTime(), 0.0);
        expectChainEquilibrium(c, s, 1e-7);
    }
    {
        const double m = 1.2, l = 0.25, kr = 2.0, kt = 5000;
        Rig rig;
        MobilizedBody::Free b(rig.matter.Ground(), Transform(), body(m, Vec3(l, 0, 0)), Transform());
        Force::LinearBushing(rig.forces, rig.matter.Ground(), b, Vec6(kr, kr, kr, kt, kt, kt), Vec6(0));
        State s = rig.sys.realizeTopology();
        rig.sys.realizeModel(s);
        b.setQToFitTransform(s, Transform(Rotation(BodyRotationSequence, 0.2, XAxis, -0.15, YAxis, 0.0, ZAxis),
                                          Vec3(0.001, 0, -0.002)));
        const auto r = hsm::settleByKineticDamping(rig.sys, s, 1e-8);
        report("bushing pendulum, kinetic damping", r);
        ASSERT_TRUE(r.converged) << r.message;
        const double theta = bisect([&](double t) { return kr * t + m * g * l * std::cos(t); }, -Pi / 2, 0);
        EXPECT_LT(rotationAngleBetween(b.getBodyRotation(s), Rotation(theta, ZAxis)), 1e-7);
        EXPECT_NEAR(b.getBodyOriginLocation(s)[1], -m * g / kt, 1e-7);
    }
}

// A Newton phase that cannot finish (two iterations allowed; this start needs
// six) falls back to kinetic damping, which hands over at a scaled residual of
// 1e-4, and Newton finishes from there.
TEST(StaticEquilibrium, FallbackAfterNewtonStallsThenNewtonFinishes)
{
    Chain c;
    State s = c.start();
    hsm::StaticEquilibriumOptions o;
    o.maxIterations = 2;
    o.fallbackHandoffResidual = 1e-4;
    const auto r = hsm::solveStaticEquilibrium(c.rig.sys, s, o);
    report("chain, Newton stalls", r);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_EQ(r.method, "newton+kinetic-damping+newton");
    EXPECT_NE(r.message.find("2 iterations without reaching the tolerance"), std::string::npos) << r.message;
    EXPECT_GT(r.integratorSteps, 0);
    EXPECT_GT(r.velocityResets, 0);
    // History: start, two iterations, then the hand-over point and Newton's last iterations.
    ASSERT_GE(r.residualHistory.size(), 5u);
    EXPECT_LE(r.residualHistory[3], 1e-4);
    EXPECT_GT(r.residualHistory[3], 1e-8);  // Newton, not the dynamics, finished the job
    EXPECT_GE(r.iterations, 3);
    expectChainEquilibrium(c, s, 1e-9);

    Chain c2;
    State s2 = c2.start();
    o.allowDynamicFallback = false;
    const auto r2 = hsm::solveStaticEquilibrium(c2.rig.sys, s2, o);
    EXPECT_FALSE(r2.converged);
    EXPECT_EQ(r2.method, "newton");
    EXPECT_EQ(r2.iterations, 2);
    EXPECT_NE(r2.message.find("iterations without reaching the tolerance"), std::string::npos) << r2.message;
}

// (7) A pendulum on a ball joint (quaternion) started exactly inverted: the
// start is an equilibrium, but unstable, with the stiffness eigenvalue
// +g l / (k^2 + l^2) (twice). Without the fallback that is reported; with it
// the solver leaves along the unstable mode and finds the hanging equilibrium.
TEST(StaticEquilibrium, UnstableEquilibriumIsReportedAndLeft)
{
    const double m = 0.8, l = 0.4, k = 0.05;
    for (bool fallback : {false, true}) {
        Rig rig;
        MobilizedBody::Ball b(rig.matter.Ground(), Transform(), body(m, Vec3(0, -l, 0), k), Transform());
        State s = rig.sys.realizeTopology();
        rig.sys.realizeModel(s);
        b.setQToFitRotation(s, Rotation(BodyRotationSequence, Pi, ZAxis, 0.0, XAxis, 0.0, YAxis));
        hsm::StaticEquilibriumOptions o;
        o.allowDynamicFallback = fallback;
        const auto r = hsm::solveStaticEquilibrium(rig.sys, s, o);
        report(fallback ? "inverted pendulum, fallback" : "inverted pendulum", r);
        rig.sys.realize(s, Stage::Position);
        const Vec3 com = b.findStationLocationInGround(s, Vec3(0, -l, 0));
        if (!fallback) {
            EXPECT_TRUE(r.converged);  // an equilibrium ...
            EXPECT_EQ(r.iterations, 0);
            ASSERT_TRUE(r.stabilityChecked);
            EXPECT_FALSE(r.stable);    // ... but not a stable one
            EXPECT_NEAR(r.maxStiffnessEigenvalue, g * l / (k * k + l * l), 1e-4 * g / l);
            EXPECT_EQ(r.neutralModes, 1);  // spin about the vertical
            EXPECT_NE(r.message.find("unstable"), std::string::npos);
            EXPECT_NEAR(com[1], l, 1e-12);
        } else {
            ASSERT_TRUE(r.converged) << r.message;
            EXPECT_EQ(r.method, "newton+kinetic-damping+newton");
            EXPECT_TRUE(r.stable);
            EXPECT_NEAR(r.maxStiffnessEigenvalue, 0, 1e-6);  // the spin
            EXPECT_NEAR(com[0], 0, 1e-9);
            EXPECT_NEAR(com[1], -l, 1e-9);
            EXPECT_NEAR(com[2], 0, 1e-9);
        }
    }
}

// Constraints: a body hanging from a spring at the origin, held in the plane
// x = c by a PointInPlane: the spring pulls sideways, the constraint resists;
// vertically T |y| / L = m g with L = sqrt(c^2 + y^2), T = k (L - L0).
TEST(StaticEquilibrium, PointInPlaneConstraintStaysSatisfied)
{
    const double m = 1.0, k = 400, L0 = 0.3, c = 0.1;
    Rig rig;
    MobilizedBody::Free b(rig.matter.Ground(), Transform(), body(m), Transform());
    Force::TwoPointLinearSpring(rig.forces, rig.matter.Ground(), Vec3(0), b, Vec3(0), k, L0);
    Constraint::PointInPlane(rig.matter.Ground(), UnitVec3(XAxis), c, b, Vec3(0));
    State s = rig.sys.realizeTopology();
    rig.sys.realizeModel(s);
    b.setQToFitTranslation(s, Vec3(c + 0.01, -0.3, 0.02));  // off the plane: projected first

    const auto r = hsm::solveStaticEquilibrium(rig.sys, s);
    report("point in plane", r);
    ASSERT_TRUE(r.converged) << r.message;
    const double y = bisect([&](double y) {
        const double L = std::sqrt(c * c + y * y);
        return k * (L - L0) * (-y) / L - m * g;
    }, -1.0, -0.2);
    const Vec3 p = b.getBodyOriginLocation(s);
    EXPECT_NEAR(p[0], c, 1e-11);  // the constraint holds
    EXPECT_NEAR(p[1], y, 1e-9);
    EXPECT_NEAR(p[2], 0, 1e-9);
    EXPECT_EQ(r.positionUnknowns, 5);
}

// A ConstantSpeed(0) constraint on body 1's vertical speed of the chain keeps it
// at its start height for ever, so statically too: only body 2 and body 1's
// horizontal position move; spring 2 carries m2 g.
TEST(StaticEquilibrium, ConstantSpeedZeroHoldsItsCoordinate)
{
    Chain c;
    Constraint::ConstantSpeed(c.b1, MobilizerUIndex(1), 0.0);
    State s = c.start();
    const double y1 = -0.35;
    c.b1.setQToFitTranslation(s, Vec3(0.01, y1, 0));
    const auto r = hsm::solveStaticEquilibrium(c.rig.sys, s);
    report("constant speed", r);
    ASSERT_TRUE(r.converged) << r.message;
    const Vec3 p1 = c.b1.getBodyOriginLocation(s), p2 = c.b2.getBodyOriginLocation(s);
    EXPECT_DOUBLE_EQ(p1[1], y1);
    EXPECT_NEAR(p1[0], 0, 1e-9);
    EXPECT_NEAR(p2[0], 0, 1e-9);
    EXPECT_NEAR(p2[1], y1 - (Chain::L2 + Chain::m2 * g / Chain::k2), 1e-9);
    EXPECT_EQ(r.positionUnknowns, 5);
}

// A Weld to ground and a locked mobilizer take their bodies out of the unknowns.
TEST(StaticEquilibrium, WeldedAndLockedBodiesStayPut)
{
    const double m2 = 0.7, k2 = 300, L2 = 0.2;
    for (bool weld : {true, false}) {
        Rig rig;
        MobilizedBody::Free b1(rig.matter.Ground(), Transform(), body(1.0), Transform());
        MobilizedBody::Free b2(rig.matter.Ground(), Transform(), body(m2), Transform());
        Force::TwoPointLinearSpring(rig.forces, b1, Vec3(0, -0.05, 0), b2, Vec3(0), k2, L2);
        const Transform X1(Rotation(0.4, ZAxis), Vec3(0.1, -0.4, 0));
        if (weld) Constraint::Weld(rig.matter.Ground(), X1, b1, Transform());
        State s = rig.sys.realizeTopology();
        rig.sys.realizeModel(s);
        b1.setQToFitTransform(s, X1);
        if (!weld) b1.lock(s);
        b2.setQToFitTranslation(s, Vec3(0.1, -0.7, 0.01));
        const auto r = hsm::solveStaticEquilibrium(rig.sys, s);
        report(weld ? "weld" : "lock", r);
        ASSERT_TRUE(r.converged) << r.message;
        EXPECT_EQ(r.freeMobilities, weld ? 12 : 6);
        EXPECT_EQ(r.positionUnknowns, 6);
        const Transform X = b1.getBodyTransform(s);
        EXPECT_LT((X.p() - X1.p()).norm(), 1e-12);
        EXPECT_LT(rotationAngleBetween(X.R(), X1.R()), 1e-12);
        const Vec3 hook = X1 * Vec3(0, -0.05, 0);
        const Vec3 p2 = b2.getBodyOriginLocation(s);
        EXPECT_NEAR(p2[0], hook[0], 1e-9);
        EXPECT_NEAR(p2[1], hook[1] - (L2 + m2 * g / k2), 1e-9);
        EXPECT_NEAR(p2[2], hook[2], 1e-9);
    }
}

// The shipped verification models through the builder (model frame z down,
// gravity 1 g0 along +z): the upper body is held by six ConstantSpeed(0)
// constraints, the lower one hangs on a cubic spring or on a disc element.
// Both have the static deflection m g0 / k = 0.1 * 9.80665 / 10 m.
TEST(StaticEquilibrium, ShippedVerificationModelsSettleToMgOverK)
{
    const double delta = 0.1 * hsm::kStandardGravity / 10;
    struct Case {
        const char* file;
        double z0;  // the lower body's start height
    };
    for (const Case c : {Case{"spring_pair.xml", 0.05}, Case{"disc_suspension.xml", 0.0}}) {
        hsm::Simulation sim(hsm::loadScenarioString(std::string("<hsm version=\"1\"><include file=\"") +
                                                    HSM_SOURCE_DIR + "/models/verification/" + c.file +
                                                    "\"/><simulation end=\"1\" print_interval=\"0.1\"/></hsm>"));
        State s = sim.state();
        sim.system().realize(s, Stage::Position);
        const Transform upper0 = sim.model().body("Upper").getBodyTransform(s);
        const auto r = hsm::solveStaticEquilibrium(sim.system(), s);
        report(c.file, r);
        ASSERT_TRUE(r.converged) << c.file << ": " << r.message;
        EXPECT_TRUE(r.stable) << c.file;
        EXPECT_EQ(r.freeMobilities, 12) << c.file;
        EXPECT_EQ(r.positionUnknowns, 6) << c.file;  // the upper body's six speeds are held at 0
        const Vec3 p = sim.model().body("Lower").getBodyOriginLocation(s);
        EXPECT_NEAR(p[0], 0, 1e-10) << c.file;
        EXPECT_NEAR(p[1], 0, 1e-10) << c.file;
        EXPECT_NEAR(p[2], c.z0 + delta, 1e-9) << c.file;
        const Transform upper = sim.model().body("Upper").getBodyTransform(s);
        EXPECT_EQ(upper.p(), upper0.p()) << c.file;
    }
}

// (12) A kink within the difference step. A bar (1 kg, half-length L = 0.1 m) on a Planar mobilizer
// rests on two stiff one-sided supports at its ends, written as mobility forces on (theta, y): support i
// pushes with k_i max(0, -(y +- L theta)). Soft springs on y and theta, a torque and gravity complete
// it. At the equilibrium only support 1 touches, pressed by 16 nm, less than the difference step fdStep
// = 0.1 um, and from this start Newton's iterates pass as close to the supports' kinks: a forward
// difference that straddles a kink mixes its two pieces, and on the second iteration no backtracked
// step decreases the residual. A Jacobian from a 100 times shorter one-sided difference does
// (StaticEquilibriumOptions::kinkRetryStepFactor). The same failure kept the HCSM with a 2 kg helmet
// 4 cm forward from settling (docs/static-equilibrium.md section 5). The equilibrium is the solution of
// the 2 x 2 linear system with support 1 active, by Cramer's rule.
namespace {
struct TwoSupports : Force::Custom::Implementation {
    static constexpr double k1 = 6e8, k2 = 1.8e6, ky = 2.7, kt = 3.2, torque = -1.56, L = 0.1, m = 1;
    const MobilizedBody& bar;  // Planar: q = (theta, x, y)
    explicit TwoSupports(const MobilizedBody& b) : bar(b) {}
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobility) const override
    {
        const double th = bar.getOneQ(s, 0), x = bar.getOneQ(s, 1), y = bar.getOneQ(s, 2);
        const double f1 = k1 * std::max(0.0, -(y + L * th)), f2 = k2 * std::max(0.0, -(y - L * th));
        bar.applyOneMobilityForce(s, 0, L * (f1 - f2) - kt * th + torque, mobility);
        bar.applyOneMobilityForce(s, 1, -1000 * x, mobility);
        bar.applyOneMobilityForce(s, 2, f1 + f2 - ky * y - m * g, mobility);
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }
};
}  // namespace

TEST(StaticEquilibrium, KinkWithinTheDifferenceStepIsRetriedWithAShorterStep)
{
    using K = TwoSupports;
    const auto solve = [](double kinkRetryStepFactor, double& y, double& th) {
        MultibodySystem sys;
        SimbodyMatterSubsystem matter(sys);
        GeneralForceSubsystem forces(sys);
        const double I = K::m * K::L * K::L / 3;
        MobilizedBody::Planar bar(matter.Ground(), Transform(), Body::Rigid(MassProperties(K::m, Vec3(0), Inertia(I))),
                                  Transform());
        Force::Custom supports(forces, new TwoSupports(bar));
        State s = sys.realizeTopology();
        sys.realizeModel(s);
        bar.setOneQ(s, 0, -6.8e-5);
        bar.setOneQ(s, 2, -8.6e-6);
        hsm::StaticEquilibriumOptions o;
        o.allowDynamicFallback = false;  // Newton alone
        o.kinkRetryStepFactor = kinkRetryStepFactor;
        const auto r = hsm::solveStaticEquilibrium(sys, s, o);
        th = bar.getOneQ(s, 0);
        y = bar.getOneQ(s, 2);
        return r;
    };
    // Support 1 active: -(k1 + ky) y - k1 L th = m g and -k1 L y - (k1 L^2 + kt) th = -torque.
    const double a11 = -(K::k1 + K::ky), a12 = -K::k1 * K::L, a21 = a12, a22 = -(K::k1 * K::L * K::L + K::kt);
    const double b1 = K::m * g, b2 = -K::torque, det = a11 * a22 - a12 * a21;
    const double yEq = (b1 * a22 - a12 * b2) / det, thEq = (a11 * b2 - a21 * b1) / det;
    ASSERT_LT(yEq + K::L * thEq, 0);      // support 1 pressed ...
    ASSERT_GT(yEq + K::L * thEq, -2e-8);  // ... by less than 20 nm (16.4 nm)
    ASSERT_GT(yEq - K::L * thEq, 0);      // support 2 open

    double y = 0, th = 0;
    const auto r = solve(1e-2, y, th);
    report("bar on two supports, kink retry", r);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(y, yEq, 1e-10);
    EXPECT_NEAR(th, thEq, 1e-9);

    const auto r0 = solve(0, y, th);
    report("bar on two supports, no kink retry", r0);
    EXPECT_FALSE(r0.converged);
    EXPECT_NE(r0.message.find("Newton: line search failed at iteration 2"), std::string::npos) << r0.message;
}
