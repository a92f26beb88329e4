#pragma once
/// @file RunFolder: what one `hsm run` does, as a function: read the scenario (with any attribute
/// overrides), simulate, and write the run folder: log.txt, channels.csv, results.csv (or
/// results.partial.csv), scene.json, run.json, summary.json (and report.html if asked).
/// `hsm run` calls it with the terminal's streams; `hsm sweep` once per variant, on its threads,
/// with streams of its own. It holds no state between calls: each call builds its own Simulation.

#include <hsm/analysis/CriteriaSummary.h>
#include <hsm/model/Diagnostics.h>
#include <hsm/model/Spec.h>
#include <hsm/model/XmlReader.h>

#include <iosfwd>
#include <optional>
#include <string>

namespace hsm::cli {

/// The exit codes of hsm's commands.
enum RunExit { kOk = 0, kInputError = 1, kRunFailed = 3, kIoError = 4 };

struct RunOptions {
    std::string initialState;  ///< overrides <simulation initial_state>
    double printInterval = 0;  ///< s; > 0 overrides <simulation print_interval>
    std::string rows;          ///< "exact" or "interpolated": overrides <simulation rows>; "": the scenario's
    std::string traceFile;     ///< step-by-step print of the first and last bodies
    std::string criteriaMap;   ///< column map for summary.json (default: our channel names)
    int animationFrames = 500; ///< at most this many rows sampled into scene.json
    bool report = false;       ///< write report.html at the end
    std::string reportTemplate;
    bool visualize = false;    ///< show the run in Simbody's Visualizer
    double slowMotion = 10;    ///< wall s per simulated s in the Visualizer
    bool quiet = false;
    bool progress = true;      ///< a progress line on a terminal
    ReadOptions read;          ///< attribute overrides (a sweep's variant)
    bool settleFirst = false;  ///< settle the model first (<settle>), not from initial_state; writes settled-state.xml
    double wallTimeLimit = 0;  ///< s of wall clock for the run (Simulation::setWallTimeLimit); 0: none
};

struct RunOutcome {
    int exitCode = kOk;
    std::string failure;                     ///< why it failed, one line ("" when kOk)
    std::optional<CriteriaSummary> summary;  ///< what summary.json holds, once written
};

/// Reads and validates `path` (an HSM-PC input.txt through the legacy reader, which takes no
/// overrides); prints every diagnostic to `err`. False if there are errors.
bool loadReporting(const std::string& path, Scenario& sc, Diagnostics& d, const ReadOptions& read, std::ostream& err);

/// One run into `outDir` (default: <SIM>-out); messages to `console` and `err`.
RunOutcome runFolder(const std::string& simFile, std::string outDir, const RunOptions& opt, std::ostream& console,
                     std::ostream& err);

}  // namespace hsm::cli
