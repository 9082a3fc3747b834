#pragma once
// `deckwake cfd case`: a complete OpenFOAM (v1912, Debian's `openfoam`) case of a ship shape in a
// relative wind, written from nothing but the shape file and the options, so the same inputs give
// the same case byte for byte (docs/cfd_cases.md):
//
//   CASE/deckwake_case.json   the case record (studies/cfd/case_record.h)
//   CASE/rans/                steady kOmegaSST (simpleFoam) from a uniform start: the mesh is built here
//   CASE/ddes/                kOmegaSSTDDES (pimpleFoam) at a fixed time step from the mapped RANS
//                             solution; its `probes` function object samples U on the probe grid
//
// Inflow: the marine atmospheric boundary layer (log law with Charnock's roughness, OpenFOAM's
// atmBoundaryLayerInletVelocity and atmBoundaryLayerInletK; omega = epsilon / (C_mu k) from the
// same profile, mapped onto the inlet faces). An oblique wind turns the inflow, not the ship: each
// side of the box is an inlet, an outlet or a slip plane by the sign of the wind across it. The
// inflow is steady: the wake's turbulence is the ship's own (the database says so, docs/cfd_cases.md).
#include <string>

#include "studies/cfd/block_mesh.h"
#include "studies/cfd/case_record.h"
#include "studies/cfd/ship_shape.h"

namespace deckwake::cfd {

struct CaseSpec {
  double wind_kt = 0;           ///< [kt] V, full scale, at the reference height
  double beta_deg = 0;          ///< [deg] relative-wind sideslip, positive from port
  double reference_height_m = 10;
  MeshOptions mesh;
  int processes = 2;            ///< solver ranks
  int rans_iterations = 300;
  double courant = 1.5;         ///< DDES time step from the fine cells at 1.3 V (the fastest air over the ship)
  double probe_rate_hz = 16;    ///< probes sampled at this rate (the time step divides its interval)
  double washout_flow_throughs = 3;  ///< DDES time before the probes start, in domain flow-through times
  double averaging_s = 60;      ///< [s] probed DDES time after the wash-out
  std::string shape_path;       ///< recorded
  std::string command_line;     ///< recorded
};

/// The marine surface layer of the inflow: U(z) = u* / kappa ln((z + z0) / z0), Charnock's z0 =
/// alpha u*^2 / g (alpha = 0.011, shared/data/airwake_facts.md), k = u*^2 / sqrt(C_mu), epsilon =
/// u*^3 / (kappa (z + z0)) (Richards and Hoxey's profiles, which OpenFOAM's atmBoundaryLayer uses).
struct MarineBoundaryLayer {
  double u_star_mps = 0, z0_m = 0;
  double kappa = 0.41, c_mu = 0.09;
  double k_m2ps2() const;
  double omega_per_s(double height_m) const;  ///< epsilon / (C_mu k)
  double speed_mps(double height_m) const;
};
/// @param speed_mps  U at `reference_height_m`
MarineBoundaryLayer CharnockBoundaryLayer(double speed_mps, double reference_height_m);

/// The smallest multiple of `step` at or above `t` (1e-9 of a step of rounding forgiven).
double RoundUpToMultiple(double t, double step);

/// Checks the options against docs/valid_ranges.md. @throws InputError naming the option.
void CheckCaseSpec(const ShipShape& shape, const CaseSpec& spec);

/// The record the case will carry (also what `cfd case` prints); `abl` is the case's inflow boundary
/// layer, CharnockBoundaryLayer at V and the reference height.
CaseRecord PlanCase(const ShipShape& shape, const CaseSpec& spec, const ShipBlockMesh& mesh, const MarineBoundaryLayer& abl);

/// Writes the case as a new folder `out` (whole or not at all). @throws InputError.
CaseRecord WriteOpenFoamCase(const ShipShape& shape, const CaseSpec& spec, const std::string& out);

}  // namespace deckwake::cfd
