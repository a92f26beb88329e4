/// @file bench_evaluation: what one force-and-acceleration evaluation costs,
/// and what a whole run costs, for a cervical-spine-sized model.
///
/// The model (generated here as HSM XML, then read with loadScenarioString and
/// built with buildModel, the same path as a user's file) is a vertical chain of
/// 9 free bodies, Head, C1..C7, T1, 2 cm apart (+z is down), each body with a
/// ring of 5 nodes above and 5 below its centre of mass. N damped cubic springs
/// join the lower ring of each body to the upper ring of the next one, N/8 per
/// joint: the near-vertical ones are `dual` (disc-like), the oblique ones
/// `tension` (ligament-like). Gravity acts on every body.
///
///   BM_Evaluation/N               one evaluation, N springs; N = 0 is the floor
///                                  (the same 9 bodies, gravity only)
///   BM_EvaluationSimbodyOnly      the floor built with bare Simbody (no hsm
///                                  force element at all), to check that an empty
///                                  spring set costs nothing
///   BM_EvaluationRatio/N          N springs and the floor measured alternately in
///                                  the same iterations; counters: ratio (goal
///                                  <= 1.3), ns per spring per evaluation
///   BM_Simulation/N               a whole 0.1 s run through hsm::Simulation
///
/// One "evaluation" is what an explicit integrator asks for at each stage:
/// time, q and u change (integrator_like:1, the figure that matters), then the
/// system is realised to Stage::Acceleration. integrator_like:0 instead only
/// invalidates the cache from Stage::Position up; Simbody then skips what
/// depends on q alone (position kinematics, articulated-body inertias: ~70 % of
/// its own work), so those rows understate the floor (see Evaluator below). The state evaluated is
/// taken from a real run (20 ms after the head was set moving), so that the
/// springs are stretched, moving and mostly active, not at rest.

#include <hsm/hsm.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <time.h>

#include <sys/resource.h>

#ifdef NDEBUG
#error "Simbody 3.7 from Debian must not be used with NDEBUG (see the top-level CMakeLists.txt)"
#endif

using namespace SimTK;

namespace {

constexpr int kBodies = 9;
constexpr int kJoints = kBodies - 1;
constexpr int kRing = 5;           // nodes per ring; kRing * kRing node pairs per joint
constexpr double kSpacing = 0.02;  // m between centres of mass
constexpr double kRingZ = 0.006;   // m, rings above (-) and below (+) the centre of mass
constexpr double kRingR = 0.015;   // m, ring radius
constexpr double kEvalStateTime = 0.02;  // s, where the evaluated state is taken from

struct BodyData {
    const char* name;
    double mass;  // kg
    double I[3];  // kg m^2
};

// Head, C1..C7, T1: masses of the order of the HSM's (head 4.6 kg, vertebrae ~0.2-0.5 kg).
const BodyData kChain[kBodies] = {
    {"Head", 4.6, {0.022, 0.025, 0.016}},
    {"C1", 0.22, {2.6e-5, 2.6e-5, 4.4e-5}},
    {"C2", 0.26, {3.1e-5, 3.1e-5, 5.2e-5}},
    {"C3", 0.24, {2.9e-5, 2.9e-5, 4.8e-5}},
    {"C4", 0.24, {2.9e-5, 2.9e-5, 4.8e-5}},
    {"C5", 0.25, {3.0e-5, 3.0e-5, 5.0e-5}},
    {"C6", 0.26, {3.1e-5, 3.1e-5, 5.2e-5}},
    {"C7", 0.28, {3.4e-5, 3.4e-5, 5.6e-5}},
    {"T1", 0.45, {5.4e-5, 5.4e-5, 9.0e-5}},
};

/// The chain with `nSprings` springs as an HSM XML scenario: 0.1 s, RK Merson,
/// accuracy 1e-4, the head given 0.5 m/s forwards so that the chain moves.
/// `record` = "all" records every channel (no <output>), "head" only the head's
/// position, at `printInterval`.
std::string chainXml(int nSprings, double end = 0.1, double printInterval = 0.001, const std::string& record = "all")
{
    std::ostringstream x;
    x.precision(10);
    x << "<?xml version=\"1.0\"?>\n<hsm version=\"1\">\n"
      << "  <model name=\"bench-chain-" << nSprings << "\" source=\"bench_evaluation.cpp\">\n";
    for (int b = 0; b < kBodies; ++b) {
        const BodyData& d = kChain[b];
        x << "    <body name=\"" << d.name << "\" mass=\"" << d.mass << "\" inertia=\"" << d.I[0] << ' ' << d.I[1]
          << ' ' << d.I[2] << "\" position=\"0 0 " << b * kSpacing << "\""
          << (b == 0 ? " velocity=\"0.5 0 0\" angular_velocity=\"0 2 0\"" : "") << ">\n";
        for (int ring = 0; ring < 2; ++ring)
            for (int i = 0; i < kRing; ++i) {
                const double a = 2 * Pi * i / kRing;
                x << "      <node name=\"" << (ring == 0 ? 't' : 'b') << i << "\" position=\"" << kRingR * std::cos(a)
                  << ' ' << kRingR * std::sin(a) << ' ' << (ring == 0 ? -kRingZ : kRingZ) << "\"/>\n";
            }
        x << "    </body>\n";
    }
    // Springs joint by joint (the order of a hand-written model file).
    int s = 0;
    for (int j = 0; j < kJoints; ++j) {
        const int here = nSprings / kJoints + (j < nSprings % kJoints ? 1 : 0);
        for (int c = 0; c < here; ++c, ++s) {
            const int i = (c / kRing) % kRing, k = c % kRing;  // lower node i of body j -> upper node k of body j+1
            const int skew = std::min((i - k + kRing) % kRing, (k - i + kRing) % kRing);
            const bool dual = skew <= 1;
            x << "    <spring name=\"S" << s << ' ' << kChain[j].name << '-' << kChain[j + 1].name << ' ' << i << k
              << (c >= kRing * kRing ? "'" + std::to_string(c / (kRing * kRing)) : std::string()) << "\" type=\""
              << (dual ? "dual" : "tension") << "\" k1=\"" << (dual ? 2.0e4 : 1.0e4) << "\" k2=\""
              << (dual ? 2.0e9 : 1.0e9) << "\" damping=\"0.1\" from=\"" << kChain[j].name << "/b" << i << "\" to=\""
              << kChain[j + 1].name << "/t" << k << "\"/>\n";
        }
    }
    x << "  </model>\n"
      << "  <simulation end=\"" << end << "\" print_interval=\"" << printInterval
      << "\" accuracy=\"1e-4\" integrator=\"rk-merson\">\n"
      << "    <gravity g=\"1\" direction=\"0 0 1\"/>\n";
    if (record == "head") x << "    <output element=\"body\" quantities=\"position\" names=\"Head\"/>\n";
    x << "  </simulation>\n</hsm>\n";
    return x.str();
}

/// A system the benchmark owns, built from a scenario with buildModel, as an
/// embedding application would.
struct Rig {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    hsm::BuiltModel model;
    State state;

    explicit Rig(const hsm::Scenario& sc)
    {
        model = hsm::buildModel(sc.model, system, matter, forces, matter.Ground());
        Force::Gravity(forces, matter, UnitVec3(0, 0, 1), hsm::kStandardGravity);
        state = system.realizeTopology();
        system.realizeModel(state);
        model.applyInitialVelocities(state);
    }
};

/// The state of the 200-spring chain `kEvalStateTime` into the run: springs
/// stretched and moving. Its time and y = [q u] fit every chain (9 free
/// bodies, no z), whatever its springs.
struct EvalState {
    double t = 0;
    Vector y;
};

const EvalState& evalState()
{
    static const EvalState s = [] {
        hsm::Simulation sim(hsm::loadScenarioString(chainXml(200, kEvalStateTime, kEvalStateTime, "head")));
        const hsm::RunResult r = sim.run();
        if (!r.completed) throw std::runtime_error("bench: the run to the evaluated state failed: " + r.failure);
        return EvalState{sim.state().getTime(), sim.state().getY()};
    }();
    return s;
}

std::unique_ptr<Rig> makeRig(int nSprings)
{
    auto rig = std::make_unique<Rig>(hsm::loadScenarioString(chainXml(nSprings)));
    const EvalState& es = evalState();
    if (rig->state.getNY() != es.y.size()) throw std::logic_error("bench: state layouts differ");
    rig->state.setTime(es.t);
    rig->state.updY() = es.y;
    rig->system.realize(rig->state, Stage::Acceleration);
    return rig;
}

/// The floor with no hsm code at all: the same 9 free bodies and gravity.
struct BareRig {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    State state;

    BareRig()
    {
        for (const BodyData& d : kChain) {
            Body::Rigid info(MassProperties(d.mass, Vec3(0), Inertia(Vec3(d.I[0], d.I[1], d.I[2]))));
            MobilizedBody::Free(matter.Ground(), Transform(), info, Transform());
        }
        Force::Gravity(forces, matter, UnitVec3(0, 0, 1), hsm::kStandardGravity);
        state = system.realizeTopology();
        system.realizeModel(state);
        const EvalState& es = evalState();
        state.setTime(es.t);
        state.updY() = es.y;
        system.realize(state, Stage::Acceleration);
    }
};

enum Invalidate { kAtPosition = 0, kIntegratorLike = 1 };

/// One evaluation. kIntegratorLike: time, q and u change, as between two stages
/// of an explicit integrator (state.setTime, state.updY: alternately the
/// state's own values and a copy 1e-9 away, so that nothing drifts).
/// kAtPosition: state.invalidateAllCacheAtOrAbove(Stage::Position) only. The
/// two differ: Simbody keeps cache entries that depend on the q values (the
/// position kinematics, the articulated-body inertias) and recomputes them only
/// when q changes, so kAtPosition skips ~70 % of the engine's work per
/// evaluation and is NOT what an integrator pays (docs/performance.md).
struct Evaluator {
    const MultibodySystem& system;
    State& state;
    Invalidate mode;
    Vector y0, y1;
    double t0;
    bool odd = false;

    Evaluator(const MultibodySystem& sys, State& s, Invalidate m) : system(sys), state(s), mode(m)
    {
        y0 = y1 = s.getY();
        for (int i = 0; i < y1.size(); ++i) y1[i] += 1e-9;
        t0 = s.getTime();
    }

    void operator()()
    {
        if (mode == kAtPosition) {
            state.invalidateAllCacheAtOrAbove(Stage::Position);
        } else {
            odd = !odd;
            state.setTime(odd ? t0 + 1e-9 : t0);
            state.updY() = odd ? y1 : y0;
        }
        system.realize(state, Stage::Acceleration);
        benchmark::DoNotOptimize(state.getUDot()[0]);
    }
};

/// CPU time of the calling thread, s: immune to being descheduled on a busy machine.
double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int activeSprings(const Rig& rig)
{
    int n = 0;
    for (int i = 0; i < rig.model.springs().size(); ++i) n += rig.model.springs().status(rig.state, i).tension != 0;
    return n;
}

void BM_Evaluation(benchmark::State& st)
{
    const int n = static_cast<int>(st.range(0));
    const auto mode = static_cast<Invalidate>(st.range(1));
    auto rig = makeRig(n);
    Evaluator eval(rig->system, rig->state, mode);
    for (auto _ : st) eval();
    st.counters["springs"] = n;
    st.counters["active_springs"] = activeSprings(*rig);
    st.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Evaluation)
    ->ArgNames({"springs", "integrator_like"})
    ->ArgsProduct({{0, 50, 100, 200, 400}, {kIntegratorLike}})
    ->Args({0, kAtPosition})
    ->Args({200, kAtPosition})
    ->Unit(benchmark::kMicrosecond);

void BM_EvaluationSimbodyOnly(benchmark::State& st)
{
    BareRig rig;
    Evaluator eval(rig.system, rig.state, static_cast<Invalidate>(st.range(0)));
    for (auto _ : st) eval();
}
BENCHMARK(BM_EvaluationSimbodyOnly)->ArgName("integrator_like")->Arg(kIntegratorLike)->Unit(benchmark::kMicrosecond);

/// (a) N springs and (b) the floor (0 springs), in blocks of 50 evaluations
/// alternately in every iteration, so that both see the same clock speed and
/// the same neighbours on a shared machine; timed with the thread's CPU clock.
/// The Time column is that of one iteration (kBlock evaluations of each); the
/// figures are the counters, per evaluation.
void BM_EvaluationRatio(benchmark::State& st)
{
    const int n = static_cast<int>(st.range(0));
    const auto mode = static_cast<Invalidate>(st.range(1));
    constexpr int kBlock = 50;
    auto springs = makeRig(n);
    auto floor = makeRig(0);
    Evaluator evalA(springs->system, springs->state, mode);
    Evaluator evalB(floor->system, floor->state, mode);
    double secA = 0, secB = 0;
    for (auto _ : st) {
        const double t0 = threadCpuSeconds();
        for (int k = 0; k < kBlock; ++k) evalA();
        const double t1 = threadCpuSeconds();
        for (int k = 0; k < kBlock; ++k) evalB();
        const double t2 = threadCpuSeconds();
        secA += t1 - t0;
        secB += t2 - t1;
        st.SetIterationTime(t2 - t0);  // the whole iteration, so that min_time means what it says
    }
    const double evals = static_cast<double>(st.iterations()) * kBlock;
    const double nsA = 1e9 * secA / evals, nsB = 1e9 * secB / evals;
    st.counters["ns_per_eval"] = nsA;
    st.counters["floor_ns_per_eval"] = nsB;
    st.counters["ratio"] = nsA / nsB;
    st.counters["ns_per_spring"] = n > 0 ? (nsA - nsB) / n : 0.0;
    st.counters["active_springs"] = activeSprings(*springs);
}
BENCHMARK(BM_EvaluationRatio)
    ->ArgNames({"springs", "integrator_like"})
    ->ArgsProduct({{50, 100, 200, 400}, {kIntegratorLike}})
    ->Args({200, kAtPosition})
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

double peakRssMiB()
{
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss / 1024.0;  // Linux: KiB
}

/// A whole run through hsm::Simulation (build excluded from the time): 0.1 s,
/// RK Merson, accuracy 1e-4, rows every `print interval` (µs, the second
/// argument; 100000 = only the end), every channel (third argument 1) or only
/// the head's position (0).
void BM_Simulation(benchmark::State& st)
{
    const int n = static_cast<int>(st.range(0));
    const double printInterval = st.range(1) * 1e-6;
    const std::string record = st.range(2) ? "all" : "head";
    const hsm::Scenario sc = hsm::loadScenarioString(chainXml(n, 0.1, printInterval, record));
    const double simulated = sc.simulation.end - sc.simulation.start;
    hsm::RunResult last;
    int channels = 0;
    double wall = 0;
    for (auto _ : st) {
        st.PauseTiming();
        auto sim = std::make_unique<hsm::Simulation>(sc);  // run() continues from the last state: a fresh one each time
        channels = static_cast<int>(sim->recorder().channels().size());
        st.ResumeTiming();
        last = sim->run();
        st.PauseTiming();
        if (!last.completed) {
            st.SkipWithError(("run failed: " + last.failure).c_str());
            break;
        }
        wall += last.wallSeconds;
        sim.reset();
        st.ResumeTiming();
    }
    const double meanWall = wall / static_cast<double>(st.iterations());
    st.counters["wall_s"] = meanWall;
    st.counters["realtime_factor"] = meanWall / simulated;  // wall / simulated, as bench_hcsm: < 1 is faster than real time
    st.counters["steps"] = last.steps;
    st.counters["evaluations"] = last.realizations;
    st.counters["us_per_eval"] = 1e6 * meanWall / last.realizations;
    st.counters["channels"] = channels;
    st.counters["peak_rss_MiB"] = peakRssMiB();
}
BENCHMARK(BM_Simulation)
    ->ArgNames({"springs", "print_us", "all_channels"})
    ->Args({200, 1000, 1})
    ->Args({200, 1000, 0})
    ->Args({200, 100000, 0})
    ->Args({0, 1000, 1})
    ->Unit(benchmark::kMillisecond);

std::string cpuModel()
{
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown";
}

}  // namespace

int main(int argc, char** argv)
{
    // --print-xml=N: write the generated N-spring scenario to stdout and stop
    // (to inspect the model, or to run it with `hsm run` or a profiler).
    const std::string printXml = "--print-xml=";
    if (argc == 2 && std::string(argv[1]).rfind(printXml, 0) == 0) {
        std::cout << chainXml(std::stoi(std::string(argv[1]).substr(printXml.size())));
        return 0;
    }
    benchmark::AddCustomContext("hsm_version", HSM_VERSION_STRING);
    benchmark::AddCustomContext("build_type", HSM_BENCH_BUILD_TYPE);
    benchmark::AddCustomContext("cpu_model", cpuModel());
    benchmark::AddCustomContext("hardware_threads", std::to_string(std::thread::hardware_concurrency()));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
