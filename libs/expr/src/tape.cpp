// Compilation of expressions into a register program, and its evaluation.

#include "ergon/expr/tape.h"

#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "ergon/base/error.h"
#include "ergon/expr/recipe_trace.h"
#include "node_views.h"
#include "op_math.h"
#include "open_hash_map.h"

namespace ergon::expr {

namespace {

// Structural identity of an instruction: equal keys compute equal values.
struct InstructionKey {
  Op op;
  int a, b, c;
  std::uint64_t valueBits;
  bool operator==(const InstructionKey& o) const {
    return op == o.op && a == o.a && b == o.b && c == o.c && valueBits == o.valueBits;
  }
};

struct InstructionKeyHash {
  size_t operator()(const InstructionKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.op) * 0x9E3779B97F4A7C15ull;
    for (std::uint64_t part :
         {static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)),
          static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.b)),
          static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.c)), k.valueBits}) {
      h ^= part + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    }
    return detail::mixBits(h);
  }
};

struct NodeAddressHash {
  size_t operator()(const Node* n) const {
    return detail::mixBits(reinterpret_cast<std::uintptr_t>(n));
  }
};

}  // namespace

// Emits one instruction per distinct subexpression; each instruction writes its own
// register. Trees and arena nodes take the same walk (Walk::compile over a view of either),
// so a node compiles to what its exported tree would.
class TapeCompiler::Walk {
 public:
  /// Under a recipe trace, `recipeSlots` receives the constant slots with a recipe, and the
  /// trace the merges of equal constants into one slot (interned in `space`, a key of its own).
  Walk(std::vector<Tape::Instruction>& code, std::vector<std::pair<int, int>>& recipeSlots)
      : code_(code), recipeSlots_(recipeSlots), trace_(activeTrace()) {
    if (trace_) space_ = trace_->newSpace();
  }

  int compileTree(const ExprPtr& root) {
    ERGON_ASSERT(root != nullptr);
    return compile(TreeSource{{}, *this}, root.get());
  }

  int compileNode(const Graph& g, NodeId root) {
    ERGON_ASSERT(!graph_ || graph_ == &g);  // one graph per tape
    if (!graph_) {
      graph_ = &g;
      registerOfNode_.assign(g.size(), -1);
    }
    ERGON_ASSERT(root < registerOfNode_.size());
    return compile(GraphSource{{&g}, *this}, root);
  }

  int compileConstant(double value, int recipe) {
    Tape::Instruction ins{Op::Constant, -1};
    ins.value = value;
    return emit(ins, recipe);
  }

 private:
  // A tree as the walk reads it: only nodes with more than one reference can be met twice,
  // so only they are remembered.
  struct TreeSource : detail::TreeView {
    Walk& walk;
    static bool shared(Ref n) { return n->references.load(std::memory_order_relaxed) > 1; }
    const int* known(Ref n) const { return walk.byNode_.find(n); }
    void remember(Ref n, int reg) const { walk.byNode_.insert(n, reg); }
    int recipe(Ref n) const { return walk.trace_ ? walk.trace_->recipeOf(n) : -1; }
  };
  // An arena's nodes: a node met again (through a second parent, where its tree is shared
  // too) reuses its register, so the arena's sharing is walked once as the tree's is.
  struct GraphSource : detail::GraphView {
    Walk& walk;
    static bool shared(Ref /*id*/) { return true; }
    const int* known(Ref id) const {
      const int& reg = walk.registerOfNode_[id];
      return reg >= 0 ? &reg : nullptr;
    }
    void remember(Ref id, int reg) const { walk.registerOfNode_[id] = reg; }
    int recipe(Ref id) const { return walk.trace_ ? g->recipeOf(id) : -1; }
  };

  // Register holding the value of `root`. Iterative post-order walk (an explicit stack
  // instead of recursion) so that very deep generated expressions cannot exhaust the call
  // stack.
  template <class Source>
  int compile(const Source& source, typename Source::Ref root) {
    using Ref = typename Source::Ref;
    std::vector<Frame<Ref>>& frames = framesOf(root);
    frames.clear();
    frames.push_back({root, 0});
    registers_.clear();
    while (!frames.empty()) {
      const Ref n = frames.back().node;
      const size_t next = frames.back().nextOperand;
      const bool shared = source.shared(n);
      if (next == 0 && shared) {
        if (const int* known = source.known(n)) {
          registers_.push_back(*known);
          frames.pop_back();
          continue;
        }
      }
      const size_t count = source.arity(n);
      if (next < count) {
        frames.back().nextOperand = next + 1;
        frames.push_back({source.arg(n, next), 0});
        continue;
      }
      // Every operand has its register on top of registers_, in order.
      const int* operands = registers_.data() + (registers_.size() - count);
      const int reg = emit(instructionFor(source, n, operands),
                           source.op(n) == Op::Constant ? source.recipe(n) : -1);
      registers_.resize(registers_.size() - count);
      if (shared) source.remember(n, reg);
      registers_.push_back(reg);
      frames.pop_back();
    }
    ERGON_ASSERT(registers_.size() == 1);
    return registers_.back();
  }

  // The instruction computing `n` from its operands' registers.
  template <class Source>
  static Tape::Instruction instructionFor(const Source& source, typename Source::Ref n,
                                          const int* operands) {
    const Op op = source.op(n);
    const size_t count = source.arity(n);
    Tape::Instruction ins{op, -1};
    switch (op) {
      case Op::Constant:
        ins.value = source.value(n);
        break;
      case Op::Time:
        break;
      case Op::Variable:
      case Op::Derivative:
      case Op::External:
      case Op::Held:
        ERGON_ASSERT(source.index(n) >= 0);
        ins.a = source.index(n);
        break;
      case Op::Symbol:
        throw InternalError("internal error: compiling the unresolved name '" + source.name(n) +
                            "'");
      case Op::Table:
      case Op::TableSlope:
        ERGON_ASSERT(count == 1 && source.index(n) >= 0);
        ins.a = operands[0];
        ins.b = source.index(n);
        break;
      default: {
        ERGON_ASSERT(static_cast<int>(count) == detail::arityOf(op));
        ins.a = operands[0];
        if (count > 1) ins.b = operands[1];
        if (count > 2) ins.c = operands[2];
      }
    }
    return ins;
  }

  // Reuses the register of an identical instruction, or appends a new one. Under a trace a
  // constant tells the trace its recipe (a constant slot shared by two recipes, or a recipe
  // and a literal, is a merge the trace guards) and a new slot keeps its recipe.
  int emit(Tape::Instruction ins, int recipe) {
    InstructionKey key{ins.op, ins.a, ins.b, ins.c, 0};
    std::memcpy(&key.valueBits, &ins.value, sizeof(double));
    if (!trace_ || ins.op != Op::Constant) recipe = -1;
    if (trace_ && ins.op == Op::Constant) trace_->interned(space_, ins.value, recipe);
    if (const int* known = byKey_.find(key)) return *known;
    ins.dst = static_cast<int>(code_.size());
    code_.push_back(ins);
    byKey_.insert(key, ins.dst);
    if (recipe >= 0) recipeSlots_.emplace_back(ins.dst, recipe);
    return ins.dst;
  }

  std::vector<Tape::Instruction>& code_;
  std::vector<std::pair<int, int>>& recipeSlots_;
  RecipeTrace* trace_;
  const void* space_ = nullptr;
  detail::OpenHashMap<const Node*, int, NodeAddressHash> byNode_;
  detail::OpenHashMap<InstructionKey, int, InstructionKeyHash> byKey_;
  const Graph* graph_ = nullptr;     ///< the graph of the nodes compiled, once one is
  std::vector<int> registerOfNode_;  ///< by node id of graph_: its register, -1 when not met
  std::vector<int> registers_;       ///< registers of walked operands not yet consumed
  // The walk's stacks, reused between outputs.
  template <class Ref>
  struct Frame {
    Ref node;
    size_t nextOperand;  ///< operands already walked
  };
  std::vector<Frame<const Node*>> treeFrames_;
  std::vector<Frame<NodeId>> nodeFrames_;
  std::vector<Frame<const Node*>>& framesOf(const Node* /*tree*/) { return treeFrames_; }
  std::vector<Frame<NodeId>>& framesOf(NodeId /*node*/) { return nodeFrames_; }
};

// The compiler's outputs, one by one.
TapeCompiler::TapeCompiler(const Tables* tables)
    : tables_(tables), walk_(std::make_unique<Walk>(code_, recipeSlots_)) {}

TapeCompiler::~TapeCompiler() = default;

void TapeCompiler::add(const ExprPtr& e) {
  outputRegisters_.push_back(walk_->compileTree(e));
}

void TapeCompiler::add(const Graph& graph, NodeId id) {
  outputRegisters_.push_back(walk_->compileNode(graph, id));
}

void TapeCompiler::addConstant(double value, int recipe) {
  outputRegisters_.push_back(walk_->compileConstant(value, recipe));
}

Tape TapeCompiler::finish() {
  walk_.reset();
  return Tape(std::move(code_), std::move(outputRegisters_), tables_, std::move(recipeSlots_));
}

Tape::Tape(std::vector<Instruction> code, std::vector<int> outputRegisters, const Tables* tables,
           std::vector<std::pair<int, int>> recipeSlots)
    : code_(std::move(code)),
      outputRegisters_(std::move(outputRegisters)),
      registerCount_(static_cast<int>(code_.size())),
      tables_(tables),
      recipeSlots_(std::move(recipeSlots)) {}

Tape::Tape(const std::vector<ExprPtr>& outputs, const Tables* tables) {
  TapeCompiler compiler(tables);
  for (const auto& e : outputs)
    compiler.add(e);
  *this = compiler.finish();
}

Tape::Tape(const Graph& graph, const std::vector<NodeId>& outputs, const Tables* tables) {
  TapeCompiler compiler(tables);
  for (const NodeId id : outputs)
    compiler.add(graph, id);
  *this = compiler.finish();
}

// One pass over the instructions; If selects between both computed branches.
void Tape::evaluate(double t, const double* y, const double* yp, double* scratch,
                    double* out) const {
  evaluate(t, y, yp, nullptr, scratch, out);
}

void Tape::evaluate(double t, const double* y, const double* yp, const double* externals,
                    double* scratch, double* out) const {
  evaluate(t, y, yp, externals, nullptr, scratch, out);
}

void Tape::evaluate(double t, const double* y, const double* yp, const double* externals,
                    const double* modes, double* scratch, double* out) const {
  double* r = scratch;
  for (const Instruction& ins : code_) {
    double v;
    switch (ins.op) {
      case Op::Constant:
        v = ins.value;
        break;
      case Op::Time:
        v = t;
        break;
      case Op::Variable:
        if (!y) throw InternalError("internal error: tape evaluated without unknowns");
        v = y[ins.a];
        break;
      case Op::Derivative:
        if (!yp) throw InternalError("internal error: tape evaluated without derivatives");
        v = yp[ins.a];
        break;
      case Op::External:
        if (!externals)
          throw InternalError("internal error: tape evaluated without external values");
        v = externals[ins.a];
        break;
      case Op::Held:
        if (!modes) throw InternalError("internal error: tape evaluated without held relations");
        v = modes[ins.a];
        break;
      case Op::If:
        v = detail::truthOf(r[ins.a]) ? r[ins.b] : r[ins.c];
        break;
      case Op::Table:
      case Op::TableSlope: {
        if (!tables_ || ins.b >= static_cast<int>(tables_->size()))
          throw InternalError("internal error: table " + std::to_string(ins.b) +
                              " is not available for evaluation");
        const Table& table = (*tables_)[static_cast<size_t>(ins.b)];
        v = ins.op == Op::Table ? table.value(r[ins.a]) : table.slope(r[ins.a]);
        break;
      }
      case Op::Neg:
      case Op::Not:
      case Op::Sin:
      case Op::Cos:
      case Op::Tan:
      case Op::Asin:
      case Op::Acos:
      case Op::Atan:
      case Op::Exp:
      case Op::Log:
      case Op::Sqrt:
      case Op::Abs:
      case Op::Sign:
        v = detail::applyUnary(ins.op, r[ins.a]);
        break;
      default:
        v = detail::applyBinary(ins.op, r[ins.a], r[ins.b]);
        break;
    }
    r[ins.dst] = v;
  }
  for (size_t k = 0; k < outputRegisters_.size(); ++k)
    out[k] = r[outputRegisters_[k]];
}

// The constant table and its copy with other recipe values.
std::vector<double> Tape::constants() const {
  std::vector<double> out;
  for (const Instruction& ins : code_)
    if (ins.op == Op::Constant) out.push_back(ins.value);
  return out;
}

Tape Tape::withRecipeValues(const std::vector<double>& recipeValues, const Tables* tables) const {
  Tape copy = *this;
  copy.tables_ = tables;
  for (const auto& [instruction, recipe] : recipeSlots_)
    copy.code_[static_cast<size_t>(instruction)].value =
        recipeValues.at(static_cast<size_t>(recipe));
  return copy;
}

bool Tape::usesExternals() const {
  for (const Instruction& ins : code_)
    if (ins.op == Op::External) return true;
  return false;
}

}  // namespace ergon::expr
