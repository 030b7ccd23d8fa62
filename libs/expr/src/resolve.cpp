// Rewriting, traversal and printing of expressions.

#include "ergon/expr/resolve.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <unordered_map>

#include "ergon/expr/builders.h"
#include "ergon/expr/parser.h"
#include "node_alloc.h"
#include "op_math.h"

namespace ergon::expr {

const char* functionName(Op op) {
  switch (op) {
    case Op::Sin:
      return "sin";
    case Op::Cos:
      return "cos";
    case Op::Tan:
      return "tan";
    case Op::Asin:
      return "asin";
    case Op::Acos:
      return "acos";
    case Op::Atan:
      return "atan";
    case Op::Exp:
      return "exp";
    case Op::Log:
      return "log";
    case Op::Sqrt:
      return "sqrt";
    case Op::Abs:
      return "abs";
    case Op::Sign:
      return "sign";
    case Op::Atan2:
      return "atan2";
    case Op::Min:
      return "min";
    case Op::Max:
      return "max";
    case Op::If:
      return "if";
    default:
      return nullptr;
  }
}

std::string symbolText(const Node& n) {
  if (n.symbolIndex == 0) return n.name;
  if (n.symbolColumn != 0)
    return n.name + "[" + std::to_string(n.symbolIndex) + ", " + std::to_string(n.symbolColumn) +
           "]";
  return n.name + "[" + std::to_string(n.symbolIndex) + "]";
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kE = 2.71828182845904523536;

// Bottom-up rebuild shared by substitute() and resolveSymbols(); `memo` keeps shared
// subtrees shared (and the work linear on DAGs).
class Rebuilder {
 public:
  /// keepUnchanged: a subtree in which nothing was replaced is returned as it is (for trees
  /// already built by the folding builders); otherwise every operator is rebuilt (folding
  /// parsed text).
  Rebuilder(const std::function<ExprPtr(const Node&)>& replace, bool keepUnchanged)
      : replace_(replace), keepUnchanged_(keepUnchanged) {}

  ExprPtr run(const ExprPtr& e) {
    ExprPtr rebuilt = visit(e, 0);
    return rebuilt ? rebuilt : e;
  }

 private:
  // An operator whose operands are being rebuilt; theirs are results_[firstResult, ...).
  struct Frame {
    const ExprPtr* node;
    size_t firstResult;
    size_t count;  ///< operands
    bool shared;   ///< more than one owner: the result goes to the memo
  };

  // Recursion is fastest for the usual small trees, so the first kRecursion levels recurse;
  // a subtree below them is rebuilt with a stack of its own (visitDeep).
  static constexpr int kRecursion = 64;

  // The rebuilt `e`, or nullptr when it stays as it is (an unchanged subtree with
  // keepUnchanged, or a leaf not replaced), so that unchanged parts cost no reference counts.
  // `depth`: the levels of recursion above.
  ExprPtr visit(const ExprPtr& e, int depth) {
    // Leaves go straight to `replace` (cheaper than a memo lookup; a shared leaf, such as an
    // unknown's, is met once per use).
    if (e->args.empty()) {
      ExprPtr result = replace_(*e);
      return result == e ? nullptr : result;
    }
    if (depth >= kRecursion) return visitDeep(e);
    // A node with a single owner is reached only through its one parent, so it needs no memo.
    const bool shared = e.use_count() > 1;
    if (shared) {
      if (const ExprPtr* known = find(e.get())) return *known;
    }
    ExprPtr args[Operands::kCapacity];
    const size_t count = e->args.size();
    for (size_t k = 0; k < count; ++k)
      args[k] = visit(e->args[k], depth + 1);
    ExprPtr result = rebuild(e, args, count);
    if (shared) remember(e.get(), result);
    return result;
  }

  // visit() without recursion: each operator waits on frames_ while its operands are
  // rebuilt, left to right, onto results_.
  ExprPtr visitDeep(const ExprPtr& root) {
    enter(root);
    while (!frames_.empty()) {
      const Frame& top = frames_.back();
      const size_t done = results_.size() - top.firstResult;
      if (done < top.count) {
        enter((*top.node)->args[done]);
        continue;
      }
      const Frame frame = frames_.pop();
      ExprPtr result = rebuild(*frame.node, &results_[frame.firstResult], frame.count);
      results_.truncate(frame.firstResult);
      if (frame.shared) remember(frame.node->get(), result);
      results_.push_back(std::move(result));
    }
    return results_.pop();
  }

  // For visitDeep(): a leaf or a shared subtree already rebuilt gives its result at once; an
  // operator gets a frame.
  void enter(const ExprPtr& e) {
    // Leaves go straight to `replace` (cheaper than a memo lookup; a shared leaf, such as an
    // unknown's, is met once per use).
    if (e->args.empty()) {
      ExprPtr result = replace_(*e);
      results_.push_back(result == e ? nullptr : std::move(result));
      return;
    }
    // A node with a single owner is reached only through its one parent, so it needs no memo.
    const bool shared = e.use_count() > 1;
    if (shared) {
      if (const ExprPtr* known = find(e.get())) {
        results_.push_back(*known);
        return;
      }
    }
    frames_.push_back({&e, results_.size(), e->args.size(), shared});
  }

  // The operator `e` over its `count` rebuilt operands `args` (nullptr: unchanged, filled in
  // here): rebuilt when an operand changed (always, without keepUnchanged), else nullptr.
  ExprPtr rebuild(const ExprPtr& e, ExprPtr* args, size_t count) {
    bool changed = false;
    for (size_t k = 0; k < count; ++k)
      changed = changed || args[k] != nullptr;
    if (!changed && keepUnchanged_) return nullptr;
    // A matrix function belongs to expandMatrix (matrix_expression.h); a scalar rewrite
    // refuses it as input.
    if (e->op == Op::Call)
      throw ParseError(e->position < 0 ? 0 : e->position,
                       literal::isCell(*e)
                           ? std::string("a vector or matrix literal is not allowed here")
                           : "function '" + excerpt(e->name) +
                                 "' takes vectors or matrices, which are not allowed here");
    for (size_t k = 0; k < count; ++k)
      if (!args[k]) args[k] = e->args[k];
    ExprPtr result = detail::make(e->op, args, count, e->index);
    // A freshly built node inherits the source position of the node it replaces.
    bool fresh = true;
    for (size_t k = 0; k < count; ++k)
      fresh = fresh && result != args[k];
    if (fresh && result->position < 0) const_cast<Node&>(*result).position = e->position;
    return result;
  }

  // Memo of rebuilt subtrees: a short list for the usual small trees, a hash map beyond.
  static constexpr size_t kSmall = 24;
  const ExprPtr* find(const Node* n) const {
    if (memo_.empty()) {
      for (size_t k = 0; k < smallCount_; ++k)
        if (small_[k].first == n) return &small_[k].second;
      return nullptr;
    }
    auto it = memo_.find(n);
    return it == memo_.end() ? nullptr : &it->second;
  }
  void remember(const Node* n, const ExprPtr& value) {
    if (memo_.empty() && smallCount_ < kSmall) {
      small_[smallCount_++] = {n, value};
      return;
    }
    if (memo_.empty())
      for (size_t k = 0; k < smallCount_; ++k)
        memo_.emplace(small_[k].first, small_[k].second);
    memo_.emplace(n, value);
  }

  const std::function<ExprPtr(const Node&)>& replace_;
  bool keepUnchanged_;
  std::pair<const Node*, ExprPtr> small_[kSmall];
  size_t smallCount_ = 0;
  std::unordered_map<const Node*, ExprPtr> memo_;
  detail::WalkStack<Frame> frames_;
  detail::WalkStack<ExprPtr> results_;
};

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

// Infix operators: text and level.
bool infixOp(Op op, const char** text, int* level) {
  switch (op) {
    case Op::Or:
      *text = " || ";
      *level = kOr;
      return true;
    case Op::And:
      *text = " && ";
      *level = kAnd;
      return true;
    case Op::Lt:
      *text = " < ";
      *level = kCmp;
      return true;
    case Op::Le:
      *text = " <= ";
      *level = kCmp;
      return true;
    case Op::Gt:
      *text = " > ";
      *level = kCmp;
      return true;
    case Op::Ge:
      *text = " >= ";
      *level = kCmp;
      return true;
    case Op::Eq:
      *text = " == ";
      *level = kCmp;
      return true;
    case Op::Ne:
      *text = " != ";
      *level = kCmp;
      return true;
    case Op::Add:
      *text = " + ";
      *level = kSum;
      return true;
    case Op::Sub:
      *text = " - ";
      *level = kSum;
      return true;
    case Op::Mul:
      *text = "*";
      *level = kProd;
      return true;
    case Op::Div:
      *text = "/";
      *level = kProd;
      return true;
    default:
      return false;
  }
}

// Printer producing text that the parser reads back as the same tree. Writes into one
// buffer, so the cost is linear in the length of the text; without recursion: what remains
// to be written waits on a stack, operands and the fixed texts between them.
class Printer {
 public:
  Printer(const std::function<std::string(const Node&)>& leafName, std::string& out)
      : leafName_(leafName), out_(out) {}

  // Appends the text of `e`.
  void write(const Node& e) {
    pending_.push_back({&e, 0, nullptr});
    while (!pending_.empty()) {
      const Item item = pending_.pop();
      if (!item.node) {
        out_ += item.text;
        continue;
      }
      // An operand that binds less tightly than its place asks is parenthesised.
      if (levelOf(*item.node) < item.minLevel) {
        out_ += '(';
        pending_.push_back({nullptr, 0, ")"});
      }
      writeNode(*item.node);
    }
  }

 private:
  // Something still to write: an operand (`node`, parenthesised below `minLevel`) or text.
  struct Item {
    const Node* node;
    int minLevel;
    const char* text;
  };

  // Writes what comes before the first operand of `e` and queues the rest: the items are
  // pushed last first.
  void writeNode(const Node& e) {
    const char* op = nullptr;
    int opLevel = 0;
    switch (e.op) {
      case Op::Constant:
        out_ += constantText(e.value);
        return;
      case Op::Symbol:
        out_ += symbolText(e);
        return;
      case Op::Time:
        out_ += 't';
        return;
      case Op::External:
        out_ += "external(" + e.name + ")";
        return;
      case Op::Held:
        out_ += "held(" + std::to_string(e.index) + ")";
        return;
      case Op::Variable:
        out_ += leafName_ ? leafName_(e) : "y[" + std::to_string(e.index) + "]";
        return;
      case Op::Derivative:
        out_ += leafName_ ? leafName_(e) : "der(y[" + std::to_string(e.index) + "])";
        return;
      case Op::Neg:
      case Op::Not:
        out_ += e.op == Op::Neg ? '-' : '!';
        operand(*e.args[0], kUnary);
        return;
      case Op::Pow:
        operand(*e.args[1], kUnary);
        text("^");
        operand(*e.args[0], kAtom);
        return;
      case Op::Table:
      case Op::TableSlope:
        out_ += e.op == Op::Table ? "table(" : "tableSlope(";
        out_ += std::to_string(e.index) + ", ";
        text(")");
        operand(*e.args[0], 0);
        return;
      default:
        break;
    }
    if (infixOp(e.op, &op, &opLevel)) {
      // Left-associative chains need parentheses only on the right; comparisons on both.
      operand(*e.args[1], opLevel + 1);
      text(op);
      operand(*e.args[0], opLevel == kCmp ? opLevel + 1 : opLevel);
      return;
    }
    if (literal::isLiteral(e)) {
      writeLiteral(e);
      return;
    }
    if (e.op == Op::Call)
      out_ += e.name;
    else
      out_ += functionName(e.op) ? functionName(e.op) : "?";
    out_ += '(';
    text(")");
    for (size_t i = e.args.size(); i-- > 0;) {
      operand(*e.args[i], 0);
      if (i > 0) text(", ");
    }
  }

  // A literal as written, "[a, b]" or "[[a, b], [c, d]]" (parser.h): the items of its chain
  // of cells, queued last first. An entry whose text may start with a literal is
  // parenthesised (written bare, "[[1, 2]*v, 3]" would read as a matrix's rows).
  void writeLiteral(const Node& head) {
    std::vector<const Node*> items;
    for (const Node* cell = &head; cell;
         cell = cell->args.size() > 1 ? cell->args[1].get() : nullptr)
      items.push_back(cell->args[0].get());
    const bool rows = head.name == literal::kMatrix;
    out_ += '[';
    text("]");
    for (size_t k = items.size(); k-- > 0;) {
      const bool group = !rows && startsWithLiteral(*items[k]);
      if (group) text(")");
      operand(*items[k], 0);
      if (group) text("(");
      if (k > 0) text(", ");
    }
  }

  // Whether the text of `e` may start with a literal: it is one, or its leftmost operand
  // is (whether or not that operand gets parentheses).
  static bool startsWithLiteral(const Node& e) {
    const Node* n = &e;
    const char* op = nullptr;
    int level = 0;
    while (!literal::isLiteral(*n)) {
      if (n->op != Op::Pow && !infixOp(n->op, &op, &level)) return false;
      n = n->args[0].get();
    }
    return true;
  }

  void operand(const Node& e, int minLevel) { pending_.push_back({&e, minLevel, nullptr}); }
  void text(const char* t) { pending_.push_back({nullptr, 0, t}); }

  // How tightly the printed form of `e` binds.
  static int levelOf(const Node& e) {
    const char* op = nullptr;
    int opLevel = 0;
    if (infixOp(e.op, &op, &opLevel)) return opLevel;
    switch (e.op) {
      case Op::Constant:
        if (std::isnan(e.value) || std::isinf(e.value)) return kProd;
        return std::signbit(e.value) ? kUnary : kAtom;
      case Op::Neg:
      case Op::Not:
        return kUnary;
      case Op::Pow:
        return kPower;
      default:
        return kAtom;
    }
  }

  // Numbers; NaN and infinities are written as divisions that fold back to them.
  static std::string constantText(double v) {
    if (std::isnan(v)) return "0/0";
    if (std::isinf(v)) return v > 0 ? "1/0" : "-1/0";
    if (std::signbit(v)) return "-" + numberText(-v);
    return numberText(v);
  }

  const std::function<std::string(const Node&)>& leafName_;
  std::string& out_;
  detail::WalkStack<Item> pending_;
};

// Tree size of `root` (shared subtrees counted at each use), saturating at INT_MAX; memoised
// per node so that it stays linear on DAGs. Bottom-up without recursion: a node is counted
// once its operands are (`ready`).
int countNodes(const Node& root) {
  std::unordered_map<const Node*, int> memo;
  struct Pending {
    const Node* node;
    bool ready;
  };
  detail::WalkStack<Pending> pending;
  pending.push_back({&root, false});
  while (!pending.empty()) {
    Pending& top = pending.back();
    const Node* n = top.node;
    if (memo.count(n)) {
      pending.pop();
      continue;
    }
    if (!top.ready) {
      top.ready = true;
      for (const auto& a : n->args)
        pending.push_back({a.get(), false});
      continue;
    }
    pending.pop();
    long long count = 1;
    for (const auto& a : n->args)
      count = std::min<long long>(count + memo.at(a.get()), INT_MAX);
    memo.emplace(n, static_cast<int>(count));
  }
  return memo.at(&root);
}

}  // namespace

ExprPtr substitute(const ExprPtr& e, const std::function<ExprPtr(const Node& leaf)>& replace) {
  Rebuilder rebuilder(replace, true);
  return rebuilder.run(e);
}

ExprPtr resolveSymbols(const ExprPtr& e, const std::function<ExprPtr(const Node& symbol)>& lookup) {
  std::function<ExprPtr(const Node&)> replace = [&](const Node& leaf) -> ExprPtr {
    if (leaf.op != Op::Symbol) return nullptr;
    if (ExprPtr found = lookup ? lookup(leaf) : nullptr) return found;
    if (leaf.symbolIndex == 0) {
      if (leaf.name == "pi") return constant(kPi);
      if (leaf.name == "e") return constant(kE);
      if (leaf.name == "t") return timeNode();
    }
    throw ParseError(leaf.position < 0 ? 0 : leaf.position,
                     "unknown name '" + excerpt(symbolText(leaf)) + "'");
  };
  Rebuilder rebuilder(replace, false);
  return rebuilder.run(e);
}

int nodeCount(const ExprPtr& e) {
  return countNodes(*e);
}

std::string toString(const ExprPtr& e,
                     const std::function<std::string(const Node& leaf)>& leafName) {
  std::string out;
  Printer printer(leafName, out);
  printer.write(*e);
  return out;
}

}  // namespace ergon::expr
