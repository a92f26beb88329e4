#pragma once
/// @file RunDescription: `run.json`, what a run folder needs besides its tables to be shown
/// later (hsm report): the run's status, the input files' texts, what each element is, and
/// the corridors to draw (docs/report.md#run-folder).

#include "hsm/model/Spec.h"

#include <iosfwd>
#include <string>

namespace hsm {

struct RunStatus {
    bool completed = false;  ///< false: the tables hold the rows up to endTime only (partial)
    double endTime = 0;      ///< s, time of the last row
    std::string failure;     ///< why the run stopped early
};

/// Writes run.json: {"format": "hsm-run/1", "title", "hsm_version", "scenario", "status":
/// {completed, end_time, failure}, "element_kinds": {name: kind}, "inputs": [{path, text}],
/// "corridors": [{channel, label, source, file, baseline, time, lower, upper, mean}]}.
/// The inputs are every file the scenario read (Scenario::files), as they are on disk now;
/// one that cannot be read is listed with "text": null.
void writeRunDescription(std::ostream& out, const Scenario& scenario, const RunStatus& status,
                         const std::string& hsmVersion);

}  // namespace hsm
