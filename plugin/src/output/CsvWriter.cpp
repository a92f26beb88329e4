#include "hsm/output/CsvWriter.h"

#include "hsm/output/NumberFormat.h"

#include <cstring>
#include <vector>

namespace hsm {

std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string q = "\"";
    for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

void writeResultsHeader(std::ostream& out, const Recorder& rec)
{
    out << "time";
    for (const auto& c : rec.channels()) out << ',' << csvField(c.name);
    out << '\n';
}

std::vector<Quantity> channelQuantities(const Recorder& rec)
{
    std::vector<Quantity> q;
    q.reserve(rec.channels().size());
    for (const Channel& c : rec.channels()) q.push_back(c.quantity);
    return q;
}

std::size_t formatResultsRow(std::vector<char>& text, double time, const std::vector<double>& row,
                             const std::vector<Quantity>& quantities, OutputUnits units)
{
    // The row is composed in memory and written with one call: a stream write per
    // field (sentry, buffer checks) cost a third as much as the number formatting.
    const std::size_t need = (row.size() + 1) * (kMaxNumberChars + 1) + 1;
    if (text.size() < need) text.resize(need);
    char* p = text.data();
    char buf[kMaxNumberChars];
    const auto put = [&](double x) {
        const std::size_t n = formatNumberTo(buf, x, 12);
        std::memcpy(p, buf, n);
        p += n;
    };
    put(time);
    for (size_t i = 0; i < row.size(); ++i) {
        *p++ = ',';
        put(convertFromSI(row[i], quantities[i], units));
    }
    *p++ = '\n';
    return static_cast<std::size_t>(p - text.data());
}

void writeResultsRow(std::ostream& out, const Recorder& rec, int r, OutputUnits units)
{
    std::vector<char> text;
    const std::size_t n = formatResultsRow(text, rec.times().at(r), rec.row(r), channelQuantities(rec), units);
    out.write(text.data(), static_cast<std::streamsize>(n));
}

void writeResultsCsv(std::ostream& out, const Recorder& rec, OutputUnits units)
{
    writeResultsHeader(out, rec);
    const std::vector<Quantity> quantities = channelQuantities(rec);
    std::vector<char> text;
    for (int r = 0; r < rec.numRows(); ++r) {
        const std::size_t n = formatResultsRow(text, rec.times()[r], rec.row(r), quantities, units);
        out.write(text.data(), static_cast<std::streamsize>(n));
    }
}

void writeChannelsCsv(std::ostream& out, const Recorder& rec, OutputUnits units)
{
    out << "name,unit,description\n";
    out << "time," << unitSymbol(Quantity::Time, units) << ",simulation time\n";
    for (const auto& c : rec.channels())
        out << csvField(c.name) << ',' << csvField(unitSymbol(c.quantity, units)) << ',' << csvField(c.description)
            << '\n';
}

}  // namespace hsm
