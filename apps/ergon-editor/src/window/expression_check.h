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

/// Checks `text` as an element's property value (a number, an expression or an array of
/// them) for syntax only: which names an element's expression may use (parameters, t, its
/// inputs, the enclosing components' parameters) the build decides.
std::optional<ExpressionIssue> checkValueSyntax(const std::string& text);

/// Checks `text` as one expression (an output's: no array, no quoted text) for syntax only:
/// which variables it may name the build decides. An empty text is an issue.
std::optional<ExpressionIssue> checkExpressionSyntax(const std::string& text);

}  // namespace ergon::editor
