// Compilation of expressions into a register program, and its evaluation.

#include "ergon/expr/tape.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>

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
  const std::vector<Tape::Instruction> code = std::move(code_);
  return Tape(code, std::move(outputRegisters_), tables_, std::move(recipeSlots_));
}

// The compiled instructions laid out for evaluation: the registers of t, of the leaves of
// each array by slot (runs of consecutive slots, each copied as one block), of the constants
// (one block), then of the operations, which keep only their operator and operands.
Tape::Tape(const std::vector<Instruction>& code, std::vector<int> outputRegisters,
           const Tables* tables, std::vector<std::pair<int, int>> recipeSlots)
    : outputRegisters_(std::move(outputRegisters)),
      registerCount_(static_cast<int>(code.size())),
      tables_(tables) {
  // The leaves of each array as (slot, instruction), the constants, and the operations' count.
  std::vector<std::pair<int, int>> leaves[kSourceCount];
  std::vector<int> registerOf(code.size(), -1);  ///< by instruction: its register
  std::vector<int> constantOf(code.size(), -1);  ///< by instruction: its constant slot
  int time = -1;
  size_t operationCount = 0;
  for (size_t k = 0; k < code.size(); ++k) {
    const Instruction& ins = code[k];
    ERGON_ASSERT(ins.dst == static_cast<int>(k));
    switch (ins.op) {
      case Op::Time:
        time = ins.dst;
        break;
      case Op::Variable:
        leaves[kUnknowns].emplace_back(ins.a, ins.dst);
        break;
      case Op::Derivative:
        leaves[kDerivatives].emplace_back(ins.a, ins.dst);
        break;
      case Op::External:
        leaves[kExternals].emplace_back(ins.a, ins.dst);
        break;
      case Op::Held:
        leaves[kModes].emplace_back(ins.a, ins.dst);
        break;
      case Op::Constant:
        constantOf[k] = static_cast<int>(constants_.size());
        constants_.push_back(ins.value);
        break;
      default:
        ++operationCount;
    }
  }

  // t first, then each array's leaves in slot order, consecutive slots one run.
  int next = 0;
  if (time >= 0) {
    timeRegister_ = next;
    registerOf[static_cast<size_t>(time)] = next++;
  }
  for (int s = 0; s < kSourceCount; ++s) {
    std::sort(leaves[s].begin(), leaves[s].end());
    std::vector<Copy>& runs = copies_[s];
    for (const auto& [slot, instruction] : leaves[s]) {
      if (!runs.empty() && runs.back().from + runs.back().count == slot) {
        ++runs.back().count;
      } else {
        ERGON_ASSERT(runs.empty() || runs.back().from + runs.back().count < slot);
        runs.push_back({slot, next, 1});
      }
      registerOf[static_cast<size_t>(instruction)] = next++;
    }
  }

  // The constants' block, and the recipe slots as slots of it.
  constantBase_ = next;
  for (size_t k = 0; k < code.size(); ++k)
    if (constantOf[k] >= 0) registerOf[k] = constantBase_ + constantOf[k];
  next += static_cast<int>(constants_.size());
  for (const auto& [instruction, recipe] : recipeSlots)
    recipeSlots_.emplace_back(constantOf[static_cast<size_t>(instruction)], recipe);

  // The operations in compile order, their operands renumbered (a table's id kept).
  operationBase_ = next;
  operations_.reserve(operationCount);
  const auto renumbered = [&registerOf](int reg) {
    return reg < 0 ? -1 : registerOf[static_cast<size_t>(reg)];
  };
  for (size_t k = 0; k < code.size(); ++k) {
    const Instruction& ins = code[k];
    if (registerOf[k] >= 0) continue;  // a leaf or constant
    const bool table = ins.op == Op::Table || ins.op == Op::TableSlope;
    operations_.push_back(
        {ins.op, renumbered(ins.a), table ? ins.b : renumbered(ins.b), renumbered(ins.c)});
    registerOf[k] = next++;
  }
  ERGON_ASSERT(next == registerCount_);

  // The outputs' registers renumbered.
  for (int& reg : outputRegisters_)
    reg = renumbered(reg);
}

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

// The leaves and constants copied in as blocks, then one pass over the operations; If
// selects between both computed branches.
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
  // t, and each array's runs of slots read (the array must be there when one is).
  if (timeRegister_ >= 0) r[timeRegister_] = t;
  const double* const from[kSourceCount] = {y, yp, externals, modes};
  static const char* const kMissing[kSourceCount] = {"unknowns", "derivatives", "external values",
                                                     "held relations"};
  for (int s = 0; s < kSourceCount; ++s) {
    const std::vector<Copy>& runs = copies_[s];
    if (runs.empty()) continue;
    if (!from[s])
      throw InternalError(std::string("internal error: tape evaluated without ") + kMissing[s]);
    for (const Copy& run : runs) {
      if (run.count == 1) {
        r[run.to] = from[s][run.from];
      } else {
        std::memcpy(r + run.to, from[s] + run.from,
                    static_cast<size_t>(run.count) * sizeof(double));
      }
    }
  }

  // The constants' block.
  if (!constants_.empty())
    std::memcpy(r + constantBase_, constants_.data(), constants_.size() * sizeof(double));

  // The operations, each writing the register after the previous one's.
  double* dst = r + operationBase_;
  for (const Operation& op : operations_) {
    double v;
    switch (op.op) {
      case Op::If:
        v = detail::truthOf(r[op.a]) ? r[op.b] : r[op.c];
        break;
      case Op::Table:
      case Op::TableSlope: {
        if (!tables_ || op.b >= static_cast<int>(tables_->size()))
          throw InternalError("internal error: table " + std::to_string(op.b) +
                              " is not available for evaluation");
        const Table& table = (*tables_)[static_cast<size_t>(op.b)];
        v = op.op == Op::Table ? table.value(r[op.a]) : table.slope(r[op.a]);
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
        v = detail::applyUnary(op.op, r[op.a]);
        break;
      default:
        v = detail::applyBinary(op.op, r[op.a], r[op.b]);
        break;
    }
    *dst++ = v;
  }
  for (size_t k = 0; k < outputRegisters_.size(); ++k)
    out[k] = r[outputRegisters_[k]];
}

// The instructions rebuilt in register order from the layout.
std::vector<Tape::Instruction> Tape::instructions() const {
  static constexpr Op kLeafOp[kSourceCount] = {Op::Variable, Op::Derivative, Op::External,
                                               Op::Held};
  std::vector<Instruction> out;
  out.reserve(static_cast<size_t>(registerCount_));
  if (timeRegister_ >= 0) out.push_back({Op::Time, timeRegister_});
  for (int s = 0; s < kSourceCount; ++s)
    for (const Copy& run : copies_[s])
      for (int i = 0; i < run.count; ++i)
        out.push_back({kLeafOp[s], run.to + i, run.from + i});
  for (size_t k = 0; k < constants_.size(); ++k) {
    Instruction ins{Op::Constant, constantBase_ + static_cast<int>(k)};
    ins.value = constants_[k];
    out.push_back(ins);
  }
  for (size_t k = 0; k < operations_.size(); ++k) {
    const Operation& op = operations_[k];
    out.push_back({op.op, operationBase_ + static_cast<int>(k), op.a, op.b, op.c});
  }
  return out;
}

// The copy with other recipe values in its constant slots.
Tape Tape::withRecipeValues(const std::vector<double>& recipeValues, const Tables* tables) const {
  Tape copy = *this;
  copy.tables_ = tables;
  for (const auto& [slot, recipe] : recipeSlots_)
    copy.constants_[static_cast<size_t>(slot)] = recipeValues.at(static_cast<size_t>(recipe));
  return copy;
}

bool Tape::usesExternals() const {
  return !copies_[kExternals].empty();
}

}  // namespace ergon::expr
