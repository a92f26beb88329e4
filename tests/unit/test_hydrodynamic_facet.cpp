// The hydrodynamic facet element (spec 4.2.4): the pentahedron volume against closed forms and
// independent computations, its rate, the pressure law, the loads (equal and opposite, no net
// moment, no suction), collapse, energy conservation, and the spec 6.1 suspended-body check.

#include <hsm/elements/HydrodynamicFacetSet.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

using namespace SimTK;

namespace {

constexpr double g0 = 9.80665;

// ---------------------------------------------------------------------------------------------
// Independent volume computations (none of them shares code with the element)

// Signed tetrahedron volume as the spec writes it: a = P0 - P1, b = P0 - P2, c = P0 - P3, det/6.
double tet(const Vec3& P0, const Vec3& P1, const Vec3& P2, const Vec3& P3)
{
    const Vec3 a = P0 - P1, b = P0 - P2, c = P0 - P3;
    return dot(a, b % c) / 6;
}

// The spec's decomposition V_IJKL + V_JLMN + V_JKLN (side diagonals J-L, J-N, K-L) and its
// complement V_IJKM + V_IMKN + V_ILMN (the other diagonal of every side face: I-M, K-M, I-N).
double specVolume(const Vec3 x[6]) { return tet(x[0], x[1], x[2], x[3]) + tet(x[1], x[3], x[4], x[5]) + tet(x[1], x[2], x[3], x[5]); }
double complementVolume(const Vec3 x[6]) { return tet(x[0], x[1], x[2], x[4]) + tet(x[0], x[4], x[2], x[5]) + tet(x[0], x[3], x[4], x[5]); }

// Volume of the isoparametric 6-node wedge x(xi, eta, zeta) = (1 - zeta) T_l(xi, eta) + zeta T_u(xi, eta)
// by quadrature of its Jacobian: Gauss-Legendre (3 points) in zeta times the 6-point degree-4 rule on
// the triangle. With our winding x_xi x x_eta points away from the upper plate, so V = -integral det J.
double wedgeQuadratureVolume(const Vec3 x[6])
{
    const double gz[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
    const double wz[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    const double a1 = 0.445948490915965, w1 = 0.223381589678011 / 2;  // Dunavant degree 4, weights sum to 1/2
    const double a2 = 0.091576213509771, w2 = 0.109951743655322 / 2;
    const double tri[6][3] = {{a1, a1, w1}, {1 - 2 * a1, a1, w1}, {a1, 1 - 2 * a1, w1},
                              {a2, a2, w2}, {1 - 2 * a2, a2, w2}, {a2, 1 - 2 * a2, w2}};
    double V = 0;
    for (int kz = 0; kz < 3; ++kz)
        for (const auto& t : tri) {
            const double xi = t[0], eta = t[1], z = gz[kz];
            const Vec3 x_xi = (1 - z) * (x[1] - x[0]) + z * (x[4] - x[3]);
            const Vec3 x_eta = (1 - z) * (x[2] - x[0]) + z * (x[5] - x[3]);
            const Vec3 Tl = x[0] + xi * (x[1] - x[0]) + eta * (x[2] - x[0]);
            const Vec3 Tu = x[3] + xi * (x[4] - x[3]) + eta * (x[5] - x[3]);
            V -= wz[kz] * t[2] * dot(x_xi, x_eta % (Tu - Tl));
        }
    return V;
}

double triangleArea(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * ((b - a) % (c - a)).norm(); }

// A lower triangle in the plane z = 0, wound so that (J - I) x (K - I) = +z points away from an upper
// plate above it (z is down: above is -z).
void lowerTriangle(Vec3 x[6])
{
    x[0] = Vec3(0.002, -0.001, 0);
    x[1] = Vec3(0.031, 0.004, 0);
    x[2] = Vec3(0.012, 0.023, 0);
}

// ---------------------------------------------------------------------------------------------
// Volume

TEST(FacetVolume, RightPrismIsAreaTimesHeightAnywhereInSpace)
{
    Vec3 x[6];
    lowerTriangle(x);
    const double h = 0.004, A = triangleArea(x[0], x[1], x[2]);
    for (int n = 0; n < 3; ++n) x[n + 3] = x[n] - Vec3(0, 0, h);
    EXPECT_NEAR(hsm::hydrodynamicFacetVolume(x), A * h, 1e-18);
    // A rigid motion far from the origin changes nothing (the element is mm, the model metres).
    const Transform X(Rotation(BodyRotationSequence, 0.7, XAxis, -1.1, YAxis, 2.3, ZAxis), Vec3(0.4, -0.9, 1.3));
    Vec3 y[6];
    for (int n = 0; n < 6; ++n) y[n] = X * x[n];
    EXPECT_NEAR(hsm::hydrodynamicFacetVolume(y), A * h, 1e-17);
    // The other winding gives the negative volume (the builder reorders J K and M N then).
    Vec3 w[6] = {x[0], x[2], x[1], x[3], x[5], x[4]};
    EXPECT_NEAR(hsm::hydrodynamicFacetVolume(w), -A * h, 1e-18);
}

TEST(FacetVolume, ShearedPrismIsAreaTimesNormalHeight)
{
    // Parallel plates offset by s: the side faces are parallelograms (planar), V = A h exactly.
    Vec3 x[6];
    lowerTriangle(x);
    const double h = 0.003, A = triangleArea(x[0], x[1], x[2]);
    const Vec3 s(0.006, -0.004, -h);
    for (int n = 0; n < 3; ++n) x[n + 3] = x[n] + s;
    EXPECT_NEAR(hsm::hydrodynamicFacetVolume(x), A * h, 1e-18);
    EXPECT_NEAR(specVolume(x), A * h, 1e-18);  // planar side faces: every decomposition agrees
    EXPECT_NEAR(complementVolume(x), A * h, 1e-18);
}

TEST(FacetVolume, TwistedPrismMatchesCavalieri)
{
    // The upper plate is the lower one turned by theta about a vertical axis through Q, raised by h.
    // Each horizontal section of the ruled solid at height fraction z is the triangle of the points
    // (1 - z) P + z R P, the image of the lower triangle under (1 - z) I + z R, whose area is
    // A det((1 - z) I + z R) = A ((1 - z + z cos theta)^2 + z^2 sin^2 theta). Integrating over z:
    //   V = A h (2 + cos theta) / 3            (Cavalieri)
    Vec3 x[6];
    lowerTriangle(x);
    const double h = 0.004, A = triangleArea(x[0], x[1], x[2]);
    const Vec3 Q(0.01, 0.005, 0);
    for (const double theta : {0.3, -0.3, 1.0, -1.9}) {
        const Rotation R(theta, ZAxis);
        for (int n = 0; n < 3; ++n) x[n + 3] = Q + R * (x[n] - Q) - Vec3(0, 0, h);
        const double V = hsm::hydrodynamicFacetVolume(x);
        EXPECT_NEAR(V, A * h * (2 + std::cos(theta)) / 3, 1e-17) << theta;
        // The spec's decomposition alone is off for warped side faces, and not symmetric in the
        // twist direction; the mean with its complement is the ruled volume.
        EXPECT_GT(std::abs(specVolume(x) - V), 1e-3 * V) << theta;
        EXPECT_NEAR(0.5 * (specVolume(x) + complementVolume(x)), V, 1e-18) << theta;
    }
}

TEST(FacetVolume, GeneralPrismMatchesWedgeQuadratureAndPrismatoid)
{
    // Non-planar side faces, unequal tilted plates, sheared and twisted.
    const Vec3 x[6] = {Vec3(0.001, 0.002, 0.0005), Vec3(0.028, -0.003, -0.001), Vec3(0.009, 0.025, 0.002),
                       Vec3(0.004, 0.006, -0.006),  Vec3(0.025, 0.001, -0.0035), Vec3(0.014, 0.022, -0.0052)};
    const double V = hsm::hydrodynamicFacetVolume(x);
    EXPECT_GT(V, 0);
    EXPECT_NEAR(V, wedgeQuadratureVolume(x), 1e-12 * V);
    EXPECT_NEAR(V, 0.5 * (specVolume(x) + complementVolume(x)), 1e-12 * V);
    // Prismatoid: (c_l - c_u) . (S_l + 4 S_m + S_u) / 6.
    auto S = [](const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * ((b - a) % (c - a)); };
    const Vec3 m0 = 0.5 * (x[0] + x[3]), m1 = 0.5 * (x[1] + x[4]), m2 = 0.5 * (x[2] + x[5]);
    const Vec3 d = (x[0] + x[1] + x[2] - x[3] - x[4] - x[5]) / 3;
    EXPECT_NEAR(V, dot(d, S(x[0], x[1], x[2]) + 4 * S(m0, m1, m2) + S(x[3], x[4], x[5])) / 6, 1e-12 * V);
}

TEST(FacetVolume, GradientMatchesFiniteDifferencesAndIsRigidInvariant)
{
    const Vec3 x[6] = {Vec3(0.001, 0.002, 0.0005), Vec3(0.028, -0.003, -0.001), Vec3(0.009, 0.025, 0.002),
                       Vec3(0.004, 0.006, -0.006),  Vec3(0.025, 0.001, -0.0035), Vec3(0.014, 0.022, -0.0052)};
    Vec3 G[6];
    hsm::hydrodynamicFacetVolume(x, G);
    const double eps = 1e-6;
    Vec3 sumG(0), sumM(0);
    for (int n = 0; n < 6; ++n) {
        for (int k = 0; k < 3; ++k) {
            Vec3 xp[6], xm[6];
            for (int j = 0; j < 6; ++j) xp[j] = xm[j] = x[j];
            xp[n][k] += eps;
            xm[n][k] -= eps;
            // V is cubic in the coordinates: the central difference is exact up to eps^2 times a constant.
            const double fd = (hsm::hydrodynamicFacetVolume(xp) - hsm::hydrodynamicFacetVolume(xm)) / (2 * eps);
            EXPECT_NEAR(G[n][k], fd, 1e-12) << n << "," << k;
        }
        sumG += G[n];
        sumM += x[n] % G[n];
    }
    // Translations and rotations do not change V: the gradients have no resultant and no moment.
    EXPECT_NEAR(sumG.norm(), 0, 1e-18);
    EXPECT_NEAR(sumM.norm(), 0, 1e-19);
}

// ---------------------------------------------------------------------------------------------
// The pressure law

hsm::HydrodynamicFacetParams law(double B, double alpha, double V0)
{
    hsm::HydrodynamicFacetParams p;
    p.name = "F";
    p.bulkModulus = B;
    p.damping = alpha;
    p.V0 = V0;
    return p;
}

TEST(FacetLaw, CompressionPushesAndNothingPulls)
{
    const auto p = law(4.0e7, 1e-4, 2e-8);
    // V = 0.99 V0 at rest: Delta = -0.01, p = 4e7 * 0.01 = 4e5 Pa.
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, 0.99 * 2e-8, 0), 4.0e5, 1e-6);
    // Closing at Delta' = -50 /s adds alpha B 50 = 2e5 Pa.
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, 0.99 * 2e-8, -50 * 2e-8), 6.0e5, 1e-6);
    // Stretched: no suction.
    EXPECT_EQ(hsm::hydrodynamicFacetPressure(p, 1.01 * 2e-8, 0), 0.0);
    EXPECT_EQ(hsm::hydrodynamicFacetPressure(p, 1.01 * 2e-8, 50 * 2e-8), 0.0);
    // Compressed but opening fast: the damper would pull; the pressure is 0, not negative.
    EXPECT_EQ(hsm::hydrodynamicFacetPressure(p, 0.99 * 2e-8, 500 * 2e-8), 0.0);
    // Still slightly stretched but closing fast: the damper pushes (continuity of the clipped sum,
    // onset at Delta = -alpha Delta').
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, 1.001 * 2e-8, -50 * 2e-8), 4e7 * (0.005 - 0.001), 1e-6);
    // Energy: B V0 Delta^2 / 2 when compressed.
    EXPECT_NEAR(hsm::hydrodynamicFacetEnergy(p, 0.99 * 2e-8), 0.5 * 4e7 * 2e-8 * 1e-4, 1e-16);
    EXPECT_EQ(hsm::hydrodynamicFacetEnergy(p, 1.01 * 2e-8), 0.0);
}

TEST(FacetLaw, HyperbolicLawHasTheClosedFormAndMeetsTheLinearOneAtSmallStrain)
{
    auto p = law(4.0e7, 1e-4, 2e-8);
    p.pressureLaw = hsm::FacetPressureLaw::Hyperbolic;
    const double V0 = 2e-8;
    // Half the volume squeezed out: p = B (V0/V - 1) = B; the linear law would give B/2.
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, 0.5 * V0, 0), 4.0e7, 1e-6);
    // A tenth left: 9 B, where the linear law stops at 0.9 B.
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, 0.1 * V0, 0), 3.6e8, 1e-5);
    // Damping: alpha times the tangent stiffness B V0 / V^2 times the closing rate. At V = 0.5 V0 closing
    // at dV/dt = -50 V0 /s: 1e-4 * 4e7 * V0 / (0.25 V0^2) * 50 V0 = 1e-4 * 4e7 * 200 = 8e5 Pa.
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, 0.5 * V0, -50 * V0), 4.0e7 + 8.0e5, 1e-6);
    // No suction, as with the linear law, and the clipped sum is continuous.
    EXPECT_EQ(hsm::hydrodynamicFacetPressure(p, 1.01 * V0, 0), 0.0);
    EXPECT_EQ(hsm::hydrodynamicFacetPressure(p, 0.99 * V0, 500 * V0), 0.0);
    // Small strain: the two laws differ by B Delta^2 / (1 + Delta), 4e7 * 1e-6 / 0.999 = 40.04 Pa at Delta = -1e-3.
    const auto lin = law(4.0e7, 1e-4, V0);
    const double V = (1 - 1e-3) * V0;
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, V, 0) - hsm::hydrodynamicFacetPressure(lin, V, 0),
                4.0e7 * 1e-6 / (1 - 1e-3), 1e-6);
    // Energy B (V0 ln(V0/V) - (V0 - V)): at V = V0/2, B V0 (ln 2 - 1/2).
    EXPECT_NEAR(hsm::hydrodynamicFacetEnergy(p, 0.5 * V0), 4.0e7 * V0 * (std::log(2.0) - 0.5), 1e-15);
    EXPECT_EQ(hsm::hydrodynamicFacetEnergy(p, 1.01 * V0), 0.0);
    // Near V0 (the series branch): Delta - ln(1 + Delta) = Delta^2/2 (1 - 2 Delta/3 + Delta^2/2 - ...), at
    // Delta = -1e-5 the linear law's energy times 1 + 6.667e-6 + 5e-11 (Delta itself carries ~1e-11 of rounding).
    EXPECT_NEAR(hsm::hydrodynamicFacetEnergy(p, (1 - 1e-5) * V0) / (0.5 * 4.0e7 * V0 * 1e-10), 1 + 2e-5 / 3 + 5e-11, 3e-11);
    // The elastic pressure is -dE/dV on both branches (central differences).
    auto elastic = p;
    elastic.damping = 0;
    for (const double r : {0.3, 0.9, 0.9995, 0.99995}) {
        const double h = 1e-7 * V0;
        const double dEdV = (hsm::hydrodynamicFacetEnergy(p, r * V0 + h) - hsm::hydrodynamicFacetEnergy(p, r * V0 - h)) / (2 * h);
        EXPECT_NEAR(-dEdV, hsm::hydrodynamicFacetPressure(elastic, r * V0, 0), 1e-6 * 4.0e7) << "V/V0 = " << r;
    }
}

TEST(FacetLaw, RelaxingBranchAddsTheInstantaneousStiffnessUntilItConsolidates)
{
    auto p = law(1e6, 0, 2e-8);
    p.instantaneousModulus = 4e7;
    p.relaxationTime = 100;
    const double V0 = 2e-8, V = 0.99 * V0;  // compressive strain 0.01
    // Fresh (x = 0): B_i times the strain, 4e5 Pa; half consolidated (x = 0.005): 1e4 + 3.9e7 * 0.005;
    // fully (x = 0.01): the drained 1e4 Pa.
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, V, 0, 0.0), 4.0e5, 1e-6);
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, V, 0, 0.005), 1.0e4 + 3.9e7 * 0.005, 1e-6);
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, V, 0, 0.01), 1.0e4, 1e-6);
    // x creeps towards the strain at 1/tau while closed, and recovers towards 0 while open.
    EXPECT_NEAR(hsm::hydrodynamicFacetConsolidationRate(p, V, 0.004), (0.01 - 0.004) / 100, 1e-15);
    EXPECT_NEAR(hsm::hydrodynamicFacetConsolidationRate(p, 1.02 * V0, 0.004), -0.004 / 100, 1e-15);
    // A consolidated facet unloaded faster than it relaxes: the branch pulls against the drained spring,
    // 1e6 * 0.005 - 3.9e7 * (0.01 - 0.005) < 0, so nothing pushes; unloaded a little, 1e6 * 0.0099 - 3.9e7 * 1e-4.
    EXPECT_EQ(hsm::hydrodynamicFacetPressure(p, 0.995 * V0, 0, 0.01), 0.0);
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, 0.9901 * V0, 0, 0.01), 1e6 * 0.0099 - 3.9e7 * 1e-4, 1e-5);
    // Damping acts on the branch too: alpha (B_i - B) closing rate, here 1e-4 s * 3.9e7 * 50 /s.
    p.damping = 1e-4;
    EXPECT_NEAR(hsm::hydrodynamicFacetPressure(p, V, -50 * V0, 0.0), 4.0e5 + 1e-4 * 4e7 * 50, 1e-6);
    // Energy: both springs, B V0 e^2 / 2 + (B_i - B) V0 (e - x)^2 / 2.
    EXPECT_NEAR(hsm::hydrodynamicFacetEnergy(p, V, 0.004), 0.5 * 1e6 * V0 * 1e-4 + 0.5 * 3.9e7 * V0 * 0.006 * 0.006, 1e-18);
    // Without the branch the state changes nothing.
    const auto plain = law(1e6, 0, V0);
    EXPECT_EQ(hsm::hydrodynamicFacetPressure(plain, V, 0, 0.5), hsm::hydrodynamicFacetPressure(plain, V, 0));
    EXPECT_EQ(hsm::hydrodynamicFacetConsolidationRate(plain, V, 0.5), 0.0);
}

TEST(FacetLaw, BadParametersAreRejected)
{
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    auto p = law(40, 0.01, 0);
    p.name = "Flat";
    p.lowerBody = p.upperBody = GroundIndex;
    const auto expectRejected = [&](const hsm::HydrodynamicFacetParams& q, const std::string& message) {
        try {
            hsm::HydrodynamicFacetSet set(forces, matter, {q});
            ADD_FAILURE() << "accepted; expected: " << message;
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()), message);
        }
    };
    expectRejected(p, "facet 'Flat': the reference volume V0 must be positive");
    p.V0 = 1;
    p.instantaneousModulus = 30;  // below B = 40
    p.relaxationTime = 1;
    expectRejected(p, "facet 'Flat': the instantaneous modulus must not be below the bulk modulus");
    p.instantaneousModulus = 400;
    p.relaxationTime = 0;
    expectRejected(p, "facet 'Flat': a relaxing facet needs a positive relaxation time");
}

// ---------------------------------------------------------------------------------------------
// Two bodies joined by one facet

// A system with a lower and an upper body (each free, or the lower one welded to ground) and one
// facet whose nodes are given in ground for the initial poses X_GL, X_GU.
struct Rig {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody lower, upper;
    std::unique_ptr<hsm::HydrodynamicFacetSet> facets;
    State state;
};

enum class Mount { BothFree, LowerWeldedUpperFree, LowerWeldedUpperTranslating };

std::unique_ptr<Rig> makeRig(Mount mount, const Transform& X_GL, const Transform& X_GU, const Vec3 x_G[6],
                             hsm::HydrodynamicFacetParams p, double upperMass = 0.5, double gravity = 0)
{
    auto r = std::make_unique<Rig>();
    const Body::Rigid lowerBody(MassProperties(0.8, Vec3(0), UnitInertia(0.003, 0.002, 0.004)));
    const Body::Rigid upperBody(MassProperties(upperMass, Vec3(0), UnitInertia(0.002, 0.003, 0.0025)));
    if (mount == Mount::BothFree)
        r->lower = MobilizedBody::Free(r->matter.Ground(), Transform(), lowerBody, Transform());
    else
        r->lower = MobilizedBody::Weld(r->matter.Ground(), X_GL, lowerBody, Transform());
    if (mount == Mount::LowerWeldedUpperTranslating)
        r->upper = MobilizedBody::Translation(r->matter.Ground(), Transform(X_GU.R()), upperBody, Transform());
    else
        r->upper = MobilizedBody::Free(r->matter.Ground(), Transform(), upperBody, Transform());
    if (gravity != 0) Force::UniformGravity(r->forces, r->matter, Vec3(0, 0, gravity));  // z is down
    p.lowerBody = r->lower.getMobilizedBodyIndex();
    p.upperBody = r->upper.getMobilizedBodyIndex();
    for (int n = 0; n < 3; ++n) {
        p.p_lower[n] = ~X_GL * x_G[n];
        p.p_upper[n] = ~X_GU * x_G[n + 3];
    }
    if (p.V0 == 0) p.V0 = hsm::hydrodynamicFacetVolume(x_G);  // what the builder does
    r->facets = std::make_unique<hsm::HydrodynamicFacetSet>(r->forces, r->matter, std::vector<hsm::HydrodynamicFacetParams>{p});
    r->state = r->system.realizeTopology();
    r->system.realizeModel(r->state);
    if (mount == Mount::BothFree) r->lower.setQToFitTransform(r->state, X_GL);
    if (mount == Mount::LowerWeldedUpperTranslating)
        r->upper.setQToFitTranslation(r->state, X_GU.p());
    else
        r->upper.setQToFitTransform(r->state, X_GU);
    return r;
}

// A skewed, twisted, non-planar facet between two rotated bodies.
const Vec3 kSkewed[6] = {Vec3(0.101, 0.052, 0.2005), Vec3(0.128, 0.047, 0.199), Vec3(0.109, 0.075, 0.202),
                         Vec3(0.104, 0.056, 0.194),  Vec3(0.125, 0.051, 0.1965), Vec3(0.114, 0.072, 0.1948)};
const Transform kX_GL(Rotation(BodyRotationSequence, 0.3, XAxis, -0.2, YAxis, 0.5, ZAxis), Vec3(0.11, 0.06, 0.21));
const Transform kX_GU(Rotation(BodyRotationSequence, -0.4, XAxis, 0.25, YAxis, -0.1, ZAxis), Vec3(0.12, 0.05, 0.185));

void setVelocities(Rig& r)
{
    r.lower.setUToFitVelocity(r.state, SpatialVec(Vec3(1, -2, 0.5), Vec3(0.03, -0.01, 0.02)));
    r.upper.setUToFitVelocity(r.state, SpatialVec(Vec3(-0.5, 1.5, 2), Vec3(-0.02, 0.04, 0.06)));
}

TEST(FacetElement, StatusVolumeIsTheGeometryAndRateIsItsDerivative)
{
    auto p = law(4.0e7, 1e-4, 0);
    auto r = makeRig(Mount::BothFree, kX_GL, kX_GU, kSkewed, p);
    setVelocities(*r);
    State& s = r->state;
    r->system.realize(s, Stage::Velocity);
    const auto st = r->facets->status(s, 0);
    EXPECT_NEAR(st.volume, hsm::hydrodynamicFacetVolume(kSkewed), 1e-12 * st.volume);
    EXPECT_NEAR(st.volume, r->facets->params(0).V0, 1e-12 * st.volume);
    // Central difference along the straight line q(t) = q0 + t qdot (tangent to the motion at t = 0).
    const Vector q0 = s.getQ(), qdot = s.getQDot();
    const double h = 1e-6;
    auto volumeAt = [&](double t) {
        State s2 = s;
        s2.updQ() = q0 + t * qdot;
        r->system.realize(s2, Stage::Position);
        return r->facets->status(s2, 0).volume;
    };
    const double fd = (volumeAt(h) - volumeAt(-h)) / (2 * h);
    EXPECT_GT(std::abs(st.volumeRate), 1e-2 * st.volume);  // the rate is really exercised (> 1 %/s)
    EXPECT_NEAR(st.volumeRate, fd, 1e-6 * std::abs(st.volumeRate));
}

class FacetLoads : public ::testing::TestWithParam<hsm::FacetForceModel> {};

TEST_P(FacetLoads, EqualOppositeAndNoNetMomentAboutAnyPoint)
{
    auto p = law(4.0e7, 1e-4, 0);
    p.forceModel = GetParam();
    p.V0 = 1.02 * hsm::hydrodynamicFacetVolume(kSkewed);  // compressed by 2 %
    auto r = makeRig(Mount::BothFree, kX_GL, kX_GU, kSkewed, p);
    setVelocities(*r);
    const State& s = r->state;
    r->system.realize(s, Stage::Velocity);
    Vector_<SpatialVec> bodyForces(r->matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    Vector_<Vec3> particleForces;
    Vector mobilityForces(r->matter.getNumMobilities(), 0.0);
    r->facets->calcForceContribution(s, bodyForces, particleForces, mobilityForces);

    const SpatialVec FL = bodyForces[r->lower.getMobilizedBodyIndex()], FU = bodyForces[r->upper.getMobilizedBodyIndex()];
    const auto st = r->facets->status(s, 0);
    ASSERT_GT(st.pressure, 1e5);
    EXPECT_NEAR(FU[1].norm(), st.force, 1e-12 * st.force);
    EXPECT_NEAR((FL[1] + FU[1]).norm(), 0.0, 1e-13 * st.force);
    for (const Vec3 P : {Vec3(0), Vec3(1, -2, 3), Vec3(-0.3, 0.7, 0.05)}) {
        const Vec3 M = FL[0] + (r->lower.getBodyOriginLocation(s) - P) % FL[1] + FU[0] +
                       (r->upper.getBodyOriginLocation(s) - P) % FU[1];
        EXPECT_NEAR(M.norm(), 0.0, 1e-13 * st.force * (1 + P.norm())) << P;
    }
    // The pressure pushes the plates apart: the upper body's force points away from the lower plate.
    const Vec3 cl = (kSkewed[0] + kSkewed[1] + kSkewed[2]) / 3, cu = (kSkewed[3] + kSkewed[4] + kSkewed[5]) / 3;
    const UnitVec3 u(cu - cl);
    EXPECT_GT(dot(FU[1], u), 0.9 * st.force);
    if (GetParam() == hsm::FacetForceModel::CentroidLine) {
        // Along the centroid line exactly, magnitude p (A_l + A_u) / 2.
        const double A = 0.5 * (triangleArea(kSkewed[0], kSkewed[1], kSkewed[2]) + triangleArea(kSkewed[3], kSkewed[4], kSkewed[5]));
        EXPECT_NEAR(st.force, st.pressure * A, 1e-12 * st.force);
        EXPECT_NEAR((FU[1] - st.force * u).norm(), 0, 1e-12 * st.force);
    } else {
        // Resultant of p dV/dx over the upper nodes.
        Vec3 G[6];
        hsm::hydrodynamicFacetVolume(kSkewed, G);
        EXPECT_NEAR((FU[1] - st.pressure * (G[3] + G[4] + G[5])).norm(), 0, 1e-9 * st.force);
    }
}

TEST_P(FacetLoads, StretchedFacetCarriesNoForce)
{
    auto p = law(4.0e7, 1e-4, 0);
    p.forceModel = GetParam();
    p.V0 = 0.97 * hsm::hydrodynamicFacetVolume(kSkewed);  // stretched by 3 %
    auto r = makeRig(Mount::BothFree, kX_GL, kX_GU, kSkewed, p);
    setVelocities(*r);
    const State& s = r->state;
    r->system.realize(s, Stage::Velocity);
    Vector_<SpatialVec> bodyForces(r->matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    Vector_<Vec3> particleForces;
    Vector mobilityForces(r->matter.getNumMobilities(), 0.0);
    r->facets->calcForceContribution(s, bodyForces, particleForces, mobilityForces);
    const auto st = r->facets->status(s, 0);
    EXPECT_EQ(st.pressure, 0.0);
    EXPECT_EQ(st.force, 0.0);
    for (int b = 0; b < r->matter.getNumBodies(); ++b) EXPECT_EQ(bodyForces[b], SpatialVec(Vec3(0), Vec3(0)));
    EXPECT_EQ(r->facets->potentialEnergy(s), 0.0);
}

TEST_P(FacetLoads, RightPrismLoadsAreTheSameForBothModels)
{
    // Parallel plates one above the other: both models give p A normal to the plates at the centroids.
    Vec3 x[6];
    lowerTriangle(x);
    const double h = 0.004, A = triangleArea(x[0], x[1], x[2]);
    for (int n = 0; n < 3; ++n) x[n + 3] = x[n] - Vec3(0, 0, h);
    auto p = law(1e6, 0, 1.05 * A * h);
    p.forceModel = GetParam();
    auto r = makeRig(Mount::BothFree, Transform(Vec3(0.01, 0.01, 0.001)), Transform(Vec3(0.01, 0.01, -0.005)), x, p);
    r->system.realize(r->state, Stage::Velocity);
    Vector_<SpatialVec> bodyForces(r->matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    Vector_<Vec3> particleForces;
    Vector mobilityForces(r->matter.getNumMobilities(), 0.0);
    r->facets->calcForceContribution(r->state, bodyForces, particleForces, mobilityForces);
    const double pc = 1e6 * 0.05 / 1.05;
    const Vec3 f_GU(0, 0, -pc * A);  // upwards on the upper body
    const Vec3 cu = (x[3] + x[4] + x[5]) / 3 - r->upper.getBodyOriginLocation(r->state);
    const SpatialVec FU = bodyForces[r->upper.getMobilizedBodyIndex()];
    EXPECT_NEAR((FU[1] - f_GU).norm(), 0, 1e-12 * pc * A);
    EXPECT_NEAR((FU[0] - cu % f_GU).norm(), 0, 1e-14 * pc * A);
    EXPECT_NEAR(r->facets->status(r->state, 0).pressure, pc, 1e-9 * pc);
}

TEST_P(FacetLoads, ShearOfParallelPlates)
{
    // A compressed right prism whose upper plate is slid sideways by s at constant height h: the
    // volume does not change (V = A h). The fluid pushes normal to the plates (virtual work: a
    // frictionless facet); the centroid-line force tilts with the line and pushes the upper plate
    // further along s - a negative shear stiffness -F / |d| (a compressed pinned strut).
    Vec3 x[6];
    lowerTriangle(x);
    const double h = 0.004, A = triangleArea(x[0], x[1], x[2]);
    const Vec3 s(0.001, 0.0005, 0);
    for (int n = 0; n < 3; ++n) x[n + 3] = x[n] - Vec3(0, 0, h) + s;
    auto p = law(1e6, 0, 1.05 * A * h);
    p.forceModel = GetParam();
    auto r = makeRig(Mount::BothFree, Transform(Vec3(0.01, 0.01, 0.001)), Transform(Vec3(0.011, 0.01, -0.005)), x, p);
    r->system.realize(r->state, Stage::Velocity);
    Vector_<SpatialVec> bodyForces(r->matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
    Vector_<Vec3> particleForces;
    Vector mobilityForces(r->matter.getNumMobilities(), 0.0);
    r->facets->calcForceContribution(r->state, bodyForces, particleForces, mobilityForces);
    const Vec3 f = bodyForces[r->upper.getMobilizedBodyIndex()][1];
    const double F = 1e6 * 0.05 / 1.05 * A;
    if (GetParam() == hsm::FacetForceModel::VirtualWork) {
        EXPECT_NEAR((f - Vec3(0, 0, -F)).norm(), 0, 1e-12 * F);
    } else {
        const Vec3 d = s - Vec3(0, 0, h);
        EXPECT_NEAR((f - F * d / d.norm()).norm(), 0, 1e-12 * F);
        EXPECT_GT(dot(f, s), 0.2 * F * s.norm() / h * s.norm());  // along s: destabilising
    }
}

INSTANTIATE_TEST_SUITE_P(BothModels, FacetLoads,
                         ::testing::Values(hsm::FacetForceModel::VirtualWork, hsm::FacetForceModel::CentroidLine),
                         [](const auto& info) {
                             return std::string(info.param == hsm::FacetForceModel::VirtualWork ? "VirtualWork" : "CentroidLine");
                         });

TEST(FacetCollapse, CrushedOrInvertedFacetThrowsNamingIt)
{
    // Right prism 1 x 1 / 2 m^2 by 0.2 m (V0 = 0.1 m^3); the upper plate pushed through the lower one.
    const Vec3 x[6] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -0.2), Vec3(1, 0, -0.2), Vec3(0, 1, -0.2)};
    auto p = law(40, 0.01, 0);
    p.name = "C3-C4 left";
    auto r = makeRig(Mount::LowerWeldedUpperTranslating, Transform(), Transform(), x, p);
    r->upper.setQToFitTranslation(r->state, Vec3(0, 0, 0.3));  // V = 0.5 * (0.2 - 0.3) = -0.05 m^3
    r->state.updTime() = 0.25;
    try {
        r->system.realize(r->state, Stage::Dynamics);
        FAIL() << "no exception";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("facet 'C3-C4 left': the volume collapsed (V = -0.05 m^3, V0 = 0.1 m^3) at t = 0.25 s"),
                  std::string::npos)
            << e.what();
    }
    // Crushed to less than 1e-3 V0 (but not inverted) counts too; the status query does not throw.
    r->upper.setQToFitTranslation(r->state, Vec3(0, 0, 0.2 - 1e-5));
    r->system.realize(r->state, Stage::Velocity);
    EXPECT_NEAR(r->facets->status(r->state, 0).volume, 0.5e-5, 1e-15);
    EXPECT_THROW(r->system.realize(r->state, Stage::Dynamics), std::exception);
}

TEST(FacetCollapse, HeavyBodyCrushingTheFacetStopsTheIntegrationWithTheMessage)
{
    // 10 kg on the spec 6.1 facet (k = 100 N/m) would need 0.98 m of travel; the facet is 0.2 m tall.
    const Vec3 x[6] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -0.2), Vec3(1, 0, -0.2), Vec3(0, 1, -0.2)};
    auto p = law(40, 0.01, 0);
    p.name = "Crushed";
    auto r = makeRig(Mount::LowerWeldedUpperTranslating, Transform(), Transform(), x, p, 10.0, g0);
    RungeKuttaMersonIntegrator integ(r->system);
    integ.setAccuracy(1e-6);
    // Simbody treats an exception in a trial step as a failed step and shrinks it; with no minimum
    // step it ends with "Unable to advance time past ...", our message lost. With a minimum step
    // (the scenario's min_step) the step at the floor is accepted and the next evaluation rethrows
    // the facet's message inside Integrator::StepFailed: "Integrator step failed at time 0.2061...
    // apparently because:\nfacet 'Crushed': the volume collapsed (V = 9.99999e-05 m^3, V0 = 0.1 m^3)
    // at t = 0.206182767 s".
    integ.setMinimumStepSize(1e-9);
    TimeStepper ts(r->system, integ);
    ts.initialize(r->state);
    try {
        ts.stepTo(2.0);
        FAIL() << "no exception; z = " << r->upper.getBodyOriginLocation(ts.getState())[2];
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("facet 'Crushed': the volume collapsed (V = "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("V0 = 0.1 m^3) at t = "), std::string::npos) << e.what();
    }
}

TEST(FacetCollapse, HyperbolicFacetHoldsTheLoadThatCrushesTheLinearOne)
{
    // The rig above: 10 kg on B = 40 Pa, A = 0.5 m^2, h0 = 0.2 m. The linear law gives at most B A = 20 N;
    // the hyperbolic one balances m g = B A (h0 / (h0 - delta) - 1) at delta = m g h0 / (B A + m g)
    // = 98.0665 * 0.2 / 118.0665 = 0.16612 m, a sixth of the height left.
    const double h0 = 0.2, A = 0.5, B = 40, m = 10;
    const Vec3 x[6] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -h0), Vec3(1, 0, -h0), Vec3(0, 1, -h0)};
    auto p = law(B, 0.05, 0);
    p.name = "Held";
    p.pressureLaw = hsm::FacetPressureLaw::Hyperbolic;
    auto r = makeRig(Mount::LowerWeldedUpperTranslating, Transform(), Transform(), x, p, m, g0);
    RungeKuttaMersonIntegrator integ(r->system);
    integ.setAccuracy(1e-8);
    TimeStepper ts(r->system, integ);
    ts.initialize(r->state);
    ts.stepTo(20.0);
    const State& s = ts.getState();
    r->system.realize(s, Stage::Velocity);
    const double delta = m * g0 * h0 / (B * A + m * g0);
    EXPECT_NEAR(delta, 0.166121, 1e-6);
    EXPECT_NEAR(r->upper.getBodyOriginLocation(s)[2], delta, 1e-7);
    const auto st = r->facets->status(s, 0);
    EXPECT_NEAR(st.volume, A * (h0 - delta), 1e-7);
    EXPECT_NEAR(st.force, m * g0, 1e-5);
}

TEST(FacetCreep, RelaxingFacetCreepsFromTheInstantaneousToTheDrainedDeflection)
{
    // A 1 N body on the spec 6.1 prism (A = 0.5 m^2, h0 = 0.2 m), linear law, B = 40 Pa (k = B A / h0 =
    // 100 N/m), B_i = 400 Pa (k_i = 1000 N/m), tau = 1 s. A standard linear solid under a constant load
    // creeps from delta_i = W / k_i = 0.001 m to delta_d = W / k = 0.01 m with the retardation time
    // tau_c = tau B_i / B = 10 s: delta(t) = delta_d - (delta_d - delta_i) exp(-t / tau_c). The body's own
    // oscillation (99 rad/s, zeta 0.05 from alpha = 1e-3 s) has decayed by e^-25 at 5 s; alpha also
    // lengthens tau_c by the fraction (B_i - B) alpha / (B tau) = 0.9 %, i.e. by 9e-3 s: below 1e-5 m here.
    const double h0 = 0.2, m = 1 / g0;
    const Vec3 x[6] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -h0), Vec3(1, 0, -h0), Vec3(0, 1, -h0)};
    auto p = law(40, 1e-3, 0);
    p.name = "Creeping";
    p.instantaneousModulus = 400;
    p.relaxationTime = 1;
    auto r = makeRig(Mount::LowerWeldedUpperTranslating, Transform(), Transform(), x, p, m, g0);
    RungeKuttaMersonIntegrator integ(r->system);
    integ.setAccuracy(1e-9);
    TimeStepper ts(r->system, integ);
    ts.initialize(r->state);
    const double di = 0.001, dd = 0.01, tc = 10;
    for (const double t : {5.0, 10.0, 30.0, 100.0}) {
        ts.stepTo(t);
        const double expected = dd - (dd - di) * std::exp(-t / tc);
        EXPECT_NEAR(r->upper.getBodyOriginLocation(ts.getState())[2], expected, 1e-5) << "t = " << t;
    }
    // At the end the branch has consolidated to the strain: x = delta_d / h0, and it carries nothing.
    EXPECT_NEAR(r->facets->consolidation(ts.getState(), 0), dd / h0, 1e-5);
    r->system.realize(ts.getState(), Stage::Velocity);
    EXPECT_NEAR(r->facets->status(ts.getState(), 0).force, 1.0, 1e-5);
}

// ---------------------------------------------------------------------------------------------
// Spec 6.1: "the suspended body with an intervening hydrodynamic element. The element has a bulk
// modulus of 40.0 and damping factor of 0.01. Equations from Section 4 verify that the correct
// deflection of the suspended body is 0.01 m."
//
// Hand calculation. For a right prism of plate area A and height h0 (V0 = A h0) compressed by delta,
// V = A (h0 - delta) exactly, so Delta = -delta / h0 and Delta' = -delta' / h0, and the force on the
// body is p A = (B A / h0) delta + alpha (B A / h0) delta': a linear spring k = B A / h0 with a damper
// c = alpha k. At rest m g = k delta, so delta = m g h0 / (B A). With B = 40 Pa, a plate of
// legs 1 m x 1 m (A = 0.5 m^2) and h0 = 0.2 m: k = 40 * 0.5 / 0.2 = 100 N/m, and a body weighing
// 1 N (m = 1 / g0 = 0.10197 kg) settles at delta = 1 N / (100 N/m) = 0.01 m. (The spec's 0.1 kg
// test body would give 0.980665 / 100 = 0.0098 m, "0.01 m" to the two figures printed.)
// The motion is the damped oscillator m delta'' + c delta' + k delta = m g from rest:
// omega = sqrt(k / m) = sqrt(100 g0) = 31.32 rad/s, zeta = c / (2 sqrt(k m)) = sqrt(g0) / 20 = 0.157,
//   delta(t) = delta_s [1 - e^(-zeta omega t) (cos omega_d t + zeta / sqrt(1 - zeta^2) sin omega_d t)],
// and k delta + c delta' = m (g - delta'') stays positive (delta'' < g after t = 0), so the
// no-suction clip never acts and the closed form is exact.
//
// The body rests ON the facet (the lower body is welded to ground, the upper body translates
// freely above it, gravity +z = down). HSM-PC hung the body BELOW the facet, in tension: that needs
// suction, which this element refuses by design (see StretchedFacetCarriesNoForce); the magnitude
// of the check is the same.

class FacetSpecVerification : public ::testing::TestWithParam<hsm::FacetForceModel> {};

TEST_P(FacetSpecVerification, BodyOnFacetSettlesToTheHandCalculatedDeflection)
{
    const double h0 = 0.2, A = 0.5, B = 40, alpha = 0.01, m = 1 / g0;
    const Vec3 x[6] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -h0), Vec3(1, 0, -h0), Vec3(0, 1, -h0)};
    auto p = law(B, alpha, 0);
    p.name = "Verification";
    p.forceModel = GetParam();
    auto r = makeRig(Mount::LowerWeldedUpperTranslating, Transform(), Transform(), x, p, m, g0);
    EXPECT_NEAR(r->facets->params(0).V0, A * h0, 1e-16);

    const double k = B * A / h0, c = alpha * k, ds = m * g0 / k;
    EXPECT_NEAR(ds, 0.01, 1e-15);
    const double w = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m)), wd = w * std::sqrt(1 - zeta * zeta);
    auto delta = [&](double t) {
        return ds * (1 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
    };

    RungeKuttaMersonIntegrator integ(r->system);
    integ.setAccuracy(1e-9);
    TimeStepper ts(r->system, integ);
    ts.initialize(r->state);
    for (const double t : {0.05, 0.1, 0.2, 0.5, 1.0}) {
        ts.stepTo(t);
        EXPECT_NEAR(r->upper.getBodyOriginLocation(ts.getState())[2], delta(t), 1e-8) << "t = " << t;
    }
    ts.stepTo(6.0);  // e^(-zeta omega 6) = 1.6e-13
    const State& s = ts.getState();
    r->system.realize(s, Stage::Velocity);
    EXPECT_NEAR(r->upper.getBodyOriginLocation(s)[2], 0.01, 1e-9);
    const auto st = r->facets->status(s, 0);
    EXPECT_NEAR(st.volume, A * (h0 - 0.01), 1e-9);
    EXPECT_NEAR(st.pressure, B * 0.01 / h0, 1e-7);  // 2 Pa
    EXPECT_NEAR(st.force, 1.0, 1e-7);              // the body's weight, 1 N
}

INSTANTIATE_TEST_SUITE_P(BothModels, FacetSpecVerification,
                         ::testing::Values(hsm::FacetForceModel::VirtualWork, hsm::FacetForceModel::CentroidLine),
                         [](const auto& info) {
                             return std::string(info.param == hsm::FacetForceModel::VirtualWork ? "VirtualWork" : "CentroidLine");
                         });

// ---------------------------------------------------------------------------------------------
// Energy: without damping the virtual-work facet is conservative.

class FacetEnergy : public ::testing::TestWithParam<hsm::FacetPressureLaw> {};

TEST_P(FacetEnergy, UndampedVirtualWorkFacetConservesEnergy)
{
    // A free 1 kg body resting under gravity on a skewed, twisted facet welded to ground, started with
    // a push and a spin: it bounces and rocks on the fluid cushion.
    const Vec3 x[6] = {Vec3(-0.02, -0.015, 0.001), Vec3(0.025, -0.01, -0.001), Vec3(-0.004, 0.024, 0.0005),
                       Vec3(-0.017, -0.012, -0.01), Vec3(0.023, -0.006, -0.0095), Vec3(-0.002, 0.021, -0.0105)};
    auto p = law(1e6, 0, 0);
    p.name = "Cushion";
    p.pressureLaw = GetParam();
    const Transform X_GU(Rotation(0.05, XAxis), (x[3] + x[4] + x[5]) / 3);  // body origin at the plate centroid
    auto r = makeRig(Mount::LowerWeldedUpperFree, Transform(), X_GU, x, p, 1.0, g0);
    r->upper.setUToFitVelocity(r->state, SpatialVec(Vec3(0.4, -0.3, 0.2), Vec3(0.01, -0.02, 0.05)));
    RungeKuttaMersonIntegrator integ(r->system);
    integ.setAccuracy(1e-10);
    TimeStepper ts(r->system, integ);
    ts.initialize(r->state);
    auto energy = [&](const State& s) {
        r->system.realize(s, Stage::Dynamics);
        return r->system.calcKineticEnergy(s) + r->system.calcPotentialEnergy(s);
    };
    const double E0 = energy(ts.getState());
    double maxFacetEnergy = 0, maxDev = 0;
    for (int k = 1; k <= 100; ++k) {
        ts.stepTo(0.003 * k);
        const State& s = ts.getState();
        maxFacetEnergy = std::max(maxFacetEnergy, r->facets->potentialEnergy(s));
        maxDev = std::max(maxDev, std::abs(energy(s) - E0));
    }
    EXPECT_GT(maxFacetEnergy, 1e-3);  // the facet really stores and returns energy
    EXPECT_LT(maxDev, 1e-6 * maxFacetEnergy) << "max |E - E0| = " << maxDev;
    // The facet's energy is in the system's.
    const State& s = ts.getState();
    r->system.realize(s, Stage::Dynamics);
    EXPECT_NEAR(r->facets->calcPotentialEnergyContribution(s), r->facets->potentialEnergy(s), 0);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, FacetEnergy,
                         ::testing::Values(hsm::FacetPressureLaw::Linear, hsm::FacetPressureLaw::Hyperbolic),
                         [](const auto& info) {
                             return std::string(info.param == hsm::FacetPressureLaw::Linear ? "Linear" : "Hyperbolic");
                         });

}  // namespace
