#include "RunFolder.h"

#include "CriteriaCommand.h"
#include "LiveView.h"
#include "Progress.h"
#include "ReportCommand.h"

#include <hsm/hsm.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <tuple>

namespace fs = std::filesystem;

namespace hsm::cli {
namespace {

std::string firstLine(const std::string& s)
{
    const auto n = s.find('\n');
    return n == std::string::npos ? s : s.substr(0, n);
}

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

}  // namespace

bool loadReporting(const std::string& path, Scenario& sc, Diagnostics& d, const ReadOptions& read, std::ostream& err)
{
    // An HSM-PC input.txt is read through the same conversion `hsm import` writes out.
    if (legacy::isLegacyInputFile(path)) {
        if (!read.overrides.empty())
            d.error({path, 0}, "", "attribute overrides apply to XML scenarios; convert this HSM-PC file with 'hsm import' first");
        else
            sc = legacy::readLegacyScenarioFile(path, d);
    } else {
        sc = readScenarioFile(path, d, read);
    }
    validateScenario(sc, d);
    if (!d.items().empty()) err << d.format();
    return !d.hasErrors();
}

RunOutcome runFolder(const std::string& simFile, std::string outDir, const RunOptions& opt, std::ostream& console,
                     std::ostream& err)
{
    RunOutcome outcome;
    const auto done = [&outcome](int code, std::string why = "") {
        outcome.exitCode = code;
        if (code != kOk && outcome.failure.empty()) outcome.failure = firstLine(why);
        return outcome;
    };
    const bool quiet = opt.quiet;
    if (outDir.empty()) outDir = fs::path(simFile).stem().string() + "-out";
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec) {
        err << "hsm: cannot create output folder '" << outDir << "': " << ec.message() << "\n";
        return done(kIoError, "cannot create output folder '" + outDir + "': " + ec.message());
    }
    // Results of an earlier run in the same folder must not pass for this run's.
    for (const char* f : {"results.csv", "results.partial.csv", "channels.csv", "summary.json", "scene.json", "run.json", "report.html",
                          "settled-state.xml"})
        fs::remove(fs::path(outDir) / f, ec);
    std::ofstream logFile(fs::path(outDir) / "log.txt");
    hsm::Log log(logFile);
    log.status("hsm " HSM_VERSION_STRING " reading '" + simFile + "'.");

    const auto criteriaMap = hsm::cli::loadCriteriaMap(opt.criteriaMap);  // prints what is wrong
    if (!criteriaMap) {
        log.error("The criteria map '" + opt.criteriaMap + "' is not usable; nothing was simulated.");
        return done(kInputError, "the criteria map '" + opt.criteriaMap + "' is not usable");
    }
    hsm::Scenario sc;
    hsm::Diagnostics diags;
    if (loadReporting(simFile, sc, diags, opt.read, err) && !sc.simulation.present) {
        diags.error({simFile, 0}, "", "no <simulation> element: 'hsm run' needs one (times, print interval)");
        err << diags.items().back().format() << "\n";
    }
    log.diagnostics(diags);
    if (diags.hasErrors()) {
        log.error("The input has " + std::to_string(diags.numErrors()) + " error(s); nothing was simulated.");
        for (const auto& d : diags.items())
            if (d.severity == hsm::Severity::Error) return done(kInputError, d.format());
        return done(kInputError);
    }
    log.status("HSM has successfully read the input files: " + std::to_string(sc.files.size()) + " file(s).");
    if (sc.simulation.gravity_g == 0 && sc.model.springs.empty())
        log.warning("No gravity and no elements: the bodies move only with their initial velocities.");

    if (!opt.initialState.empty()) sc.simulation.initial_state = opt.initialState;
    if (opt.settleFirst) sc.simulation.initial_state.clear();  // settling starts from the model's own pose, as hsm settle
    if (opt.printInterval > 0) {
        const double span = sc.simulation.end - sc.simulation.start;
        if (opt.printInterval > span) {
            const std::string m = "--print-interval " + hsm::formatNumber(opt.printInterval) + " s is longer than the run (" +
                                  hsm::formatNumber(span) + " s)";
            err << "hsm: error: " << m << "\n";
            log.error(m + "; nothing was simulated.");
            return done(kInputError, m);
        }
        sc.simulation.print_interval = opt.printInterval;
        log.status("Print interval " + hsm::formatNumber(opt.printInterval) + " s (--print-interval).");
    }
    if (!opt.rows.empty()) {
        const bool interpolated = opt.rows == "interpolated";
        if (interpolated && sc.simulation.integrator != hsm::IntegratorKind::RungeKuttaMerson) {
            const std::string m = std::string("--rows interpolated needs integrator rk-merson, not ") +
                                  hsm::toString(sc.simulation.integrator) + " (whose rows are exact stops)";
            err << "hsm: error: " << m << "\n";
            log.error(m + "; nothing was simulated.");
            return done(kInputError, m);
        }
        sc.simulation.rows = interpolated ? hsm::RowTiming::Interpolated : hsm::RowTiming::Exact;
        log.status("Rows " + opt.rows + " (--rows).");
    }
    std::unique_ptr<hsm::Simulation> simPtr;
    try {
        simPtr = std::make_unique<hsm::Simulation>(sc);
    } catch (const std::runtime_error& e) {
        // Only reading the initial state can fail here: the scenario itself was validated.
        err << e.what() << "\n";
        log.error(std::string(e.what()) + "; nothing was simulated.");
        return done(kInputError, e.what());
    }
    hsm::Simulation& sim = *simPtr;
    if (opt.wallTimeLimit > 0) sim.setWallTimeLimit(opt.wallTimeLimit);
    if (opt.settleFirst) {
        const hsm::SettleResult r = sim.settle();
        char buf[200];
        std::snprintf(buf, sizeof buf, "method %s, %g s simulated, %d steps, %.3f s wall clock", r.method.c_str(), r.settleTime,
                      r.steps, r.wallSeconds);
        if (!r.settled) {
            const std::string m = "the model did not settle: " + r.message;
            err << "hsm: error: " << m << "\n";
            log.error(m + " (" + buf + "); nothing was simulated.");
            return done(kRunFailed, m);
        }
        const fs::path state = fs::path(outDir) / "settled-state.xml";
        try {
            hsm::writeStateFile(state.string(), sim.savedState(r.method, r.settleTime));
        } catch (const std::exception& e) {
            err << "hsm: " << e.what() << "\n";
            return done(kIoError, e.what());
        }
        log.status(std::string("Settled the model first (") + buf + "); its state is in " + state.filename().string() + ".");
    }
    // What could stop the report or the live view is checked before anything is simulated.
    std::string reportTemplate;
    if (opt.report && (reportTemplate = hsm::cli::findReportTemplate(opt.reportTemplate)).empty()) {
        log.error("No report page template; nothing was simulated.");
        return done(kInputError, "no report page template");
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
            err << "hsm: error: " << why << "\n";
            log.error(why + "; nothing was simulated.");
            return done(kInputError, why);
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
            err << "hsm: cannot write '" << opt.traceFile << "'\n";
            return done(kIoError, "cannot write '" + opt.traceFile + "'");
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
        return done(kInputError, "the criteria map names a channel this run does not record");
    }
    std::unique_ptr<hsm::LimitMonitor> limits;
    try {
        limits = std::make_unique<hsm::LimitMonitor>(sc.model.limits, sim.recorder());
    } catch (const hsm::InputError& e) {
        err << e.what();
        log.error("A limit names a channel this run does not record; nothing was simulated.");
        return done(kInputError, e.what());
    }
    int crossings = 0;
    {
        std::ofstream ch(fs::path(outDir) / "channels.csv");
        hsm::writeChannelsCsv(ch, sim.recorder(), units);
        if (!ch) {
            err << "hsm: cannot write '" << (fs::path(outDir) / "channels.csv").string() << "'\n";
            return done(kIoError, "cannot write channels.csv");
        }
    }
    std::ofstream out(partial);
    hsm::writeResultsHeader(out, sim.recorder());
    hsm::cli::Progress progress(opt.progress);
    const double start = sc.simulation.start, span = sc.simulation.end - sc.simulation.start;
    // Formatted and written on a second thread, flushed a few times a second (a system call per
    // row was ~10 % of a 0.3 s HCSM run): a run that crashes still leaves nearly all of its rows.
    hsm::ResultsRowWriter rows(out, hsm::channelQuantities(sim.recorder()), units);
    const hsm::RunResult res = sim.run([&](const hsm::Recorder& rec) {
        rows.push(rec.times().back(), rec.row(rec.numRows() - 1));
        for (const hsm::LimitRecord* r : limits->update(rec)) {  // spec 7.2: report, and go on
            log.warning(hsm::LimitMonitor::describe(*r, rec));
            ++crossings;
        }
        progress.update(rec.times().back() - start, span);
    });
    rows.finish();
    progress.finish();
    out.close();
    if (!out) {
        err << "hsm: cannot write '" << partial.string() << "'\n";
        return done(kIoError, "cannot write " + partial.string());
    }
    if (res.completed) fs::rename(partial, results);
    {
        std::ofstream sj(fs::path(outDir) / "scene.json"), rj(fs::path(outDir) / "run.json");
        scene.writeJson(sj);
        hsm::writeRunDescription(rj, sc, {res.completed, res.endTime, res.failure}, HSM_VERSION_STRING);
        if (!sj || !rj) {
            err << "hsm: cannot write scene.json and run.json in '" << outDir << "'\n";
            return done(kIoError, "cannot write scene.json and run.json");
        }
    }
    const auto summary = hsm::cli::writeRunSummary(outDir, (res.completed ? results : partial).filename().string(),
                                                   sim.recorder(), *criteriaMap, !res.completed, limits->records());
    if (!summary) return done(kIoError, "cannot write summary.json");
    outcome.summary = *summary;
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
        err << "hsm: warning: " << crossings << " limit" << (crossings > 1 ? "s" : "")
                  << " of the model crossed (the run went on): see log.txt and summary.json\n";
    char stats[200];
    std::snprintf(stats, sizeof stats, "%d steps, %d evaluations, %.3f s wall clock.", res.steps, res.realizations,
                  res.wallSeconds);
    // The report shows the log, so it is written last; a partial run's report says it is partial.
    const auto report = [&]() {
        if (live) live->holdIfInteractive(console);
        if (!opt.report) return kOk;
        logFile.flush();
        const int rc = hsm::cli::reportCommand(outDir, "", reportTemplate, hsm::ReportOptions().maxPlotPoints, quiet);
        return rc == 0 ? kOk : rc == kIoError ? kIoError : kRunFailed;
    };
    if (!res.completed) {
        log.error("The simulation failed: " + res.failure + ". The " + std::to_string(sim.recorder().numRows()) +
                  " rows up to t = " + hsm::formatSeconds(res.endTime) + " are in " + partial.filename().string() +
                  " (partial).");
        err << "hsm: error: the simulation failed: " << res.failure << "\n"
                  << "hsm: partial results up to t = " << res.endTime << " s in " << partial.string() << "\n";
        report();
        return done(kRunFailed, "the simulation failed: " + res.failure);
    }
    log.status(std::string("The simulation completed: ") + stats);
    if (!quiet)
        console << "hsm: " << sim.recorder().numRows() << " rows x " << sim.recorder().channels().size()
                  << " channels written to " << results.string() << " (" << stats << ")\n";
    return done(report(), "the report could not be written");
}


}  // namespace hsm::cli
