#include "studies/cfd/openfoam_case.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "engine/airwake/database_io.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/core/units.h"
#include "engine/io/new_folder.h"
#include "studies/cfd/openfoam_text.h"
#include "studies/synth/synthetic_frigate.h"

namespace deckwake::cfd {
namespace {

namespace fs = std::filesystem;

constexpr double kCharnockAlpha = 0.011;        // shared/data/airwake_facts.md (marine boundary layer)
constexpr double kGravity_mps2 = 9.80665;
constexpr double kAirKinematicViscosity_m2ps = 1.5e-5;  // air at 15 deg C
constexpr double kFastestAirRatio = 1.3;        // peak speed over the hangar roof / V, for the Courant number
constexpr double kRestartWriteInterval_s = 10;  // DDES fields kept for a resume at most every 10 s
constexpr long kRansWriteIterations = 100;      // RANS fields kept for a resume at most every 100 iterations

enum class SideRole { kInlet, kOutlet, kSlip };

// The six outer faces of the box, in the block mesh's patch order, and the ship.
struct Patch {
  const char* name;
  SideRole role;  // for the four vertical faces; the sea and the ship are walls, the top a slip plane
};

std::array<Patch, 4> VerticalFaces(double beta_rad) {
  // Air moves along d = (cos beta, sin beta, 0) in C; a face is an inlet where d points into the box.
  const double dx = std::cos(beta_rad), dy = std::sin(beta_rad);
  const auto role = [](double inward) { return inward > 1e-9 ? SideRole::kInlet : inward < -1e-9 ? SideRole::kOutlet : SideRole::kSlip; };
  return {{{"front", role(dx)}, {"back", role(-dx)}, {"port", role(dy)}, {"starboard", role(-dy)}}};
}

struct FieldContext {
  MarineBoundaryLayer abl;
  double speed_mps = 0, reference_height_m = 0, beta_rad = 0;
  std::array<Patch, 4> faces;
};

std::string FlowDirection(const FieldContext& c) { return FoamVector(std::cos(c.beta_rad), std::sin(c.beta_rad), 0.0); }
std::string FreeStream(const FieldContext& c) {
  return "uniform " + FoamVector(c.speed_mps * std::cos(c.beta_rad), c.speed_mps * std::sin(c.beta_rad), 0.0);
}

std::string AblEntries(const FieldContext& c) {
  return "        flowDir         " + FlowDirection(c) + ";\n        zDir            (0 0 1);\n        Uref            " +
         FoamNumber(c.speed_mps) + ";\n        Zref            " + FoamNumber(c.reference_height_m) + ";\n        z0              uniform " +
         FoamNumber(c.abl.z0_m) + ";\n        zGround         uniform 0;\n        kappa           " + FoamNumber(c.abl.kappa) +
         ";\n        Cmu             " + FoamNumber(c.abl.c_mu) + ";\n";
}

std::string Entry(const std::string& patch, const std::string& body) { return "    " + patch + "\n    {\n" + body + "    }\n"; }

// One field file (0/U, 0/p, ...) from the boundary condition of each role.
struct FieldBoundaries {
  std::string inlet, outlet, slip, top, sea, ship;
};

std::string FieldFile(const std::string& foam_class, const std::string& name, const std::string& dimensions, const std::string& internal,
                      const FieldContext& c, const FieldBoundaries& b) {
  std::string t = FoamHeader(foam_class, "0", name);
  t += "dimensions      " + dimensions + ";\n\ninternalField   " + internal + ";\n\nboundaryField\n{\n";
  for (const Patch& p : c.faces) t += Entry(p.name, p.role == SideRole::kInlet ? b.inlet : p.role == SideRole::kOutlet ? b.outlet : b.slip);
  t += Entry("sea", b.sea) + Entry("top", b.top) + Entry("ship", b.ship) + "}\n";
  return t;
}

std::string Type(const std::string& type, const std::string& more = "") { return "        type            " + type + ";\n" + more; }
std::string Value(const std::string& v) { return "        value           " + v + ";\n"; }

void WriteFields(const fs::path& case_dir, const FieldContext& c) {
  const std::string u_free = FreeStream(c);
  const std::string k_free = "uniform " + FoamNumber(c.abl.k_m2ps2());
  const std::string omega_free = "uniform " + FoamNumber(c.abl.omega_per_s(c.reference_height_m));
  const fs::path zero = case_dir / "0";
  fs::create_directories(zero);
  io::WriteTextFile(zero / "U", FieldFile("volVectorField", "U", "[0 1 -1 0 0 0 0]", u_free, c,
                                          {Type("atmBoundaryLayerInletVelocity", AblEntries(c) + Value(u_free)),
                                           Type("inletOutlet", "        inletValue      uniform (0 0 0);\n" + Value(u_free)), Type("slip"),
                                           Type("slip"), Type("noSlip"), Type("noSlip")}));
  io::WriteTextFile(zero / "p", FieldFile("volScalarField", "p", "[0 2 -2 0 0 0 0]", "uniform 0", c,
                                          {Type("zeroGradient"), Type("fixedValue", Value("uniform 0")), Type("slip"), Type("slip"),
                                           Type("zeroGradient"), Type("zeroGradient")}));
  io::WriteTextFile(zero / "k", FieldFile("volScalarField", "k", "[0 2 -2 0 0 0 0]", k_free, c,
                                          {Type("atmBoundaryLayerInletK", AblEntries(c) + Value(k_free)),
                                           Type("inletOutlet", "        inletValue      " + k_free + ";\n" + Value(k_free)), Type("slip"),
                                           Type("slip"), Type("kqRWallFunction", Value(k_free)), Type("kqRWallFunction", Value(k_free))}));
  io::WriteTextFile(zero / "omega",
                    FieldFile("volScalarField", "omega", "[0 0 -1 0 0 0 0]", omega_free, c,
                              {Type("timeVaryingMappedFixedValue", "        offset          0;\n        setAverage      off;\n"
                                                                   "        mapMethod       planarInterpolation;\n" + Value(omega_free)),
                               Type("inletOutlet", "        inletValue      " + omega_free + ";\n" + Value(omega_free)), Type("slip"),
                               Type("slip"), Type("omegaWallFunction", Value(omega_free)), Type("omegaWallFunction", Value(omega_free))}));
  io::WriteTextFile(zero / "nut", FieldFile("volScalarField", "nut", "[0 2 -1 0 0 0 0]", "uniform 0", c,
                                            {Type("calculated", Value("uniform 0")), Type("calculated", Value("uniform 0")),
                                             Type("calculated", Value("uniform 0")), Type("calculated", Value("uniform 0")),
                                             Type("nutkAtmRoughWallFunction", "        z0              uniform " + FoamNumber(c.abl.z0_m) + ";\n" +
                                                                                   Value("uniform 0")),
                                             Type("nutkWallFunction", Value("uniform 0"))}));
}

// omega on each inlet face from the boundary layer, as timeVaryingMappedFixedValue reads it: points on
// the face (its two vertical edges at heights from the sea to the top) and one value per point.
void WriteInletOmega(const fs::path& case_dir, const FieldContext& c, const std::array<double, 6>& domain) {
  std::vector<double> heights{0.0};
  for (double z = 0.05; z < domain[5]; z *= 1.25) heights.push_back(z);
  heights.push_back(domain[5]);
  for (const Patch& p : c.faces) {
    if (p.role != SideRole::kInlet) continue;
    const std::string name = p.name;
    std::array<std::array<double, 2>, 2> edges{};  // (x, y) of the face's two vertical edges
    if (name == "front") edges = {{{domain[0], domain[2]}, {domain[0], domain[3]}}};
    if (name == "back") edges = {{{domain[1], domain[2]}, {domain[1], domain[3]}}};
    if (name == "port") edges = {{{domain[0], domain[2]}, {domain[1], domain[2]}}};
    if (name == "starboard") edges = {{{domain[0], domain[3]}, {domain[1], domain[3]}}};
    const std::size_t n = 2 * heights.size();
    // A bare list (timeVaryingMappedFixedValue reads no FoamFile header here), after a comment line.
    std::string points = "// written by deckwake cfd case: points of the inlet " + name + " [m, frame C]\n" + std::to_string(n) + "\n(\n";
    std::string values = "// written by deckwake cfd case: omega [1/s] of the marine boundary layer at the points\n" + std::to_string(n) + "\n(\n";
    for (const auto& e : edges)
      for (double z : heights) {
        points += FoamVector(e[0], e[1], z) + "\n";
        values += FoamNumber(c.abl.omega_per_s(z)) + "\n";
      }
    const fs::path folder = case_dir / "constant" / "boundaryData" / name;
    fs::create_directories(folder / "0");
    io::WriteTextFile(folder / "points", points + ")\n");
    io::WriteTextFile(folder / "0" / "omega", values + ")\n");
  }
}

// The DDES length scale: OpenFOAM's maxDeltaxyz is deltaCoeff times the largest distance from a cell's
// centre to its faces' centres, half a hexahedron's width: deltaCoeff 2 makes it the largest cell
// width, the DDES's Delta_max.
void WriteConstant(const fs::path& case_dir, bool ddes) {
  const fs::path constant = case_dir / "constant";
  fs::create_directories(constant);
  io::WriteTextFile(constant / "transportProperties", FoamHeader("dictionary", "constant", "transportProperties") +
                                                          "transportModel  Newtonian;\n\nnu              " +
                                                          FoamNumber(kAirKinematicViscosity_m2ps) + ";\n");
  io::WriteTextFile(constant / "turbulenceProperties",
                    FoamHeader("dictionary", "constant", "turbulenceProperties") +
                        (ddes ? "simulationType  LES;\n\nLES\n{\n    LESModel        kOmegaSSTDDES;\n    turbulence      on;\n"
                                "    printCoeffs     on;\n    delta           maxDeltaxyz;\n    maxDeltaxyzCoeffs\n    {\n"
                                "        deltaCoeff      2;\n    }\n}\n"
                              : "simulationType  RAS;\n\nRAS\n{\n    RASModel        kOmegaSST;\n    turbulence      on;\n"
                                "    printCoeffs     on;\n}\n"));
}

std::string Schemes(bool ddes) {
  std::string t = FoamHeader("dictionary", "system", "fvSchemes");
  if (ddes) {
    // Second-order in time; LUST (75 % linear, 25 % linear-upwind) for momentum, the usual DES blend.
    t += "ddtSchemes\n{\n    default         backward;\n}\n\ngradSchemes\n{\n    default         Gauss linear;\n}\n\n"
         "divSchemes\n{\n    default         none;\n    div(phi,U)      Gauss LUST grad(U);\n"
         "    div(phi,k)      Gauss limitedLinear 1;\n    div(phi,omega)  Gauss limitedLinear 1;\n";
  } else {
    t += "ddtSchemes\n{\n    default         steadyState;\n}\n\ngradSchemes\n{\n    default         Gauss linear;\n"
         "    grad(U)         cellLimited Gauss linear 1;\n}\n\n"
         "divSchemes\n{\n    default         none;\n    div(phi,U)      bounded Gauss linearUpwind grad(U);\n"
         "    div(phi,k)      bounded Gauss upwind;\n    div(phi,omega)  bounded Gauss upwind;\n";
  }
  t += "    div((nuEff*dev2(T(grad(U))))) Gauss linear;\n}\n\nlaplacianSchemes\n{\n    default         Gauss linear corrected;\n}\n\n"
       "interpolationSchemes\n{\n    default         linear;\n}\n\nsnGradSchemes\n{\n    default         corrected;\n}\n\n"
       "wallDist\n{\n    method          meshWave;\n}\n";
  return t;
}

std::string Solution(bool ddes) {
  std::string t = FoamHeader("dictionary", "system", "fvSolution");
  if (ddes) {
    t += "solvers\n{\n    p\n    {\n        solver          GAMG;\n        smoother        GaussSeidel;\n        tolerance       1e-06;\n"
         "        relTol          0.05;\n    }\n    pFinal\n    {\n        solver          GAMG;\n        smoother        GaussSeidel;\n"
         "        tolerance       1e-06;\n        relTol          0;\n    }\n    \"(U|k|omega)\"\n    {\n        solver          smoothSolver;\n"
         "        smoother        symGaussSeidel;\n        tolerance       1e-07;\n        relTol          0.1;\n    }\n"
         "    \"(U|k|omega)Final\"\n    {\n        solver          smoothSolver;\n        smoother        symGaussSeidel;\n"
         "        tolerance       1e-07;\n        relTol          0;\n    }\n}\n\n"
         "PIMPLE\n{\n    nOuterCorrectors 1;\n    nCorrectors     2;\n    nNonOrthogonalCorrectors 0;\n}\n";
  } else {
    t += "solvers\n{\n    p\n    {\n        solver          GAMG;\n        smoother        GaussSeidel;\n        tolerance       1e-07;\n"
         "        relTol          0.1;\n    }\n    \"(U|k|omega)\"\n    {\n        solver          smoothSolver;\n"
         "        smoother        symGaussSeidel;\n        tolerance       1e-08;\n        relTol          0.1;\n    }\n}\n\n"
         "SIMPLE\n{\n    nNonOrthogonalCorrectors 0;\n    consistent      yes;\n    residualControl\n    {\n        p               1e-05;\n"
         "        U               1e-06;\n        \"(k|omega)\"     1e-06;\n    }\n}\n\n"
         "relaxationFactors\n{\n    equations\n    {\n        U               0.9;\n        \".*\"            0.7;\n    }\n}\n";
  }
  return t;
}

std::string Decomposition(int processes) {
  return FoamHeader("dictionary", "system", "decomposeParDict") + "numberOfSubdomains " + std::to_string(processes) +
         ";\n\nmethod          simple;\n\nsimpleCoeffs\n{\n    n               (" + std::to_string(processes) +
         " 1 1);\n    delta           0.001;\n}\n";
}

std::string ControlDict(const std::string& application, double end_time, double time_step, long write_interval_steps,
                        const std::string& functions) {
  return FoamHeader("dictionary", "system", "controlDict") + "application     " + application +
         ";\n\nstartFrom       latestTime;\n\nstartTime       0;\n\nstopAt          endTime;\n\nendTime         " + FoamNumber(end_time) +
         ";\n\ndeltaT          " + FoamNumber(time_step) + ";\n\nwriteControl    timeStep;\n\nwriteInterval   " +
         std::to_string(write_interval_steps) +
         ";\n\npurgeWrite      2;\n\nwriteFormat     ascii;\n\nwritePrecision  10;\n\nwriteCompression off;\n\ntimeFormat      general;\n\n"
         "timePrecision   10;\n\nrunTimeModifiable false;\n\nfunctions\n{\n" + functions + "}\n";
}

std::string ProbesFunction(const ShipShape& shape, const CaseRecord& r) {
  const long steps = std::lround(r.probe_interval_s / r.time_step_s);
  std::string t = "    probes\n    {\n        type            probes;\n        libs            (\"libsampling.so\");\n"
                  "        timeStart       " + FoamNumber(r.washout_s) + ";\n        writeControl    timeStep;\n        writeInterval   " +
                  std::to_string(steps) + ";\n        fixedLocations  true;\n        interpolationScheme cell;\n        fields          (U);\n"
                  "        probeLocations\n        (\n";
  // Probe order: x_S, then y_S, then height, as the database grid (C: x_C = -x_S, z_C = deck + height).
  for (double x : shape.probe_x_S_m)
    for (double y : shape.probe_y_S_m)
      for (double h : shape.probe_height_above_deck_m) {
        t += "            ";
        t += FoamVector(-x, y, shape.deck_height_m + h);
        t += '\n';
      }
  t += "        );\n    }\n";
  // Mean and variance fields over the probed window, for looking at the wake in a viewer.
  t += "    fieldAverage\n    {\n        type            fieldAverage;\n        libs            (\"libfieldFunctionObjects.so\");\n"
       "        timeStart       " + FoamNumber(r.washout_s) + ";\n        writeControl    writeTime;\n        fields\n        (\n"
       "            U\n            {\n                mean        on;\n                prime2Mean  on;\n                base        time;\n"
       "            }\n        );\n    }\n";
  return t;
}

// The ship description the importer uses when it is given none (docs/cfd_cases.md): the shape's
// geometry, the synthetic database's face transitions and validity rules, and the inflow's boundary
// layer: its log-law mean and no turbulence, since the inlet is steady.
airwake::ShipDatabase CaseShipDescription(const ShipShape& shape, const CaseRecord& r, const MarineBoundaryLayer& abl) {
  airwake::ShipDatabase d;
  d.name = shape.name + " (OpenFOAM CFD)";
  d.description = "Computed by deckwake cfd case / cfd run (OpenFOAM, RANS kOmegaSST then DDES kOmegaSSTDDES) from the ship shape " +
                  shape.name + ". The inflow is the steady marine boundary layer: the tables hold the ship's own turbulence and no "
                  "atmospheric turbulence, and boundary_layer.csv says so (zero intensities).";
  d.geometry = shape.DatabaseGeometry();
  d.reference_height_m = r.reference_height_m;
  synth::SetFlightDeckVolumeRules(d);
  // The synthetic database's heights and integral scales, nominal here: with no turbulence they scale
  // nothing. The mean profile is the inflow's log law.
  std::vector<airwake::BoundaryLayerRow> rows = synth::SyntheticFrigateModel().boundary_layer().rows();
  for (airwake::BoundaryLayerRow& row : rows) {
    row.speed_ratio = abl.speed_mps(row.height_m) / abl.speed_mps(r.reference_height_m);
    row.intensity = {0.0, 0.0, 0.0};
  }
  d.boundary_layer = airwake::BoundaryLayerProfile(std::move(rows));
  return d;
}

std::string MapFieldsDict() {
  return FoamHeader("dictionary", "system", "mapFieldsDict") + "patchMap        ();\n\ncuttingPatches  ();\n";
}

}  // namespace

double RoundUpToMultiple(double t, double step) { return std::ceil(t / step - 1e-9) * step; }

double MarineBoundaryLayer::k_m2ps2() const { return u_star_mps * u_star_mps / std::sqrt(c_mu); }
double MarineBoundaryLayer::omega_per_s(double z) const { return u_star_mps / (kappa * std::sqrt(c_mu) * (z + z0_m)); }
double MarineBoundaryLayer::speed_mps(double z) const { return u_star_mps / kappa * std::log((z + z0_m) / z0_m); }

MarineBoundaryLayer CharnockBoundaryLayer(double speed_mps, double reference_height_m) {
  MarineBoundaryLayer abl;
  abl.u_star_mps = 0.04 * speed_mps;
  for (int i = 0; i < 100; ++i) {  // fixed point; converges in a few steps for any sea wind
    abl.z0_m = kCharnockAlpha * abl.u_star_mps * abl.u_star_mps / kGravity_mps2;
    abl.u_star_mps = abl.kappa * speed_mps / std::log((reference_height_m + abl.z0_m) / abl.z0_m);
  }
  abl.z0_m = kCharnockAlpha * abl.u_star_mps * abl.u_star_mps / kGravity_mps2;
  return abl;
}

void CheckCaseSpec(const ShipShape& shape, const CaseSpec& s) {
  const auto range = [](const char* option, double v, double lo, double hi, bool lo_open, const char* rule) {
    if (!std::isfinite(v) || v > hi || (lo_open ? v <= lo : v < lo)) throw InputError(option, FormatNumber(v), rule);
  };
  range("--wind-kt", s.wind_kt, 0, 150, true, "must be in (0, 150] kt (docs/valid_ranges.md)");
  range("--beta-deg", s.beta_deg, -360, 360, false, "must be in [-360, 360] deg");
  const double H = shape.hangar().height_above_deck_m;
  if (s.mesh.fine_spacing_m != 0)
    range("--fine-spacing-m", s.mesh.fine_spacing_m, 0, H, true,
          ("must be in (0, " + FormatNumber(H) + "] m: at most the hangar height, or the hangar wake is not resolved at all").c_str());
  range("--growth", s.mesh.growth, 1, 2, true, "must be in (1, 2]: the ratio of neighbouring cells outside the refinement zone");
  range("--max-spacing-m", s.mesh.max_spacing_m, 0, 100, true, "must be in (0, 100] m");
  range("--processes", s.processes, 1, 256, false, "must be in [1, 256]");
  range("--rans-iterations", s.rans_iterations, 1, 100000, false, "must be in [1, 100000]");
  range("--courant", s.courant, 0, 10, true, "must be in (0, 10]");
  range("--probe-rate-hz", s.probe_rate_hz, 0, 1000, true, "must be in (0, 1000] Hz");
  range("--washout-flow-throughs", s.washout_flow_throughs, 0, 100, false, "must be in [0, 100]");
  range("--averaging-s", s.averaging_s, 0, 1e5, true, "must be in (0, 1e5] s");
}

CaseRecord PlanCase(const ShipShape& shape, const CaseSpec& s, const ShipBlockMesh& mesh, const MarineBoundaryLayer& abl) {
  CaseRecord r;
  r.wind_kt = s.wind_kt;
  r.beta_deg = s.beta_deg;
  r.free_stream_mps = units::KnotsToMps(s.wind_kt);
  r.model_scale = 1;
  r.reference_height_m = s.reference_height_m;
  r.case_origin_in_S_m = {0.0, 0.0, shape.deck_height_m};
  r.processes = s.processes;
  r.rans_iterations = s.rans_iterations;
  // Fixed time step: the Courant number at the fine cells and the fastest air, then shortened so
  // that a whole number of steps makes one probe interval.
  r.probe_interval_s = 1.0 / s.probe_rate_hz;
  const double dt_courant = s.courant * mesh.fine_spacing_m() / (kFastestAirRatio * r.free_stream_mps);
  const long steps_per_probe = std::max(1L, static_cast<long>(std::ceil(r.probe_interval_s / dt_courant - 1e-9)));
  r.time_step_s = r.probe_interval_s / static_cast<double>(steps_per_probe);
  // Wash-out in flow-through times: the air's path along the wind across the box.
  const std::array<double, 6> d = mesh.domain_m();
  const double beta = units::DegToRad(s.beta_deg);
  const double path_m = (d[1] - d[0]) * std::abs(std::cos(beta)) + (d[3] - d[2]) * std::abs(std::sin(beta));
  const double flow_through_s = path_m / r.free_stream_mps;
  // Whole probe intervals, so the probed window starts on a sample.
  r.washout_s = RoundUpToMultiple(s.washout_flow_throughs * flow_through_s, r.probe_interval_s) + 0.0;  // + 0.0: no "-0"
  // Fields are written for a resume every restart interval (at most 10 s, whole probe intervals), and
  // the end is one of those writes, so the run's last state is always on disk.
  const double averaging_s = RoundUpToMultiple(s.averaging_s, r.probe_interval_s);
  r.restart_interval_s = std::min(averaging_s, std::max(1.0, std::floor(kRestartWriteInterval_s / r.probe_interval_s)) * r.probe_interval_s);
  r.end_time_s = RoundUpToMultiple(r.washout_s + averaging_s, r.restart_interval_s);

  nlohmann::ordered_json& j = r.details;
  j["solver"] = {{"openfoam", "v1912 (Debian's openfoam package)"},
                 {"rans", "simpleFoam, kOmegaSST, SIMPLEC, linearUpwind momentum"},
                 {"ddes", "pimpleFoam, kOmegaSSTDDES (maxDeltaxyz, deltaCoeff 2: the largest cell width), backward in time, LUST momentum, fixed time step"}};
  j["time"] = {{"courant_at_fine_cells", s.courant},
               {"fastest_air_ratio", kFastestAirRatio},
               {"steps_per_probe", steps_per_probe},
               {"flow_through_s", flow_through_s},
               {"washout_flow_throughs", s.washout_flow_throughs},
               {"averaging_s", r.end_time_s - r.washout_s}};
  j["mesh"] = {{"generator", "blockMesh (multi-block lattice, ship blocks left out)"},
               {"cells", mesh.cell_count()},
               {"blocks", mesh.block_count()},
               {"fine_spacing_m", mesh.fine_spacing_m()},
               {"growth", s.mesh.growth},
               {"max_spacing_m", std::max(s.mesh.max_spacing_m, mesh.fine_spacing_m())},
               {"domain_C_m", mesh.domain_m()},
               {"refinement_zone_C_m", mesh.zone_m()}};
  j["inflow"] = {{"profile", "log law, Charnock roughness (alpha 0.011), steady: no atmospheric turbulence"},
                 {"u_star_mps", abl.u_star_mps},
                 {"z0_m", abl.z0_m},
                 {"kappa", abl.kappa},
                 {"c_mu", abl.c_mu},
                 {"k_m2ps2", abl.k_m2ps2()}};
  j["probe_grid_S"] = {{"x_S_m", shape.probe_x_S_m}, {"y_S_m", shape.probe_y_S_m}, {"height_above_deck_m", shape.probe_height_above_deck_m}};
  j["ship_shape"] = {{"file", s.shape_path}, {"name", shape.name}, {"source", shape.source}};
  j["command"] = s.command_line;
  return r;
}

CaseRecord WriteOpenFoamCase(const ShipShape& shape, const CaseSpec& spec, const std::string& out) {
  CheckCaseSpec(shape, spec);
  const ShipBlockMesh mesh(shape, spec.mesh);
  FieldContext c;
  c.abl = CharnockBoundaryLayer(units::KnotsToMps(spec.wind_kt), spec.reference_height_m);
  const CaseRecord record = PlanCase(shape, spec, mesh, c.abl);
  c.speed_mps = record.free_stream_mps;
  c.reference_height_m = spec.reference_height_m;
  c.beta_rad = units::DegToRad(spec.beta_deg);
  c.faces = VerticalFaces(c.beta_rad);
  // The last iteration must be written (mapFields takes the latest): the largest divisor up to 100.
  long rans_write = std::min<long>(spec.rans_iterations, kRansWriteIterations);
  while (spec.rans_iterations % rans_write != 0) --rans_write;
  const long ddes_write = std::lround(record.restart_interval_s / record.time_step_s);
  io::WriteNewFolder(out, [&](const fs::path& staging) {
    for (const char* stage : {"rans", "ddes"}) {
      const bool ddes = std::string(stage) == "ddes";
      const fs::path dir = staging / stage;
      fs::create_directories(dir / "system");
      if (!ddes) io::WriteTextFile(dir / "system" / "blockMeshDict", mesh.BlockMeshDict());
      io::WriteTextFile(dir / "system" / "controlDict",
                        ddes ? ControlDict("pimpleFoam", record.end_time_s, record.time_step_s, ddes_write, ProbesFunction(shape, record))
                             : ControlDict("simpleFoam", spec.rans_iterations, 1, rans_write, ""));
      io::WriteTextFile(dir / "system" / "fvSchemes", Schemes(ddes));
      io::WriteTextFile(dir / "system" / "fvSolution", Solution(ddes));
      io::WriteTextFile(dir / "system" / "decomposeParDict", Decomposition(spec.processes));
      if (ddes) io::WriteTextFile(dir / "system" / "mapFieldsDict", MapFieldsDict());
      WriteConstant(dir, ddes);
      WriteInletOmega(dir, c, mesh.domain_m());
      WriteFields(dir, c);
    }
    airwake::WriteShipDescription(CaseShipDescription(shape, record, c.abl), staging.string());
    io::WriteTextFile(staging / kCaseRecordFile, CaseRecordJson(record).dump(2) + "\n");
  });
  return record;
}

}  // namespace deckwake::cfd
