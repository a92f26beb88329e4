#include "ReportCommand.h"

#include <hsm/output/HtmlReport.h>

#include <filesystem>
#include <iostream>
#include <system_error>

namespace fs = std::filesystem;

namespace hsm::cli {

std::string findReportTemplate(const std::string& given)
{
    if (!given.empty()) {
        if (fs::exists(given)) return given;
        std::cerr << "hsm: error: the report template '" << given << "' does not exist\n";
        return "";
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const auto candidates = hsm::reportTemplateCandidates(ec ? "" : exe.string());
    for (const std::string& c : candidates)
        if (fs::exists(c)) return c;
    std::cerr << "hsm: error: no report page template found; looked for:";
    for (const std::string& c : candidates) std::cerr << " '" << c << "'";
    std::cerr << ". It is bundled from report/ when the build finds Node.js and report/node_modules: run `bash setup.sh` "
                 "(or set HSM_REPORT_TEMPLATE, or pass --template)\n";
    return "";
}

int reportCommand(const std::string& dir, const std::string& out, const std::string& templ, int maxPoints, bool quiet)
{
    const fs::path target = out.empty() ? fs::path(dir) / "report.html" : fs::path(out);
    std::error_code ec;
    fs::remove(target, ec);  // a report of an earlier run must not pass for this one
    if (maxPoints < 2) {
        std::cerr << "hsm: error: --max-points must be at least 2\n";
        return 1;
    }
    const std::string t = findReportTemplate(templ);
    if (t.empty()) return 1;
    hsm::ReportOptions opt;
    opt.maxPlotPoints = maxPoints;
    try {
        hsm::writeHtmlReport(dir, t, target.string(), opt);
    } catch (const std::exception& e) {
        std::cerr << "hsm: error: " << e.what() << "; no report written\n";
        fs::remove(target, ec);
        return std::string(e.what()).find("cannot write") != std::string::npos ? 4 : 1;
    }
    if (!quiet) std::cout << "hsm: report written to " << target.string() << "\n";
    return 0;
}

}  // namespace hsm::cli
