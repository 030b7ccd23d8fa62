#pragma once
// The laws of the element kinds: the equations each power element and signal block adds to
// the flat system, in one table by kind. A new kind of element adds its law here; the
// flattening gives every law the same context (its bonds, its unknowns, its properties as
// expressions in the model's arena) and keeps what it writes.

#include <map>
#include <string>
#include <vector>

#include "ergon/expr/graph.h"
#include "ergon/model/document.h"
#include "ergon/model/element_kind.h"

namespace ergon::dae::detail {

/// A matrix of nodes of the model's expression arena (rows x cols, row-major); scalars are
/// 1 x 1, vectors n x 1.
struct NodeMatrix {
  int rows = 0, cols = 0;
  std::vector<expr::NodeId> data;  ///< row-major

  NodeMatrix() = default;
  NodeMatrix(int r, int c) : rows(r), cols(c), data(static_cast<size_t>(r * c), expr::kNoNode) {}
  expr::NodeId at(int r, int c) const { return data[static_cast<size_t>(r * cols + c)]; }
  bool isScalar() const { return rows == 1 && cols == 1; }
  bool empty() const { return data.empty(); }
  int size() const { return rows * cols; }
  bool sameShape(const NodeMatrix& o) const { return rows == o.rows && cols == o.cols; }
};

/// Names an element's expressions may use besides parameters and its signal inputs: its own
/// variables ("q" of a C, "f" of an R), each a vector of its components.
using LocalValues = std::map<std::string, std::vector<expr::NodeId>>;

/// What a law reads of its element and the flattening, and where it writes its equations.
/// A law writes its equations straight into the model's arena (graph()), with the arena's
/// folding builders; the property expressions and signals it reads come into the arena as
/// the context reads them.
class ElementLawContext {
 public:
  virtual ~ElementLawContext() = default;
  virtual const model::Element& element() const = 0;
  /// The model's expression arena, where every node a law reads or makes lives.
  virtual expr::Graph& graph() = 0;

  // The bonds at the element's power ports, in port order (p1, p2 for two-ports).
  virtual int bondCount() const = 0;
  /// Components of the bond at port `port` (0-based).
  virtual int bondDim(int port) const = 0;
  /// Effort and flow component k (0-based) of the bond at `port`, as the bond has them
  /// (power positive along the bond).
  virtual expr::NodeId effort(int port, int k) = 0;
  virtual expr::NodeId flow(int port, int k) = 0;
  /// +1 when the bond at `port` points into the element, -1 when out of it.
  virtual double powerSign(int port) const = 0;

  /// Component k of the element's own unknown (q of a C, p of an I, a block's output), and
  /// its time derivative.
  virtual expr::NodeId own(int k) = 0;
  virtual expr::NodeId ownRate(int k) = 0;

  /// Property `key` as a matrix of expressions. They see `locals`, then (with `withInputs`)
  /// the element's signal inputs, then parameters; an undefined name is an error that names
  /// the element and the property.
  virtual NodeMatrix matrix(const std::string& key, const LocalValues& locals, bool withInputs) = 0;
  /// The signal connected to input `name` ("" for the only input): a scalar, vector or matrix.
  virtual NodeMatrix input(const std::string& name) = 0;
  /// A signal block's output unknowns in the shape of its output (with `rates`, their time
  /// derivatives).
  virtual NodeMatrix signalOutput(bool rates) = 0;
  /// Whether any signal is connected to the element.
  virtual bool hasInputConnected() const = 0;
  /// The element's table (from "data" or "file"), as a table id of the flat system.
  virtual int table() = 0;

  /// Adds residual = 0 to the flat system; `what` describes it in listings and messages.
  virtual void equation(expr::NodeId residual, const char* what) = 0;
  /// Throws the model error `message` about the element.
  [[noreturn]] virtual void fail(const std::string& message) = 0;
};

/// The description of a rigid C's constraint equation (listings, and how the build finds them).
inline constexpr const char* kRigidConstraint = "rigid C: constraint q(inputs) = 0";

/// Whether `e` is a rigid C (a position-level constraint): a C with a displacement "q" given
/// as an expression of its signal inputs. It has no state of its own.
bool isRigidStorage(const model::Element& e);

/// Writes the equations of one element.
using ElementLaw = void (*)(ElementLawContext& context);

/// The law of `kind`, or nullptr for kinds that add no equations of their own (component
/// instances, signal ports, ipc blocks).
ElementLaw elementLaw(model::ElementKind kind);

}  // namespace ergon::dae::detail
