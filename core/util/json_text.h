#pragma once
/// @file JSON text to a document, with located errors (the readers of the machine profile and
/// of path JSON share it).

#include "core/util/expected.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sp::util {

/// Parses `text`. Errors: BadInput, with the line and column of a syntax error, or the reason
/// when the text is well-formed but unreadable (a number too large for a double).
Expected<nlohmann::json> parseJsonText(const std::string& text, const std::string& fileName);

} // namespace sp::util
