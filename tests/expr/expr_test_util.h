#pragma once
// Helpers shared by the expr tests: parsing with x, y, z as unknowns, structural equality
// and a seeded random expression generator.

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "ergon/expr/builders.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"

namespace ergon::expr::testing {

/// Parses `text` and resolves x, y, z to the unknowns 0, 1, 2 and xd to y'[0].
inline ExprPtr parseXyz(const std::string& text) {
  return resolveSymbols(parse(text), [](const Node& s) -> ExprPtr {
    if (s.symbolIndex != 0) return nullptr;
    if (s.name == "x") return variable(0);
    if (s.name == "y") return variable(1);
    if (s.name == "z") return variable(2);
    if (s.name == "xd") return derivative(0);
    return nullptr;
  });
}

/// Same shape, operators, leaves and constants (NaNs equal to NaNs); positions ignored.
inline bool sameTree(const ExprPtr& a, const ExprPtr& b) {
  if (a->op != b->op || a->index != b->index || a->name != b->name ||
      a->symbolIndex != b->symbolIndex || a->args.size() != b->args.size())
    return false;
  if (a->op == Op::Constant && !(std::isnan(a->value) && std::isnan(b->value)) &&
      std::memcmp(&a->value, &b->value, sizeof(double)) != 0)
    return false;
  for (size_t i = 0; i < a->args.size(); ++i)
    if (!sameTree(a->args[i], b->args[i])) return false;
  return true;
}

/// Random expressions over y[0..2], y'[0], t, constants, every operator and (optionally)
/// table 0, built with the folding builders.
class RandomExpr {
 public:
  explicit RandomExpr(unsigned seed, bool withTables = false)
      : rng_(seed), withTables_(withTables) {}

  ExprPtr operator()(int depth) {
    std::uniform_int_distribution<int> pick(0, depth <= 0 ? 4 : 40);
    const int k = pick(rng_);
    switch (k) {
      case 0: return constant(randomConstant());
      case 1: return variable(uniformInt(0, 2));
      case 2: return derivative(0);
      case 3: return timeNode();
      case 4: return variable(uniformInt(0, 2));
      default: break;
    }
    static const Op ops[] = {Op::Neg, Op::Not, Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Pow,
                             Op::Lt, Op::Le, Op::Gt, Op::Ge, Op::Eq, Op::Ne, Op::And, Op::Or,
                             Op::If, Op::Sin, Op::Cos, Op::Tan, Op::Asin, Op::Acos, Op::Atan,
                             Op::Exp, Op::Log, Op::Sqrt, Op::Abs, Op::Sign, Op::Atan2, Op::Min,
                             Op::Max, Op::Table, Op::TableSlope, Op::Add, Op::Mul, Op::Sub,
                             Op::Neg};
    const Op op = ops[static_cast<size_t>(k - 5)];
    if ((op == Op::Table || op == Op::TableSlope) && !withTables_) return (*this)(depth - 1);
    int arity = 2;
    if (op == Op::If) arity = 3;
    if (op == Op::Neg || op == Op::Not || (op >= Op::Sin && op <= Op::Sign) ||
        op == Op::Table || op == Op::TableSlope)
      arity = 1;
    std::vector<ExprPtr> args;
    for (int i = 0; i < arity; ++i) args.push_back((*this)(depth - 1));
    return make(op, std::move(args), op == Op::Table || op == Op::TableSlope ? 0 : -1);
  }

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int uniformInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

 private:
  double randomConstant() {
    switch (uniformInt(0, 5)) {
      case 0: return 0.0;
      case 1: return 1.0;
      case 2: return static_cast<double>(uniformInt(-3, 3));
      case 3: return uniform(-1e3, 1e3);
      case 4: return uniform(-1.0, 1.0) * 1e-7;
      default: return uniform(-5.0, 5.0);
    }
  }

  std::mt19937 rng_;
  bool withTables_;
};

}  // namespace ergon::expr::testing
