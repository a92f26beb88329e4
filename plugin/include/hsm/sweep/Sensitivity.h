#pragma once
/// @file Sensitivity: how much each output of a sweep moves with each parameter
/// (docs/sweeps.md#sensitivity), from the rows of its summary.csv.
///
/// Theory. Only rows with status "ok" and numeric values count; an output column that is empty
/// or not a number in any of them is left out.
///
/// One-at-a-time tables (row 0 the base point, every other row differing from it in exactly one
/// parameter, at least two parameters): for parameter j, the least-squares slope b_j of y over the
/// base row and the rows that move j, normalised by the base point,
///     S_j = b_j x_j0 / y_0        (per cent change of y per per cent change of x_j),
/// not computed where x_j0 = 0 or y_0 = 0.
///
/// Any other table (full factorial, Latin hypercube): the standardised regression coefficients
/// of the linear least-squares fit y = a + sum_j b_j x_j over all rows,
///     SRC_j = b_j sd(x_j) / sd(y),
/// with the fit's R^2 (how much of y's variance the linear model explains: small R^2 means the
/// SRCs do not tell the story). Needs more rows than parameters + 1, and y and every x_j varying.

#include "hsm/sweep/SweepSummary.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace hsm {

struct SensitivityEntry {
    std::string output, parameter;
    std::string method;             ///< "normalised slope" or "SRC"
    std::optional<double> value;    ///< nothing: not computable (a zero base value, no variation)
    std::optional<double> r2;       ///< the fit's R^2 (SRC only)
    int rows = 0;                   ///< rows the value is computed from
};

std::vector<SensitivityEntry> sweepSensitivity(const SweepTable& table);

/// sensitivity.csv: output,parameter,method,value,r2,rows (empty fields where not computed).
void writeSensitivityCsv(std::ostream& out, const std::vector<SensitivityEntry>& entries);

}  // namespace hsm
