#pragma once
// How numbers appear in messages: enough digits to find the value in the user's file.
#include <cstdio>
#include <string>

namespace deckwake {

inline std::string FormatNumber(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

/// "(x, y, z)" with FormatNumber's digits. Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on
/// "(" + std::string&&.
inline std::string FormatPoint(double x, double y, double z) {
  std::string text = "(";
  text += FormatNumber(x);
  text += ", ";
  text += FormatNumber(y);
  text += ", ";
  text += FormatNumber(z);
  text += ")";
  return text;
}

}  // namespace deckwake
