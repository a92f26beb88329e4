// hsm: run, check and describe HSM scenarios from the command line.

#include "CriteriaCommand.h"
#include "ImportCommand.h"
#include "HeapPages.h"
#include "LiveView.h"
#include "Progress.h"
#include "ReportCommand.h"
#include "RunFolder.h"
#include "SweepCommand.h"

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

using hsm::cli::RunOptions;

/// Reads and validates; prints every diagnostic to stderr.
bool load(const std::string& path, hsm::Scenario& sc, hsm::Diagnostics& d)
{
    return hsm::cli::loadReporting(path, sc, d, {}, std::cerr);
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

/// A number > 0 (CLI::PositiveNumber's message spells out the largest double).
const CLI::Validator kPositive(
    [](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0' && v > 0 ? std::string() : "must be a positive number, not " + text;
    },
    "> 0");

}  // namespace

int main(int argc, char** argv)
{
    if (!std::getenv("HSM_NO_HUGEPAGES")) hsm::cli::adviseHugePagesForTheHeap(std::size_t{32} << 20);
    CLI::App app{"hsm " HSM_VERSION_STRING " - the Head-Spine Model on Simbody: run, check and describe scenarios."};
    app.require_subcommand(1);
    app.set_version_flag("--version", HSM_VERSION_STRING);
    // A command-line mistake is an input error (exit 1), worded as the others are.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return "hsm: error: " + std::string(e.what()) + "\nRun with --help for more information.\n";
    });

    std::string simFile, outDir;
    RunOptions runOpt;
    auto* run = app.add_subcommand("run", "Run a scenario; write results.csv, channels.csv and log.txt");
    run->add_option("SIM.xml", simFile, "Scenario file with a <simulation>, or an HSM-PC input.txt")->required()->check(CLI::ExistingFile);
    run->add_option("-o,--output", outDir, "Output folder (default: <SIM>-out)");
    run->add_option("--print-interval", runOpt.printInterval,
                    "Interval between output rows, s, instead of the scenario's (criteria filters need a fine one: "
                    "Nij's CFC 600 above 2.5 kHz, HIC's CFC 1000 above 4.2 kHz)")
        ->check(kPositive);
    run->add_option("--rows", runOpt.rows,
                    "exact: a step ends at every print time; interpolated: rk-merson's rows are interpolated between "
                    "its own steps (faster when the print interval is shorter than the steps). Instead of the "
                    "scenario's <simulation rows> (docs/theory.md §15)")
        ->check(CLI::IsMember({"exact", "interpolated"}));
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
        ->capture_default_str()->check(kPositive);
    run->add_flag("--visualize", runOpt.visualize, "Show the run in Simbody's Visualizer as it is computed (needs a display)");
    run->add_option("--slow-motion", runOpt.slowMotion, "Visualizer: wall seconds per simulated second")
        ->capture_default_str()->check(kPositive);
    run->add_flag("-q,--quiet", runOpt.quiet, "Print nothing on success");

    std::string reportDir, reportOut, reportTemplate;
    int reportMaxPoints = hsm::ReportOptions().maxPlotPoints;
    bool reportQuiet = false;
    auto* reportCmd = app.add_subcommand("report", "Write report.html for the output folder of an 'hsm run' (docs/report.md) or of an 'hsm sweep' (docs/sweeps.md)");
    reportCmd->add_option("DIR", reportDir, "Output folder of hsm run, or of hsm sweep / sweep-merge")->required();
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

    hsm::cli::SweepOptions sweepOpt;
    auto* sweep = app.add_subcommand("sweep", "Run a parametric study: every variant of a sweep file's design (docs/sweeps.md)");
    sweep->add_option("SWEEP.xml", sweepOpt.sweepFile, "Sweep file (<sweep scenario=...>)")->required()->check(CLI::ExistingFile);
    sweep->add_option("-o,--output", sweepOpt.outDir, "Output folder: variant-NNNN/ per variant, summary.csv")->required();
    sweep->add_option("-j,--threads", sweepOpt.threads, "Variants run at once, each on its own thread")->capture_default_str();
    sweep->add_option("--shard", sweepOpt.shard, "K/N: run only the variants with index % N == K-1 (cluster array jobs)");
    sweep->add_option("--criteria-map", sweepOpt.criteriaMap, "Column map (JSON) for each variant's summary.json")
        ->check(CLI::ExistingFile);
    sweep->add_option("--print-interval", sweepOpt.printInterval, "As for hsm run")->check(kPositive);
    sweep->add_option("--rows", sweepOpt.rows, "As for hsm run")->check(CLI::IsMember({"exact", "interpolated"}));
    sweep->add_flag("--retry-failed", sweepOpt.retryFailed, "Run again the variants that failed (complete ones are skipped)");
    sweep->add_option("--variant-time-limit", sweepOpt.variantTimeLimit,
                      "SECONDS of wall clock for each variant's run; past it the variant fails, its rows kept as partial (default: none)")
        ->check(kPositive);
    sweep->add_flag("-q,--quiet", sweepOpt.quiet, "Print only failures");

    std::vector<std::string> mergeDirs;
    std::string mergeOut;
    bool mergeQuiet = false;
    auto* sweepMerge = app.add_subcommand("sweep-merge", "Join the summary.csv of a sweep's shards into one");
    sweepMerge->add_option("DIR", mergeDirs, "Output folders of hsm sweep --shard")->required();
    sweepMerge->add_option("-o,--output", mergeOut, "Folder for the merged summary.csv")->required();
    sweepMerge->add_flag("-q,--quiet", mergeQuiet, "Print nothing on success");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // prints the help, the version or the message
        return code == 0 ? kOk : kInputError;
    }
    try {
        if (*run) return hsm::cli::runFolder(simFile, outDir, runOpt, std::cout, std::cerr).exitCode;
        if (*settle) return settleCommand(settleFile, settleOut, settleQuiet);
        if (*check) return checkCommand(checkFiles);
        if (*info) return infoCommand(infoFile);
        if (*segment) return segmentCommand(segFile, segOpt);
        if (*rate) return rateCommand(rateOpt);
        if (*import) return hsm::cli::importCommand(importIn, importOut, importQuiet);
        if (*criteria) return hsm::cli::criteriaCommand(critResults, critMap, critOut, critQuiet);
        if (*reportCmd) {
            // A sweep's folder (hsm sweep, sweep-merge) has design.txt: its page is the sweep's tables.
            if (hsm::cli::isSweepFolder(reportDir)) return hsm::cli::sweepReportCommand(reportDir, reportOut, reportQuiet);
            return hsm::cli::reportCommand(reportDir, reportOut, reportTemplate, reportMaxPoints, reportQuiet);
        }
        if (*sweep) return hsm::cli::sweepCommand(sweepOpt);
        if (*sweepMerge) return hsm::cli::sweepMergeCommand(mergeDirs, mergeOut, mergeQuiet);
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
