#pragma once
// Flattening a component hierarchy into an equation system and a flat bond graph.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ergon/dae/equation_system.h"
#include "ergon/model/component_library.h"
#include "ergon/model/document.h"

namespace ergon::dae {

/// One power element of the flat bond graph (for causality analysis and diagnostics).
struct FlatElement {
  std::string path;  ///< "cell1.spring"
  model::ElementKind kind;
  std::vector<int> bonds;  ///< attached bonds, in port order (p1, p2 for two-ports)
};

/// One scalar-or-vector bond of the flat bond graph.
struct FlatBond {
  int from = -1, to = -1;  ///< FlatElement indices; power positive from -> to
  int dim = 1;
  int effort = -1;  ///< index of the unknown e[1] (e[k] = effort + 2*(k-1))
  int flow = -1;    ///< index of the unknown f[1] (f[k] = flow + 2*(k-1))
  /// Where the bond is drawn: the instance path of the component holding it ("" for the
  /// top) and its index in that component's `bonds` (the editor maps causality back).
  std::string owner;
  int documentBond = -1;
};

struct FlatGraph {
  std::vector<FlatElement> elements;
  std::vector<FlatBond> bonds;
};

/// A named run output: its expression over the unknowns of the equation system.
struct OutputDefinition {
  std::string name;
  expr::ExprPtr expr;
};

/// An event of the top component (model::EventAction) over the flat system's unknowns.
struct FlatEvent {
  std::string when;         ///< the condition as written
  expr::ExprPtr condition;  ///< one comparison (checked when the model runs)
  std::vector<std::pair<int, expr::ExprPtr>> reinit;  ///< (flat unknown, its new value)
};

/// An IPC block (kind "ipc"): at each output time the run sends its inputs to another
/// program and holds what comes back as its outputs (External leaves) until the next time.
struct IpcBlock {
  std::string path;                      ///< "visual"
  std::string script;                    ///< the peer's script, absolute ("" when not given)
  std::vector<std::string> inputNames;   ///< sent, in this order
  std::vector<expr::ExprPtr> inputs;     ///< their values over the flat system's unknowns
  std::vector<std::string> returnNames;  ///< received, in this order
  int firstSlot = 0;                     ///< External slots firstSlot .. + returnNames.size()
};

/// A parameter's value that is not a scalar: a vector (n x 1) or a matrix, row-major.
struct ArrayParameter {
  int rows = 0, cols = 0;
  std::vector<double> data;
};

struct FlatModel {
  FlatSystem system;
  FlatGraph graph;
  std::vector<OutputDefinition> outputs;     ///< the top component's declared outputs
  std::vector<FlatEvent> events;             ///< the top component's events
  int elementCount = 0;                      ///< all elements, every level, blocks included
  std::map<std::string, double> parameters;  ///< every scalar parameter by hierarchical name
  std::map<std::string, ArrayParameter> arrayParameters;  ///< every vector and matrix one
  /// Every text parameter ('...' in the file) by hierarchical name, without the quotes.
  std::map<std::string, std::string> textParameters;
  std::vector<IpcBlock> ipcBlocks;  ///< in the order of their External slots
  int externalCount = 0;            ///< External slots in use
};

struct FlattenOptions {
  /// Parameter overrides by hierarchical name ("k", "cell1.k"), numeric.
  std::map<std::string, double> overrides;
  /// Vector and matrix overrides (--set r0=[1,2,3]) by hierarchical name; each must have the
  /// shape of the value it replaces.
  std::map<std::string, ArrayParameter> arrayOverrides;
};

/// Flattens `top` (loaded from `file`), resolving component references through `library`.
/// Throws InputError naming the file, component path and element for every modelling error:
/// dangling or doubly connected ports, mismatched vector sizes, undefined names, bad
/// expressions (with their position), recursive components.
FlatModel flatten(const model::Component& top, const std::string& file,
                  model::ComponentLibrary& library, const FlattenOptions& options = {});
/// The same for a top component handed over: the parts of it that the flattening has read
/// are freed as it goes (its bonds once connected), so that a large model's document and its
/// flat model are not all alive at once. What is left of `top` is only to be destroyed.
FlatModel flatten(model::Component&& top, const std::string& file, model::ComponentLibrary& library,
                  const FlattenOptions& options = {});

}  // namespace ergon::dae
