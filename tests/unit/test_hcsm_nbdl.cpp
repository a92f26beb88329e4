// The HCSM in the NBDL -15 Gx frontal sled scenario (examples/scenarios/nbdl-frontal-15g.xml):
// the committed settled state still belongs to the model, and the run reproduces the head
// rotation docs/validation.md reports, with C1 kept on C2 (docs/models.md#c1-c2).

#include <hsm/hsm.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

const std::string kScenario = std::string(HSM_SOURCE_DIR) + "/examples/scenarios/nbdl-frontal-15g.xml";
const std::string kSettled = std::string(HSM_SOURCE_DIR) + "/models/hcsm-settled.xml";

TEST(HcsmNbdl, SettledStatesBelongToTheirModels)
{
    const std::string dir = std::string(HSM_SOURCE_DIR);
    for (const char* variant : {"", "-hill"}) {
        const std::string scenario = dir + "/examples/scenarios/nbdl-frontal-15g" + variant + ".xml";
        const std::string state = dir + "/models/hcsm" + variant + "-settled.xml";
        hsm::Scenario sc = hsm::loadScenario(scenario);
        EXPECT_EQ(sc.simulation.initial_state, state);
        sc.simulation.initial_state.clear();
        hsm::Simulation sim(sc);
        EXPECT_EQ(hsm::readStateFile(state).fingerprint, sim.fingerprint())
            << state << " is stale: hsm settle " << scenario << " -o " << state;
    }
}

TEST(HcsmNbdl, RunCompletesWithTheHeadRotationDocsValidationReports)
{
    hsm::Simulation sim(hsm::loadScenario(kScenario));  // starts from models/hcsm-settled.xml
    const hsm::RunResult r = sim.run();
    ASSERT_TRUE(r.completed) << r.failure;
    EXPECT_NEAR(r.endTime, 0.299, 1e-12);
    const hsm::Recorder& rec = sim.recorder();
    const int pitch = rec.indexOf("Head.orientation.pitch");
    ASSERT_GE(pitch, 0);
    // NBDL's head rotation is flexion-positive about y; the model's pitch about +y is extension.
    const double p0 = rec.row(0)[pitch];
    double peak = -1e9, tPeak = 0;
    for (int i = 0; i < rec.numRows(); ++i) {
        const double flexion = -(rec.row(i)[pitch] - p0);  // the channel is in degrees
        if (rec.times()[i] <= 0.25 && flexion > peak) {
            peak = flexion;
            tPeak = rec.times()[i];
        }
    }
    // docs/validation.md: 105.3 deg at 184.0 ms (106.7 deg with HYOID's 3.4 kg neck, before
    // docs/models.md#bodies' 1.1 kg), beyond the volunteers' 85.8 +- 5.8 deg at 165.4 +- 5.6 ms; the
    // band claimed for this model is 100-113 deg at 175-195 ms. (The pitch is
    // continued past -90 deg, docs/theory.md par. 16; the folded principal angle peaked at 81.4 deg at
    // 136 ms, where the absolute pitch passed -90 deg, and was reported as the peak until 2026-12-17.
    // Without the muscles' crossing nodes, docs/models.md#muscles, the head flexed to 141.7 deg at
    // 210.5 ms.)
    EXPECT_GT(peak, 100.0);
    EXPECT_LT(peak, 113.0);
    EXPECT_GT(tPeak, 0.175);
    EXPECT_LT(tPeak, 0.195);
    // The settled head, flexed 8 deg: -7.55 deg since rk-merson's PI step control (settling with
    // Simbody's step rule stopped at -7.58 deg; -7.81 with the heavier neck).
    EXPECT_NEAR(rec.row(0)[pitch], -7.55, 0.01);
}

// The model's disc limits (docs/models.md#limits: axial strain -0.5, half the disc height). With the
// discs' stiffening compression side (docs/models.md#disc-compression) only C7-T1 crosses its limit in
// this run, at 0.1520 s, and is compressed by 57 % of its height at most; the other five stay above it
// (docs/validation.md, "Disc compression"). Before that law all six crossed, C7-T1 first at 0.1205 s,
// and C7-T1 reached -1.12: its endplate nodes passed each other. Before the muscles' crossing nodes
// (docs/models.md#muscles) C7-T1 crossed at 0.1655 s and reached -0.53; before the upper levels' end-of-range
// stops (docs/models.md#stops) at 0.1505 s; with HYOID's 3.4 kg neck (before docs/models.md#bodies'
// 1.1 kg) at 0.1500 s, C7-T1 at -0.6586 and C6-C7 to C2-C3 at -0.4672, -0.4365, -0.3318, -0.2876, -0.2538.
TEST(HcsmNbdl, OnlyDiscC7T1PassesItsHalfHeightLimitAtTheTimeDocsValidationReports)
{
    const hsm::Scenario sc = hsm::loadScenario(kScenario);
    std::vector<hsm::LimitSpec> discLimits;
    for (const hsm::LimitSpec& l : sc.model.limits)
        if (l.element.rfind("disc ", 0) == 0) discLimits.push_back(l);
    ASSERT_EQ(discLimits.size(), 6u);
    hsm::Simulation sim(sc);
    ASSERT_TRUE(sim.run().completed);
    std::map<std::string, double> first, least;  // each limit's first row below its min; its channel's minimum
    for (const hsm::LimitSpec& l : discLimits) {
        EXPECT_EQ(l.quantity, "axial_strain");
        ASSERT_TRUE(l.min.has_value());
        EXPECT_EQ(*l.min, -0.5);
        const int c = sim.recorder().indexOf(l.channel());
        ASSERT_GE(c, 0) << l.channel();
        least[l.element] = 0;
        for (int i = 0; i < sim.recorder().numRows(); ++i) {
            const double strain = sim.recorder().row(i)[c];
            if (strain < -0.5 && !first.count(l.element)) first[l.element] = sim.recorder().times()[i];
            least[l.element] = std::min(least[l.element], strain);
        }
    }
    ASSERT_EQ(first.size(), 1u);
    // before the multifidus (docs/models.md#multifidus): 0.1520 s; -0.5652, -0.4355, -0.4173, -0.3276
    EXPECT_NEAR(first["disc C7-T1"], 0.1510, 1e-9);
    EXPECT_NEAR(least["disc C7-T1"], -0.5725, 0.001);
    EXPECT_NEAR(least["disc C6-C7"], -0.4418, 0.001);
    EXPECT_NEAR(least["disc C5-C6"], -0.4228, 0.001);
    EXPECT_NEAR(least["disc C4-C5"], -0.3320, 0.001);
    EXPECT_NEAR(least["disc C3-C4"], -0.2826, 0.001);
    EXPECT_NEAR(least["disc C2-C3"], -0.2514, 0.001);
}

// The lower facets are soft when drained (the segment calibration, docs/models.md#facets) and meet the
// spec's 4e7 Pa in an impact: they settle crept to their load (consolidation x = 1 - V/V0 > 0, their
// branches unloaded), and in the run no lower facet loses more than the fraction docs/validation.md
// reports of its reference volume V0 (without the relaxing branch one kept 2.8 % of it).
TEST(HcsmNbdl, RelaxingFacetsSettleCreptAndMeetTheirInstantaneousModulusInTheRun)
{
    hsm::Simulation sim(hsm::loadScenario(kScenario));
    const hsm::HydrodynamicFacetSet& facets = sim.model().facets();
    const int c34 = facets.indexOf("facet C3-C4 L");
    ASSERT_GE(c34, 0);
    {
        const SimTK::State& s0 = sim.state();
        sim.system().realize(s0, SimTK::Stage::Velocity);
        const auto st = facets.status(s0, c34);
        EXPECT_NEAR(facets.consolidation(s0, c34), 1 - st.volume / facets.params(c34).V0, 1e-9);
        // settled at 93.2 % of V0 (93.1 % before the multifidus, docs/models.md#multifidus; 90.9 % under
        // HYOID's heavier neck, before docs/models.md#bodies' 1.1 kg)
        EXPECT_NEAR(facets.consolidation(s0, c34), 0.0679, 0.001);
        EXPECT_FALSE(facets.isDrained(s0));
    }
    ASSERT_TRUE(sim.run().completed);
    const hsm::Recorder& rec = sim.recorder();
    std::string worst;
    double least = 1e9, tLeast = 0;
    for (int f = 0; f < facets.size(); ++f) {
        const auto& p = facets.params(f);
        if (p.name.rfind("facet C1-C2", 0) == 0) continue;  // the atlanto-axial facets keep the spec's law
        EXPECT_EQ(p.pressureLaw, hsm::FacetPressureLaw::Hyperbolic) << p.name;
        EXPECT_EQ(p.instantaneousModulus, 4e7) << p.name;
        const int c = rec.indexOf(p.name + ".volume");
        ASSERT_GE(c, 0) << p.name;
        for (int i = 0; i < rec.numRows(); ++i)
            if (rec.row(i)[c] / p.V0 < least) {
                least = rec.row(i)[c] / p.V0;
                tLeast = rec.times()[i];
                worst = p.name;
            }
    }
    // The run stays symmetric (the discs' preload stiffening, docs/models.md#disc-preload), so the two
    // sides differ by round-off only: the level is asserted, not the side.
    EXPECT_EQ(worst.rfind("facet C3-C4 ", 0), 0u) << worst;
    // 0.7842 before the upper levels' stops (docs/models.md#stops); 0.7827 at 0.1035 s before the
    // lighter neck (docs/models.md#bodies); 0.8121 at 0.1070 s before the multifidus
    // (docs/models.md#multifidus)
    EXPECT_NEAR(least, 0.8107, 0.0005);
    EXPECT_NEAR(tLeast, 0.1065, 1e-9);
}

// In this sagittal pulse the model stays symmetric to the end of the run: no lower disc bends
// sideways by more than 0.01 deg (channel rotation.x, degrees). Before the discs' preload stiffening
// (docs/models.md#disc-preload) a lateral mode of the mid neck grew from round-off from 0.239 s and
// bent C7-T1 21 deg by 0.288 s (docs/validation.md, "Lateral stability").
TEST(HcsmNbdl, ReboundStaysSymmetricToTheEndOfTheRun)
{
    hsm::Simulation sim(hsm::loadScenario(kScenario));
    ASSERT_TRUE(sim.run().completed);
    const hsm::Recorder& rec = sim.recorder();
    double largest = 0;
    for (const char* level : {"C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"}) {
        const int c = rec.indexOf(std::string("disc ") + level + ".rotation.x");
        ASSERT_GE(c, 0) << level;
        for (int i = 0; i < rec.numRows(); ++i) largest = std::max(largest, std::abs(rec.row(i)[c]));
    }
    EXPECT_NEAR(rec.times().back(), 0.299, 1e-9);
    EXPECT_LT(largest, 0.01);
}

// Each lower-cervical ligament has a force limit at the mean quasi-static failure force of the tests its
// stiffness was fitted to (models/sources/ligament_fits.csv: pooled for ALL, PLL, LF, ISL, the level pair
// for each capsule), the alar and transverse ligaments at Dvorak et al.'s (docs/models.md#limits). In the
// NBDL run the interspinous ligament of C7-T1 is the first to pass its limit, at 91 ms, and by 0.299 s
// 7 of the 39 have (docs/validation.md): the model's lower-neck ligaments carry loads at which they would
// have torn in a quasi-static test. (With HYOID's 3.4 kg neck, before docs/models.md#bodies' 1.1 kg: 20,
// the first at 85.5 ms; 8 before the multifidus, docs/models.md#multifidus, LF C6-C7 the eighth.)
TEST(HcsmNbdl, LigamentsHaveTheirFailureForcesAsLimitsAndTheRunSaysWhichPassThem)
{
    const hsm::Scenario sc = hsm::loadScenario(kScenario);
    std::map<std::string, double> max;
    for (const hsm::LimitSpec& l : sc.model.limits)
        if (l.quantity == "force") {
            ASSERT_TRUE(l.max.has_value()) << l.element;
            EXPECT_FALSE(l.min.has_value()) << l.element;
            max[l.element] = *l.max;
        }
    EXPECT_EQ(max.size(), 6u * 6u + 3u);
    // models/sources/ligament_fits.csv: peak_force_mean_N of ISL pooled 55.38 N, LF pooled 242.7 N, CL C6-T1 228.4 N.
    EXPECT_NEAR(max["ISL C5-C6"], 55.4, 0.05);
    EXPECT_NEAR(max["LF C2-C3"], 242.7, 0.05);
    EXPECT_NEAR(max["CL C7-T1 L"], 228.4, 0.05);
    EXPECT_EQ(max["alar R"], 200.0);
    EXPECT_EQ(max["transverse ligament"], 350.0);

    hsm::Simulation sim(sc);
    ASSERT_TRUE(sim.run().completed);
    std::map<std::string, double> first;
    for (const auto& [element, limit] : max) {
        const int c = sim.recorder().indexOf(element + ".force");
        ASSERT_GE(c, 0) << element;
        for (int i = 0; i < sim.recorder().numRows(); ++i)
            if (sim.recorder().row(i)[c] > limit) {
                first[element] = sim.recorder().times()[i];
                break;
            }
    }
    EXPECT_EQ(first.size(), 7u);
    EXPECT_FALSE(first.count("LF C6-C7"));
    const auto earliest = std::min_element(first.begin(), first.end(),
                                           [](const auto& a, const auto& b) { return a.second < b.second; });
    EXPECT_EQ(earliest->first, "ISL C7-T1");
    EXPECT_NEAR(earliest->second, 0.0910, 1e-9);
    EXPECT_FALSE(first.count("transverse ligament"));
}

// The chest is a sensor of the chin (docs/models.md#chin-chest): a plane fixed in T1 with stiffness 0 and
// a penetration limit. In the NBDL run the chin passes the skin of the chest at 0.136 s
// (docs/validation.md, "The chin and the chest"), and the plane pushes nothing.
TEST(HcsmNbdl, TheChinPassesTheChestAtTheTimeDocsValidationReportsAndIsNotPushed)
{
    const hsm::Scenario sc = hsm::loadScenario(kScenario);
    ASSERT_EQ(sc.model.planes.size(), 1u);
    EXPECT_EQ(sc.model.planes[0].body, "T1");
    EXPECT_EQ(sc.model.planes[0].stiffness, 0.0);
    hsm::Simulation sim(sc);
    ASSERT_TRUE(sim.run().completed);
    const hsm::Recorder& rec = sim.recorder();
    const int pen = rec.indexOf("chest.penetration"), fx = rec.indexOf("chest.force.x");
    ASSERT_GE(pen, 0);
    double first = -1, deepest = 0;
    for (int i = 0; i < rec.numRows(); ++i) {
        EXPECT_EQ(rec.row(i)[fx], 0.0);
        if (first < 0 && rec.row(i)[pen] > 0) first = rec.times()[i];
        deepest = std::max(deepest, rec.row(i)[pen]);
    }
    EXPECT_NEAR(first, 0.136, 1e-9);
    EXPECT_GT(deepest, 0.03);  // by 0.17 s the mandible is inside the thorax
}

// The C1-C2 pair's distraction law holds C1 on C2 (docs/validation.md, "C1 on C2"): the lateral
// atlanto-axial facets' mean gap (volume / area, 3.0 mm settled) peaks at 5.7 mm (it reached 10.6 mm with
// the pair's 4e3 N/m in distraction), the pair's axial displacement at 3.3 mm, and the pair carries at most
// 2 x 321 N (5.9 mm, 3.7 mm and 2 x 390 N with HYOID's heavier neck, docs/models.md#bodies), below the 1229 +- 181 N at which occiput-C2 specimens dislocated atlanto-axially in axial
// tension (Yuksel et al. 2008, Spine 33:2066).
TEST(HcsmNbdl, C1StaysOnC2)
{
    hsm::Simulation sim(hsm::loadScenario(kScenario));
    const hsm::RunResult r = sim.run();
    ASSERT_TRUE(r.completed) << r.failure;
    const hsm::Recorder& rec = sim.recorder();
    const double area = 2.2e-4, l0 = 0.003;  // facet triangle and pair length (models/tools/build_hcsm.py)
    double gapMax = 0, dzMax = 0, pairTension = 0;
    for (const char* side : {"R", "L"}) {
        const int vol = rec.indexOf(std::string("facet C1-C2 ") + side + ".volume");
        const int strain = rec.indexOf(std::string("disc C1-C2 ") + side + ".axial_strain");
        const int fz = rec.indexOf(std::string("disc C1-C2 ") + side + ".force.z");
        ASSERT_GE(vol, 0);
        ASSERT_GE(strain, 0);
        ASSERT_GE(fz, 0);
        EXPECT_NEAR(rec.row(0)[vol] / area, 0.003, 0.0001) << side;  // settled: the cartilage gap
        double tension = 0;
        for (int i = 0; i < rec.numRows(); ++i) {
            gapMax = std::max(gapMax, rec.row(i)[vol] / area);
            dzMax = std::max(dzMax, rec.row(i)[strain] * l0);
            tension = std::max(tension, -rec.row(i)[fz]);  // force on C1: negative pulls it down onto C2
        }
        pairTension += tension;
    }
    EXPECT_GT(gapMax, 0.0055);  // docs: 5.73 mm
    EXPECT_LT(gapMax, 0.0060);
    EXPECT_GT(dzMax, 0.0031);   // docs: 3.35 mm
    EXPECT_LT(dzMax, 0.0036);
    EXPECT_LT(pairTension, 1229.0 - 181.0);
    EXPECT_GT(pairTension, 600.0);  // docs: 2 x 321 N
}

}  // namespace

TEST(HcsmNbdl, InterpolatedRowsLeaveTheStepsAsTheyAre)
{
    // The scenario interpolates its 599 rows (rows="interpolated"): the integrator takes the same 928
    // steps as with one row at the end and reaches the same state, bit for bit — no row's
    // realisation leaks into the steps (a cache, a discrete variable) — while exact rows every
    // 0.5 ms need two steps per row (docs/theory.md par. 15, "Interpolated rows").
    hsm::Scenario sc = hsm::loadScenario(kScenario);
    ASSERT_EQ(sc.simulation.rows, hsm::RowTiming::Interpolated);
    const auto run = [&](double printInterval, hsm::RowTiming rows) {
        hsm::Scenario s = sc;
        s.simulation.print_interval = printInterval;
        s.simulation.rows = rows;
        auto sim = std::make_unique<hsm::Simulation>(s);
        const hsm::RunResult r = sim->run();
        EXPECT_TRUE(r.completed) << r.failure;
        return std::make_pair(r, sim->recorder().row(sim->recorder().numRows() - 1));
    };
    const auto [dense, denseLast] = run(0.0005, hsm::RowTiming::Interpolated);
    const auto [one, oneLast] = run(0.299, hsm::RowTiming::Interpolated);
    const auto [exact, exactLast] = run(0.0005, hsm::RowTiming::Exact);
    EXPECT_EQ(dense.steps, one.steps);
    EXPECT_EQ(denseLast, oneLast);
    EXPECT_EQ(dense.realizations, one.realizations + 598 - 1);  // a realisation a row, but the last (a step's end)
    EXPECT_GT(exact.steps, 2 * 598);
    EXPECT_LT(dense.steps, 1000);
}
