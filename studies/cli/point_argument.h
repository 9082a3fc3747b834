#pragma once
// Parsing "X,Y,Z" command-line points (metres, ship frame S).
#include <string>
#include <vector>

#include "engine/core/vec3.h"

namespace deckwake::cli {

/// @throws InputError naming `option` unless `text` is three finite numbers separated by commas.
Vec3d ParsePoint(const std::string& option, const std::string& text);

/// `count` finite numbers separated by commas. @throws InputError(option, text, rule) otherwise.
std::vector<double> ParseNumberList(const std::string& option, const std::string& text, std::size_t count, const std::string& rule);

}  // namespace deckwake::cli
