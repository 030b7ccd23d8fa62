// Rewriting, traversal and printing of expressions.

#include "ergon/expr/resolve.h"

#include <cmath>
#include <charconv>
#include <unordered_map>

#include "ergon/expr/builders.h"
#include "ergon/expr/parser.h"
#include "op_math.h"

namespace ergon::expr {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kE = 2.71828182845904523536;

// Bottom-up rebuild shared by substitute() and resolveSymbols(); `memo` keeps shared
// subtrees shared (and the work linear on DAGs).
class Rebuilder {
 public:
  explicit Rebuilder(const std::function<ExprPtr(const Node&)>& replace) : replace_(replace) {}

  ExprPtr run(const ExprPtr& e) {
    if (auto it = memo_.find(e.get()); it != memo_.end()) return it->second;
    ExprPtr result;
    if (e->args.empty()) {
      result = replace_(*e);
      if (!result) result = e;
    } else {
      std::vector<ExprPtr> args;
      args.reserve(e->args.size());
      for (const auto& a : e->args) args.push_back(run(a));
      const std::vector<ExprPtr> operands = args;
      result = make(e->op, std::move(args), e->index);
      // A freshly built node inherits the source position of the node it replaces.
      bool fresh = true;
      for (const auto& a : operands) fresh = fresh && result != a;
      if (fresh && result->position < 0) const_cast<Node&>(*result).position = e->position;
    }
    memo_.emplace(e.get(), result);
    return result;
  }

 private:
  const std::function<ExprPtr(const Node&)>& replace_;
  std::unordered_map<const Node*, ExprPtr> memo_;
};

// The Symbol as written: name or name[i].
std::string symbolText(const Node& n) {
  if (n.symbolIndex == 0) return n.name;
  return n.name + "[" + std::to_string(n.symbolIndex) + "]";
}

// Shortest text that reads back as exactly `v` (finite v), like trying "%.{p}g" for
// p = 1..17 but also choosing plain notation when shorter (25000, not 2.5e+04); to_chars
// keeps it independent of the C locale.
std::string numberText(double v) {
  char buf[40];
  char* end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

// Binding strength of each printed form; higher binds tighter.
enum Level { kOr = 1, kAnd, kCmp, kSum, kProd, kUnary, kPower, kAtom };

const char* functionName(Op op) {
  switch (op) {
    case Op::Sin: return "sin";
    case Op::Cos: return "cos";
    case Op::Tan: return "tan";
    case Op::Asin: return "asin";
    case Op::Acos: return "acos";
    case Op::Atan: return "atan";
    case Op::Exp: return "exp";
    case Op::Log: return "log";
    case Op::Sqrt: return "sqrt";
    case Op::Abs: return "abs";
    case Op::Sign: return "sign";
    case Op::Atan2: return "atan2";
    case Op::Min: return "min";
    case Op::Max: return "max";
    case Op::If: return "if";
    default: return nullptr;
  }
}

// Infix operators: text and level.
bool infixOp(Op op, const char** text, int* level) {
  switch (op) {
    case Op::Or: *text = " || "; *level = kOr; return true;
    case Op::And: *text = " && "; *level = kAnd; return true;
    case Op::Lt: *text = " < "; *level = kCmp; return true;
    case Op::Le: *text = " <= "; *level = kCmp; return true;
    case Op::Gt: *text = " > "; *level = kCmp; return true;
    case Op::Ge: *text = " >= "; *level = kCmp; return true;
    case Op::Eq: *text = " == "; *level = kCmp; return true;
    case Op::Ne: *text = " != "; *level = kCmp; return true;
    case Op::Add: *text = " + "; *level = kSum; return true;
    case Op::Sub: *text = " - "; *level = kSum; return true;
    case Op::Mul: *text = "*"; *level = kProd; return true;
    case Op::Div: *text = "/"; *level = kProd; return true;
    default: return false;
  }
}

// Printer producing text that the parser reads back as the same tree.
class Printer {
 public:
  explicit Printer(const std::function<std::string(const Node&)>& leafName)
      : leafName_(leafName) {}

  // Text of `e` and its level.
  std::string print(const Node& e, int* level) {
    *level = kAtom;
    const char* op = nullptr;
    int opLevel = 0;
    switch (e.op) {
      case Op::Constant: return constantText(e.value, level);
      case Op::Symbol: return symbolText(e);
      case Op::Time: return "t";
      case Op::Variable:
        if (leafName_) return leafName_(e);
        return "y[" + std::to_string(e.index) + "]";
      case Op::Derivative:
        if (leafName_) return leafName_(e);
        return "der(y[" + std::to_string(e.index) + "])";
      case Op::Neg:
      case Op::Not:
        *level = kUnary;
        return std::string(e.op == Op::Neg ? "-" : "!") + operand(*e.args[0], kUnary);
      case Op::Pow:
        *level = kPower;
        return operand(*e.args[0], kAtom) + "^" + operand(*e.args[1], kUnary);
      case Op::Table:
      case Op::TableSlope:
        return std::string(e.op == Op::Table ? "table" : "tableSlope") + "(" +
               std::to_string(e.index) + ", " + operand(*e.args[0], 0) + ")";
      default:
        break;
    }
    if (infixOp(e.op, &op, &opLevel)) {
      *level = opLevel;
      // Left-associative chains need parentheses only on the right; comparisons on both.
      const int leftMin = opLevel == kCmp ? opLevel + 1 : opLevel;
      return operand(*e.args[0], leftMin) + op + operand(*e.args[1], opLevel + 1);
    }
    std::string text = functionName(e.op) ? functionName(e.op) : "?";
    text += "(";
    for (size_t i = 0; i < e.args.size(); ++i) {
      if (i > 0) text += ", ";
      text += operand(*e.args[i], 0);
    }
    return text + ")";
  }

 private:
  // Operand text, parenthesised when it binds less tightly than `minLevel`.
  std::string operand(const Node& e, int minLevel) {
    int level = 0;
    std::string text = print(e, &level);
    if (level < minLevel) return "(" + text + ")";
    return text;
  }

  // Numbers; NaN and infinities are written as divisions that fold back to them.
  static std::string constantText(double v, int* level) {
    if (std::isnan(v)) {
      *level = kProd;
      return "0/0";
    }
    if (std::isinf(v)) {
      *level = kProd;
      return v > 0 ? "1/0" : "-1/0";
    }
    if (std::signbit(v)) {
      *level = kUnary;
      return "-" + numberText(-v);
    }
    return numberText(v);
  }

  const std::function<std::string(const Node&)>& leafName_;
};

}  // namespace

ExprPtr substitute(const ExprPtr& e, const std::function<ExprPtr(const Node& leaf)>& replace) {
  Rebuilder rebuilder(replace);
  return rebuilder.run(e);
}

ExprPtr resolveSymbols(const ExprPtr& e,
                       const std::function<ExprPtr(const Node& symbol)>& lookup) {
  return substitute(e, [&](const Node& leaf) -> ExprPtr {
    if (leaf.op != Op::Symbol) return nullptr;
    if (ExprPtr found = lookup ? lookup(leaf) : nullptr) return found;
    if (leaf.symbolIndex == 0) {
      if (leaf.name == "pi") return constant(kPi);
      if (leaf.name == "e") return constant(kE);
      if (leaf.name == "t") return timeNode();
    }
    throw ParseError(leaf.position < 0 ? 0 : leaf.position,
                     "unknown name '" + symbolText(leaf) + "'");
  });
}

void forEachNode(const ExprPtr& e, const std::function<void(const Node&)>& visit) {
  visit(*e);
  for (const auto& a : e->args) forEachNode(a, visit);
}

bool containsNode(const ExprPtr& e, const std::function<bool(const Node&)>& pred) {
  if (pred(*e)) return true;
  for (const auto& a : e->args)
    if (containsNode(a, pred)) return true;
  return false;
}

int nodeCount(const ExprPtr& e) {
  int count = 1;
  for (const auto& a : e->args) count += nodeCount(a);
  return count;
}

std::string toString(const ExprPtr& e,
                     const std::function<std::string(const Node& leaf)>& leafName) {
  Printer printer(leafName);
  int level = 0;
  return printer.print(*e, &level);
}

}  // namespace ergon::expr
