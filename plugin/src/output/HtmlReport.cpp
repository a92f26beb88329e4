#include "hsm/output/HtmlReport.h"

#include "hsm/analysis/CsvTable.h"
#include "hsm/output/Base64.h"
#include "hsm/output/SeriesDecimation.h"
#include "hsm/output/Units.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;
using Json = nlohmann::json;

#ifndef HSM_REPORT_TEMPLATE_BUILD_PATH
#define HSM_REPORT_TEMPLATE_BUILD_PATH ""
#endif

namespace hsm {

namespace {

static_assert(sizeof(float) == 4, "the report's f32 arrays are IEEE single precision");

bool littleEndian()
{
    const unsigned one = 1;
    return *reinterpret_cast<const unsigned char*>(&one) == 1;
}

/// {"dtype": "f32"|"f64", "b64": little-endian bytes}: a third of the text of decimal numbers,
/// and decoded by the page without parsing.
Json typedArray(const std::vector<double>& v, bool single)
{
    if (!littleEndian()) throw std::runtime_error("hsm report: big-endian machines are not supported");
    if (single) {
        std::vector<float> f(v.begin(), v.end());
        return {{"dtype", "f32"}, {"b64", base64Encode(f.data(), f.size() * sizeof(float))}};
    }
    return {{"dtype", "f64"}, {"b64", base64Encode(v.data(), v.size() * sizeof(double))}};
}

std::string readText(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p.string() + ": cannot read the file");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

Json readJson(const fs::path& p, const char* format)
{
    Json j;
    try {
        j = Json::parse(readText(p));
    } catch (const Json::parse_error& e) {
        throw std::runtime_error(p.string() + ": not valid JSON (" + e.what() + ")");
    }
    if (format && (!j.is_object() || j.value("format", "") != format))
        throw std::runtime_error(p.string() + ": not an hsm file of format '" + format + "'");
    return j;
}

struct ChannelInfo {
    std::string name, unit, description;
};

std::vector<ChannelInfo> readChannels(const fs::path& p)
{
    std::istringstream in(readText(p));
    std::string line;
    std::vector<ChannelInfo> out;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        const auto f = splitCsvRecord(line);
        if (lineNo == 1) {
            if (f.size() < 3 || f[0] != "name" || f[1] != "unit")
                throw std::runtime_error(p.string() + ":1: expected the header 'name,unit,description'");
            continue;
        }
        if (f.size() != 3)
            throw std::runtime_error(p.string() + ":" + std::to_string(lineNo) + ": " + std::to_string(f.size()) +
                                     " fields, the header has 3");
        out.push_back({f[0], f[1], f[2]});
    }
    return out;
}

/// The factor from SI to the unit the results were written in (1 for SI; English per Units.h).
double factorFromSI(const std::string& unit)
{
    for (int q = 0; q <= static_cast<int>(Quantity::Dimensionless); ++q)
        if (unit == unitSymbol(static_cast<Quantity>(q), OutputUnits::SI)) return 1;
    for (int q = 0; q <= static_cast<int>(Quantity::Dimensionless); ++q)
        if (unit == unitSymbol(static_cast<Quantity>(q), OutputUnits::English))
            return convertFromSI(1.0, static_cast<Quantity>(q), OutputUnits::English);
    return 1;
}

/// The element a channel belongs to: the longest known element name that prefixes it and a '.'.
std::string elementOf(const std::string& channel, const Json& kinds)
{
    std::string best;
    for (auto it = kinds.begin(); it != kinds.end(); ++it) {
        const std::string& e = it.key();
        if (e.size() > best.size() && channel.size() > e.size() && channel.compare(0, e.size(), e) == 0 &&
            channel[e.size()] == '.')
            best = e;
    }
    return best;
}

std::string isoNow()
{
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

Json sceneData(const Json& scene)
{
    Json out = scene;
    out.erase("format");
    out["time"] = typedArray(scene.at("time").get<std::vector<double>>(), false);
    const auto numbers = [](const Json& a) {
        std::vector<double> v;
        v.reserve(a.size());
        for (const Json& x : a) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
        return v;
    };
    Json poses = Json::object(), forces = Json::object();
    for (auto it = scene.at("poses").begin(); it != scene.at("poses").end(); ++it) poses[it.key()] = typedArray(numbers(*it), true);
    for (auto it = scene.at("forces").begin(); it != scene.at("forces").end(); ++it) forces[it.key()] = typedArray(numbers(*it), true);
    out["poses"] = poses;
    out["forces"] = forces;
    return out;
}

}  // namespace

std::string reportDataJson(const std::string& dirName, const ReportOptions& options)
{
    const fs::path dir(dirName);
    if (!fs::is_directory(dir)) throw std::runtime_error(dirName + ": no such folder");
    for (const char* f : {"run.json", "scene.json", "channels.csv"})
        if (!fs::exists(dir / f))
            throw std::runtime_error((dir / f).string() + ": missing; '" + dirName +
                                     "' is not the output folder of an 'hsm run' (or one made before reports existed: run it again)");
    const Json run = readJson(dir / "run.json", "hsm-run/1");
    const Json scene = readJson(dir / "scene.json", "hsm-scene/1");
    fs::path results = dir / "results.csv";
    if (!fs::exists(results)) results = dir / "results.partial.csv";
    if (!fs::exists(results))
        throw std::runtime_error((dir / "results.csv").string() + ": missing (and no results.partial.csv either)");
    const bool partialFile = results.filename() == "results.partial.csv";
    const CsvTable table = readCsvTable(results.string());
    const std::vector<ChannelInfo> channels = readChannels(dir / "channels.csv");
    if (channels.size() != table.names.size())
        throw std::runtime_error((dir / "channels.csv").string() + ": lists " + std::to_string(channels.size()) +
                                 " channels, " + results.string() + " has " + std::to_string(table.names.size()) + " columns");
    for (size_t c = 0; c < channels.size(); ++c)
        if (channels[c].name != table.names[c])
            throw std::runtime_error((dir / "channels.csv").string() + ": channel " + std::to_string(c + 1) + " is '" +
                                     channels[c].name + "', column " + std::to_string(c + 1) + " of " + results.string() +
                                     " is '" + table.names[c] + "'");
    if (table.names.empty() || table.names[0] != "time")
        throw std::runtime_error(results.string() + ": its first column is not 'time'");

    Json d;
    d["format"] = "hsm-report/1";
    d["title"] = run.value("title", "");
    d["generated"] = isoNow();
    d["hsm_version"] = run.value("hsm_version", "");
    Json status = run.at("status");
    if (partialFile && status.value("completed", false)) status["completed"] = false;  // the tables say otherwise
    d["status"] = status;
    d["scene"] = sceneData(scene);

    const Json& kinds = run.at("element_kinds");
    Json chans = Json::array();
    std::vector<std::vector<double>> values;
    for (size_t c = 1; c < channels.size(); ++c) {
        const std::string element = elementOf(channels[c].name, kinds);
        chans.push_back({{"name", channels[c].name},
                         {"unit", channels[c].unit},
                         {"description", channels[c].description},
                         {"kind", element.empty() ? "other" : kinds.at(element).get<std::string>()},
                         {"element", element}});
        values.push_back(table.columns[c]);
    }
    const DecimatedSeries shown = decimateMinMax(table.columns[0], values, options.maxPlotPoints);
    d["channels"] = chans;
    Json series;
    series["time"] = typedArray(shown.time, false);
    series["values"] = Json::array();
    for (const auto& v : shown.values) series["values"].push_back(typedArray(v, true));
    series["rows"] = shown.time.size();
    series["source_rows"] = table.columns[0].size();
    series["decimated"] = shown.decimated;
    d["series"] = series;

    d["corridors"] = Json::array();
    for (const Json& c : run.at("corridors")) {
        const std::string ch = c.at("channel");
        const int col = table.indexOf(ch);
        if (col < 0) continue;  // recorded by every run that has it; absent only in a hand-made folder
        const double k = factorFromSI(channels[col].unit);
        const double base = c.value("baseline", "zero") == "start" ? table.columns[col].front() : 0.0;
        const auto band = [&](const char* key) {
            std::vector<double> v = c.at(key).get<std::vector<double>>();
            for (double& x : v) x = base + k * x;
            return v;
        };
        Json j = {{"channel", ch},
                  {"label", c.value("label", "")},
                  {"source", c.value("source", "")},
                  {"time", typedArray(c.at("time").get<std::vector<double>>(), false)},
                  {"lower", typedArray(band("lower"), true)},
                  {"upper", typedArray(band("upper"), true)}};
        if (!c.at("mean").empty()) j["mean"] = typedArray(band("mean"), true);
        d["corridors"].push_back(j);
    }
    d["criteria"] = fs::exists(dir / "summary.json") ? readJson(dir / "summary.json", nullptr) : Json(nullptr);
    d["texts"] = Json::array();
    for (const Json& in : run.at("inputs")) {
        const std::string role = d["texts"].empty() ? "Scenario" : "Included";
        d["texts"].push_back({{"title", role + ": " + in.value("path", "")},
                              {"text", in.at("text").is_null() ? "(the file could not be read when the run was made)"
                                                               : in.at("text").get<std::string>()}});
    }
    if (fs::exists(dir / "log.txt")) d["texts"].push_back({{"title", "log.txt"}, {"text", readText(dir / "log.txt")}});
    return d.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string fillReportTemplate(const std::string& html, const std::string& data)
{
    static const std::string placeholder = "__HSM_REPORT_DATA_JSON__";
    const size_t at = html.find(placeholder);
    if (at == std::string::npos || html.find(placeholder, at + 1) != std::string::npos)
        throw std::runtime_error("the report template must hold the placeholder " + placeholder + " exactly once");
    std::string safe;
    safe.reserve(data.size() + data.size() / 50);
    for (char c : data) {
        if (c == '<') safe += "\\u003c";
        else safe += c;
    }
    return html.substr(0, at) + safe + html.substr(at + placeholder.size());
}

std::vector<std::string> reportTemplateCandidates(const std::string& executablePath)
{
    std::vector<std::string> out;
    if (const char* env = std::getenv("HSM_REPORT_TEMPLATE"); env && *env) out.push_back(env);
    if (!executablePath.empty())
        out.push_back((fs::path(executablePath).parent_path().parent_path() / "share" / "hsm" / "report-template.html").string());
    if (*HSM_REPORT_TEMPLATE_BUILD_PATH) out.push_back(HSM_REPORT_TEMPLATE_BUILD_PATH);
    return out;
}

void writeHtmlReport(const std::string& dir, const std::string& templatePath, const std::string& outPath,
                     const ReportOptions& options)
{
    const std::string html = fillReportTemplate(readText(templatePath), reportDataJson(dir, options));
    const fs::path out = outPath.empty() ? fs::path(dir) / "report.html" : fs::path(outPath);
    std::ofstream f(out, std::ios::binary);
    f << html;
    f.close();
    if (!f) throw std::runtime_error(out.string() + ": cannot write the file");
}

}  // namespace hsm
