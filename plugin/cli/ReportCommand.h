#pragma once
/// @file The `hsm report` command, and the report `hsm run --report` writes (docs/report.md).

#include <string>

namespace hsm::cli {

/// The page template to use: `given` if not empty, else the first of
/// hsm::reportTemplateCandidates() that exists. Returns "" after printing
/// "hsm: error: ..." (what was looked for, and how to build it) if there is none.
std::string findReportTemplate(const std::string& given);

/// Writes the report of run folder `dir` to `out` (default dir/report.html) with `templ`
/// (see findReportTemplate). 0, 1 for a folder that is not a usable run folder or a bad
/// template, 4 if the file cannot be written; prints "hsm: error: <file>: <what>".
int reportCommand(const std::string& dir, const std::string& out, const std::string& templ, int maxPoints, bool quiet);

}  // namespace hsm::cli
