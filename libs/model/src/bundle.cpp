// Reading the members of bundle ports (see bundle.h).

#include "ergon/model/bundle.h"

#include <cmath>
#include <set>

#include "ergon/base/error.h"

namespace ergon::model {

namespace {

// A size: a whole number from 1 to 100000.
bool isSize(const Value& v) {
  if (!v.is_number()) return false;
  const double x = v.get<double>();
  return x >= 1 && x <= 100000 && x == std::floor(x);
}

[[noreturn]] void refuse(const std::string& member, const std::string& message) {
  throw InputError(member.empty() ? "bundle member: " + message
                                  : "bundle member \"" + member + "\": " + message);
}

}  // namespace

std::vector<BundleMember> bundleMembers(const Element& bundle) {
  auto it = bundle.properties.find("members");
  if (it == bundle.properties.end() || !it->second.is_array() || it->second.empty())
    throw InputError("a bundle needs \"members\": an array of bonds and signals");
  std::vector<BundleMember> members;
  std::set<std::string> names;
  for (const Value& m : it->second) {
    if (!m.is_object())
      refuse("", "each member is an object with \"name\" and \"bond\" or \"signal\"");
    BundleMember member;
    if (!m.contains("name") || !m["name"].is_string() ||
        !isIdentifier(m["name"].get<std::string>()))
      refuse("", "\"name\" must be an identifier");
    member.name = m["name"].get<std::string>();
    if (!names.insert(member.name).second) refuse(member.name, "the name is used twice");
    for (const auto& [key, value] : m.items())
      if (key != "name" && key != "bond" && key != "signal" && key != "direction")
        refuse(member.name, "unknown field \"" + key + "\"");
    const bool bond = m.contains("bond"), signal = m.contains("signal");
    if (bond == signal)
      refuse(member.name, "give either \"bond\" (its size) or \"signal\" (its shape)");
    member.isBond = bond;
    if (bond) {
      if (!isSize(m["bond"])) refuse(member.name, "\"bond\" must be a size (a positive integer)");
      member.dim = static_cast<int>(m["bond"].get<double>());
    } else {
      const Value& shape = m["signal"];
      const bool ok =
          isSize(shape) || (shape.is_array() && (shape.size() == 1 || shape.size() == 2) &&
                            isSize(shape[0]) && (shape.size() == 1 || isSize(shape[1])));
      if (!ok) refuse(member.name, "\"signal\" must be a size n or [rows, columns]");
      const Value& rows = shape.is_array() ? shape[0] : shape;
      member.rows = static_cast<int>(rows.get<double>());
      member.cols =
          shape.is_array() && shape.size() == 2 ? static_cast<int>(shape[1].get<double>()) : 1;
    }
    if (!m.contains("direction") || !m["direction"].is_string() ||
        (m["direction"] != "in" && m["direction"] != "out"))
      refuse(member.name, "\"direction\" must be \"in\" or \"out\"");
    member.in = m["direction"] == "in";
    members.push_back(std::move(member));
  }
  return members;
}

std::string bundleType(const Element& bundle) {
  auto it = bundle.properties.find("type");
  return it != bundle.properties.end() && it->second.is_string() ? it->second.get<std::string>()
                                                                 : std::string();
}

std::string memberText(const BundleMember& member) {
  if (member.isBond) return "a " + std::to_string(member.dim) + "-bond";
  if (member.rows == 1 && member.cols == 1) return "a scalar signal";
  if (member.cols == 1) return "a " + std::to_string(member.rows) + "-vector signal";
  return "a " + std::to_string(member.rows) + "x" + std::to_string(member.cols) + " matrix signal";
}

}  // namespace ergon::model
