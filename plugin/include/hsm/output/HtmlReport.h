#pragma once
/// @file HtmlReport: `report.html`, one self-contained page (3D animation, plots, criteria,
/// inputs and log) made from a run folder and the page template built from `report/`
/// (docs/report.md). The template holds the viewer's code and libraries; this fills in the data.

#include <string>
#include <vector>

namespace hsm {

struct ReportOptions {
    int maxPlotPoints = 4000;  ///< more rows than this are min-max decimated (SeriesDecimation.h)
};

/// The report's data, the "hsm-report/1" JSON of docs/report.md, from run folder `dir`: its
/// results.csv (or results.partial.csv), channels.csv, scene.json and run.json, and summary.json
/// and log.txt where present. Throws std::runtime_error naming the file and what is wrong.
std::string reportDataJson(const std::string& dir, const ReportOptions& options = ReportOptions());

/// `templateHtml` with its placeholder `__HSM_REPORT_DATA_JSON__` replaced by `dataJson`, every
/// '<' of which becomes \u003c so that no text in the data can end the script element holding it.
/// Throws std::runtime_error if the template has not exactly one placeholder.
std::string fillReportTemplate(const std::string& templateHtml, const std::string& dataJson);

/// Where the template is looked for, in order: $HSM_REPORT_TEMPLATE; `share/hsm/report-template.html`
/// beside the executable's folder (an installed hsm); the build tree's (compiled in).
std::vector<std::string> reportTemplateCandidates(const std::string& executablePath);

/// Reads run folder `dir`, writes `outPath` (default dir/report.html). Throws std::runtime_error.
void writeHtmlReport(const std::string& dir, const std::string& templatePath, const std::string& outPath,
                     const ReportOptions& options = ReportOptions());

}  // namespace hsm
