// Compilation of expressions into a register program, and its evaluation.

#include "ergon/expr/tape.h"

#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "ergon/base/error.h"
#include "ergon/expr/recipe_trace.h"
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

// Emits one instruction per distinct subtree; each instruction writes its own register.
class Compiler {
 public:
  /// Under a recipe trace, `recipeSlots` receives the constant slots with a recipe, and the
  /// trace the merges of equal constants into one slot (interned in `space`, a key of its own).
  Compiler(std::vector<Tape::Instruction>& code, std::vector<std::pair<int, int>>& recipeSlots)
      : code_(code), recipeSlots_(recipeSlots), trace_(activeTrace()) {
    if (trace_) space_ = trace_->newSpace();
  }

  // Register holding the value of `e`. Iterative post-order walk (an explicit stack instead
  // of recursion) so that very deep generated expressions cannot exhaust the call stack.
  // Only nodes with more than one reference can be met twice, so only they are remembered.
  int compile(const ExprPtr& root) {
    ERGON_ASSERT(root != nullptr);
    frames_.clear();
    registers_.clear();
    frames_.push_back({root.get(), 0});
    while (!frames_.empty()) {
      const Node* n = frames_.back().node;
      const size_t next = frames_.back().nextOperand;
      const bool shared = n->references.load(std::memory_order_relaxed) > 1;
      if (next == 0 && shared) {
        if (const int* known = byNode_.find(n)) {
          registers_.push_back(*known);
          frames_.pop_back();
          continue;
        }
      }
      if (next < n->args.size()) {
        ERGON_ASSERT(n->args[next] != nullptr);
        frames_.back().nextOperand = next + 1;
        frames_.push_back({n->args[next].get(), 0});
        continue;
      }
      // Every operand has its register on top of registers_, in order.
      const size_t count = n->args.size();
      const int* operands = registers_.data() + (registers_.size() - count);
      const int reg = emit(instructionFor(*n, operands), n);
      registers_.resize(registers_.size() - count);
      if (shared) byNode_.insert(n, reg);
      registers_.push_back(reg);
      frames_.pop_back();
    }
    ERGON_ASSERT(registers_.size() == 1);
    return registers_.back();
  }

 private:
  // The instruction computing `n` from its operands' registers.
  Tape::Instruction instructionFor(const Node& n, const int* operands) const {
    Tape::Instruction ins{n.op, -1};
    switch (n.op) {
      case Op::Constant:
        ins.value = n.value;
        break;
      case Op::Time:
        break;
      case Op::Variable:
      case Op::Derivative:
      case Op::External:
      case Op::Held:
        ERGON_ASSERT(n.index >= 0);
        ins.a = n.index;
        break;
      case Op::Symbol:
        throw InternalError("internal error: compiling the unresolved name '" + n.name + "'");
      case Op::Table:
      case Op::TableSlope:
        ERGON_ASSERT(n.args.size() == 1 && n.index >= 0);
        ins.a = operands[0];
        ins.b = n.index;
        break;
      default: {
        ERGON_ASSERT(static_cast<int>(n.args.size()) == detail::arityOf(n.op));
        ins.a = operands[0];
        if (n.args.size() > 1) ins.b = operands[1];
        if (n.args.size() > 2) ins.c = operands[2];
      }
    }
    return ins;
  }

  // Reuses the register of an identical instruction, or appends a new one. Under a trace a
  // constant tells the trace its recipe (a constant slot shared by two recipes, or a recipe
  // and a literal, is a merge the trace guards) and a new slot keeps its recipe.
  int emit(Tape::Instruction ins, const Node* n) {
    InstructionKey key{ins.op, ins.a, ins.b, ins.c, 0};
    std::memcpy(&key.valueBits, &ins.value, sizeof(double));
    const int recipe = trace_ && ins.op == Op::Constant ? trace_->recipeOf(n) : -1;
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
  struct Frame {
    const Node* node;
    size_t nextOperand;  ///< operands already walked
  };
  std::vector<Frame> frames_;   ///< the walk's stack, reused between outputs
  std::vector<int> registers_;  ///< registers of walked operands not yet consumed
};

}  // namespace

Tape::Tape(const std::vector<ExprPtr>& outputs, const Tables* tables) : tables_(tables) {
  Compiler compiler(code_, recipeSlots_);
  outputRegisters_.reserve(outputs.size());
  for (const auto& e : outputs)
    outputRegisters_.push_back(compiler.compile(e));
  registerCount_ = static_cast<int>(code_.size());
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
