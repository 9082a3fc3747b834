// libFuzzer target (tests/fuzz/fuzz_support.h): the importer's series file (SERIES.csv), with a
// valid probe file of two probes.
#include "studies/fit/probe_records.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string probes = [] {
    const std::string path = fuzz::InWorkspace("probes.csv");
    fuzz::WriteBytes(path, std::string("probe,x_m,y_m,z_m\n0,-1,0,-2\n1,-1,0.5,-2\n"));
    return path;
  }();
  static const std::string series = fuzz::InWorkspace("series.csv");
  fuzz::FuzzFile(series, data, size, "ReadProbeCsv", [] { fit::ReadProbeCsv(probes, series); });
  return 0;
}
