#include "ergon/model/element_kind.h"

#include <array>
#include <string_view>
#include <utility>

namespace ergon::model {

namespace {

// File names of the kinds, in declaration order (views, so that a name is told apart by its
// length first).
constexpr std::array<std::pair<ElementKind, std::string_view>, 22> kKindNames = {{
    {ElementKind::Se, "Se"},
    {ElementKind::Sf, "Sf"},
    {ElementKind::C, "C"},
    {ElementKind::I, "I"},
    {ElementKind::R, "R"},
    {ElementKind::TF, "TF"},
    {ElementKind::GY, "GY"},
    {ElementKind::MTF, "MTF"},
    {ElementKind::MGY, "MGY"},
    {ElementKind::ZeroJunction, "0"},
    {ElementKind::OneJunction, "1"},
    {ElementKind::PowerPort, "port"},
    {ElementKind::SignalInput, "input"},
    {ElementKind::SignalOutput, "output"},
    {ElementKind::Bundle, "bundle"},
    {ElementKind::Expression, "expr"},
    {ElementKind::Gain, "gain"},
    {ElementKind::Sum, "sum"},
    {ElementKind::Integrator, "integrator"},
    {ElementKind::Table, "table"},
    {ElementKind::Ipc, "ipc"},
    {ElementKind::Component, "component"},
}};

}  // namespace

std::string kindName(ElementKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return std::string(name);
  return "?";
}

std::optional<ElementKind> kindFromName(const std::string& name) {
  for (const auto& [k, n] : kKindNames)
    if (name == n) return k;
  return std::nullopt;
}

std::vector<std::string> allKindNames() {
  std::vector<std::string> names;
  for (size_t i = 0; i < kKindNames.size(); ++i)
    names.emplace_back(kKindNames[i].second);
  return names;
}

bool isPowerElement(ElementKind kind) {
  switch (kind) {
    case ElementKind::Se:
    case ElementKind::Sf:
    case ElementKind::C:
    case ElementKind::I:
    case ElementKind::R:
    case ElementKind::TF:
    case ElementKind::GY:
    case ElementKind::MTF:
    case ElementKind::MGY:
    case ElementKind::ZeroJunction:
    case ElementKind::OneJunction:
    case ElementKind::PowerPort:
      return true;
    default:
      return false;
  }
}

bool isJunction(ElementKind kind) {
  return kind == ElementKind::ZeroJunction || kind == ElementKind::OneJunction;
}

bool isSignalBlock(ElementKind kind) {
  switch (kind) {
    case ElementKind::SignalInput:
    case ElementKind::SignalOutput:
    case ElementKind::Expression:
    case ElementKind::Gain:
    case ElementKind::Sum:
    case ElementKind::Integrator:
    case ElementKind::Table:
    case ElementKind::Ipc:
      return true;
    default:
      return false;
  }
}

const std::vector<std::string>& powerPortNames(ElementKind kind) {
  static const std::vector<std::string> none, one = {"p"}, two = {"p1", "p2"};
  switch (kind) {
    case ElementKind::Se:
    case ElementKind::Sf:
    case ElementKind::C:
    case ElementKind::I:
    case ElementKind::R:
      return one;
    case ElementKind::TF:
    case ElementKind::GY:
    case ElementKind::MTF:
    case ElementKind::MGY:
      return two;
    default:
      return none;
  }
}

const std::vector<std::string>& propertyKeys(ElementKind kind) {
  static const std::vector<std::string> none;
  static const std::vector<std::string> se = {"e"}, sf = {"f"};
  static const std::vector<std::string> c = {"C", "e", "q0", "q"}, i = {"I", "f", "p0"};
  static const std::vector<std::string> r = {"R", "e", "f"};
  static const std::vector<std::string> tf = {"m"}, gy = {"r"};
  static const std::vector<std::string> expr = {"expr", "shape"}, gain = {"k", "shape"};
  static const std::vector<std::string> sum = {"signs", "shape"};
  static const std::vector<std::string> integrator = {"x0", "shape"},
                                        table = {"data", "file", "interpolation"};
  static const std::vector<std::string> signalPort = {"shape"};
  static const std::vector<std::string> bundle = {"type", "members"};
  static const std::vector<std::string> component = {"ref"};
  static const std::vector<std::string> ipc = {"returns", "script"};
  switch (kind) {
    case ElementKind::Se:
      return se;
    case ElementKind::Sf:
      return sf;
    case ElementKind::C:
      return c;
    case ElementKind::I:
      return i;
    case ElementKind::R:
      return r;
    case ElementKind::TF:
    case ElementKind::MTF:
      return tf;
    case ElementKind::GY:
    case ElementKind::MGY:
      return gy;
    case ElementKind::Expression:
      return expr;
    case ElementKind::Gain:
      return gain;
    case ElementKind::Sum:
      return sum;
    case ElementKind::Integrator:
      return integrator;
    case ElementKind::Table:
      return table;
    case ElementKind::Component:
      return component;
    case ElementKind::Ipc:
      return ipc;
    case ElementKind::SignalInput:
    case ElementKind::SignalOutput:
      return signalPort;
    case ElementKind::Bundle:
      return bundle;
    default:
      return none;
  }
}

}  // namespace ergon::model
