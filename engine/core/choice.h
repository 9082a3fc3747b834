#pragma once
// A named choice in user input ("coupling": "mass-point" | "multi-element"): one check and one
// message for every keyword field of every input file and command-line option.
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>

#include "engine/core/input_error.h"

namespace deckwake {

/// The index of `value` in `options`.
/// @throws InputError(where, value, "must be 'a', 'b' or 'c'") when it is none of them.
inline std::size_t ChoiceIndex(const std::string& where, const std::string& value, std::span<const char* const> options) {
  std::size_t index = 0;
  for (const char* option : options) {
    if (value == option) return index;
    ++index;
  }
  std::string rule = "must be ";
  index = 0;
  for (const char* option : options) {
    if (index > 0) rule += index + 1 == options.size() ? " or " : ", ";
    rule += std::string("'") + option + "'";
    ++index;
  }
  throw InputError(where, value, rule);
}
inline std::size_t ChoiceIndex(const std::string& where, const std::string& value, std::initializer_list<const char*> options) {
  return ChoiceIndex(where, value, std::span<const char* const>(options.begin(), options.size()));
}

}  // namespace deckwake
