#include "SweepCommand.h"

#include "RunFolder.h"

#include <hsm/hsm.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace hsm::cli {
namespace {

/// What design.txt says: the design's hash and its number of variants.
struct DesignStamp {
    std::string hash;
    int variants = 0;
};

std::string designText(const DesignStamp& d, const std::string& sweepFile)
{
    return "hsm sweep design " + d.hash + "\nvariants " + std::to_string(d.variants) + "\nsweep " + sweepFile + "\n";
}

/// design.txt of `dir`, or nothing if there is none; throws for a file that is not one.
std::optional<DesignStamp> readDesignStamp(const fs::path& dir)
{
    const fs::path p = dir / "design.txt";
    std::ifstream in(p);
    if (!in) return std::nullopt;
    std::string l1, l2;
    std::getline(in, l1);
    std::getline(in, l2);
    const std::string h = "hsm sweep design ", v = "variants ";
    DesignStamp d;
    if (l1.rfind(h, 0) != 0 || l2.rfind(v, 0) != 0)
        throw std::runtime_error(p.string() + ":1: not a design stamp (expected 'hsm sweep design HASH' and 'variants N')");
    d.hash = l1.substr(h.size());
    d.variants = std::atoi(l2.c_str() + v.size());
    return d;
}

std::string variantFolderName(int index, int total)
{
    int width = 4;
    for (int n = total - 1; n >= 10000; n /= 10) ++width;
    std::string digits = std::to_string(index);
    return "variant-" + std::string(digits.size() < static_cast<size_t>(width) ? width - digits.size() : 0, '0') + digits;
}

/// A variant's marker, row.csv: its status and result columns, written last (complete = present).
void writeMarker(const fs::path& folder, const SweepRow& r)
{
    std::vector<std::string> keys = {"status"}, values = {r.status};
    for (const auto& [k, v] : r.results) keys.push_back(k), values.push_back(v);
    const fs::path tmp = folder / "row.csv.tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << joinCsvRecord(keys) << '\n' << joinCsvRecord(values) << '\n';
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
    }
    fs::rename(tmp, folder / "row.csv");
}

std::optional<SweepRow> readMarker(const fs::path& folder)
{
    std::ifstream in(folder / "row.csv", std::ios::binary);
    if (!in) return std::nullopt;
    std::string h, v;
    if (!std::getline(in, h) || !std::getline(in, v)) return std::nullopt;
    const auto keys = splitCsvRecord(h), values = splitCsvRecord(v);
    if (keys.size() != values.size() || keys.empty() || keys[0] != "status") return std::nullopt;
    SweepRow r;
    r.status = values[0];
    for (size_t i = 1; i < keys.size(); ++i) r.results[keys[i]] = values[i];
    return r;
}

bool parseShard(const std::string& s, int& k, int& n)
{
    const auto slash = s.find('/');
    if (slash == std::string::npos) return false;
    try {
        size_t a = 0, b = 0;
        k = std::stoi(s.substr(0, slash), &a);
        n = std::stoi(s.substr(slash + 1), &b);
        return a == slash && b == s.size() - slash - 1 && n >= 1 && k >= 1 && k <= n;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

/// sensitivity.csv beside summary.csv (hsm/sweep/Sensitivity.h); false after saying why not.
bool writeSensitivity(const fs::path& dir, const SweepTable& table)
{
    std::ofstream f(dir / "sensitivity.csv", std::ios::binary);
    writeSensitivityCsv(f, sweepSensitivity(table));
    if (!f) std::cerr << "hsm: cannot write '" << (dir / "sensitivity.csv").string() << "'\n";
    return static_cast<bool>(f);
}

bool isSweepFolder(const std::string& dir) { return fs::exists(fs::path(dir) / "design.txt"); }

int sweepReportCommand(const std::string& dir, const std::string& out, bool quiet)
{
    const fs::path target = out.empty() ? fs::path(dir) / "report.html" : fs::path(out);
    std::error_code ec;
    fs::remove(target, ec);  // an earlier page must not pass for this one
    std::string html;
    try {
        const auto stamp = readDesignStamp(dir);
        if (!stamp) throw std::runtime_error("'" + dir + "' has no design.txt: not the output folder of hsm sweep");
        const SweepTable table = readSweepSummaryCsv((fs::path(dir) / "summary.csv").string());
        std::optional<std::vector<SensitivityEntry>> sensitivity;
        if (fs::exists(fs::path(dir) / "sensitivity.csv")) sensitivity = readSensitivityCsv((fs::path(dir) / "sensitivity.csv").string());
        // Links are relative to the page, to the variant folders that are beside it.
        std::vector<std::string> folders;
        const fs::path base = target.parent_path().empty() ? fs::path(".") : target.parent_path();
        for (const SweepRow& r : table.rows) {
            const fs::path f = fs::path(dir) / variantFolderName(r.index, stamp->variants);
            folders.push_back(fs::exists(f) ? fs::relative(f, base, ec).generic_string() : "");
        }
        html = sweepReportHtml("hsm sweep, design " + stamp->hash + " (" + fs::path(dir).filename().string() + ")", table,
                               sensitivity, folders);
    } catch (const std::exception& e) {
        std::cerr << "hsm: error: " << e.what() << "; no report written\n";
        return kInputError;
    }
    std::ofstream f(target, std::ios::binary);
    f << html;
    f.close();
    if (!f) {
        std::cerr << "hsm: error: cannot write '" << target.string() << "'\n";
        fs::remove(target, ec);
        return kIoError;
    }
    if (!quiet) std::cout << "hsm: sweep report written to " << target.string() << "\n";
    return kOk;
}

int sweepCommand(const SweepOptions& opt)
{
    SweepSpec spec;
    {
        Diagnostics d;
        spec = readSweepFile(opt.sweepFile, d);
        if (!d.items().empty()) std::cerr << d.format();
        if (d.hasErrors()) return kInputError;
    }
    int shardK = 1, shardN = 1;
    if (!opt.shard.empty() && !parseShard(opt.shard, shardK, shardN)) {
        std::cerr << "hsm: error: --shard '" << opt.shard << "' is not K/N with 1 <= K <= N\n";
        return kInputError;
    }
    if (opt.threads < 1) {
        std::cerr << "hsm: error: -j must be at least 1\n";
        return kInputError;
    }
    const std::vector<SweepVariant> variants = sweepVariants(spec);
    const DesignStamp stamp{sweepDesignHash(spec, variants), static_cast<int>(variants.size())};

    // Problems every variant would have stop the sweep before anything runs: the base scenario's
    // own errors, and parameters that name nothing in it (these are reported at the sweep file).
    {
        Diagnostics base;
        Scenario sc;
        if (!loadReporting(spec.scenario, sc, base, {}, std::cerr)) {
            std::cerr << "hsm: error: the base scenario '" << spec.scenario << "' has errors; no variant was run\n";
            return kInputError;
        }
        if (!sc.simulation.present) {
            std::cerr << spec.scenario << ":0: error: no <simulation> element: 'hsm sweep' needs one\n";
            return kInputError;
        }
        Diagnostics d;
        ReadOptions ro;
        ro.overrides = variantOverrides(spec, variants.front());
        readScenarioFile(spec.scenario, d, ro);
        bool fatal = false;
        for (const auto& item : d.items())
            if (item.severity == Severity::Error && item.loc.file == spec.file) {
                std::cerr << item.format() << "\n";
                fatal = true;
            }
        if (fatal) return kInputError;
    }

    const fs::path out = opt.outDir;
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) {
        std::cerr << "hsm: cannot create output folder '" << opt.outDir << "': " << ec.message() << "\n";
        return kIoError;
    }
    try {
        if (const auto old = readDesignStamp(out); old && old->hash != stamp.hash) {
            std::cerr << "hsm: error: '" << opt.outDir << "' holds the results of another design (design.txt: " << old->hash
                      << ", this sweep: " << stamp.hash << "); give a new output folder\n";
            return kInputError;
        }
    } catch (const std::exception& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return kInputError;
    }
    {
        std::ofstream d(out / "design.txt");
        d << designText(stamp, opt.sweepFile);
        if (!d) {
            std::cerr << "hsm: cannot write '" << (out / "design.txt").string() << "'\n";
            return kIoError;
        }
    }
    fs::remove(out / "summary.csv", ec);  // an old summary must not pass for this run's

    std::vector<int> mine, todo;
    for (const auto& v : variants)
        if (v.index % shardN == shardK - 1) mine.push_back(v.index);
    for (int i : mine) {
        const auto m = readMarker(out / variantFolderName(i, stamp.variants));
        if (!m || (opt.retryFailed && m->status != "ok")) todo.push_back(i);
    }
    const int threads = std::min<int>(opt.threads, std::max<size_t>(todo.size(), 1));
    if (!opt.quiet)
        std::cout << "hsm sweep: design " << stamp.hash << ", " << stamp.variants << " variant(s)"
                  << (opt.shard.empty() ? std::string() : ", shard " + opt.shard + ": " + std::to_string(mine.size())) << "; "
                  << mine.size() - todo.size() << " already complete, running " << todo.size() << " on " << threads
                  << " thread(s)\n";

    std::mutex printMutex;
    std::atomic<size_t> next{0};
    std::atomic<int> ioErrors{0};
    const auto worker = [&]() {
        for (size_t t; (t = next++) < todo.size();) {
            const SweepVariant& v = variants[todo[t]];
            const fs::path folder = out / variantFolderName(v.index, stamp.variants);
            fs::create_directories(folder);
            fs::remove(folder / "row.csv");
            RunOptions ro;
            ro.quiet = true;
            ro.progress = false;
            ro.criteriaMap = opt.criteriaMap;
            ro.printInterval = opt.printInterval;
            ro.rows = opt.rows;
            ro.read.overrides = variantOverrides(spec, v);
            ro.settleFirst = spec.settleEach;
            ro.wallTimeLimit = opt.variantTimeLimit;
            std::ostringstream console, err;
            const auto t0 = std::chrono::steady_clock::now();
            RunOutcome r;
            try {
                r = runFolder(spec.scenario, folder.string(), ro, console, err);
            } catch (const std::exception& e) {
                r.exitCode = kRunFailed;
                r.failure = std::string("internal error: ") + e.what();
            }
            SweepRow row;
            row.index = v.index;
            row.status = r.exitCode == kOk ? "ok" : "failed: " + (r.failure.empty() ? std::string("exit code ") + std::to_string(r.exitCode) : r.failure);
            if (r.summary) row.results = criteriaResultColumns(*r.summary);
            try {
                writeMarker(folder, row);
            } catch (const std::exception& e) {
                ++ioErrors;
                std::lock_guard<std::mutex> lock(printMutex);
                std::cerr << "hsm: error: " << e.what() << "\n";
                continue;
            }
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::lock_guard<std::mutex> lock(printMutex);
            if (!opt.quiet || r.exitCode != kOk)
                std::cout << "hsm sweep: ran " << folder.filename().string() << ": " << row.status << " (" << formatNumber(s, 3)
                          << " s)\n";
        }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();

    SweepTable table;
    for (const auto& p : spec.parameters) table.parameterColumns.push_back(p.column());
    int failed = 0;
    for (int i : mine) {
        SweepRow row;
        if (auto m = readMarker(out / variantFolderName(i, stamp.variants))) row = *m;
        else row.status = "failed: not run (no complete result)";
        row.index = i;
        row.values = variants[i].values;
        if (row.status != "ok") ++failed;
        table.rows.push_back(std::move(row));
    }
    {
        std::ofstream s(out / "summary.csv", std::ios::binary);
        writeSweepSummaryCsv(s, table);
        if (!s) {
            std::cerr << "hsm: cannot write '" << (out / "summary.csv").string() << "'\n";
            return kIoError;
        }
    }
    // A shard holds part of the design: its sensitivity comes with sweep-merge.
    fs::remove(out / "sensitivity.csv", ec);
    if (shardN == 1 && !writeSensitivity(out, table)) return kIoError;
    if (const int rc = sweepReportCommand(out.string(), "", true); rc != kOk) return rc;
    if (!opt.quiet || failed)
        std::cout << "hsm sweep: " << mine.size() - failed << " ok, " << failed << " failed; summary in "
                  << (out / "summary.csv").string() << "\n";
    if (ioErrors) return kIoError;
    return failed ? kRunFailed : kOk;
}

int sweepMergeCommand(const std::vector<std::string>& dirs, const std::string& outDir, bool quiet)
{
    std::optional<DesignStamp> design;
    std::string firstDir;
    SweepTable merged;
    std::map<int, std::string> seen;  // index -> folder
    try {
        for (const auto& dir : dirs) {
            const auto stamp = readDesignStamp(dir);
            if (!stamp) {
                std::cerr << "hsm: error: '" << dir << "' has no design.txt: not the output folder of hsm sweep\n";
                return kInputError;
            }
            if (!design) {
                design = stamp;
                firstDir = dir;
            } else if (stamp->hash != design->hash || stamp->variants != design->variants) {
                std::cerr << "hsm: error: '" << dir << "' is of another design (" << stamp->hash << ") than '" << firstDir << "' ("
                          << design->hash << ")\n";
                return kInputError;
            }
            const SweepTable t = readSweepSummaryCsv((fs::path(dir) / "summary.csv").string());
            if (merged.parameterColumns.empty()) merged.parameterColumns = t.parameterColumns;
            for (const auto& r : t.rows) {
                if (const auto it = seen.find(r.index); it != seen.end()) {
                    std::cerr << "hsm: error: variant " << r.index << " is in both '" << it->second << "' and '" << dir << "'\n";
                    return kInputError;
                }
                if (r.index >= design->variants) {
                    std::cerr << "hsm: error: '" << dir << "/summary.csv' has variant " << r.index << ", the design has "
                              << design->variants << "\n";
                    return kInputError;
                }
                seen[r.index] = dir;
                merged.rows.push_back(r);
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "hsm: error: " << e.what() << "\n";
        return kInputError;
    }
    std::string missing;
    int nMissing = 0;
    for (int i = 0; i < design->variants; ++i)
        if (!seen.count(i) && nMissing++ < 10) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    if (nMissing) {
        std::cerr << "hsm: error: " << nMissing << " variant(s) of the design are in none of the folders (" << missing
                  << (nMissing > 10 ? ", ..." : "") << "); run the missing shards first\n";
        return kInputError;
    }
    std::error_code ec;
    fs::create_directories(outDir, ec);
    std::ofstream s(fs::path(outDir) / "summary.csv", std::ios::binary);
    writeSweepSummaryCsv(s, merged);
    std::ofstream d(fs::path(outDir) / "design.txt");
    d << designText(*design, "(merged)");
    if (!writeSensitivity(outDir, merged)) return kIoError;
    s.close();
    d.close();
    if (!s || !d) {
        std::cerr << "hsm: cannot write in '" << outDir << "'\n";
        return kIoError;
    }
    if (const int rc = sweepReportCommand(outDir, "", true); rc != kOk) return rc;
    if (!quiet)
        std::cout << "hsm sweep-merge: " << merged.rows.size() << " variants from " << dirs.size() << " folder(s) in "
                  << (fs::path(outDir) / "summary.csv").string() << "\n";
    return kOk;
}

}  // namespace hsm::cli
