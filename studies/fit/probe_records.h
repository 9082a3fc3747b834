#pragma once
// Simultaneous velocity records at probe points, as the importers bring them in: the CSV pair
// (PROBES.csv `probe,x_m,y_m,z_m`; SERIES.csv `t_s` then `u_<probe>,v_<probe>,w_<probe>`) or an
// OpenFOAM `probes` function object's output (studies/fit/openfoam_probes.h). Positions and
// velocities are in the ship frame S (x forward, y starboard, z down; velocities along the same axes),
// at the records' own scale (a wind-tunnel model's metres and seconds, or full-scale CFD).
#include <array>
#include <string>
#include <vector>

#include "engine/core/vec3.h"

namespace deckwake::fit {

struct ProbeRecords {
  std::string source;                    ///< for messages
  std::vector<long> probe;               ///< probe ids, in the probe file's order
  std::vector<Vec3d> position_S_m;       ///< [m] at the records' scale
  double time_step_s = 0;                ///< [s] uniform
  std::vector<std::array<std::vector<double>, 3>> velocity_mps;  ///< [probe][u, v, w in S][sample]
  std::size_t sample_count() const { return velocity_mps.empty() ? 0 : velocity_mps.front()[0].size(); }
};

/// @throws InputError naming the file and line: a probe id that is not a non-negative integer or is
///   repeated, a probe without its three series columns, a series column of no probe, non-uniform
///   sampling (studies/fit/measured_records.h), any malformed cell.
ProbeRecords ReadProbeCsv(const std::string& probes_path, const std::string& series_path);

/// Writes `records` as the CSV pair ReadProbeCsv reads (both files complete before either is put in
/// place; numbers with 9 significant digits, so a round trip loses nothing that matters).
void WriteProbeCsv(const ProbeRecords& records, const std::string& probes_path, const std::string& series_path);

}  // namespace deckwake::fit
