// Expression builders with constant folding.

#include "ergon/expr/builders.h"

#include <cstring>
#include <utility>

#include "ergon/base/error.h"
#include "op_math.h"

namespace ergon::expr {

namespace {

// A fresh operator node with the given operands.
ExprPtr node(Op op, std::vector<ExprPtr> args, int index = -1) {
  auto n = std::make_shared<Node>();
  n->op = op;
  n->index = index;
  n->args = std::move(args);
  return n;
}

// Bit-identical constants (distinguishes -0 from 0, keeps NaN payloads apart).
bool sameConstant(const ExprPtr& a, const ExprPtr& b) {
  return isConstant(a) && isConstant(b) && std::memcmp(&a->value, &b->value, sizeof(double)) == 0;
}

}  // namespace

// Leaves.
ExprPtr constant(double value) {
  auto n = std::make_shared<Node>();
  n->op = Op::Constant;
  n->value = value;
  return n;
}

ExprPtr symbol(const std::string& name, int symbolIndex) {
  auto n = std::make_shared<Node>();
  n->op = Op::Symbol;
  n->name = name;
  n->symbolIndex = symbolIndex;
  return n;
}

ExprPtr variable(int index) {
  auto n = std::make_shared<Node>();
  n->op = Op::Variable;
  n->index = index;
  return n;
}

ExprPtr derivative(int index) {
  auto n = std::make_shared<Node>();
  n->op = Op::Derivative;
  n->index = index;
  return n;
}

ExprPtr timeNode() {
  auto n = std::make_shared<Node>();
  n->op = Op::Time;
  return n;
}

// Predicates.
bool isConstant(const ExprPtr& e) { return e && e->op == Op::Constant; }

bool isConstant(const ExprPtr& e, double value) { return isConstant(e) && e->value == value; }

// Arithmetic with folding of constants and neutral operands.
ExprPtr neg(const ExprPtr& a) {
  if (isConstant(a)) return constant(-a->value);
  if (a->op == Op::Neg) return a->args[0];
  return node(Op::Neg, {a});
}

ExprPtr add(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return constant(a->value + b->value);
  if (isConstant(b, 0.0)) return a;
  if (isConstant(a, 0.0)) return b;
  return node(Op::Add, {a, b});
}

ExprPtr sub(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return constant(a->value - b->value);
  if (isConstant(b, 0.0)) return a;
  if (isConstant(a, 0.0)) return neg(b);
  return node(Op::Sub, {a, b});
}

ExprPtr mul(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return constant(a->value * b->value);
  if (isConstant(a, 0.0) || isConstant(b, 0.0)) return constant(0.0);
  if (isConstant(a, 1.0)) return b;
  if (isConstant(b, 1.0)) return a;
  return node(Op::Mul, {a, b});
}

ExprPtr div(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return constant(a->value / b->value);
  if (isConstant(b, 1.0)) return a;
  if (isConstant(a, 0.0)) return constant(0.0);
  return node(Op::Div, {a, b});
}

ExprPtr pow(const ExprPtr& a, const ExprPtr& b) {
  if (isConstant(a) && isConstant(b)) return constant(std::pow(a->value, b->value));
  if (isConstant(b, 1.0)) return a;
  if (isConstant(b, 0.0)) return constant(1.0);
  return node(Op::Pow, {a, b});
}

// Generic construction: checks the operand count, routes arithmetic through the builders
// above and evaluates operators whose operands are all constant.
ExprPtr make(Op op, std::vector<ExprPtr> args, int index) {
  const int arity = detail::arityOf(op);
  ERGON_ASSERT(arity > 0);
  ERGON_ASSERT(static_cast<int>(args.size()) == arity);
  for (const auto& a : args) ERGON_ASSERT(a != nullptr);
  switch (op) {
    case Op::Neg: return neg(args[0]);
    case Op::Add: return add(args[0], args[1]);
    case Op::Sub: return sub(args[0], args[1]);
    case Op::Mul: return mul(args[0], args[1]);
    case Op::Div: return div(args[0], args[1]);
    case Op::Pow: return pow(args[0], args[1]);
    case Op::If:
      if (isConstant(args[0])) return detail::truthOf(args[0]->value) ? args[1] : args[2];
      if (args[1] == args[2] || sameConstant(args[1], args[2])) return args[1];
      return node(op, std::move(args), index);
    case Op::Table:
    case Op::TableSlope:
      return node(op, std::move(args), index);
    default:
      break;
  }
  if (arity == 1 && isConstant(args[0])) return constant(detail::applyUnary(op, args[0]->value));
  if (arity == 2 && isConstant(args[0]) && isConstant(args[1]))
    return constant(detail::applyBinary(op, args[0]->value, args[1]->value));
  return node(op, std::move(args), index);
}

// Left-to-right sum.
ExprPtr sum(const std::vector<ExprPtr>& terms) {
  ExprPtr total = constant(0.0);
  for (const auto& term : terms) total = add(total, term);
  return total;
}

}  // namespace ergon::expr
