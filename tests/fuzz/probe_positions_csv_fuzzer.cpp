// libFuzzer target (tests/fuzz/fuzz_support.h): the importer's probe file (PROBES.csv), with a
// valid series file of two probes.
#include "studies/fit/probe_records.h"
#include "tests/fuzz/fuzz_support.h"

using namespace deckwake;

namespace {
// Probes 0 and 1, 16 samples at 0.1 s.
std::string SeriesOfTwoProbes() {
  std::string s = "t_s,u_0,v_0,w_0,u_1,v_1,w_1\n";
  for (int k = 0; k < 16; ++k) s += std::to_string(k / 10.0) + ",10,0,-1,10.5,1,-1\n";
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string series = [] {
    const std::string path = fuzz::InWorkspace("series.csv");
    fuzz::WriteBytes(path, SeriesOfTwoProbes());
    return path;
  }();
  static const std::string probes = fuzz::InWorkspace("probes.csv");
  fuzz::FuzzFile(probes, data, size, "ReadProbeCsv", [] { fit::ReadProbeCsv(probes, series); });
  return 0;
}
