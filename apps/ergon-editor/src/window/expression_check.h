#pragma once
// Checking a parameter's value text as it is typed: the expression parser's syntax errors
// and names that are neither parameters of the component nor constants, with positions.

#include <optional>
#include <set>
#include <string>

namespace ergon::editor {

/// What is wrong with a value text and where.
struct ExpressionIssue {
  std::string message;  ///< "at character 5: expected an operand"
  int position = -1;    ///< 0-based character offset in the text (-1: the whole text)
};

/// Checks `text` as the value of parameter `self`, whose component's parameters are
/// `names`: a number, an expression, or a JSON array of numbers and expressions.
std::optional<ExpressionIssue> checkParameterValue(const std::string& text,
                                                   const std::set<std::string>& names,
                                                   const std::string& self);

}  // namespace ergon::editor
