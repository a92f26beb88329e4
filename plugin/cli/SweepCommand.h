#pragma once
/// @file `hsm sweep` and `hsm sweep-merge` (docs/sweeps.md).

#include <string>
#include <vector>

namespace hsm::cli {

struct SweepOptions {
    std::string sweepFile;
    std::string outDir;
    int threads = 1;
    std::string shard;         ///< "K/N": only variants with index % N == K - 1 ("" = all)
    std::string criteriaMap;   ///< as `hsm run --criteria-map`
    double printInterval = 0;  ///< as `hsm run --print-interval`
    std::string rows;          ///< as `hsm run --rows`
    bool retryFailed = false;  ///< run again the variants whose folder says they failed
    double variantTimeLimit = 0;  ///< s of wall clock per variant's run (0: none); past it the variant fails, partial
    bool quiet = false;
};

/// Runs the design's variants (those of the shard) that have no complete folder, on `threads`
/// threads, each variant in OUT/variant-NNNN/; then writes OUT/summary.csv for the shard's
/// variants and OUT/design.txt. 0 if every variant is ok, 3 if some failed, 1 for bad input.
int sweepCommand(const SweepOptions& opt);

/// Whether `dir` is the output folder of hsm sweep or sweep-merge (it has design.txt).
bool isSweepFolder(const std::string& dir);

/// Writes the sweep folder's report (default DIR/report.html; hsm/sweep/SweepReport.h) from its
/// summary.csv and sensitivity.csv. 0; 1 for a folder whose files are missing or malformed; 4 if
/// the page cannot be written.
int sweepReportCommand(const std::string& dir, const std::string& out, bool quiet);

/// Joins the summary.csv of shard folders (same design, by design.txt's hash) into
/// OUT/summary.csv; every variant of the design must be in exactly one of them.
int sweepMergeCommand(const std::vector<std::string>& dirs, const std::string& outDir, bool quiet);

}  // namespace hsm::cli
