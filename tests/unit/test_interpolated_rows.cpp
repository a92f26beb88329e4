// <simulation rows="interpolated">: rk-merson takes the steps its accuracy allows and the rows are
// interpolated between them. The steps must not depend on the rows (their interval, or whether
// the run goes a step at a time), the rows must keep the constraints and follow the closed form,
// and the step observer must see the steps, not the rows.

#include <hsm/hsm.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

// Bob (2 kg) hangs from the held anchor on an 800 N/m spring, starting at the spring's natural
// length at rest; constraints keep Bob on the vertical line. z down:
// z(t) = z0 + (m g / k)(1 - cos(w t)), w = 20 rad/s.
std::string hangingMass(const std::string& simulationAttributes)
{
    return R"(<hsm version="1">
  <model>
    <body name="Anchor" mass="1" inertia="0.01 0.01 0.01" position="0 0 -0.5"><node name="hook" position="0 0 0.1"/></body>
    <body name="Bob" mass="2" inertia="0.001 0.002 0.003" position="0 0 -0.2"><node name="eye" position="0 0 -0.1"/></body>
    <spring name="Cord" type="dual" from="Anchor/hook" to="Bob/eye" k1="800" k2="0"/>
  </model>
  <environment>
    <constraint name="Hold anchor" body="Anchor" axes="x y z rx ry rz"/>
    <constraint name="Bob vertical" body="Bob" axes="x y rx ry rz"/>
  </environment>
  <simulation end="0.2" )" + simulationAttributes + R"(><gravity g="1" direction="0 0 1"/></simulation>
</hsm>)";
}

struct Outcome {
    hsm::RunResult result;
    std::vector<std::vector<double>> rows;
    std::vector<double> times;
    std::vector<double> observed;  // the step observer's times
};

Outcome run(const std::string& attributes, bool wallTimeLimit = false, bool observe = false)
{
    hsm::Simulation sim(hsm::loadScenarioString(hangingMass(attributes)));
    Outcome r;
    if (wallTimeLimit) sim.setWallTimeLimit(1e6);  // never reached: the run goes a step at a time
    if (observe) sim.setStepObserver([&](const SimTK::State& s) { r.observed.push_back(s.getTime()); });
    r.result = sim.run();
    EXPECT_TRUE(r.result.completed) << r.result.failure;
    for (int k = 0; k < sim.recorder().numRows(); ++k) {
        r.rows.push_back(sim.recorder().row(k));
        r.times.push_back(sim.recorder().times()[k]);
    }
    return r;
}

}  // namespace

TEST(InterpolatedRows, TheStepsDoNotDependOnThePrintInterval)
{
    const Outcome fine = run(R"(print_interval="0.001" rows="interpolated" accuracy="1e-6")");
    const Outcome coarse = run(R"(print_interval="0.02" rows="interpolated" accuracy="1e-6")");
    const Outcome exact = run(R"(print_interval="0.001" accuracy="1e-6")");
    EXPECT_EQ(fine.rows.size(), 201u);
    EXPECT_EQ(coarse.rows.size(), 11u);
    EXPECT_EQ(fine.result.steps, coarse.result.steps);
    // The last row is the last step's end, the same bits whatever the rows before it.
    EXPECT_EQ(fine.rows.back(), coarse.rows.back());
    // Rows every 1 ms stop each step with exact rows: at least one step per row.
    EXPECT_GE(exact.result.steps, 200);
    EXPECT_LT(fine.result.steps, exact.result.steps / 4);
    // The extra evaluations are the 190 extra rows' (one each), give or take the rows that fall
    // on a step's end and need none (the coarse run's first, at 0.02 s, ends the second step).
    const int extra = fine.result.realizations - coarse.result.realizations;
    EXPECT_LE(extra, 190 + 1);
    EXPECT_GE(extra, 190 - 5);
}

TEST(InterpolatedRows, FollowTheClosedFormAndKeepTheConstraints)
{
    // Each row within the interpolation's error bound (test_merson_stepper.cpp,
    // InterpolatedRowsMeetTheHermiteErrorBound): h^4/384 w^4 delta for the step h it falls in,
    // plus the integrator's error at the steps' ends (eps_z, and eps_v times h/4), which the step
    // observer measures.
    const double m = 2, k = 800, g = 9.80665, w = std::sqrt(k / m), delta = m * g / k;
    hsm::Simulation sim(hsm::loadScenarioString(hangingMass(R"(print_interval="0.001" rows="interpolated" accuracy="1e-6")")));
    const hsm::Recorder& rec = sim.recorder();
    const int iz = rec.indexOf("Bob.position.z"), ivz = rec.indexOf("Bob.velocity.z"), ix = rec.indexOf("Bob.position.x");
    const int iF = rec.indexOf("Cord.force");
    ASSERT_GE(iz, 0);
    ASSERT_GE(ivz, 0);
    ASSERT_GE(ix, 0);
    ASSERT_GE(iF, 0);
    const auto z = [&](double t) { return -0.2 + delta * (1 - std::cos(w * t)); };
    std::vector<double> ends{0};
    double epsZ = 0, epsV = 0;
    sim.setStepObserver([&](const SimTK::State& s) {
        const double t = s.getTime();
        ends.push_back(t);
        epsZ = std::max(epsZ, std::abs(rec.channels()[iz].value(s) - z(t)));
        epsV = std::max(epsV, std::abs(rec.channels()[ivz].value(s) - delta * w * std::sin(w * t)));
    });
    const hsm::RunResult res = sim.run();
    ASSERT_TRUE(res.completed) << res.failure;
    ASSERT_EQ(rec.numRows(), 201);
    size_t step = 1;
    int inside = 0;
    for (int j = 0; j < rec.numRows(); ++j) {
        const double t = rec.times()[j];
        EXPECT_DOUBLE_EQ(t, 0.001 * j);
        while (step + 1 < ends.size() && ends[step] < t) ++step;
        const double h = ends[step] - ends[step - 1];
        inside += t < ends[step] && t > ends[step - 1];
        const double bound = h * h * h * h / 384 * std::pow(w, 4) * delta + epsZ + h / 4 * epsV;
        EXPECT_NEAR(rec.row(j)[iz], z(t), bound) << "t = " << t;
        // The spring's force is k times its stretch, evaluated at the row's state.
        EXPECT_NEAR(rec.row(j)[iF], k * (rec.row(j)[iz] + 0.2), 1e-9) << "t = " << t;
        EXPECT_EQ(rec.row(j)[ix], 0) << "t = " << t;  // held by the constraint
    }
    EXPECT_GT(inside, 150);  // most rows are interpolated
}

TEST(InterpolatedRows, OneStepAtATimeGivesTheSameRows)
{
    // A wall-time limit makes the run return after every step (and sweeps set one).
    const Outcome plain = run(R"(print_interval="0.001" rows="interpolated")");
    const Outcome stepwise = run(R"(print_interval="0.001" rows="interpolated")", true);
    EXPECT_EQ(plain.result.steps, stepwise.result.steps);
    EXPECT_EQ(plain.result.realizations, stepwise.result.realizations);
    ASSERT_EQ(plain.rows.size(), stepwise.rows.size());
    for (size_t j = 0; j < plain.rows.size(); ++j) EXPECT_EQ(plain.rows[j], stepwise.rows[j]) << "row " << j;
}

TEST(InterpolatedRows, TheStepObserverSeesTheSteps)
{
    const Outcome r = run(R"(print_interval="0.001" rows="interpolated")", false, true);
    ASSERT_EQ(static_cast<int>(r.observed.size()), r.result.steps);
    for (size_t j = 1; j < r.observed.size(); ++j) EXPECT_GT(r.observed[j], r.observed[j - 1]);
    EXPECT_EQ(r.observed.back(), 0.2);
    // Steps of several ms: most rows fall inside a step, and the observer sees none of them.
    EXPECT_LT(r.result.steps, 100);
}
