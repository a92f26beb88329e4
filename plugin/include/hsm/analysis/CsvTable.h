#pragma once
/// @file CsvTable: a numeric CSV file read whole into named columns (hsm results.csv, or a
/// reference curve file such as the NBDL channels).

#include <string>
#include <vector>

namespace hsm {

/// The columns of a CSV file whose first non-comment line names the columns and whose other
/// lines are numbers.
struct CsvTable {
    std::string path;
    std::vector<std::string> names;              ///< header fields, quotes removed
    std::vector<std::vector<double>> columns;    ///< columns[c][row]
    /// Index of the column called `name`, or -1.
    int indexOf(const std::string& name) const;
    /// "a, b, c": every column name, for error messages.
    std::string namesList() const;
};

/// Reads `path`: lines starting with '#' and blank lines are skipped, fields are separated by
/// ',' and may be quoted ("..."). Throws std::runtime_error
/// "path: cannot read the file", "path: no header line", "path:line: N fields, the header has M",
/// "path:line: column 'name': 'text' is not a number" or "path: no data rows".
CsvTable readCsvTable(const std::string& path);

/// One CSV record's fields, RFC 4180 quoting: a field may be quoted ("..."), with "" for a quote
/// inside. The line must not end in its line break.
std::vector<std::string> splitCsvRecord(const std::string& line);
/// The record text of `fields`: a field holding ',', '"' or a line break is quoted.
std::string joinCsvRecord(const std::vector<std::string>& fields);

}  // namespace hsm
