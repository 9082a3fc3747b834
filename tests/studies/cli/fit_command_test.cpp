// `deckwake fit psd|strouhal` end to end: the real binary on real files.
//
// Records of known spectrum come from a spectral filter (engine/turbulence/spectral_filter.h, exact in
// distribution). Bounds: a fitted log-PSD over N points with k parameters has an rms error against the
// truth of about sigma sqrt(k / N), sigma = sqrt(psi'(nu / 2)) per point; neighbouring Hann bins are
// correlated (variance factor 35/18), and each bound is three times the result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/io/csv_table.h"
#include "engine/turbulence/spectral_filter.h"
#include "fits/chi_square.h"
#include "fits/psd_model.h"
#include "fits/spectral_filter_realization.h"
#include "tests/support/deckwake_process.h"
#include "tests/support/temporary_directory.h"
#include "tests/support/test_database.h"

namespace deckwake {
namespace {

using testing::RunDeckwake;
const std::string kShipped = std::string(DECKWAKE_SOURCE_DIR) + "/studies/ships/la_fayette_synthetic";

// A sharp peak at 0.5 Hz (zeta 0.15) over a first-order plateau: order 3, double real zero at 2 Hz.
const fits::PsdModelShape kTruthShape{fits::PsdFamily::kRational, 3, false};
const std::vector<double> kTruth{std::log(0.03), std::log(0.5), std::log(0.15), std::log(0.2), std::log(2.0), 0.0};
constexpr double kFreeStream_mps = 20.0;
constexpr double kMean_mps = -17.0;
constexpr double kRate_Hz = 8.0;
constexpr std::size_t kSamples = 8192;  // 1024 s: segments of 1024 samples (0.0078 Hz), 15 of them

/// t_s,u_mps,w_mps: u from the truth filter (times U, plus a mean), w white-ish from another slot.
std::string WriteSeries(const testing::TemporaryDirectory& dir, const std::string& name) {
  const turbulence::DiscreteFilter d =
      turbulence::Discretise(fits::RealiseRationalFilter(kTruthShape, kTruth), 1.0 / kRate_Hz, 1.0, kFreeStream_mps);
  turbulence::FilterSynthesizer synth(5, 0);
  synth.AddChannel(0, d);
  synth.AddChannel(1, d);
  std::string text = "t_s,u_mps,w_mps\n";
  double y[2];
  char line[128];
  for (std::size_t k = 0; k < kSamples; ++k) {
    synth.Step(y);
    std::snprintf(line, sizeof line, "%.6f,%.9g,%.9g\n", k / kRate_Hz, kMean_mps + y[0], 0.5 * y[1]);
    text += line;
  }
  testing::WriteFile(dir.Sub(name), text);
  return dir.Sub(name);
}

double RmsAgainstTruthDb(const nlohmann::json& component, const std::vector<double>& frequencies) {
  const std::string model = component["model"];
  fits::PsdModelShape shape{fits::PsdFamily::kRational, 1, false};
  if (model == "peaks") shape = {fits::PsdFamily::kPeaks, static_cast<int>(component["parameters"]["peaks"].size()), false};
  if (model == "rational") shape.order = component["parameters"]["order"];
  if (model == "vonkarman") shape = {fits::PsdFamily::kVonKarman, 1, component["parameters"]["form"] == "transverse"};
  const std::vector<double> p = component["parameters"]["log_parameters"];
  double sum = 0;
  for (double f : frequencies) {
    // The sampled record's PSD is the truth folded about the Nyquist frequency (aliasing).
    double folded = 0;
    for (int m = 0; m < 200; ++m)
      folded += std::exp(fits::LogPsd(kTruthShape, kTruth.data(), m * kRate_Hz + f)) +
                (m > 0 ? std::exp(fits::LogPsd(kTruthShape, kTruth.data(), m * kRate_Hz - f)) : 0.0);
    const double e = 10.0 / std::log(10.0) * (fits::LogPsd(shape, p.data(), f) - std::log(folded));
    sum += e * e;
  }
  return std::sqrt(sum / frequencies.size());
}

TEST(FitCommand, SeriesFitRecoversTheKnownSpectrum) {
  testing::TemporaryDirectory dir;
  const std::string series = WriteSeries(dir, "series.csv");
  const auto r = RunDeckwake("fit psd --series " + series + " --free-stream-mps 20 --model rational --out " + dir.Sub("fit.json") +
                             " --fitted-csv " + dir.Sub("fitted.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(testing::ReadFile(dir.Sub("fit.json")));
  const nlohmann::json& u = j["components"]["u"];
  for (const char* key : {"model", "parameters", "within_2db_fraction", "variance_ratio", "termination"})
    EXPECT_TRUE(u.contains(key)) << key;
  EXPECT_EQ(u["termination"], "CONVERGENCE");
  EXPECT_TRUE(u["passed"].get<bool>());
  EXPECT_TRUE(u.contains("state_space"));
  // The fitted CSV: f_hz, measured_u, fitted_u, measured_w, fitted_w, fitted = the model of FIT.json.
  const io::CsvTable csv = io::ReadCsvTable(dir.Sub("fitted.csv"));
  EXPECT_EQ(csv.columns, (std::vector<std::string>{"f_hz", "measured_u", "fitted_u", "measured_w", "fitted_w"}));
  std::vector<double> frequencies;
  for (std::size_t i = 0; i < csv.row_count(); ++i) frequencies.push_back(csv.At(i, 0));
  EXPECT_EQ(frequencies.size(), 511u);  // bins 1 .. 511 of 1024
  const double dof = j["degrees_of_freedom"];
  const int k = 2 * static_cast<int>(u["parameters"]["order"]);
  const double sigma_db = 10.0 / std::log(10.0) * std::sqrt(fits::Trigamma(dof / 2));
  const double bound = 3.0 * sigma_db * std::sqrt(k / static_cast<double>(frequencies.size()) * 35.0 / 18.0);
  EXPECT_LE(RmsAgainstTruthDb(u, frequencies), bound) << "order " << u["parameters"]["order"];
}

TEST(FitCommand, StrouhalFindsThePeakWithinOneBin) {
  testing::TemporaryDirectory dir;
  const std::string series = WriteSeries(dir, "series.csv");
  const auto r = RunDeckwake("fit strouhal --series " + series + " --length-m 15.4 --free-stream-mps 20 --out " + dir.Sub("st.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(testing::ReadFile(dir.Sub("st.json")));
  // The truth's maximum of f S(f), on a fine grid.
  double truth_hz = 0, best = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double f = 0.01 * std::pow(400.0, i / 20000.0);
    const double v = f * std::exp(fits::LogPsd(kTruthShape, kTruth.data(), f));
    if (v > best) best = v, truth_hz = f;
  }
  const double f = j["components"]["u"]["frequency_hz"];
  EXPECT_NEAR(f, truth_hz, kRate_Hz / 1024.0) << "one Welch bin";
  EXPECT_DOUBLE_EQ(j["components"]["u"]["strouhal"].get<double>(), f * 15.4 / 20.0);
  EXPECT_EQ(j["speed_source"], "--free-stream-mps");
  // Without a speed: the record's mean speed, |(mean u, mean w)|.
  const io::CsvTable table = io::ReadCsvTable(series);
  double mean_u = 0, mean_w = 0;
  for (std::size_t i = 0; i < table.row_count(); ++i) mean_u += table.At(i, 1), mean_w += table.At(i, 2);
  const double n = static_cast<double>(table.row_count());
  const auto r2 = RunDeckwake("fit strouhal --series " + series + " --length-m 15.4");
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  const nlohmann::json j2 = nlohmann::json::parse(r2.output);
  EXPECT_NEAR(j2["speed_mps"].get<double>(), std::hypot(mean_u / n, mean_w / n), 1e-9);
  EXPECT_EQ(j2["speed_source"], "the record's mean speed");
}

TEST(FitCommand, FitsANodeOfTheShippedDatabase) {
  testing::TemporaryDirectory dir;
  // Node (7.5, 0, 2.4) in data axes: the deck centre line at the lowest plane, head wind.
  const io::CsvTable table = io::ReadCsvTable(kShipped + "/psd_v50_b0.csv");
  std::string text = "f_hz,S_u,S_v,S_w\n";
  for (std::size_t i = 0; i < table.row_count(); ++i)
    if (table.At(i, 0) == 7.5 && table.At(i, 1) == 0 && table.At(i, 2) == 2.4)
      text += std::to_string(table.At(i, 3)) + "," + std::to_string(table.At(i, 4)) + "," + std::to_string(table.At(i, 5)) + "," +
              std::to_string(table.At(i, 6)) + "\n";
  testing::WriteFile(dir.Sub("node.csv"), text);
  const auto r = RunDeckwake("fit psd --psd " + dir.Sub("node.csv") + " --dof 28.5 --out " + dir.Sub("fit.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(testing::ReadFile(dir.Sub("fit.json")));
  for (const char* c : {"u", "v", "w"}) {
    EXPECT_TRUE(j["components"][c]["passed"].get<bool>()) << c;
    EXPECT_GE(j["components"][c]["within_2db_fraction"].get<double>(), j["components"][c]["within_2db_floor"].get<double>());
  }
}

TEST(FitCommand, AFailedFitIsReportedWithExitTwo) {
  testing::TemporaryDirectory dir;
  // A comb: every other point 2.04 dB up or down, which no model comes within 2 dB of.
  std::string text = "f_hz,S_u\n";
  for (int k = 1; k < 64; ++k) text += std::to_string(k / 16.0) + "," + std::to_string(1e-2 / (1 + k * k / 50.0) * (k % 2 ? 1.6 : 1 / 1.6)) + "\n";
  testing::WriteFile(dir.Sub("comb.csv"), text);
  const auto r = RunDeckwake("fit psd --psd " + dir.Sub("comb.csv") + " --dof 28 --out " + dir.Sub("fit.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("FAILED"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(testing::ReadFile(dir.Sub("fit.json")));
  EXPECT_FALSE(j["components"]["u"]["passed"].get<bool>());
  EXPECT_TRUE(j["components"]["u"].contains("failure"));
}

TEST(FitCommand, MalformedSeriesAreRefusedWithFileAndLine) {
  testing::TemporaryDirectory dir;
  auto series = [&](const std::string& name, const std::vector<std::string>& times, const std::string& bad_cell = "") {
    std::string text = "t_s,u_mps\n";
    for (std::size_t i = 0; i < times.size(); ++i) text += times[i] + "," + (i == 5 && !bad_cell.empty() ? bad_cell : "1.5") + "\n";
    testing::WriteFile(dir.Sub(name), text);
    return dir.Sub(name);
  };
  std::vector<std::string> uniform;
  for (int i = 0; i < 64; ++i) uniform.push_back(std::to_string(i * 0.125));
  std::vector<std::string> jump = uniform, back = uniform;
  jump[10] = "1.3";  // line 12
  back[7] = "0.5";   // line 9: earlier than line 8's 0.75
  struct Case {
    std::string file, expected;
  };
  const Case cases[] = {{series("jump.csv", jump), "jump.csv:12"},
                        {series("back.csv", back), "back.csv:9"},
                        {series("nan.csv", uniform, "nan"), "nan.csv:7"},
                        {series("short.csv", {"0", "0.1", "0.2"}), "at least 16 samples"}};
  for (const Case& c : cases) {
    const auto r = RunDeckwake("fit psd --series " + c.file + " --out " + dir.Sub("fit.json"));
    EXPECT_EQ(r.exit_code, 1) << c.file;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.Sub("fit.json")));
  }
  // Wrong first column; one too many cells on a row.
  testing::WriteFile(dir.Sub("cols.csv"), "time,u_mps\n0,1\n");
  EXPECT_NE(RunDeckwake("fit psd --series " + dir.Sub("cols.csv") + " --out " + dir.Sub("fit.json")).output.find("'t_s'"),
            std::string::npos);
  // A constant column: nothing to fit, said before any fit.
  std::vector<std::string> long_uniform;
  for (int i = 0; i < 512; ++i) long_uniform.push_back(std::to_string(i * 0.125));
  const auto constant = RunDeckwake("fit psd --series " + series("constant.csv", long_uniform) + " --out " + dir.Sub("fit.json"));
  EXPECT_EQ(constant.exit_code, 1);
  EXPECT_NE(constant.output.find("positive densities"), std::string::npos) << constant.output;
  testing::WriteFile(dir.Sub("ragged.csv"), "t_s,u_mps\n0,1\n0.1,1,2\n");
  EXPECT_NE(RunDeckwake("fit psd --series " + dir.Sub("ragged.csv") + " --out " + dir.Sub("fit.json")).output.find("ragged.csv:3"),
            std::string::npos);
}

TEST(FitCommand, RefusesToReplaceItsInputAndNeedsDofForATable) {
  testing::TemporaryDirectory dir;
  const std::string series = WriteSeries(dir, "series.csv");
  const std::string before = testing::ReadFile(series);
  const auto r = RunDeckwake("fit psd --series " + series + " --out " + series);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("is the input"), std::string::npos) << r.output;
  EXPECT_EQ(testing::ReadFile(series), before);
  testing::WriteFile(dir.Sub("psd.csv"), "f_hz,S_u\n0.1,1\n0.2,1\n0.3,1\n0.4,1\n");
  const auto r2 = RunDeckwake("fit psd --psd " + dir.Sub("psd.csv") + " --out " + dir.Sub("fit.json"));
  EXPECT_EQ(r2.exit_code, 1);
  EXPECT_NE(r2.output.find("--dof"), std::string::npos) << r2.output;
}

TEST(DbFitCommand, WritesANewFittedDatabaseAndNeverTouchesItsInput) {
  testing::TemporaryDirectory dir;
  const std::string db = testing::WriteTestDatabase(dir.Sub("db"));
  std::map<std::string, std::string> before;
  for (const auto& e : std::filesystem::directory_iterator(db)) before[e.path().filename().string()] = testing::ReadFile(e.path().string());
  const auto r = RunDeckwake("db fit " + db + " --dof 28 --out " + dir.Sub("fitted"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("v50_b0"), std::string::npos) << r.output;
  // The input is as it was; the output holds every input file, byte for byte, and the fits.
  for (const auto& [name, text] : before) {
    EXPECT_EQ(testing::ReadFile(db + "/" + name), text) << name;
    if (name != "ship.json") {
      EXPECT_EQ(testing::ReadFile(dir.Sub("fitted/" + name)), text) << name;
    }
  }
  const nlohmann::json ship = nlohmann::json::parse(testing::ReadFile(dir.Sub("fitted/ship.json")));
  EXPECT_EQ(ship["format_version"], 2);
  EXPECT_EQ(ship["configurations"][0]["fits_json"], "fits_v50_b0.json");
  EXPECT_EQ(RunDeckwake("db check " + dir.Sub("fitted")).exit_code, 0);
  // `wake --turbulence filters` runs on the fitted database and is refused on the input, which has no fits.
  const std::string query = " --wind-kt 50 --beta-deg 10 --at -9,1.5,-5 --duration 5 --turbulence filters --out ";
  const auto filtered = RunDeckwake("wake " + dir.Sub("fitted") + query + dir.Sub("wake.csv"));
  EXPECT_EQ(filtered.exit_code, 0) << filtered.output;
  EXPECT_NE(filtered.output.find("spectral filters"), std::string::npos) << filtered.output;
  const auto corrected = RunDeckwake("wake " + dir.Sub("fitted") + query + dir.Sub("wake3.csv") + " --hf-correction 2,0.5,0.01,0.01,0.01");
  EXPECT_EQ(corrected.exit_code, 0) << corrected.output;
  EXPECT_NE(testing::ReadFile(dir.Sub("wake3.csv")), testing::ReadFile(dir.Sub("wake.csv")));
  EXPECT_EQ(RunDeckwake("wake " + dir.Sub("fitted") + query + dir.Sub("wake4.csv") + " --hf-correction 2,0.5,0.01").exit_code, 1);
  const auto unfitted = RunDeckwake("wake " + db + query + dir.Sub("wake2.csv"));
  EXPECT_EQ(unfitted.exit_code, 1) << unfitted.output;
  EXPECT_NE(unfitted.output.find("db fit"), std::string::npos) << unfitted.output;
  EXPECT_FALSE(std::filesystem::exists(dir.Sub("wake2.csv")));
  // The same input gives the same bytes.
  ASSERT_EQ(RunDeckwake("db fit " + db + " --dof 28 --out " + dir.Sub("again")).exit_code, 0);
  for (const auto& e : std::filesystem::directory_iterator(dir.Sub("fitted")))
    EXPECT_EQ(testing::ReadFile(e.path().string()), testing::ReadFile(dir.Sub("again/" + e.path().filename().string()))) << e.path();
  // Refused before any work: an output inside the input, an existing folder, no --dof.
  const auto inside = RunDeckwake("db fit " + db + " --dof 28 --out " + db + "/fitted");
  EXPECT_EQ(inside.exit_code, 1);
  EXPECT_NE(inside.output.find("inside the input folder"), std::string::npos) << inside.output;
  EXPECT_FALSE(std::filesystem::exists(db + "/fitted"));
  EXPECT_EQ(RunDeckwake("db fit " + db + " --dof 28 --out " + dir.Sub("fitted")).exit_code, 1);
  EXPECT_NE(RunDeckwake("db fit " + db + " --out " + dir.Sub("x")).exit_code, 0);
}

TEST(DbFitCommand, AMalformedFitsFileIsRefusedWithItsField) {
  testing::TemporaryDirectory dir;
  const std::string db = testing::WriteTestDatabase(dir.Sub("db"));
  ASSERT_EQ(RunDeckwake("db fit " + db + " --dof 28 --out " + dir.Sub("fitted")).exit_code, 0);
  nlohmann::json fits = nlohmann::json::parse(testing::ReadFile(dir.Sub("fitted/fits_v25_b0.json")));
  fits["filters"][0]["A"][0] = 1.0;  // an unstable first-order filter
  testing::WriteFile(dir.Sub("fitted/fits_v25_b0.json"), fits.dump());
  const auto r = RunDeckwake("db check " + dir.Sub("fitted"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("fits_v25_b0.json: /filters/0/A"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stable"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace deckwake
