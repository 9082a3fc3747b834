#pragma once
// A PSD fit as JSON, for FIT.json (`deckwake fit psd`) and a fitted database's fit tables: the model,
// its parameters in physical units (and the exact log parameters of fits/psd_model.h), the quality
// figures and, for a rational model, its state-space filter (A, B, C) as the engine reads it.
#include <nlohmann/json.hpp>

#include "fits/psd_fit.h"

namespace deckwake::fits {

nlohmann::json FitToJson(const PsdFit& fit);

}  // namespace deckwake::fits
