#pragma once
/// @file SweepReader: a sweep file (XML, root <sweep>, docs/sweeps.md) -> SweepSpec, every problem
/// reported with the file and line. The attributes are checked from the Schema's `sweep` and
/// `parameter` tables, like a scenario's.

#include "hsm/model/Diagnostics.h"
#include "hsm/sweep/SweepDesign.h"

#include <string>

namespace hsm {

/// Reads `path`; problems are appended to `diags`. Checks each parameter against the Schema (the
/// element and its attribute exist; a range or distribution only for a numeric attribute), the
/// value forms the design needs, and duplicates. Whether each parameter names an element of the
/// scenario is checked when the scenario is read with the overrides (XmlReader.h).
SweepSpec readSweepFile(const std::string& path, Diagnostics& diags);

/// Reads; throws InputError listing every error.
SweepSpec loadSweep(const std::string& path);

}  // namespace hsm
