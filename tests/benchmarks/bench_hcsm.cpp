/// @file bench_hcsm: what the head-cervical spine model (models/hcsm.xml) costs in its
/// NBDL -15 Gx scenario (examples/scenarios/nbdl-frontal-15g.xml), and where the time goes.
///
///   BM_HcsmNbdlRun/print_us/weld_mobilizer  the whole 0.299 s run through hsm::Simulation from
///                                  models/hcsm-settled.xml, every channel recorded every
///                                  print_us (500: the scenario's 0.5 ms; 10000; 299000: only
///                                  the end). Counters: wall_s, cpu_s (this thread),
///                                  realtime_factor = wall / simulated (< 1: faster than real
///                                  time), steps, evaluations, peak_rss_MiB (of this process);
///                                  weld_mobilizer 1: T1 a weld mobilizer on its mount (the
///                                  default), 0: a free body plus Constraint::Weld (before)
///   BM_HcsmSettle                  `hsm settle`'s dynamic settling (T1 fixed, 1 G), once
///   BM_HcsmEvaluation/part/weld_mobilizer  one evaluation (time, q, u changed, realised to
///                                  Acceleration, as between two integrator stages) of the
///                                  state 100 ms into the run, with element sets disabled
///                                  (part: 0 everything, 1 without springs, 2 without discs,
///                                  3 without facets, 4 without muscles, 5 with no element at
///                                  all: Simbody's own work for the 9 bodies, the weld and the
///                                  prescribed frame, and gravity; 6 as 5 with every constraint
///                                  disabled too); the differences are what each part costs
///   BM_HcsmIntegrator/...          the run's integration alone (no recording, no checks), with
///                                  the integrator's own statistics: error-test failures
///                                  (rejected steps), smallest and largest step. Arguments:
///                                  accuracy_e5 (10: 1e-4, the default; 100: 1e-3), max_step_us
///                                  (0: none), kind (0 Simbody's RK Merson, 1 RK Feldberg, 2 RK3, 3 CPodes BDF,
///                                  4 hsm::MersonStepper, the default rk-merson; no interpolation),
///                                  report_us (stop exactly every so often, as the print interval
///                                  does; 0: only at the end), z_weights (0: a diagnostic only,
///                                  the muscles' z's left out of the error norm), interpolate
///                                  (1: the integrator steps past report times and reports
///                                  them by its interpolant; 0: it stops exactly at each)
///
///   ./build/tests/benchmarks/bench_hcsm --benchmark_filter=Nbdl
///
/// Timings are not pass/fail tests; docs/performance.md has the figures.

#include <hsm/hsm.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include <sys/resource.h>
#include <time.h>

#ifdef NDEBUG
#error "Simbody 3.7 from Debian must not be used with NDEBUG (see the top-level CMakeLists.txt)"
#endif

using namespace SimTK;

namespace {

const std::string kScenario = std::string(HSM_SOURCE_DIR) + "/examples/scenarios/nbdl-frontal-15g.xml";

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double peakRssMiB()
{
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss / 1024.0;  // Linux: KiB
}

const hsm::Scenario& scenario()
{
    static const hsm::Scenario sc = hsm::loadScenario(kScenario);
    return sc;
}

/// The scenario's simulation started from its settled state, with T1 built as a weld mobilizer on
/// its mount (weldMobilizer, the default since 2026-12-16) or as a free body held by a
/// Constraint::Weld (the layout before). The state file fits one of the two; for the other, the
/// same physical state is made from it: each free body's pose and velocity, the z's and the muscles'
/// controls, so both layouts start from the same settled state.
std::unique_ptr<hsm::Simulation> settledSimulation(hsm::Scenario sc, bool weldMobilizer)
{
    hsm::BuildOptions mine, other;
    mine.weldsAsMobilizers = weldMobilizer;
    other.weldsAsMobilizers = !weldMobilizer;
    try {
        return std::make_unique<hsm::Simulation>(sc, mine);
    } catch (const std::runtime_error&) {
        // the file is of the other layout
    }
    const hsm::Simulation from(sc, other);
    sc.simulation.initial_state.clear();
    auto to = std::make_unique<hsm::Simulation>(sc, mine);
    hsm::SavedState saved = from.savedState("translated", 0);
    State s = to->state();
    from.system().realize(from.state(), Stage::Velocity);
    for (int i = 0; i < to->model().numBodies(); ++i) {
        if (to->model().isWeldedToFrame(i)) continue;
        // Free mobilizers on Ground with the model frame at its origin: q and u are the body's pose and velocity.
        const auto& free = MobilizedBody::Free::downcast(to->model().body(i));
        free.setQToFitTransform(s, from.model().body(i).getBodyTransform(from.state()));
        free.setUToFitVelocity(s, from.model().body(i).getBodyVelocity(from.state()));
    }
    saved.q.assign(&s.getQ()[0], &s.getQ()[0] + s.getNQ());
    saved.u.assign(&s.getU()[0], &s.getU()[0] + s.getNU());
    saved.fingerprint = to->fingerprint();
    to->startFrom(saved, "translated state");
    return to;
}

void BM_HcsmNbdlRun(benchmark::State& st)
{
    hsm::Scenario sc = scenario();
    sc.simulation.print_interval = st.range(0) * 1e-6;
    const bool weldMobilizer = st.range(1) != 0;
    sc.simulation.rows = st.range(2) != 0 ? hsm::RowTiming::Interpolated : hsm::RowTiming::Exact;
    const double simulated = sc.simulation.end - sc.simulation.start;
    hsm::RunResult last;
    double wall = 0, cpu = 0;
    int channels = 0;
    for (auto _ : st) {
        st.PauseTiming();
        auto sim = settledSimulation(sc, weldMobilizer);  // reads the settled state; not timed
        channels = static_cast<int>(sim->recorder().channels().size());
        st.ResumeTiming();
        const double c0 = threadCpuSeconds();
        last = sim->run();
        const double c1 = threadCpuSeconds();
        st.PauseTiming();
        if (!last.completed) {
            st.SkipWithError(("run failed: " + last.failure).c_str());
            break;
        }
        wall += last.wallSeconds;
        cpu += c1 - c0;
        sim.reset();
        st.ResumeTiming();
    }
    const double n = static_cast<double>(st.iterations());
    st.counters["simulated_s"] = simulated;
    st.counters["wall_s"] = wall / n;
    st.counters["cpu_s"] = cpu / n;
    st.counters["realtime_factor"] = wall / n / simulated;
    st.counters["steps"] = last.steps;
    st.counters["evaluations"] = last.realizations;
    st.counters["us_per_eval"] = 1e6 * cpu / n / last.realizations;
    st.counters["channels"] = channels;
    st.counters["peak_rss_MiB"] = peakRssMiB();
}
BENCHMARK(BM_HcsmNbdlRun)
    ->ArgNames({"print_us", "weld_mobilizer", "interpolated"})
    ->ArgsProduct({{500, 10000, 299000}, {1, 0}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

void BM_HcsmSettle(benchmark::State& st)
{
    hsm::Scenario sc = scenario();
    sc.simulation.initial_state.clear();  // from the model's initial pose, as `hsm settle` does
    hsm::SettleResult last;
    double cpu = 0;
    for (auto _ : st) {
        st.PauseTiming();
        auto sim = std::make_unique<hsm::Simulation>(sc);
        st.ResumeTiming();
        const double c0 = threadCpuSeconds();
        last = sim->settle();
        cpu += threadCpuSeconds() - c0;
        st.PauseTiming();
        if (!last.settled) {
            st.SkipWithError(("not settled: " + last.message).c_str());
            break;
        }
        sim.reset();
        st.ResumeTiming();
    }
    const double n = static_cast<double>(st.iterations());
    st.counters["simulated_s"] = last.settleTime;
    st.counters["wall_s"] = last.wallSeconds;
    st.counters["cpu_s"] = cpu / n;
    st.counters["realtime_factor"] = last.wallSeconds / last.settleTime;
    st.counters["steps"] = last.steps;
    st.counters["evaluations"] = last.realizations;
    st.counters["peak_rss_MiB"] = peakRssMiB();
}
BENCHMARK(BM_HcsmSettle)->Iterations(1)->Unit(benchmark::kMillisecond);

/// The simulation, run to 100 ms (head moving fast, muscles active), kept for its system and state.
hsm::Simulation& midRun(bool weldMobilizer)
{
    static std::unique_ptr<hsm::Simulation> sims[2];
    auto& sim = sims[weldMobilizer ? 1 : 0];
    if (!sim) {
        hsm::Scenario sc = scenario();
        sc.simulation.end = 0.1;
        sc.simulation.print_interval = 0.1;
        sim = settledSimulation(sc, weldMobilizer);
        const hsm::RunResult r = sim->run();
        if (!r.completed) throw std::runtime_error("bench: the run to 100 ms failed: " + r.failure);
    }
    return *sim;
}

void BM_HcsmEvaluation(benchmark::State& st)
{
    const bool weldMobilizer = st.range(1) != 0;
    hsm::Simulation& sim = midRun(weldMobilizer);
    const MultibodySystem& system = sim.system();
    const hsm::BuiltModel& m = sim.model();
    State s = sim.state();
    const int part = static_cast<int>(st.range(0));
    // A disabled muscle set's z derivatives are garbage; nothing integrates them here.
    if (part == 1 || part >= 5) m.springs().disable(s);
    if (part == 2 || part >= 5) m.discs().disable(s);
    if (part == 3 || part >= 5) m.facets().disable(s);
    if (part >= 4) m.muscles().disable(s);
    if (part == 6)  // the weld of T1 to its mount as well: the bodies fall freely
        for (ConstraintIndex c(0); c < sim.matter().getNumConstraints(); ++c) sim.matter().getConstraint(c).disable(s);
    system.realize(s, Stage::Acceleration);
    const Vector y0 = s.getY();
    Vector y1 = y0;
    for (int i = 0; i < y1.size(); ++i) y1[i] += 1e-9;
    const double t0 = s.getTime();
    bool odd = false;
    double cpu = 0;
    for (auto _ : st) {
        const double c0 = threadCpuSeconds();
        odd = !odd;
        s.setTime(odd ? t0 + 1e-9 : t0);
        s.updY() = odd ? y1 : y0;
        system.realize(s, Stage::Acceleration);
        benchmark::DoNotOptimize(s.getUDot()[0]);
        cpu += threadCpuSeconds() - c0;
    }
    static const char* names[] = {"all", "no springs", "no discs", "no facets", "no muscles", "no elements", "no elements, no constraints"};
    st.SetLabel(std::string(names[part]) + (weldMobilizer ? "; T1 weld mobilizer" : "; T1 free + Constraint::Weld"));
    st.counters["cpu_us_per_eval"] = 1e6 * cpu / static_cast<double>(st.iterations());
    st.counters["constraint_equations"] = s.getNMultipliers();
    st.counters["mobilities"] = s.getNU();
}
BENCHMARK(BM_HcsmEvaluation)
    ->ArgNames({"part", "weld_mobilizer"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, 6, 1), {1, 0}})
    ->Unit(benchmark::kMicrosecond);

void BM_HcsmIntegrator(benchmark::State& st)
{
    hsm::Simulation& sim = midRun(true);  // only for its system; the run starts from the settled state again
    const hsm::Scenario& sc = scenario();
    const double accuracy = st.range(0) * 1e-5;
    const double maxStep = st.range(1) * 1e-6;
    const int kind = static_cast<int>(st.range(2));
    const double every = st.range(3) * 1e-6;  // 0: straight to the end
    const bool zInErrorNorm = st.range(4) != 0;  // 0: a diagnostic, the muscles' z's out of the error control
    const bool interpolate = st.range(5) != 0;   // 1: report times by the integrator's interpolant (Integrator::stepTo)
    // The settled state in this system's layout (the same system as midRun's: same scenario, same options).
    const State settled = settledSimulation(sc, true)->state();
    int steps = 0, evals = 0, failures = 0;
    double hMin = 0, hMax = 0;
    for (auto _ : st) {
        st.PauseTiming();
        State s = sim.system().getDefaultState();
        sim.system().realizeModel(s);
        s.setTime(sc.simulation.start);
        s.updQ() = settled.getQ();
        s.updU() = settled.getU();
        s.updZ() = settled.getZ();
        const hsm::MuscleSet& mu = sim.model().muscles();
        for (int i = 0; i < mu.size(); ++i) {
            mu.setPassive(s, i, mu.isPassive(settled, i));
            mu.setHoldStimulus(s, i, mu.getHoldStimulus(settled, i));
            mu.setControlLength(s, i, mu.getControlLength(settled, i));
        }
        if (!zInErrorNorm) s.updZWeights() = 0;
        if (kind == 4) {  // hsm's own stepper: exact stops only
            hsm::MersonStepperOptions o;
            o.accuracy = accuracy;
            o.maxStep = maxStep;
            hsm::MersonStepper m(sim.system(), o);
            m.initialize(s);
            hMin = 1e30, hMax = 0;
            st.ResumeTiming();
            for (long k = 1; m.state().getTime() < sc.simulation.end * (1 - 1e-12);) {
                const double target = every > 0 ? std::min(sc.simulation.start + k * every, sc.simulation.end) : sc.simulation.end;
                const double t0 = m.state().getTime();
                if (m.step(target)) ++k;
                hMin = std::min(hMin, m.state().getTime() - t0);
                hMax = std::max(hMax, m.state().getTime() - t0);
            }
            st.PauseTiming();
            steps = m.numStepsTaken();
            evals = m.numRealizations();
            failures = m.numErrorTestFailures();
            st.ResumeTiming();
            continue;
        }
        std::unique_ptr<Integrator> in;
        if (kind == 0) in = std::make_unique<RungeKuttaMersonIntegrator>(sim.system());
        if (kind == 1) in = std::make_unique<RungeKuttaFeldbergIntegrator>(sim.system());
        if (kind == 2) in = std::make_unique<RungeKutta3Integrator>(sim.system());
        if (kind == 3) in = std::make_unique<CPodesIntegrator>(sim.system(), CPodes::BDF, CPodes::Newton);
        Integrator& integ = *in;
        integ.setAccuracy(accuracy);
        if (maxStep > 0) integ.setMaximumStepSize(maxStep);
        integ.setAllowInterpolation(interpolate);
        integ.setReturnEveryInternalStep(true);
        TimeStepper ts(sim.system(), integ);
        ts.setReportAllSignificantStates(true);
        ts.initialize(s);
        hMin = 1e30, hMax = 0;
        st.ResumeTiming();
        for (long k = 1; ts.getTime() < sc.simulation.end * (1 - 1e-12);) {
            const double target = every > 0 ? std::min(sc.simulation.start + k * every, sc.simulation.end) : sc.simulation.end;
            // A TimeStepper passes its report time to the integrator as a scheduled event
            // time as well, which the integrator never steps past: with it, allowing
            // interpolation changes nothing. Interpolated reports need the integrator itself.
            const auto status = interpolate ? integ.stepTo(target, sc.simulation.end) : ts.stepTo(target);
            if (status == Integrator::ReachedReportTime) ++k;
            const double h = integ.getPreviousStepSizeTaken();
            hMin = std::min(hMin, h);
            hMax = std::max(hMax, h);
        }
        st.PauseTiming();
        steps = integ.getNumStepsTaken();
        evals = integ.getNumRealizations();
        failures = integ.getNumErrorTestFailures();
        st.ResumeTiming();
    }
    st.counters["steps"] = steps;
    st.counters["evaluations"] = evals;
    st.counters["error_test_failures"] = failures;
    st.counters["min_step_ms"] = 1e3 * hMin;
    st.counters["max_step_ms"] = 1e3 * hMax;
}
BENCHMARK(BM_HcsmIntegrator)
    ->ArgNames({"accuracy_e5", "max_step_us", "kind", "report_us", "z_weights", "interpolate"})
    ->ArgsProduct({{10}, {0, 450}, {0, 4}, {0, 500}, {1}, {0}})
    ->ArgsProduct({{10}, {0}, {0}, {250, 1000, 5000, 50000}, {1}, {0}})
    ->ArgsProduct({{10}, {0}, {0}, {250, 500, 5000}, {1}, {1}})
    ->Args({10, 0, 0, 0, 0, 0})
    ->Args({100, 0, 0, 0, 1, 0})
    ->Args({10, 0, 1, 0, 1, 0})
    ->Args({10, 0, 2, 0, 1, 0})
    ->Args({10, 0, 3, 0, 1, 0})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
