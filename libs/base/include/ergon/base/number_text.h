#pragma once
// Numbers given as text on a command line.

#include <string>

namespace ergon {

/// `text` as a finite number; throws InputError "OPTION: "TEXT" is not a number" otherwise
/// (empty text, trailing characters, out of range, inf or nan).
double parseNumber(const std::string& option, const std::string& text);

}  // namespace ergon
