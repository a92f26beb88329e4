// hsm: run, check and describe HSM scenarios from the command line.

#include "CriteriaCommand.h"
#include "ImportCommand.h"
#include "LiveView.h"
#include "Progress.h"
#include "ReportCommand.h"

#include <hsm/hsm.h>

#include <tuple>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;

namespace {

enum Exit { kOk = 0, kInputError = 1, kRunFailed = 3, kIoError = 4 };

/// Reads and validates; prints every diagnostic to stderr.
bool load(const std::string& path, hsm::Scenario& sc, hsm::Diagnostics& d)
{
    // An HSM-PC input.txt is read through the same conversion `hsm import` writes out.
    sc = hsm::legacy::isLegacyInputFile(path) ? hsm::legacy::readLegacyScenarioFile(path, d) : hsm::readScenarioFile(path, d);
    hsm::validateScenario(sc, d);
    if (!d.items().empty()) std::cerr << d.format();
    return !d.hasErrors();
}

struct RunOptions {
    std::string initialState;  ///< overrides <simulation initial_state>
    double printInterval = 0;  ///< s; > 0 overrides <simulation print_interval>
    std::string traceFile;     ///< step-by-step print of the first and last bodies
    std::string criteriaMap;   ///< column map for summary.json (default: our channel names)
    int animationFrames = 500; ///< at most this many rows sampled into scene.json
    bool report = false;       ///< write report.html at the end
    std::string reportTemplate;
    bool visualize = false;    ///< show the run in Simbody's Visualizer
    double slowMotion = 10;    ///< wall s per simulated s in the Visualizer
    bool quiet = false;
};

/// One line per integrator step: time, then position (m) and yaw-pitch-roll (deg)
/// of the first and the last body (the spec's step-by-step print style).
void writeStepTrace(std::ostream& out, const hsm::Simulation& sim, const SimTK::State& s)
{
    const auto& m = sim.model();
    sim.system().realize(s, SimTK::Stage::Position);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", s.getTime());
    out << buf;
    for (int i : {0, m.numBodies() - 1}) {
        const SimTK::Transform& X = m.body(i).getBodyTransform(s);
        const SimTK::Vec3 ypr = hsm::yawPitchRollDeg(X.R());
        for (int k = 0; k < 3; ++k) out << ' ' << hsm::formatNumber(X.p()[k]);
        for (int k = 0; k < 3; ++k) out << ' ' << hsm::formatNumber(ypr[k]);
    }
    out << '\n';
}

int runCommand(const std::string& simFile, std::string outDir, const RunOptions& opt)
{
    const bool quiet = opt.quiet;
    if (outDir.empty()) outDir = fs::path(simFile).stem().string() + "-out";
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec) {
        std::cerr << "hsm: cannot create output folder '" << outDir << "': " << ec.message() << "\n";
        return kIoError;
    }
    // Results of an earlier run in the same folder must not pass for this run's.
    for (const char* f : {"results.csv", "results.partial.csv", "channels.csv", "summary.json", "scene.json", "run.json", "report.html"})
        fs::remove(fs::path(outDir) / f, ec);
    std::ofstream logFile(fs::path(outDir) / "log.txt");
    hsm::Log log(logFile);
    log.status("hsm " HSM_VERSION_STRING " reading '" + simFile + "'.");

    const auto criteriaMap = hsm::cli::loadCriteriaMap(opt.criteriaMap);  // prints what is wrong
    if (!criteriaMap) {
        log.error("The criteria map '" + opt.criteriaMap + "' is not usable; nothing was simulated.");
        return kInputError;
    }
    hsm::Scenario sc;
    hsm::Diagnostics diags;
    if (load(simFile, sc, diags) && !sc.simulation.present) {
        diags.error({simFile, 0}, "", "no <simulation> element: 'hsm run' needs one (times, print interval)");
        std::cerr << diags.items().back().format() << "\n";
    }
    log.diagnostics(diags);
    if (diags.hasErrors()) {
        log.error("The input has " + std::to_string(diags.numErrors()) + " error(s); nothing was simulated.");
        return kInputError;
    }
    log.status("HSM has successfully read the input files: " + std::to_string(sc.files.size()) + " file(s).");
    if (sc.simulation.gravity_g == 0 && sc.model.springs.empty())
        log.warning("No gravity and no elements: the bodies move only with their initial velocities.");

    if (!opt.initialState.empty()) sc.simulation.initial_state = opt.initialState;
    if (opt.printInterval > 0) {
        const double span = sc.simulation.end - sc.simulation.start;
        if (opt.printInterval > span) {
            const std::string m = "--print-interval " + hsm::formatNumber(opt.printInterval) + " s is longer than the run (" +
                                  hsm::formatNumber(span) + " s)";
            std::cerr << "hsm: error: " << m << "\n";
            log.error(m + "; nothing was simulated.");
            return kInputError;
        }
        sc.simulation.print_interval = opt.printInterval;
        log.status("Print interval " + hsm::formatNumber(opt.printInterval) + " s (--print-interval).");
    }
    std::unique_ptr<hsm::Simulation> simPtr;
    try {
        simPtr = std::make_unique<hsm::Simulation>(sc);
    } catch (const std::runtime_error& e) {
        // Only reading the initial state can fail here: the scenario itself was validated.
        std::cerr << e.what() << "\n";
        log.error(std::string(e.what()) + "; nothing was simulated.");
        return kInputError;
    }
    hsm::Simulation& sim = *simPtr;
    // What could stop the report or the live view is checked before anything is simulated.
    std::string reportTemplate;
    if (opt.report && (reportTemplate = hsm::cli::findReportTemplate(opt.reportTemplate)).empty()) {
        log.error("No report page template; nothing was simulated.");
        return kInputError;
    }
    std::unique_ptr<hsm::cli::LiveView> live;
    if (opt.visualize) {
        std::string why = hsm::cli::liveViewUnavailableReason();
        if (why.empty()) {
            try {
                live = std::make_unique<hsm::cli::LiveView>(sim.system(), sim.model(), opt.slowMotion);
            } catch (const std::exception& e) {
                why = e.what();
            }
        }
        if (!live) {
            std::cerr << "hsm: error: " << why << "\n";
            log.error(why + "; nothing was simulated.");
            return kInputError;
        }
        log.status("Showing the run in Simbody's Visualizer, " + hsm::formatNumber(opt.slowMotion) + " times slower than real time.");
    }
    const long lastRow = static_cast<long>(
        std::floor((sc.simulation.end - sc.simulation.start) / sc.simulation.print_interval * (1 + 1e-12)));
    hsm::SceneRecorder scene(sc, sim.model(), hsm::SceneRecorder::strideFor(lastRow + 1, opt.animationFrames), lastRow);
    long rowIndex = 0;
    sim.setRowObserver([&](const SimTK::State& s) {
        scene.record(sim.system(), s, rowIndex++);
        if (live) live->show(s);
    });
    if (!sc.simulation.initial_state.empty())
        log.status("Starting from the settled state in '" + sc.simulation.initial_state + "'.");
    std::ofstream trace;
    if (!opt.traceFile.empty()) {
        trace.open(opt.traceFile);
        if (!trace) {
            std::cerr << "hsm: cannot write '" << opt.traceFile << "'\n";
            return kIoError;
        }
        trace << "# t (s), then for the first body '" << sim.model().bodyName(0) << "' and the last '"
              << sim.model().bodyName(sim.model().numBodies() - 1)
              << "': x y z (m, model frame) yaw pitch roll (deg), at every integrator step\n";
        sim.setStepObserver([&](const SimTK::State& s) { writeStepTrace(trace, sim, s); });
    }
    log.status("Built " + std::to_string(sim.model().numBodies()) + " bodies, " +
               std::to_string(sim.model().springs().size()) + " springs, " +
               std::to_string(sim.model().discs().size()) + " discs, " +
               std::to_string(sim.model().facets().size()) + " facets, " +
               std::to_string(sim.model().muscles().size()) + " muscles, " +
               std::to_string(sim.model().numLockedAxes()) + " constrained axes; integrator " +
               hsm::toString(sc.simulation.integrator) + ".");
    // Rows go to results.partial.csv as they are computed, so that a run that fails or is
    // interrupted leaves what it computed, marked partial; a complete run renames it.
    const auto units = sc.simulation.units;
    const fs::path partial = fs::path(outDir) / "results.partial.csv";
    const fs::path results = fs::path(outDir) / "results.csv";
    if (!hsm::cli::checkRunCriteriaMap(results.string(), sim.recorder(), *criteriaMap)) {
        log.error("The criteria map names a channel this run does not record; nothing was simulated.");
        return kInputError;
    }
    std::unique_ptr<hsm::LimitMonitor> limits;
    try {
        limits = std::make_unique<hsm::LimitMonitor>(sc.model.limits, sim.recorder());
    } catch (const hsm::InputError& e) {
        std::cerr << e.what();
        log.error("A limit names a channel this run does not record; nothing was simulated.");
        return kInputError;
    }
    int crossings = 0;
    {
        std::ofstream ch(fs::path(outDir) / "channels.csv");
        hsm::writeChannelsCsv(ch, sim.recorder(), units);
        if (!ch) {
            std::cerr << "hsm: cannot write '" << (fs::path(outDir) / "channels.csv").string() << "'\n";
            return kIoError;
        }
    }
    std::ofstream out(partial);
    hsm::writeResultsHeader(out, sim.recorder());
    hsm::cli::Progress progress;
    auto lastFlush = std::chrono::steady_clock::now();
    const double start = sc.simulation.start, span = sc.simulation.end - sc.simulation.start;
    const hsm::RunResult res = sim.run([&](const hsm::Recorder& rec) {
        hsm::writeResultsRow(out, rec, rec.numRows() - 1, units);
        // Flushed a few times a second, not at every row (a system call per row was ~10 % of a
        // 0.3 s HCSM run): a run that crashes still leaves nearly all of its rows.
        const auto now = std::chrono::steady_clock::now();
        if (now - lastFlush > std::chrono::milliseconds(200)) {
            out.flush();
            lastFlush = now;
        }
        for (const hsm::LimitRecord* r : limits->update(rec)) {  // spec 7.2: report, and go on
            log.warning(hsm::LimitMonitor::describe(*r, rec));
            ++crossings;
        }
        progress.update(rec.times().back() - start, span);
    });
    progress.finish();
    out.close();
    if (!out) {
        std::cerr << "hsm: cannot write '" << partial.string() << "'\n";
        return kIoError;
    }
    if (res.completed) fs::rename(partial, results);
    {
        std::ofstream sj(fs::path(outDir) / "scene.json"), rj(fs::path(outDir) / "run.json");
        scene.writeJson(sj);
        hsm::writeRunDescription(rj, sc, {res.completed, res.endTime, res.failure}, HSM_VERSION_STRING);
        if (!sj || !rj) {
            std::cerr << "hsm: cannot write scene.json and run.json in '" << outDir << "'\n";
            return kIoError;
        }
    }
    const auto summary = hsm::cli::writeRunSummary(outDir, (res.completed ? results : partial).filename().string(),
                                                   sim.recorder(), *criteriaMap, !res.completed, limits->records());
    if (!summary) return kIoError;
    for (const auto& [name, st, cfc] : {std::tuple<const char*, const hsm::CriterionStatus&, double>{"HIC", summary->hicStatus, 1000},
                                        {"NIC", summary->nicStatus, 60},
                                        {"Nij", summary->nijStatus, 600}}) {
        if (st.reason.find("sampling rate") == std::string::npos) continue;
        // The largest print interval whose rate the filter accepts, rounded down to a 1-2-5 step.
        const double need = hsm::cfcMinimumSamplingRate(cfc);
        double dt = 1e-9;
        for (double decade = 1e-6; decade < 1; decade *= 10)
            for (double m : {1.0, 2.0, 5.0})
                if (m * decade * need < 1) dt = m * decade;
        log.warning(std::string(name) + " was not computed: the rows are too far apart for its CFC " +
                    hsm::formatNumber(cfc) + " filter; run with --print-interval " + hsm::formatNumber(dt) +
                    " (or finer) to have it.");
    }
    for (const hsm::ElementLoadPeaks& e : summary->loads) {
        std::string line = "Peak loads of " + e.element + ":";
        const auto put = [&line](const char* what, const char* unit, const std::optional<hsm::LoadPeak>& p) {
            if (p && p->value > 0)
                line += std::string(" ") + what + " " + hsm::formatNumber(p->value) + " " + unit + " at " +
                        hsm::formatSeconds(p->time) + ",";
        };
        put("compression", "N", e.compression);
        put("tension", "N", e.tension);
        put("flexion", "N m", e.flexion);
        put("extension", "N m", e.extension);
        put("lateral bending", "N m", e.lateralBending);
        if (line.back() == ',') line.back() = '.';
        log.status(line);
    }
    if (crossings > 0 && !quiet)
        std::cerr << "hsm: warning: " << crossings << " limit" << (crossings > 1 ? "s" : "")
                  << " of the model crossed (the run went on): see log.txt and summary.json\n";
    char stats[200];
    std::snprintf(stats, sizeof stats, "%d steps, %d evaluations, %.3f s wall clock.", res.steps, res.realizations,
                  res.wallSeconds);
    // The report shows the log, so it is written last; a partial run's report says it is partial.
    const auto report = [&]() {
        if (live) live->holdIfInteractive(std::cout);
        if (!opt.report) return kOk;
        logFile.flush();
        const int rc = hsm::cli::reportCommand(outDir, "", reportTemplate, hsm::ReportOptions().maxPlotPoints, quiet);
        return rc == 0 ? kOk : rc == kIoError ? kIoError : kRunFailed;
    };
    if (!res.completed) {
        log.error("The simulation failed: " + res.failure + ". The " + std::to_string(sim.recorder().numRows()) +
                  " rows up to t = " + hsm::formatSeconds(res.endTime) + " are in " + partial.filename().string() +
                  " (partial).");
        std::cerr << "hsm: error: the simulation failed: " << res.failure << "\n"
                  << "hsm: partial results up to t = " << res.endTime << " s in " << partial.string() << "\n";
        report();
        return kRunFailed;
    }
    log.status(std::string("The simulation completed: ") + stats);
    if (!quiet)
        std::cout << "hsm: " << sim.recorder().numRows() << " rows x " << sim.recorder().channels().size()
                  << " channels written to " << results.string() << " (" << stats << ")\n";
    return report();
}

int settleCommand(const std::string& simFile, const std::string& outFile, bool quiet)
{
    std::error_code ec;
    fs::remove(outFile, ec);  // a stale state must not pass for this one
    hsm::Scenario sc;
    hsm::Diagnostics diags;
    if (load(simFile, sc, diags) && !sc.simulation.present) {
        diags.error({simFile, 0}, "", "no <simulation> element: 'hsm settle' needs one (gravity, integrator, <settle>)");
        std::cerr << diags.items().back().format() << "\n";
    }
    if (diags.hasErrors()) return kInputError;
    sc.simulation.initial_state.clear();  // settling starts from the model's own pose
    hsm::Simulation sim(sc);
    const hsm::SettleResult r = sim.settle();
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "%s settling: %.6g s simulated, %d steps, %d evaluations, %.3f s wall clock; at the end kinetic energy "
                  "%.3g J, largest body speed %.3g m/s, largest muscle stress rate %.3g /s",
                  r.method.c_str(), r.settleTime, r.steps, r.realizations, r.wallSeconds, r.kineticEnergy, r.maxSpeed,
                  r.maxStressRate);
    if (!r.settled) {
        std::cerr << "hsm: error: the model did not settle: " << r.message << "\nhsm: " << buf << "\nhsm: no state file written\n";
        return kRunFailed;
    }
    try {
        hsm::writeStateFile(outFile, sim.savedState(r.method, r.settleTime));
    } catch (const std::exception& e) {
        std::cerr << "hsm: " << e.what() << "\n";
        return kIoError;
    }
    if (!quiet) std::cout << "hsm: settled; " << buf << "\nhsm: state written to " << outFile << "\n";
    return kOk;
}

int checkCommand(const std::vector<std::string>& files)
{
    int bad = 0;
    for (const auto& f : files) {
        hsm::Scenario sc;
        hsm::Diagnostics d;
        if (load(f, sc, d)) std::cout << f << ": ok (" << d.numWarnings() << " warning(s))\n";
        else {
            std::cout << f << ": " << d.numErrors() << " error(s), " << d.numWarnings() << " warning(s)\n";
            ++bad;
        }
    }
    return bad ? kInputError : kOk;
}

int infoCommand(const std::string& file)
{
    hsm::Scenario sc;
    hsm::Diagnostics d;
    if (!load(file, sc, d)) return kInputError;
    const hsm::ModelSpec& m = sc.model;
    int locked = 0, nodes = 0;
    double mass = 0;
    for (const auto& c : m.constraints)
        for (bool a : c.axes) locked += a;
    for (const auto& b : m.bodies) {
        mass += b.mass;
        nodes += static_cast<int>(b.nodes.size());
    }
    int envSprings = 0;
    for (const auto& s : m.springs) envSprings += s.in_environment;
    // Stress and activator per muscle (spec 5.2), and the lagged strain of a muscle with a latency.
    int elementStates = 0;
    for (const auto& mu : m.muscles)
        elementStates += 2 + (mu.latency.value_or(mu.postural ? hsm::kDefaultPosturalLatency : 0.0) > 0 ? 1 : 0);
    std::cout << "model: " << (m.name.empty() ? "(unnamed)" : m.name) << "\n"
              << "rigid bodies: " << m.bodies.size() << "\n"
              << "secondary nodes: " << nodes << "\n"
              << "springs: " << m.springs.size() - envSprings << " (model), " << envSprings << " (environment)\n"
              << "discs: " << m.discs.size() << "\n"
              << "facets: " << m.facets.size() << "\n"
              << "frames: " << m.frames.size() << ", planes: " << m.planes.size() << "\n"
              << "muscles: " << m.muscles.size() << "\n"
              << "load cells: " << m.load_cells.size() << ", limits: " << m.limits.size() << "\n"
              << "fixed nodes: " << m.fixed_nodes.size() << "\n"
              << "constraints: " << m.constraints.size() << " (" << locked << " axes)\n"
              << "degrees of freedom: " << 6 * m.bodies.size() - locked << "\n"
              << "first-order equations: " << 12 * m.bodies.size() + elementStates
              << " (12 per rigid body + " << elementStates << " element states)\n"
              << "total mass: " << mass << " kg\n";
    return kOk;
}


struct RateOptions {
    std::string results, channel, reference, column;
    double scale = 1, timeScale = 1, offsetTime = 0, dt = 1e-4;
    std::optional<double> from, to;
};

/// `hsm rate`: the ISO/TS 18571 rating of one results.csv channel against one column of a
/// reference CSV. The reference's first column is its time: t_model = T t_file + t0, values
/// times S. Both are resampled linearly onto a uniform grid of step dt over the interval.
int rateCommand(const RateOptions& o)
{
    hsm::CsvTable res, ref;
    try {
        res = hsm::readCsvTable(o.results);
        ref = hsm::readCsvTable(o.reference);
    } catch (const std::runtime_error& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return kInputError;
    }
    const int tc = res.indexOf("time"), ch = res.indexOf(o.channel), col = ref.indexOf(o.column);
    if (tc != 0) {
        std::cerr << "hsm: error: " << o.results << ": the first column is not 'time': not an hsm results file\n";
        return kInputError;
    }
    if (ch < 1) {
        std::cerr << "hsm: error: " << o.results << " has no channel '" << o.channel << "'; its channels: "
                  << res.namesList() << "\n";
        return kInputError;
    }
    if (col < 1) {
        std::cerr << "hsm: error: " << o.reference << " has no column '" << o.column << "' (the first, '"
                  << ref.names[0] << "', is its time); its columns: " << ref.namesList() << "\n";
        return kInputError;
    }
    if (!(o.timeScale > 0) || !(o.dt > 0)) {
        std::cerr << "hsm: error: --time-scale and --dt must be positive\n";
        return kInputError;
    }
    std::vector<double> tRef = ref.columns[0], vRef = ref.columns[col];
    for (auto& t : tRef) t = o.timeScale * t + o.offsetTime;
    for (auto& v : vRef) v *= o.scale;
    const std::vector<double>& tRes = res.columns[0];
    const double lo = std::max(tRes.front(), tRef.front()), hi = std::min(tRes.back(), tRef.back());
    const double from = o.from.value_or(lo), to = o.to.value_or(hi);
    char buf[400];
    if (!(lo < hi)) {
        std::snprintf(buf, sizeof buf, "the results (%.9g .. %.9g s) and the reference (%.9g .. %.9g s) do not overlap",
                      tRes.front(), tRes.back(), tRef.front(), tRef.back());
        std::cerr << "hsm: error: " << buf << "\n";
        return kInputError;
    }
    if (!(from < to) || from < lo - 1e-12 || to > hi + 1e-12) {
        std::snprintf(buf, sizeof buf, "the interval %.9g .. %.9g s is not inside the times both curves cover, %.9g .. %.9g s",
                      from, to, lo, hi);
        std::cerr << "hsm: error: " << buf << "\n";
        return kInputError;
    }
    hsm::CurveRating r;
    std::vector<double> grid;
    try {
        grid = hsm::uniformGrid(from, to, o.dt);
        r = hsm::rateCurve(grid, hsm::resampleLinear(tRef, vRef, grid), hsm::resampleLinear(tRes, res.columns[ch], grid),
                           from, to);
    } catch (const std::invalid_argument& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return kInputError;
    }
    std::snprintf(buf, sizeof buf, "%.9g .. %.9g s, %d samples every %.9g s", grid.front(), grid.back(), r.samples, o.dt);
    std::cout << "ISO/TS 18571 rating of " << o.results << " '" << o.channel << "' against " << o.reference << " '"
              << o.column << "' (scale " << o.scale << ", time " << o.timeScale << " t + " << o.offsetTime << " s), "
              << buf << "\n";
    std::snprintf(buf, sizeof buf,
                  "corridor %.4f\nphase %.4f (shift %d samples, %.6g s)\nmagnitude %.4f (error %.4f)\nslope %.4f (error "
                  "%.4f)\ntotal %.4f\n",
                  r.corridor, r.phase, r.shiftSamples, r.shiftSamples * o.dt, r.magnitude, r.magnitudeError, r.slope,
                  r.slopeError, r.total);
    std::cout << buf;
    return kOk;
}


struct SegmentOptions {
    std::string lower, upper, direction = "all", output;
    double moment = 1.5;  // N m
    int steps = 15;
    double gravity = 0;   // g
    bool muscles = false, quiet = false;
};

/// "a.csv" -> "a.partial.csv": where curves that are not complete go.
fs::path partialPath(const fs::path& out)
{
    return out.parent_path() / (out.stem().string() + ".partial" + out.extension().string());
}

std::string degrees(double x)
{
    if (std::isnan(x)) return "failed";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", std::abs(x) < 5e-5 ? 0.0 : x);  // no "-0.0000"
    return buf;
}

int segmentCommand(const std::string& file, const SegmentOptions& o)
{
    std::vector<hsm::SegmentDirection> directions;
    if (o.direction == "all") directions.assign(hsm::allSegmentDirections().begin(), hsm::allSegmentDirections().end());
    else if (auto d = hsm::segmentDirectionFromName(o.direction)) directions.push_back(*d);
    else {
        std::cerr << "hsm: error: unknown direction '" << o.direction
                  << "' (flexion, extension, right_bending, left_bending, right_rotation, left_rotation or all)\n";
        return kInputError;
    }
    std::error_code ec;
    if (!o.output.empty()) {  // curves of an earlier test must not pass for this one's
        fs::remove(o.output, ec);
        fs::remove(partialPath(o.output), ec);
    }
    hsm::Scenario sc;
    hsm::Diagnostics diags;
    if (!load(file, sc, diags)) return kInputError;
    hsm::SegmentTestOptions opt;
    opt.peakMoment = o.moment;
    opt.steps = o.steps;
    opt.gravity_g = o.gravity;
    opt.includeMuscles = o.muscles;
    std::unique_ptr<hsm::SegmentTest> test;
    try {
        test = std::make_unique<hsm::SegmentTest>(sc, o.lower, o.upper, opt);
    } catch (const hsm::InputError& e) {
        std::cerr << e.what();
        return kInputError;
    } catch (const std::invalid_argument& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return kInputError;
    }
    const hsm::SegmentElements& el = test->elements();
    std::vector<hsm::SegmentCurve> curves;
    bool completed = true;
    for (hsm::SegmentDirection d : directions) {
        curves.push_back(test->run(d));
        if (!curves.back().completed) {
            completed = false;
            std::cerr << "hsm: error: " << curves.back().failure << "\n";
        }
    }
    fs::path written;
    if (!o.output.empty()) {
        written = completed ? fs::path(o.output) : partialPath(o.output);
        std::ofstream out(written);
        hsm::writeSegmentCurvesHeader(out);
        hsm::writeSegmentCurvesRows(out, curves);
        out.close();
        if (!out) {
            std::cerr << "hsm: cannot write '" << written.string() << "'\n";
            return kIoError;
        }
    }
    if (!o.quiet || !completed) {
        std::cout << "segment " << test->segmentName() << " of " << file << ": " << el.discs.size() << " disc(s), "
                  << el.springs.size() << " spring(s), " << el.facets.size() << " facet(s), " << el.muscles.size()
                  << " muscle(s); left out: " << el.otherSprings + el.otherDiscs + el.otherFacets
                  << " element(s) reaching other bodies, " << el.environmentSprings << " environment spring(s), "
                  << el.otherMuscles << " muscle(s)\n"
                  << "pure moment " << hsm::formatNumber(o.moment) << " N m in " << o.steps << " step(s), gravity "
                  << hsm::formatNumber(o.gravity) << " g; rotations at the peak moment (deg):\n";
        char line[200];
        std::snprintf(line, sizeof line, "%-16s %12s %12s %12s %12s\n", "direction", "rotation", "about x", "about y",
                      "about z");
        std::cout << line;
        for (const auto& c : curves) {
            const bool ok = c.completed;
            const SimTK::Vec3 r = ok ? c.steps.back().rotation_deg : SimTK::Vec3(NAN);
            std::snprintf(line, sizeof line, "%-16s %12s %12s %12s %12s\n", hsm::toString(c.direction),
                          degrees(c.rangeOfMotion()).c_str(), degrees(r[0]).c_str(), degrees(r[1]).c_str(),
                          degrees(r[2]).c_str());
            std::cout << line;
        }
        if (curves.size() == 6) {
            hsm::SegmentRangeOfMotion rom;
            rom.curves = curves;
            std::cout << "flexion+extension " << degrees(rom.flexionExtension()) << ", lateral bending (both sides) "
                      << degrees(rom.lateralBending()) << ", axial rotation (both sides) " << degrees(rom.axialRotation())
                      << "\n";
        }
        if (!written.empty()) std::cout << "curves written to " << written.string() << (completed ? "\n" : " (partial)\n");
    }
    return completed ? kOk : kRunFailed;
}

}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"hsm " HSM_VERSION_STRING " - the Head-Spine Model on Simbody: run, check and describe scenarios."};
    app.require_subcommand(1);
    app.set_version_flag("--version", HSM_VERSION_STRING);

    std::string simFile, outDir;
    RunOptions runOpt;
    auto* run = app.add_subcommand("run", "Run a scenario; write results.csv, channels.csv and log.txt");
    run->add_option("SIM.xml", simFile, "Scenario file with a <simulation>, or an HSM-PC input.txt")->required()->check(CLI::ExistingFile);
    run->add_option("-o,--output", outDir, "Output folder (default: <SIM>-out)");
    run->add_option("--print-interval", runOpt.printInterval,
                    "Interval between output rows, s, instead of the scenario's (criteria filters need a fine one: "
                    "Nij's CFC 600 above 2.5 kHz, HIC's CFC 1000 above 4.2 kHz)")
        ->check(CLI::PositiveNumber);
    run->add_option("--initial-state", runOpt.initialState, "Start from this state file (from hsm settle)")
        ->check(CLI::ExistingFile);
    run->add_option("--trace-steps", runOpt.traceFile,
                    "Write the first and last bodies' pose at every integrator step to this file (debugging)");
    run->add_option("--criteria-map", runOpt.criteriaMap,
                    "Column map (JSON, docs/injury.md) for summary.json's injury criteria")->check(CLI::ExistingFile);
    run->add_flag("--report", runOpt.report, "Also write report.html: 3D animation, plots, criteria, inputs (docs/report.md)");
    run->add_option("--template", runOpt.reportTemplate, "The report page template (default: the one built with hsm)");
    run->add_option("--animation-frames", runOpt.animationFrames,
                    "At most this many rows are sampled into scene.json for the animation")
        ->capture_default_str()->check(CLI::PositiveNumber);
    run->add_flag("--visualize", runOpt.visualize, "Show the run in Simbody's Visualizer as it is computed (needs a display)");
    run->add_option("--slow-motion", runOpt.slowMotion, "Visualizer: wall seconds per simulated second")
        ->capture_default_str()->check(CLI::PositiveNumber);
    run->add_flag("-q,--quiet", runOpt.quiet, "Print nothing on success");

    std::string reportDir, reportOut, reportTemplate;
    int reportMaxPoints = hsm::ReportOptions().maxPlotPoints;
    bool reportQuiet = false;
    auto* reportCmd = app.add_subcommand("report", "Write report.html for the output folder of an 'hsm run' (docs/report.md)");
    reportCmd->add_option("DIR", reportDir, "Output folder of hsm run")->required();
    reportCmd->add_option("-o,--output", reportOut, "Report file (default: DIR/report.html)");
    reportCmd->add_option("--template", reportTemplate, "The report page template (default: the one built with hsm)");
    reportCmd->add_option("--max-points", reportMaxPoints, "Plots: more rows than this are min-max decimated")
        ->capture_default_str();
    reportCmd->add_flag("-q,--quiet", reportQuiet, "Print nothing on success");

    std::string importIn, importOut;
    bool importQuiet = false;
    auto* import = app.add_subcommand("import", "Convert an HSM-PC input.txt (and the files it names) into model, environment and simulation XML");
    import->add_option("INPUT.txt", importIn, "HSM-PC simulation file (spec Appendix D)")->required()->check(CLI::ExistingFile);
    import->add_option("-o,--output", importOut, "Folder for model.xml, environment.xml, simulation.xml")->required();
    import->add_flag("-q,--quiet", importQuiet, "Print nothing on success");

    std::string settleFile, settleOut;
    bool settleQuiet = false;
    auto* settle = app.add_subcommand("settle", "Settle a scenario's model under gravity; write its state file");
    settle->add_option("SIM.xml", settleFile, "Scenario file with a <simulation> (and optionally <settle>)")
        ->required()->check(CLI::ExistingFile);
    settle->add_option("-o,--output", settleOut, "State file to write")->required();
    settle->add_flag("-q,--quiet", settleQuiet, "Print nothing on success");

    std::vector<std::string> checkFiles;
    auto* check = app.add_subcommand("check", "Validate files; report every problem, simulate nothing");
    check->add_option("FILE", checkFiles, "Model or scenario files")->required();

    std::string infoFile;
    auto* info = app.add_subcommand("info", "Counts of elements, degrees of freedom, equations and total mass");
    info->add_option("MODEL.xml", infoFile, "Model or scenario file")->required()->check(CLI::ExistingFile);

    std::string segFile;
    SegmentOptions segOpt;
    auto* segment = app.add_subcommand(
        "segment", "Pure-moment test of one functional spinal unit (two bodies, lower one fixed); load-rotation curves");
    segment->add_option("FILE", segFile, "Model or scenario file (its environment is ignored)")
        ->required()->check(CLI::ExistingFile);
    segment->add_option("--lower", segOpt.lower, "The lower body, fixed in its initial pose (e.g. C5)")->required();
    segment->add_option("--upper", segOpt.upper, "The upper body, loaded by the moment (e.g. C4)")->required();
    segment->add_option("--direction", segOpt.direction,
                        "flexion, extension, right_bending, left_bending, right_rotation, left_rotation or all")
        ->capture_default_str();
    segment->add_option("--moment", segOpt.moment, "Peak pure moment, N m (> 0)")->capture_default_str();
    segment->add_option("--steps", segOpt.steps, "Load steps from 0 to the peak moment (>= 1)")->capture_default_str();
    segment->add_option("--gravity", segOpt.gravity, "Gravity along +z (down), in g")->capture_default_str();
    segment->add_flag("--muscles", segOpt.muscles, "Include the muscles whose whole path is on the two bodies");
    segment->add_option("-o,--output", segOpt.output,
                        "CSV file for the curves (one row per load step); <name>.partial.csv if a step fails");
    segment->add_flag("-q,--quiet", segOpt.quiet, "Print nothing on success");

    auto* schema = app.add_subcommand("schema", "Print the file-format reference (Markdown), generated from the reader's tables");

    RateOptions rateOpt;
    auto* rate = app.add_subcommand("rate", "ISO/TS 18571 rating of a results.csv channel against a reference curve");
    rate->add_option("RESULTS.csv", rateOpt.results, "hsm results file")->required()->check(CLI::ExistingFile);
    rate->add_option("CHANNEL", rateOpt.channel, "Channel (column) of the results")->required();
    rate->add_option("REFERENCE.csv", rateOpt.reference, "Reference CSV, time in the first column ('#' comments)")
        ->required()->check(CLI::ExistingFile);
    rate->add_option("COLUMN", rateOpt.column, "Column of the reference")->required();
    rate->add_option("--scale", rateOpt.scale, "Multiply the reference values by S (e.g. 9.80665 for g)");
    rate->add_option("--time-scale", rateOpt.timeScale, "Reference time in s = T * its time column (0.001 for ms)");
    rate->add_option("--offset-time", rateOpt.offsetTime, "... + t0 (s)");
    rate->add_option("--from", rateOpt.from, "Start of the rated interval, s (default: where both curves start)");
    rate->add_option("--to", rateOpt.to, "End of the rated interval, s (default: where either curve ends)");
    rate->add_option("--dt", rateOpt.dt, "Step of the common grid, s (default 1e-4: the standard's 10 kHz)");

    std::string critResults, critMap, critOut;
    bool critQuiet = false;
    auto* criteria = app.add_subcommand("criteria", "Injury criteria (HIC, NIC, Nij, DRI) of a results file; write summary.json");
    criteria->add_option("RESULTS.csv", critResults, "Results file (hsm's, or another with a --map)")->required()
        ->check(CLI::ExistingFile);
    criteria->add_option("--map", critMap, "Column map (JSON, docs/injury.md)")->check(CLI::ExistingFile);
    criteria->add_option("-o,--output", critOut, "Summary file (default: summary.json beside RESULTS.csv)");
    criteria->add_flag("-q,--quiet", critQuiet, "Print nothing on success");

    CLI11_PARSE(app, argc, argv);
    try {
        if (*run) return runCommand(simFile, outDir, runOpt);
        if (*settle) return settleCommand(settleFile, settleOut, settleQuiet);
        if (*check) return checkCommand(checkFiles);
        if (*info) return infoCommand(infoFile);
        if (*segment) return segmentCommand(segFile, segOpt);
        if (*rate) return rateCommand(rateOpt);
        if (*import) return hsm::cli::importCommand(importIn, importOut, importQuiet);
        if (*criteria) return hsm::cli::criteriaCommand(critResults, critMap, critOut, critQuiet);
        if (*reportCmd) return hsm::cli::reportCommand(reportDir, reportOut, reportTemplate, reportMaxPoints, reportQuiet);
        if (*schema) {
            std::cout << hsm::schemaReferenceMarkdown();
            return kOk;
        }
    } catch (const std::exception& e) {
        std::cerr << "hsm: internal error: " << e.what() << "\n";
        return 2;
    }
    return kOk;
}
