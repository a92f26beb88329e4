#pragma once
/// @file CSV output: results.csv (time, then one column per channel) and
/// channels.csv (each channel's name, unit and description).

#include "hsm/output/Recorder.h"

#include <ostream>
#include <string>
#include <vector>

namespace hsm {

/// Writes the recorded rows. Numbers are printed with 12 significant digits in
/// the C locale, so the same run gives the same bytes.
void writeResultsCsv(std::ostream& out, const Recorder& rec, OutputUnits units);
/// The header line of results.csv, and row r: for writing rows as they are recorded.
void writeResultsHeader(std::ostream& out, const Recorder& rec);
void writeResultsRow(std::ostream& out, const Recorder& rec, int r, OutputUnits units);
/// The text of one results.csv row (time, then `row` converted from SI to `units`, newline) in
/// text[0 .. returned size); text grows as needed and can be reused from row to row.
/// quantities[i] is the quantity of row[i] (channelQuantities).
std::size_t formatResultsRow(std::vector<char>& text, double time, const std::vector<double>& row,
                             const std::vector<Quantity>& quantities, OutputUnits units);
/// The quantity of every channel, in channel order.
std::vector<Quantity> channelQuantities(const Recorder& rec);
void writeChannelsCsv(std::ostream& out, const Recorder& rec, OutputUnits units);
/// A CSV field, quoted if it holds a comma, quote or newline.
std::string csvField(const std::string& text);

}  // namespace hsm
