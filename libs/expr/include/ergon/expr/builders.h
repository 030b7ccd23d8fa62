#pragma once
// Building expressions. The arithmetic builders fold constants and drop neutral
// operands (x+0, x*1, x*0, x^1, --x) so that generated equations stay small.

#include <vector>

#include "ergon/expr/node.h"

namespace ergon::expr {

ExprPtr constant(double value);
ExprPtr symbol(const std::string& name, int symbolIndex = 0);
ExprPtr variable(int index);
ExprPtr derivative(int index);
ExprPtr timeNode();
/// An External leaf: slot `index` of the values set from outside, named `name` in listings.
ExprPtr external(int index, const std::string& name);
/// A Held leaf: the relation of slot `index` in the run's mode array (discontinuities.h).
ExprPtr heldRelation(int index);
/// True when `e` contains an External leaf (with slot in [first, first + count) when count > 0).
bool usesExternal(const ExprPtr& e, int first = 0, int count = 0);

ExprPtr neg(const ExprPtr& a);
ExprPtr add(const ExprPtr& a, const ExprPtr& b);
ExprPtr sub(const ExprPtr& a, const ExprPtr& b);
ExprPtr mul(const ExprPtr& a, const ExprPtr& b);
ExprPtr div(const ExprPtr& a, const ExprPtr& b);
ExprPtr pow(const ExprPtr& a, const ExprPtr& b);
/// Any operator or function node: folds to a constant when every argument is constant.
ExprPtr make(Op op, std::vector<ExprPtr> args, int index = -1);

/// Sum of terms (empty sum is 0).
ExprPtr sum(const std::vector<ExprPtr>& terms);

bool isConstant(const ExprPtr& e);
bool isConstant(const ExprPtr& e, double value);

/// One shared Variable and one shared Derivative leaf per unknown index, made on first use:
/// equations that share them allocate far fewer nodes.
class LeafCache {
 public:
  const ExprPtr& variable(int index) { return leaf(variables_, index, false); }
  const ExprPtr& derivative(int index) { return leaf(derivatives_, index, true); }

 private:
  const ExprPtr& leaf(std::vector<ExprPtr>& leaves, int index, bool isDerivative);
  std::vector<ExprPtr> variables_, derivatives_;
};

}  // namespace ergon::expr
