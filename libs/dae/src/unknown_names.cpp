// The table of element paths and variable names, and unknowns' names made from it.

#include "ergon/dae/unknown_names.h"

#include <algorithm>

#include "ergon/dae/equation_system.h"

namespace ergon::dae {

// A path equal to the last one is the last one's index; any other is appended.
std::uint32_t UnknownNames::addPath(std::string_view path) {
  if (!pathEnds_.empty() && this->path(static_cast<std::uint32_t>(pathEnds_.size() - 1)) == path)
    return static_cast<std::uint32_t>(pathEnds_.size() - 1);
  pathText_.append(path);
  pathEnds_.push_back(static_cast<std::uint32_t>(pathText_.size()));
  return static_cast<std::uint32_t>(pathEnds_.size() - 1);
}

// Variable names are few (a handful per element kind), so a linear search finds them.
std::uint32_t UnknownNames::addVariable(std::string_view variable) {
  auto it = std::find(variables_.begin(), variables_.end(), variable);
  if (it == variables_.end()) it = variables_.insert(variables_.end(), std::string(variable));
  return static_cast<std::uint32_t>(it - variables_.begin());
}

Unknown UnknownNames::unknown(std::string_view element, std::string_view variable,
                              std::uint32_t component) {
  Unknown u;
  u.element = addPath(element);
  u.variable = addVariable(variable);
  u.component = component;
  return u;
}

std::string_view UnknownNames::path(std::uint32_t index) const {
  const std::uint32_t begin = index == 0 ? 0 : pathEnds_[index - 1];
  return std::string_view(pathText_).substr(begin, pathEnds_[index] - begin);
}

std::string_view UnknownNames::element(const Unknown& unknown) const {
  return path(unknown.element);
}

// path.variable[k], wrapped in der(...) or derN(...) for a derivative.
std::string UnknownNames::name(const Unknown& unknown) const {
  const std::string_view p = path(unknown.element);
  std::string base;
  if (!p.empty()) {
    base.append(p);
    base.push_back('.');
  }
  base.append(variables_[unknown.variable]);
  if (unknown.component != 0) base += "[" + std::to_string(unknown.component) + "]";
  if (unknown.order == 0) return base;
  if (unknown.order == 1) return "der(" + base + ")";
  return "der" + std::to_string(unknown.order) + "(" + base + ")";
}

}  // namespace ergon::dae
