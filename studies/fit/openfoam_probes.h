#pragma once
// OpenFOAM's `probes` function object output as probe records (studies/fit/probe_records.h): the
// vector field `U` in `CASE/postProcessing/<function>/<start time>/U`, one folder per (re)start of the
// solver. Each file starts with one `# Probe <i> (<x> <y> <z>)` line per probe (`# Not Found` after it
// for a probe outside the mesh), then `#` header lines, then rows `<time> (<ux> <uy> <uz>) ...`.
// The folders are read in the numeric order of their names and stitched in time: a row at or before
// the last time already read (a restart re-writing an overlap) is skipped. Every folder must list the
// same probes; sampling must be uniform over the stitched record (the first offending time is named
// with its file and line).
//
// The case's axes map to S by a signed permutation and an origin (engine/frames/data_axes.h), as a
// database's data axes do: `--case-axes +x_S,+y_S,+z_S` (the default) when the case is built in S.
#include <string>

#include "engine/frames/data_axes.h"
#include "studies/fit/probe_records.h"

namespace deckwake::fit {

/// @throws InputError naming the folder, file and line.
ProbeRecords ReadOpenFoamProbes(const std::string& case_directory, const std::string& function_name,
                                const frames::DataAxes& case_axes);

}  // namespace deckwake::fit
