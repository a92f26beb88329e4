// statuses(): every element's status in one pass over the set's bodies. It must give what
// status(state, i) gives for each i, bit for bit (the run's plausibility checks use it, the
// recorder status()), and the lengths must be the distances between the elements' stations
// that Simbody computes on its own. The sets keep the statuses in the state (a lazy cache
// entry): what they return must be what a fresh computation gives, also after q or z change.

#include <hsm/hsm.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace SimTK;

namespace {

/// The HCSM 60 ms into its NBDL run (head moving fast, muscles active), realised to Velocity.
struct MidRun {
    hsm::Scenario sc = [] {
        hsm::Scenario s = hsm::loadScenario(std::string(HSM_SOURCE_DIR) + "/examples/scenarios/nbdl-frontal-15g.xml");
        s.simulation.end = 0.06;
        s.simulation.print_interval = 0.06;
        return s;
    }();
    hsm::Simulation sim{sc};
    MidRun()
    {
        const hsm::RunResult r = sim.run();
        if (!r.completed) throw std::runtime_error("the run to 60 ms failed: " + r.failure);
        sim.system().realize(sim.state(), Stage::Velocity);
    }
};

MidRun& midRun()
{
    static MidRun m;
    return m;
}

/// A copy of `s` with none of its cache entries from Position up: the sets compute afresh.
State fresh(const State& s, const System& system, Stage stage)
{
    State f = s;
    f.invalidateAllCacheAtOrAbove(Stage::Position);
    system.realize(f, stage);
    return f;
}

void expectSame(const Vec3& a, const Vec3& b, const std::string& what)
{
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]) << what << "[" << k << "]";
}

TEST(SetStatuses, SpringsAreEachSpringsStatusAndTheStationDistance)
{
    const hsm::Simulation& sim = midRun().sim;
    const State& s = sim.state();
    const hsm::CubicSpringSet& springs = sim.model().springs();
    std::vector<hsm::CubicSpringStatus> all;
    springs.statuses(s, all);
    ASSERT_EQ(static_cast<int>(all.size()), springs.size());
    ASSERT_GT(springs.size(), 20);  // the HCSM's ligaments: not a vacuous comparison
    const State f = fresh(s, sim.system(), Stage::Velocity);
    for (int i = 0; i < springs.size(); ++i) {
        const hsm::CubicSpringStatus one = springs.status(f, i);
        const std::string who = springs.params(i).name;
        EXPECT_EQ(all[i].length, one.length) << who;
        EXPECT_EQ(all[i].lengtheningSpeed, one.lengtheningSpeed) << who;
        EXPECT_EQ(all[i].tension, one.tension) << who;
        const hsm::CubicSpringParams& p = springs.params(i);
        const Vec3 pA = sim.matter().getMobilizedBody(p.bodyA).findStationLocationInGround(s, p.p_AS);
        const Vec3 pB = sim.matter().getMobilizedBody(p.bodyB).findStationLocationInGround(s, p.p_BS);
        EXPECT_NEAR(all[i].length, (pB - pA).norm(), 1e-15) << who;
    }
}

TEST(SetStatuses, DiscsAreEachDiscsStatus)
{
    const hsm::Simulation& sim = midRun().sim;
    const State& s = sim.state();
    const hsm::DiscBeamSet& discs = sim.model().discs();
    std::vector<hsm::DiscBeamStatus> all;
    discs.statuses(s, all);
    ASSERT_EQ(static_cast<int>(all.size()), discs.size());
    ASSERT_GE(discs.size(), 8);
    const State f = fresh(s, sim.system(), Stage::Velocity);
    for (int i = 0; i < discs.size(); ++i) {
        const hsm::DiscBeamStatus one = discs.status(f, i);
        const std::string who = discs.params(i).name;
        expectSame(all[i].displacement, one.displacement, who + " displacement");
        expectSame(all[i].rotation, one.rotation, who + " rotation");
        expectSame(all[i].force_D, one.force_D, who + " force");
        expectSame(all[i].moment_D, one.moment_D, who + " moment");
        expectSame(all[i].force_I, one.force_I, who + " force, lower frame");
        expectSame(all[i].moment_I, one.moment_I, who + " moment, lower frame");
        EXPECT_EQ(all[i].axialStrain, one.axialStrain) << who;
        EXPECT_EQ(all[i].potentialEnergy, one.potentialEnergy) << who;
    }
}

TEST(SetStatuses, MusclesAreEachMusclesStatusAndThePathLength)
{
    const hsm::Simulation& sim = midRun().sim;
    const State& s = sim.state();
    const hsm::MuscleSet& muscles = sim.model().muscles();
    std::vector<hsm::MuscleStatus> all;
    muscles.statuses(s, all);
    ASSERT_EQ(static_cast<int>(all.size()), muscles.size());
    ASSERT_GT(muscles.size(), 20);
    int active = 0;
    const State f = fresh(s, sim.system(), Stage::Velocity);
    for (int i = 0; i < muscles.size(); ++i) {
        const hsm::MuscleStatus one = muscles.status(f, i);
        const std::string who = muscles.params(i).name;
        EXPECT_EQ(all[i].stimulus, one.stimulus) << who;
        EXPECT_EQ(all[i].stress, one.stress) << who;
        EXPECT_EQ(all[i].activation, one.activation) << who;
        EXPECT_EQ(all[i].strain, one.strain) << who;
        EXPECT_EQ(all[i].strainRate, one.strainRate) << who;
        EXPECT_EQ(all[i].force, one.force) << who;
        EXPECT_EQ(all[i].length, one.length) << who;
        EXPECT_EQ(all[i].lengtheningSpeed, one.lengtheningSpeed) << who;
        EXPECT_EQ(all[i].sensed, one.sensed) << who;
        EXPECT_EQ(all[i].controlLength, one.controlLength) << who;
        EXPECT_EQ(all[i].holdStimulus, one.holdStimulus) << who;
        EXPECT_EQ(all[i].passive, one.passive) << who;
        if (all[i].force > 0) ++active;
        // The path length: the sum of the segments between the nodes, from Simbody's stations.
        const auto& path = muscles.params(i).path;
        double l = 0;
        for (size_t k = 1; k < path.size(); ++k) {
            const Vec3 a = sim.matter().getMobilizedBody(path[k - 1].body).findStationLocationInGround(s, path[k - 1].p_BS);
            const Vec3 b = sim.matter().getMobilizedBody(path[k].body).findStationLocationInGround(s, path[k].p_BS);
            l += (b - a).norm();
        }
        EXPECT_NEAR(all[i].length, l, 1e-14) << who;
    }
    EXPECT_GT(active, 10);  // the comparison covers muscles under tension, not only slack ones
}

TEST(SetStatuses, FacetsAreEachFacetsStatus)
{
    const hsm::Simulation& sim = midRun().sim;
    State s = sim.state();
    sim.system().realize(s, Stage::Acceleration);  // the set keeps them from Dynamics on
    const hsm::HydrodynamicFacetSet& facets = sim.model().facets();
    std::vector<hsm::HydrodynamicFacetStatus> all;
    facets.statuses(s, all);
    ASSERT_EQ(static_cast<int>(all.size()), facets.size());
    ASSERT_GE(facets.size(), 12);
    const State f = fresh(s, sim.system(), Stage::Velocity);  // below Dynamics: computed one by one
    int loaded = 0;
    for (int i = 0; i < facets.size(); ++i) {
        const hsm::HydrodynamicFacetStatus one = facets.status(f, i);
        const std::string who = facets.params(i).name;
        EXPECT_EQ(all[i].volume, one.volume) << who;
        EXPECT_EQ(all[i].volumeRate, one.volumeRate) << who;
        EXPECT_EQ(all[i].pressure, one.pressure) << who;
        EXPECT_EQ(all[i].force, one.force) << who;
        EXPECT_EQ(facets.status(s, i).pressure, one.pressure) << who;  // from the kept ones
        if (one.pressure > 0) ++loaded;
    }
    EXPECT_GT(loaded, 0);
}

TEST(SetStatuses, StatusesKeptInTheStateFollowItsChanges)
{
    const hsm::Simulation& sim = midRun().sim;
    const System& system = sim.system();
    const hsm::BuiltModel& m = sim.model();
    State s = sim.state();
    system.realize(s, Stage::Acceleration);  // as the recorder has it: every set's entry usable
    std::vector<hsm::CubicSpringStatus> springs0, springs1;
    std::vector<hsm::DiscBeamStatus> discs0, discs1;
    std::vector<hsm::MuscleStatus> muscles0, muscles1;
    m.springs().statuses(s, springs0);
    m.discs().statuses(s, discs0);
    m.muscles().statuses(s, muscles0);

    // z only (the muscles' stress states): the muscles' statuses follow, bit for bit a fresh computation.
    for (int k = 0; k < s.getNZ(); ++k) s.updZ()[k] *= 1.5;
    system.realize(s, Stage::Acceleration);
    m.muscles().statuses(s, muscles1);
    const State fz = fresh(s, system, Stage::Acceleration);
    int changed = 0;
    for (int i = 0; i < m.muscles().size(); ++i) {
        const hsm::MuscleStatus one = m.muscles().status(fz, i);
        EXPECT_EQ(muscles1[i].stress, one.stress) << m.muscles().params(i).name;
        EXPECT_EQ(muscles1[i].force, one.force) << m.muscles().params(i).name;
        EXPECT_EQ(m.muscles().status(s, i).stress, one.stress) << m.muscles().params(i).name;
        if (muscles1[i].stress != muscles0[i].stress) ++changed;
    }
    EXPECT_GT(changed, 20);

    // q (each free body moved along x by 0.05 mm times its index): springs and discs follow.
    for (int k = 0; k < s.getNQ(); ++k) s.updQ()[k] += 5e-5 * (k / 7) * (k % 7 == 4);
    system.realize(s, Stage::Acceleration);
    m.springs().statuses(s, springs1);
    m.discs().statuses(s, discs1);
    const State fq = fresh(s, system, Stage::Acceleration);
    int moved = 0;
    for (int i = 0; i < m.springs().size(); ++i) {
        EXPECT_EQ(springs1[i].length, m.springs().status(fq, i).length) << m.springs().params(i).name;
        EXPECT_EQ(springs1[i].tension, m.springs().status(fq, i).tension) << m.springs().params(i).name;
        if (springs1[i].length != springs0[i].length) ++moved;
    }
    EXPECT_GT(moved, 20);
    for (int i = 0; i < m.discs().size(); ++i)
        expectSame(discs1[i].force_D, m.discs().status(fq, i).force_D, m.discs().params(i).name + " force");
}

}  // namespace
