#pragma once
// `deckwake cfd probes CASE --rate-hz R --out DIR`: a case's probe records at a lower sampling rate,
// as a folder the importer reads like the case itself (its record, ship description, the DDES log's
// set-up up to "Starting time loop": the solver's build, its models and their coefficients as read;
// and ddes/postProcessing/probes/<start>/U with every k-th sample).
// This is how a computed database ships with the records it came from (docs/cfd_cases.md): 792
// probes over 60 s at 8 Hz, the velocities kept to 7 significant digits (about 1e-6 of the wind;
// the import from the decimated records is what is shipped, so it reproduces byte for byte).
#include <string>

namespace deckwake::cfd {

/// @throws InputError: not a case, no probes, a rate that does not divide the case's own, `out` not new.
void DecimateCaseProbes(const std::string& case_directory, double rate_hz, const std::string& out);

}  // namespace deckwake::cfd
