#include "hsm/analysis/CsvTable.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace hsm {

namespace {

std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

}  // namespace

int CsvTable::indexOf(const std::string& name) const
{
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<int>(i);
    return -1;
}

std::string CsvTable::namesList() const
{
    std::string out;
    for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
    return out;
}

CsvTable readCsvTable(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read the file");
    CsvTable t;
    t.path = path;
    std::string line;
    int lineNo = 0;
    bool haveHeader = false;
    while (std::getline(in, line)) {
        ++lineNo;
        const std::string s = trim(line);
        if (s.empty() || s[0] == '#') continue;
        std::vector<std::string> f = splitCsvRecord(s);
        for (auto& x : f) x = trim(x);
        if (!haveHeader) {
            t.names = f;
            t.columns.assign(f.size(), {});
            haveHeader = true;
            continue;
        }
        if (f.size() != t.names.size())
            throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": " + std::to_string(f.size()) +
                                     " fields, the header has " + std::to_string(t.names.size()));
        for (size_t c = 0; c < f.size(); ++c) {
            const char* b = f[c].c_str();
            char* e = nullptr;
            errno = 0;
            const double v = std::strtod(b, &e);
            if (f[c].empty() || *e != '\0' || errno == ERANGE)
                throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": column '" + t.names[c] + "': '" +
                                         f[c] + "' is not a number");
            t.columns[c].push_back(v);
        }
    }
    if (!haveHeader) throw std::runtime_error(path + ": no header line");
    if (t.columns.empty() || t.columns[0].empty()) throw std::runtime_error(path + ": no data rows");
    return t;
}

std::string joinCsvRecord(const std::vector<std::string>& fields)
{
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i) out += ',';
        const std::string& f = fields[i];
        if (f.find_first_of(",\"\r\n") == std::string::npos) {
            out += f;
            continue;
        }
        out += '"';
        for (char c : f) out += c == '"' ? std::string("\"\"") : std::string(1, c);
        out += '"';
    }
    return out;
}

std::vector<std::string> splitCsvRecord(const std::string& line)
{
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
            else if (c == '"') quoted = false;
            else out.back() += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    return out;
}

}  // namespace hsm
