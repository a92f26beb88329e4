#include "CriteriaCommand.h"

#include <hsm/analysis/CsvTable.h>
#include <hsm/output/NumberFormat.h>
#include <hsm/output/Units.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

namespace fs = std::filesystem;

namespace hsm::cli {

namespace {

bool writeText(const fs::path& path, const std::string& text)
{
    std::ofstream out(path);
    out << text;
    out.close();
    if (!out) {
        std::cerr << "hsm: error: cannot write '" << path.string() << "'\n";
        std::error_code ec;
        fs::remove(path, ec);  // half a summary must not pass for one
        return false;
    }
    return true;
}

/// name -> unit from an hsm channels.csv ("name,unit,description", fields quoted if needed).
std::map<std::string, std::string> readChannelUnits(const fs::path& path)
{
    std::map<std::string, std::string> units;
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<std::string> f(1);
        bool quoted = false;
        for (size_t i = 0; i < line.size(); ++i) {
            const char c = line[i];
            if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') f.back() += '"', ++i;
            else if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) f.emplace_back();
            else f.back() += c;
        }
        if (f.size() >= 2) units[f[0]] = f[1];
    }
    return units;
}

/// An hsm results file written in English units has its channels.csv beside it: its
/// accelerations, forces and moments are converted to SI (unless the map scales them itself).
void scaleEnglishUnits(const std::string& results, CriteriaMap& map, std::vector<std::string>& notes)
{
    const fs::path channels = fs::path(results).parent_path() / "channels.csv";
    if (!fs::exists(channels)) return;
    const auto units = readChannelUnits(channels);
    for (const CriteriaMap::Criterion* c : {&map.hic, &map.nic, &map.nij, &map.dri})
        for (const auto& name : c->columns) {
            const auto u = units.find(name);
            if (u == units.end() || map.scale.count(name)) continue;
            for (Quantity q : {Quantity::Acceleration, Quantity::Force, Quantity::Moment})
                if (u->second == unitSymbol(q, OutputUnits::English) && u->second != unitSymbol(q, OutputUnits::SI)) {
                    const double f = 1 / convertFromSI(1.0, q, OutputUnits::English);
                    map.scale[name] = f;
                    notes.push_back(name + ": " + u->second + " (" + channels.filename().string() + "), times " +
                                    formatNumber(f, 12) + " to " + unitSymbol(q, OutputUnits::SI));
                }
        }
}

}  // namespace

std::optional<CriteriaMap> loadCriteriaMap(const std::string& path)
{
    if (path.empty()) return defaultCriteriaMap();
    try {
        return readCriteriaMap(path);
    } catch (const std::runtime_error& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return std::nullopt;
    }
}

int criteriaCommand(const std::string& results, const std::string& mapFile, std::string out, bool quiet)
{
    if (out.empty()) out = (fs::path(results).parent_path() / "summary.json").string();
    std::error_code ec;
    fs::remove(out, ec);  // a summary of other results must not pass for this one's
    auto map = loadCriteriaMap(mapFile);
    if (!map) return 1;
    std::vector<std::string> notes;
    scaleEnglishUnits(results, *map, notes);
    CriteriaSummary s;
    try {
        s = computeCriteriaSummary(readCsvTable(results), *map);
        s.notes = notes;
    } catch (const std::runtime_error& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return 1;
    }
    if (!writeText(out, criteriaSummaryJson(s))) return 4;
    if (!quiet) std::cout << "hsm: criteria of " << results << " written to " << out << "\n";
    return 0;
}

namespace {

CsvTable recordedTable(const std::string& resultsFile, const Recorder& rec)
{
    CsvTable t;
    t.path = resultsFile;
    t.names.push_back("time");
    t.columns.push_back(rec.times());
    for (const auto& c : rec.channels()) t.names.push_back(c.name);
    t.columns.resize(t.names.size());
    for (size_t i = 1; i < t.columns.size(); ++i) t.columns[i].reserve(rec.numRows());  // no regrowth: 5 MB for the HCSM
    for (int r = 0; r < rec.numRows(); ++r) {
        const auto& row = rec.row(r);
        for (size_t i = 0; i < row.size(); ++i) t.columns[i + 1].push_back(row[i]);
    }
    return t;
}

}  // namespace

bool checkRunCriteriaMap(const std::string& resultsFile, const Recorder& rec, const CriteriaMap& map)
{
    try {
        computeCriteriaSummary(recordedTable(resultsFile, rec), map);  // no rows yet: only the names are checked
    } catch (const std::runtime_error& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return false;
    }
    return true;
}

std::optional<CriteriaSummary> writeRunSummary(const std::string& outDir, const std::string& resultsFile,
                                               const Recorder& rec, const CriteriaMap& map, bool partial,
                                               const std::vector<LimitRecord>& limits)
{
    CriteriaSummary s;
    try {
        s = computeCriteriaSummary(recordedTable(resultsFile, rec), map);
    } catch (const std::runtime_error& e) {
        // A map file naming a channel this model does not record.
        std::cerr << "hsm: error: summary.json not written: " << e.what() << "\n";
        return std::nullopt;
    }
    s.partial = partial;
    s.limitsChecked = true;
    s.limits.assign(limits.begin(), limits.end());  // each record's LimitEvent part
    if (!writeText(fs::path(outDir) / "summary.json", criteriaSummaryJson(s))) return std::nullopt;
    return s;
}

}  // namespace hsm::cli
