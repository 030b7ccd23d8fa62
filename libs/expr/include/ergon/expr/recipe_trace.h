#pragma once
// Recipes and guards of one build (docs/sweeps.md, "One build for many runs"). While a trace
// is active on a thread, every place that computes a constant from constants made from the
// traced parameters records how (a recipe: the operations on parameter leaves and literals,
// in the order applied), and every decision it takes on such a constant's value records a
// guard with its outcome. Evaluating the recipes with other parameter values gives the bits a
// build with those values folds, as long as every guard has the same outcome; a place that
// reads such a value without keeping its recipe marks the trace as escaped (the build then
// cannot serve other values). Without an active trace nothing is recorded.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "ergon/expr/node.h"

namespace ergon::expr {

/// An operand of a recipe: an earlier recipe (recipe >= 0) or a literal value (recipe -1).
struct RecipeOperand {
  int recipe = -1;
  double literal = 0.0;
};

/// How a guard compares its two sides.
enum class GuardTest : unsigned char {
  Equal,     ///< lhs == rhs (as double ==: -0 equals 0, NaN equals nothing)
  Less,      ///< lhs < rhs
  SameBits,  ///< the same bit pattern (the arena's merge of equal constants)
  Finite,    ///< lhs is finite (rhs unused)
};

/// A decision taken on a traced value, and its outcome in the traced build.
struct Guard {
  RecipeOperand lhs, rhs;
  GuardTest test = GuardTest::Equal;
  bool outcome = false;
  const char* site = "";  ///< where the build decided (for messages)
};

/// A number with the recipe it was computed by (-1: none, a literal or an untraced value);
/// what the linear folding and the linearity test carry under a trace.
struct TracedNumber {
  double value = 0.0;
  int recipe = -1;
};

class RecipeTrace {
 public:
  /// A trace whose leaves are the parameters `names` (hierarchical names, as --set takes).
  explicit RecipeTrace(std::vector<std::string> names);
  RecipeTrace(const RecipeTrace&) = delete;
  RecipeTrace& operator=(const RecipeTrace&) = delete;

  const std::vector<std::string>& parameters() const { return names_; }
  /// The leaf index of parameter `name`, -1 when it is not traced.
  int parameterIndex(const std::string& name) const;
  /// The recipe of parameter `parameter`'s value (made once).
  int leaf(int parameter);
  /// A recipe: `op` applied to `a` (and `b` for an operator of two operands).
  int apply(Op op, RecipeOperand a, RecipeOperand b = {});
  /// Records a decision with its outcome.
  void guard(RecipeOperand lhs, GuardTest test, RecipeOperand rhs, bool outcome, const char* site);
  /// Records a decision taken numerically on values made from recipes (a choice no single
  /// comparison states, such as the index reduction's dummy derivatives): `holds` tells, from
  /// the recipes' values (evaluate), whether a build with those values would decide alike.
  void guardChoice(std::function<bool(const std::vector<double>& recipeValues)> holds,
                   const char* site);
  /// Marks the trace as escaped: `why` says which place read a traced value without keeping
  /// its recipe (the first reason is kept).
  void escape(const std::string& why);
  const std::string& escaped() const { return escaped_; }

  /// The recipe of a tree constant (-1: none).
  int recipeOf(const Node* node) const;
  /// Whether the tree `e` holds a constant with a recipe (each shared node visited once).
  bool holdsRecipe(const ExprPtr& e) const;
  /// Gives a tree constant its recipe (the trace keeps the node alive, so that its address
  /// names it for the trace's lifetime).
  void tag(const ExprPtr& constant, int recipe);
  /// The recipe of the arena constant with bits `bits` of arena `arena` (-1: none).
  int arenaRecipe(const void* arena, std::uint64_t bits) const;
  /// An arena interned the constant `value`; `recipe` is its recipe (-1 for a literal). The
  /// first recipe of a bit pattern stays its recipe; a later one, or a literal, meeting it is
  /// a merge of equal constants and guarded as such.
  void interned(const void* arena, double value, int recipe);
  /// A key for interned() that no arena and no other caller has (a compiled tape's constant
  /// table: its slots are interned like an arena's constants), valid for the trace's life.
  const void* newSpace();

  /// Every recipe's value for parameter values `values` (in parameters() order).
  std::vector<double> evaluate(const std::vector<double>& values) const;
  /// The first guard whose outcome differs with the recipes' values `recipeValues` (from
  /// evaluate), or a merge the arenas would make that the traced build did not: a message,
  /// "" when the traced build decides as a build with those values would.
  std::string broken(const std::vector<double>& recipeValues) const;

  std::size_t recipeCount() const { return steps_.size(); }
  std::size_t guardCount() const { return guards_.size(); }

 private:
  struct Step {
    Op op = Op::Constant;  ///< Constant: the parameter leaf `parameter`
    int parameter = -1;
    RecipeOperand a, b;
  };
  struct ArenaKey {
    const void* arena;
    std::uint64_t bits;
    bool operator==(const ArenaKey& o) const { return arena == o.arena && bits == o.bits; }
  };
  struct ArenaKeyHash {
    std::size_t operator()(const ArenaKey& k) const;
  };
  double operandValue(const RecipeOperand& o, const std::vector<double>& recipeValues) const;
  std::string describe(const RecipeOperand& o) const;

  std::vector<std::string> names_;
  std::vector<int> leaves_;  ///< by parameter: its leaf recipe, -1 before its first use
  std::vector<Step> steps_;
  std::vector<Guard> guards_;
  struct ChoiceGuard {
    std::function<bool(const std::vector<double>&)> holds;
    const char* site;
  };
  std::vector<ChoiceGuard> choices_;
  std::unordered_map<const Node*, int> nodeRecipes_;
  std::vector<ExprPtr> kept_;
  std::unordered_map<ArenaKey, int, ArenaKeyHash> arenaRecipes_;  ///< -1: a literal slot
  std::vector<std::unique_ptr<char>> spaces_;                     ///< the keys newSpace() gave
  std::string escaped_;
};

/// Rewrites trees of a traced build for other parameter values: each constant with a recipe
/// becomes the recipe's value, every node above one is made again as it was (the same
/// operator and operands, no folding: the traced build's decisions stand, which the guards
/// check), and the rest is shared. Shared subtrees are rewritten once per rewriter, so one
/// rewriter serves all the expressions of one model.
class RecipeRewriter {
 public:
  RecipeRewriter(const RecipeTrace& trace, const std::vector<double>& recipeValues);
  ExprPtr operator()(const ExprPtr& e);

 private:
  const RecipeTrace& trace_;
  const std::vector<double>& values_;
  std::unordered_map<const Node*, ExprPtr> memo_;
};

namespace detail {
extern thread_local RecipeTrace* activeRecipeTrace;
}  // namespace detail

/// The trace of the build on this thread, null when none (the usual case).
inline RecipeTrace* activeTrace() {
  return detail::activeRecipeTrace;
}

/// Makes `trace` the thread's active trace for the scope's lifetime.
class TraceScope {
 public:
  explicit TraceScope(RecipeTrace& trace);
  ~TraceScope();
  TraceScope(const TraceScope&) = delete;
  TraceScope& operator=(const TraceScope&) = delete;

 private:
  RecipeTrace* previous_;
};

// Traced arithmetic and decisions: what the folding sites call under a trace. Each records a
// recipe (or a guard) only when an operand has one.
namespace traced {
/// The recipe operand of a tree constant.
RecipeOperand operandOf(const RecipeTrace& trace, const ExprPtr& constant);
/// a op b (b unused for one-operand operators), the result carrying its recipe.
TracedNumber apply(Op op, TracedNumber a, TracedNumber b = {});
/// value == than, recorded as a guard when `value` has a recipe.
bool equals(TracedNumber value, double than, const char* site);
/// value < than, recorded likewise.
bool less(TracedNumber value, double than, const char* site);
/// Whether `value` is finite, recorded likewise.
bool finite(TracedNumber value, const char* site);
}  // namespace traced

}  // namespace ergon::expr
