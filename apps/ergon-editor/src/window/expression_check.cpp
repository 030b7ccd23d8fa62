#include "window/expression_check.h"

#include <nlohmann/json.hpp>

#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"

namespace ergon::editor {

namespace {

// An issue at `position` of the text, worded like the parser's errors.
ExpressionIssue issueAt(int position, const std::string& detail) {
  return {"at character " + std::to_string(position + 1) + ": " + detail, position};
}

// Checks one expression that starts at `offset` of the whole text; its names too unless
// `names` is null.
std::optional<ExpressionIssue> checkExpression(const std::string& text, int offset,
                                               const std::set<std::string>* names,
                                               const std::string& self) {
  // Syntax, by the parser.
  expr::ExprPtr tree;
  try {
    tree = expr::parse(text);
  } catch (const expr::ParseError& e) {
    return issueAt(offset + e.position(), e.detail());
  }

  // Names: the component's other parameters and the constants pi and e.
  std::optional<ExpressionIssue> issue;
  if (names == nullptr) return issue;
  expr::forEachNode(tree, [&](const expr::Node& node) {
    if (issue || node.op != expr::Op::Symbol) return;
    const int at = offset + std::max(node.position, 0);
    if (node.name == self)
      issue = issueAt(at, "'" + expr::excerpt(self) + "' is defined in terms of itself");
    else if (node.name != "pi" && node.name != "e" && !names->count(node.name))
      issue = issueAt(at, "unknown name '" + expr::excerpt(node.name) + "'");
  });
  return issue;
}

}  // namespace

namespace {

// A value text: a number, an expression, or a JSON array of numbers and expressions.
std::optional<ExpressionIssue> checkValue(const std::string& text,
                                          const std::set<std::string>* names,
                                          const std::string& self) {
  // Leading blanks shift positions; an empty value is an error.
  const size_t start = text.find_first_not_of(" \t");
  if (start == std::string::npos) return ExpressionIssue{"a value is required", 0};

  // Text in single quotes (docs/file-format.md, "Text parameters"): no other quote inside.
  const size_t end = text.find_last_not_of(" \t");
  if (text[start] == '\'') {
    const size_t quote = text.find('\'', start + 1);
    if (quote == end) return std::nullopt;
    return issueAt(static_cast<int>(quote == std::string::npos ? end : quote),
                   quote == std::string::npos ? "text must end with a single quote"
                                              : "text may hold no other single quote");
  }

  // Arrays: JSON syntax first, then each string entry as an expression at its own place.
  // Text in brackets that is not JSON is an expression, a vector or matrix literal of names
  // ("[0, -m*g, 0]"), and is checked as one.
  if (text[start] == '[') {
    nlohmann::json array;
    try {
      array = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error&) {
      return checkExpression(text, 0, names, self);
    }
    size_t searchFrom = start;
    std::optional<ExpressionIssue> issue;
    auto visit = [&](const nlohmann::json& entry, auto& self_) -> void {
      if (issue) return;
      if (entry.is_array()) {
        for (const auto& sub : entry)
          self_(sub, self_);
      } else if (entry.is_string()) {
        const std::string s = entry.get<std::string>();
        const size_t at = text.find("\"" + s + "\"", searchFrom);
        const int offset = at == std::string::npos ? 0 : static_cast<int>(at) + 1;
        if (at != std::string::npos) searchFrom = at + s.size() + 2;
        issue = checkExpression(s, offset, names, self);
      } else if (!entry.is_number()) {
        issue = ExpressionIssue{"array entries must be numbers or expressions", -1};
      }
    };
    visit(array, visit);
    return issue;
  }

  // A plain number or expression.
  return checkExpression(text, 0, names, self);
}

}  // namespace

std::optional<ExpressionIssue> checkParameterValue(const std::string& text,
                                                   const std::set<std::string>& names,
                                                   const std::string& self) {
  return checkValue(text, &names, self);
}

std::optional<ExpressionIssue> checkValueSyntax(const std::string& text) {
  return checkValue(text, nullptr, {});
}

std::optional<ExpressionIssue> checkExpressionSyntax(const std::string& text) {
  if (text.find_first_not_of(" \t") == std::string::npos)
    return ExpressionIssue{"an expression is required", -1};
  return checkExpression(text, 0, nullptr, {});
}

}  // namespace ergon::editor
