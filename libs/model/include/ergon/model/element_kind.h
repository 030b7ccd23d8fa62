#pragma once
// The kinds of element a component can hold, and what each kind accepts.

#include <optional>
#include <string>
#include <vector>

namespace ergon::model {

enum class ElementKind {
  // Power elements (bond-graph elements)
  Se,
  Sf,  ///< effort and flow sources; controlled when their value uses signal inputs
  C,
  I,
  R,  ///< storage and dissipation, scalar or matrix, linear or nonlinear
  TF,
  GY,  ///< transformer and gyrator with constant modulus (scalar or matrix)
  MTF,
  MGY,           ///< modulated: the modulus may use signal inputs
  ZeroJunction,  ///< "0": common effort, flows sum to zero
  OneJunction,   ///< "1": common flow, efforts sum to zero
  PowerPort,     ///< external power port of a component (inside view)
  // Signal elements
  SignalInput,   ///< external signal input port of a component (inside view)
  SignalOutput,  ///< external signal output port of a component (inside view)
  Bundle,        ///< external port of a component bundling named power bonds and signals
                 ///< (inside view; see bundle.h): one connection outside joins them all
  Expression,    ///< out = expression of named inputs
  Gain,          ///< out = k * in
  Sum,           ///< out = sum of signed inputs ("signs": "+-+")
  Integrator,    ///< out' = in, out(0) = x0
  Table,         ///< out = piecewise-linear table of in (or of t when "in" is unconnected)
  Ipc,           ///< exchange with another program at each output time: its inputs are
                 ///< sent, the values that come back ("returns") are its outputs
  // Hierarchy
  Component,  ///< instance of a component document
};

/// The name used in files ("Se", "0", "expr", "component", ...).
std::string kindName(ElementKind kind);
/// Inverse of kindName; empty when unknown.
std::optional<ElementKind> kindFromName(const std::string& name);
/// Every kind name, for error messages ("expected one of ...").
std::vector<std::string> allKindNames();

bool isPowerElement(ElementKind kind);  ///< has power ports (bonds attach)
bool isJunction(ElementKind kind);
bool isSignalBlock(ElementKind kind);
/// Power port names of a kind: {"p"} for one-ports, {"p1","p2"} for two-ports, {} for
/// junctions (their ports are made by the bonds) and non-power kinds.
const std::vector<std::string>& powerPortNames(ElementKind kind);
/// The property keys a kind accepts, in the canonical order of the file format.
const std::vector<std::string>& propertyKeys(ElementKind kind);

}  // namespace ergon::model
