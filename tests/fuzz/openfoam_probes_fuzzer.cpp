// libFuzzer target (tests/fuzz/fuzz_support.h): an OpenFOAM probes output file
// (CASE/postProcessing/probes/0/U, `deckwake import openfoam`).
#include "engine/frames/data_axes.h"
#include "studies/fit/openfoam_probes.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string case_directory = fuzz::FolderInWorkspace("case");
  static const std::string file = fuzz::InWorkspace("case/postProcessing/probes/0/U");
  static const frames::DataAxes axes = frames::DataAxes::FromSpec({"+x_S", "+y_S", "+z_S"}, {0, 0, 0}, "--case-axes");
  fuzz::FuzzFile(file, data, size, "ReadOpenFoamProbes", [] { fit::ReadOpenFoamProbes(case_directory, "probes", axes); });
  return 0;
}
