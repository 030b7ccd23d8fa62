#include "expression_names.h"

#include <cctype>

namespace ergon::edit {

namespace {

bool isNameStart(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Copies `text` to the result, calling `visit(begin, end, out)` at the first part of every
// name (one not preceded by a name character, a digit or a dot: not inside a number, not a
// later part of a dotted name; [begin, end) is its first identifier). `visit` appends what
// replaces the text from `begin` and returns where copying goes on.
template <typename Visit>
std::string scanNames(const std::string& text, Visit&& visit) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    bool start =
        isNameStart(text[i]) && (i == 0 || (!isNameChar(text[i - 1]) && text[i - 1] != '.'));
    if (!start) {
      out += text[i++];
      continue;
    }
    size_t end = i;
    while (end < text.size() && isNameChar(text[end]))
      ++end;
    i = visit(i, end, out);
  }
  return out;
}

}  // namespace

std::string renameReferences(const std::string& expression, const std::string& name,
                             const std::string& replacement,
                             const std::function<bool(const std::string&)>& keepBare) {
  return scanNames(expression, [&](size_t begin, size_t end, std::string& out) {
    // The whole of `name` (dotted or not) starts here and ends at a name's end.
    const size_t after = begin + name.size();
    const char next = after < expression.size() ? expression[after] : '\0';
    bool match = expression.compare(begin, name.size(), name) == 0 && !isNameChar(next);
    // "name.x": a reference; "name(": a function; "name": unless it means something else.
    if (match && next != '.' && (next == '(' || (keepBare && keepBare(name)))) match = false;
    if (!match) {
      out.append(expression, begin, end - begin);
      return end;
    }
    out += replacement;
    return after;
  });
}

model::Value renameValueReferences(const model::Value& value, const std::string& name,
                                   const std::string& replacement,
                                   const std::function<bool(const std::string&)>& keepBare) {
  if (value.is_string())
    return renameReferences(value.get<std::string>(), name, replacement, keepBare);
  if (!value.is_array()) return value;
  model::Value out = model::Value::array();
  for (const auto& x : value)
    out.push_back(renameValueReferences(x, name, replacement, keepBare));
  return out;
}

void collectNames(const model::Value& value, std::set<std::string>& names) {
  if (value.is_array()) {
    for (const auto& x : value)
      collectNames(x, names);
    return;
  }
  if (!value.is_string()) return;
  const std::string text = value.get<std::string>();
  scanNames(text, [&](size_t begin, size_t end, std::string& out) {
    if (end >= text.size() || text[end] != '(') names.insert(text.substr(begin, end - begin));
    out.append(text, begin, end - begin);
    return end;
  });
}

std::vector<model::Parameter> parametersUsedBy(const model::Component& component,
                                               const std::vector<model::Element>& elements) {
  // Names the elements use.
  std::set<std::string> names;
  for (const auto& element : elements) {
    for (const auto& [key, value] : element.properties)
      if (key != "ref" && key != "file" && key != "script") collectNames(value, names);
    for (const auto& [name, value] : element.overrides)
      collectNames(value, names);
  }
  // Those that are parameters, and what their values use, until nothing new comes.
  std::set<std::string> used;
  std::vector<std::string> pending(names.begin(), names.end());
  while (!pending.empty()) {
    std::string name = pending.back();
    pending.pop_back();
    const model::Parameter* parameter = component.findParameter(name);
    if (!parameter || !used.insert(name).second) continue;
    std::set<std::string> more;
    collectNames(parameter->value, more);
    pending.insert(pending.end(), more.begin(), more.end());
  }
  std::vector<model::Parameter> parameters;
  for (const auto& p : component.parameters)
    if (used.count(p.name)) parameters.push_back(p);
  return parameters;
}

}  // namespace ergon::edit
