#include "studies/cli/point_argument.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/core/input_error.h"

namespace deckwake::cli {

std::vector<double> ParseNumberList(const std::string& option, const std::string& text, std::size_t count, const std::string& rule) {
  const InputError bad(option, text, rule);
  if (static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) != count - 1) throw bad;
  std::vector<double> values;
  std::stringstream ss(text);
  std::string cell;
  for (std::size_t n = 0; n < count; ++n) {
    std::getline(ss, cell, ',');
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !std::isfinite(v)) throw bad;
    values.push_back(v);
  }
  return values;
}

Vec3d ParsePoint(const std::string& option, const std::string& text) {
  const std::vector<double> v = ParseNumberList(option, text, 3, "must be three finite numbers X,Y,Z [m] in the ship frame S");
  return {v[0], v[1], v[2]};
}

}  // namespace deckwake::cli
