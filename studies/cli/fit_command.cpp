// `deckwake fit psd|strouhal`: PSD model identification from a measured PSD or a time history (seed 000
// sec. 3.1 b, steps a and b), and the dominant shedding frequency of a record (seed 001 Table 1).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "engine/core/choice.h"
#include "engine/core/format.h"
#include "engine/core/input_error.h"
#include "engine/io/atomic_file.h"
#include "engine/io/output_path.h"
#include "fits/fluctuation_psd.h"
#include "fits/psd_fit.h"
#include "fits/psd_fit_json.h"
#include "reports/csv_writer.h"
#include "studies/cli/commands.h"
#include "studies/fit/measured_records.h"

namespace deckwake::cli {
namespace {

constexpr int kExitFitFailed = 2;  ///< the outputs are written, but at least one fit failed

struct FitOptions {
  std::string psd, series, model = "auto", out, fitted_csv;
  double free_stream_mps = 0, dof = 0, length_m = 0;
  std::size_t segment = 0;
};

// The measured PSDs of the named input: a PSD table, or the Welch estimates of a time history's
// fluctuations. `speed_mps` receives the record's mean speed (|mean of the components|), for Strouhal.
fit::PsdTableRecord MeasuredInput(const FitOptions& o, double* speed_mps = nullptr) {
  if (o.free_stream_mps < 0 || !std::isfinite(o.free_stream_mps))
    throw InputError("--free-stream-mps", FormatNumber(o.free_stream_mps), "must be a finite speed > 0");
  if (!o.psd.empty()) {
    if (!(o.dof > 0) || !std::isfinite(o.dof))
      throw InputError("--dof", FormatNumber(o.dof),
                       "is required with --psd: the chi-square degrees of freedom of the table's estimates (about 28 for "
                       "the shipped tables), a finite number > 0");
    if (o.free_stream_mps > 0) throw InputError("--free-stream-mps", FormatNumber(o.free_stream_mps), "applies to --series only");
    return fit::ReadPsdCsv(o.psd, o.dof);
  }
  if (o.dof != 0) throw InputError("--dof", FormatNumber(o.dof), "applies to --psd only (a series' Welch estimate has its own)");
  const fit::SeriesRecord series = fit::ReadSeriesCsv(o.series);
  const std::size_t samples = series.values.front().size();
  const std::size_t segment = o.segment > 0 ? o.segment : fits::DefaultSegmentLength(samples);
  fit::PsdTableRecord record;
  double speed2 = 0;
  for (std::size_t c = 0; c < series.components.size(); ++c) {
    record.components.push_back(series.components[c]);
    record.psd.push_back(fits::FluctuationPsd(series.values[c], series.sample_rate_hz(),
                                              o.free_stream_mps > 0 ? o.free_stream_mps : 1.0, segment,
                                              o.series + " (" + series.components[c] + ")"));
    // A constant column has no fluctuation to fit.
    fits::ValidateMeasuredPsd(record.psd.back(), o.series + " (" + series.components[c] + "), its Welch PSD");
    double mean = 0;
    for (double v : series.values[c]) mean += v;
    mean /= static_cast<double>(samples);
    speed2 += mean * mean;
  }
  if (speed_mps) *speed_mps = std::sqrt(speed2);
  return record;
}

void CheckInputOutput(const FitOptions& o) {
  if (o.psd.empty() == o.series.empty()) throw InputError("--psd / --series", "", "exactly one of them is required");
  const std::vector<io::InputPath> inputs{{o.psd.empty() ? o.series : o.psd, false}};
  io::RequireOutputNotAnInput("--out", o.out, inputs);
  if (!o.fitted_csv.empty()) {
    io::RequireOutputNotAnInput("--fitted-csv", o.fitted_csv, inputs);
    io::RequireOutputNotAnInput("--fitted-csv", o.fitted_csv, {{o.out, false}});
    if (o.fitted_csv == o.out) throw InputError("--fitted-csv", o.fitted_csv, "must name a different file than --out");
  }
}

// u / v / w in S take the longitudinal / transverse von Karman forms; other names the longitudinal.
bool TransverseComponent(const std::string& name) { return name == "v" || name == "w"; }

int RunFitPsd(const FitOptions& o) {
  CheckInputOutput(o);
  const auto choice = static_cast<fits::PsdModelChoice>(ChoiceIndex("--model", o.model, {"vonkarman", "rational", "peaks", "auto"}));
  const fit::PsdTableRecord record = MeasuredInput(o);
  std::vector<fits::PsdFit> fits;
  for (std::size_t c = 0; c < record.psd.size(); ++c)
    fits.push_back(fits::FitPsd(record.psd[c], choice, TransverseComponent(record.components[c])));

  nlohmann::json j;
  j["format"] = "deckwake-psd-fit";
  j["format_version"] = 1;
  j["source"] = o.psd.empty() ? o.series : o.psd;
  j["source_kind"] = o.psd.empty() ? "series" : "psd";
  if (o.free_stream_mps > 0) j["free_stream_mps"] = o.free_stream_mps;
  j["model_choice"] = o.model;
  j["degrees_of_freedom"] = record.psd.front().degrees_of_freedom;
  j["frequency_hz"] = {record.psd.front().frequency_hz.front(), record.psd.front().frequency_hz.back()};
  nlohmann::json components = nlohmann::json::object();
  for (std::size_t c = 0; c < fits.size(); ++c) components[record.components[c]] = fits::FitToJson(fits[c]);
  j["components"] = components;
  io::AtomicFile out(o.out);
  out.text() = j.dump(2) + "\n";

  std::unique_ptr<reports::CsvWriter> csv;
  if (!o.fitted_csv.empty()) {
    std::vector<std::string> columns{"f_hz"};
    for (const std::string& c : record.components) columns.insert(columns.end(), {"measured_" + c, "fitted_" + c});
    csv = std::make_unique<reports::CsvWriter>(o.fitted_csv, columns);
    for (std::size_t k = 0; k < record.psd.front().frequency_hz.size(); ++k) {
      csv->Number(record.psd.front().frequency_hz[k], "%.6g");
      for (std::size_t c = 0; c < fits.size(); ++c) {
        csv->Number(record.psd[c].density[k], "%.6e");
        csv->Number(fits::Psd(fits[c].shape, fits[c].parameters, record.psd[c].frequency_hz[k]), "%.6e");
      }
      csv->EndRow();
    }
  }
  out.Stage();
  if (csv) csv->Stage();
  out.Commit();
  if (csv) csv->Commit();

  bool all_passed = true;
  std::printf("deckwake fit psd: %s (%zu points, %.3g..%.3g Hz, %.1f degrees of freedom)\n", j["source"].get<std::string>().c_str(),
              record.psd.front().frequency_hz.size(), record.psd.front().frequency_hz.front(),
              record.psd.front().frequency_hz.back(), record.psd.front().degrees_of_freedom);
  for (std::size_t c = 0; c < fits.size(); ++c) {
    const fits::PsdFit& f = fits[c];
    all_passed = all_passed && f.passed;
    std::printf("  %-4s %-24s within 2 dB %5.1f %% (floor %4.1f %%)  variance ratio %.3f  rms %.2f dB  %s%s%s\n",
                record.components[c].c_str(), fits::PsdModelName(f.shape).c_str(), 100 * f.within_2db_fraction,
                100 * f.within_2db_floor, f.variance_ratio, f.rms_db, f.termination.c_str(), f.passed ? "  passed" : "  FAILED: ",
                f.passed ? "" : f.failure.c_str());
  }
  std::printf("  wrote %s%s%s\n", o.out.c_str(), o.fitted_csv.empty() ? "" : " and ", o.fitted_csv.c_str());
  return all_passed ? 0 : kExitFitFailed;
}

// The maximum of f S(f) of the fitted rational model over the record's band, on a log grid of 2000
// points: the frequency that carries the most energy per logarithmic band.
double PremultipliedPeakHz(const fits::PsdFit& fit, double low_hz, double high_hz) {
  constexpr int kGrid = 2000;
  double best_hz = low_hz, best = -1;
  for (int i = 0; i <= kGrid; ++i) {
    const double f = low_hz * std::pow(high_hz / low_hz, static_cast<double>(i) / kGrid);
    const double value = f * fits::Psd(fit.shape, fit.parameters, f);
    if (value > best) best = value, best_hz = f;
  }
  return best_hz;
}

int RunFitStrouhal(const FitOptions& o) {
  if (!(o.length_m > 0) || !std::isfinite(o.length_m)) throw InputError("--length-m", FormatNumber(o.length_m), "must be a finite length > 0");
  if (!o.out.empty()) io::RequireOutputNotAnInput("--out", o.out, {{o.series, false}});
  double record_speed = 0;
  const fit::PsdTableRecord record = MeasuredInput(o, &record_speed);
  const bool given = o.free_stream_mps > 0;
  const double speed = given ? o.free_stream_mps : record_speed;
  if (!(speed > 0))
    throw InputError("--free-stream-mps", "", "is required: the record's mean speed is zero, so it cannot stand for the free stream");
  nlohmann::json j;
  j["format"] = "deckwake-strouhal";
  j["format_version"] = 1;
  j["source"] = o.series;
  j["length_m"] = o.length_m;
  j["speed_mps"] = speed;
  j["speed_source"] = given ? "--free-stream-mps" : "the record's mean speed";
  j["definition"] = "St = f L / U, f the maximum of f S(f) of the rational fit to the record's fluctuation PSD";
  nlohmann::json components = nlohmann::json::object();
  for (std::size_t c = 0; c < record.psd.size(); ++c) {
    const fits::MeasuredPsd& psd = record.psd[c];
    const fits::PsdFit fit = fits::FitPsd(psd, fits::PsdModelChoice::kRational, false);
    const double f = PremultipliedPeakHz(fit, psd.frequency_hz.front(), psd.frequency_hz.back());
    // The raw estimate's own maximum of f S(f), for comparison.
    std::size_t raw = 0;
    for (std::size_t k = 0; k < psd.density.size(); ++k)
      if (psd.frequency_hz[k] * psd.density[k] > psd.frequency_hz[raw] * psd.density[raw]) raw = k;
    const bool interior = f > psd.frequency_hz.front() * 1.0001 && f < psd.frequency_hz.back() / 1.0001;
    components[record.components[c]] = {{"frequency_hz", f},
                                        {"strouhal", f * o.length_m / speed},
                                        {"peak_inside_band", interior},
                                        {"raw_estimate_peak_hz", psd.frequency_hz[raw]},
                                        {"fit_model", fits::PsdModelName(fit.shape)},
                                        {"fit_passed", fit.passed}};
  }
  j["components"] = components;
  const std::string text = j.dump(2) + "\n";
  if (!o.out.empty()) {
    io::AtomicFile out(o.out);
    out.text() = text;
    out.Commit();
  }
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace

void AddFitCommands(CLI::App& app, RunStep& run) {
  static FitOptions o;
  CLI::App* fit = app.add_subcommand("fit", "Identify PSD models and shedding frequencies from measured records");
  fit->require_subcommand(1);

  CLI::App* psd = fit->add_subcommand("psd", "Fit PSD models (seed 000 sec. 3.1 b) to a PSD table or a time history");
  auto* psd_in = psd->add_option("--psd", o.psd, "Measured PSD CSV: f_hz, then one column per component");
  auto* series_in = psd->add_option("--series", o.series, "Time history CSV: t_s, then one column per component (uniform sampling)");
  psd_in->excludes(series_in);
  psd->add_option("--free-stream-mps", o.free_stream_mps, "With --series: divide the fluctuations by this speed [m/s]");
  psd->add_option("--dof", o.dof, "With --psd: chi-square degrees of freedom of the table's estimates");
  psd->add_option("--segment", o.segment, "With --series: Welch segment length [samples] (default: 1/8 of the record, a power of two)");
  psd->add_option("--model", o.model, "vonkarman, rational, peaks or auto")->capture_default_str();
  psd->add_option("--out", o.out, "FIT.json to write")->required();
  psd->add_option("--fitted-csv", o.fitted_csv, "CSV of measured and fitted PSDs (f_hz, measured_<c>, fitted_<c>)");
  psd->callback([&run] { run = [] { return RunFitPsd(o); }; });

  CLI::App* strouhal = fit->add_subcommand("strouhal", "Dominant shedding frequency and Strouhal number of a time history");
  strouhal->add_option("--series", o.series, "Time history CSV: t_s, then one column per component")->required();
  strouhal->add_option("--length-m", o.length_m, "Characteristic length L [m] (seed 001: the ship's beam)")->required();
  strouhal->add_option("--free-stream-mps", o.free_stream_mps, "Free-stream speed U [m/s] (default: the record's mean speed)");
  strouhal->add_option("--segment", o.segment, "Welch segment length [samples]");
  strouhal->add_option("--out", o.out, "Also write the JSON to this file");
  strouhal->callback([&run] { run = [] { return RunFitStrouhal(o); }; });
}

}  // namespace deckwake::cli
