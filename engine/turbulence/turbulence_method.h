#pragma once
// How turbulence is synthesised from the database: a sum of cosines with random phases from the
// interpolated PSD (seed 000 sec. 3.1 b; engine/turbulence/sum_of_cosines.h) or white noise through
// the fitted spectral filters (seed 001; engine/airwake/filter_turbulence.h). Both target the same PSD.
namespace deckwake::turbulence {

enum class TurbulenceMethod { kCosines = 0, kFilters };
inline constexpr const char* kTurbulenceMethodNames[2] = {"cosines", "filters"};

}  // namespace deckwake::turbulence
