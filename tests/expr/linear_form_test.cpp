// Linear combinations: collected through +, -, unary minus and constant factors, equal terms
// merged and cancelled, rebuilt small, folded inside non-linear operators; the value never
// changes beyond rounding (random trees against direct evaluation).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ergon/expr/evaluate.h"
#include "ergon/expr/linear_form.h"
#include "expr_test_util.h"

namespace ergon::expr {
namespace {

using testing::parseXyz;

double valueAt(const ExprPtr& e, const std::vector<double>& y, double t = 0.3) {
  const std::vector<double> yp = {0.7, 0.0, 0.0};
  EvalContext ctx;
  ctx.t = t;
  ctx.y = y.data();
  ctx.yp = yp.data();
  return evaluate(e, ctx);
}

// The sums of sums that substitution makes: 1 - (1 - x/0.01 - 2*y) is 100 x + 2 y.
TEST(LinearForm, SumsOfSumsCollapse) {
  const LinearForm form = linearForm(parseXyz("1 - (1 - x/0.01 - 2*y)"));
  EXPECT_EQ(form.constant, 0.0);
  ASSERT_EQ(form.terms.size(), 2u);
  EXPECT_EQ(form.terms[0].term->op, Op::Variable);
  EXPECT_EQ(form.terms[0].term->index, 0);
  EXPECT_DOUBLE_EQ(form.terms[0].coefficient, 100.0);
  EXPECT_EQ(form.terms[1].term->index, 1);
  EXPECT_DOUBLE_EQ(form.terms[1].coefficient, 2.0);
  // Rebuilt: 100*x + 2*y, five nodes instead of eleven.
  const ExprPtr folded = foldLinear(parseXyz("1 - (1 - x/0.01 - 2*y)"));
  EXPECT_EQ(nodeCount(folded), 7);
  EXPECT_EQ(toString(folded), "100*y[0] + 2*y[1]");
}

// The same unknown in several places is one term; terms that cancel disappear, and so does a
// sum that cancels completely.
TEST(LinearForm, EqualTermsMergeAndCancel) {
  const LinearForm form = linearForm(parseXyz("x + 3*(y - x) - 2*y + 2*x + 5"));
  EXPECT_EQ(form.constant, 5.0);
  ASSERT_EQ(form.terms.size(), 1u);
  EXPECT_EQ(form.terms[0].term->index, 1);
  EXPECT_DOUBLE_EQ(form.terms[0].coefficient, 1.0);
  EXPECT_TRUE(isConstant(foldLinear(parseXyz("x - (x - 3)")), 3.0));
  EXPECT_TRUE(isConstant(foldLinear(parseXyz("2*(x + y) - 2*y - 2*x")), 0.0));
  // Derivatives and time are terms of their own, apart from the unknown.
  EXPECT_EQ(linearForm(parseXyz("xd + x - t + t + xd")).terms.size(), 2u);
}

// Non-linear subtrees are terms: one shared node merges with itself, and linear combinations
// inside them fold too.
TEST(LinearForm, NonLinearTermsAndTheirOperandsFold) {
  const ExprPtr s = make(Op::Sin, {parseXyz("x")});
  const LinearForm form = linearForm(add(s, mul(constant(2.0), s)));
  ASSERT_EQ(form.terms.size(), 1u);
  EXPECT_DOUBLE_EQ(form.terms[0].coefficient, 3.0);
  EXPECT_EQ(toString(foldLinear(parseXyz("sin(1 - (1 - x)) + y*(z - (z - 2))"))),
            "sin(y[0]) + y[1]*2");
  // A leaf or an expression with nothing to fold comes back as it is.
  const ExprPtr x = parseXyz("x");
  EXPECT_EQ(foldLinear(x), x);
  const ExprPtr p = parseXyz("x*y");
  EXPECT_EQ(foldLinear(p), p);
}

// A junction sum of thousands of terms (the hash-map path) merges repeated terms.
TEST(LinearForm, LongSumsMergeThroughTheMap) {
  std::vector<ExprPtr> terms;
  LeafCache leaves;
  for (int k = 0; k < 3000; ++k)
    terms.push_back(mul(constant(1.0 + k % 3), leaves.variable(k % 1000)));
  const LinearForm form = linearForm(sum(terms));
  ASSERT_EQ(form.terms.size(), 1000u);
  for (const auto& term : form.terms)
    EXPECT_DOUBLE_EQ(term.coefficient, 6.0) << term.term->index;
}

// Random smooth expressions: sums, differences, negations, constant factors and divisors, and
// bounded functions (so that rounding differences stay at rounding level, with no
// discontinuity to amplify them), over y[0..2], y'[0] and t.
class RandomSmooth {
 public:
  explicit RandomSmooth(unsigned seed) : rng_(seed) {}
  ExprPtr operator()(int depth) {
    const int k = std::uniform_int_distribution<int>(0, depth <= 0 ? 3 : 10)(rng_);
    switch (k) {
      case 0:
        return constant(std::uniform_real_distribution<double>(-5.0, 5.0)(rng_));
      case 1:
        return leaves_.variable(std::uniform_int_distribution<int>(0, 2)(rng_));
      case 2:
        return leaves_.derivative(0);
      case 3:
        return timeNode();
      case 4:
        return add((*this)(depth - 1), (*this)(depth - 1));
      case 5:
        return sub((*this)(depth - 1), (*this)(depth - 1));
      case 6:
        return neg((*this)(depth - 1));
      case 7:
        return mul(constant(std::uniform_real_distribution<double>(-3.0, 3.0)(rng_)),
                   (*this)(depth - 1));
      case 8:
        return div((*this)(depth - 1),
                   constant(std::uniform_real_distribution<double>(0.5, 4.0)(rng_)));
      case 9:
        return make(Op::Sin, {(*this)(depth - 1)});
      default:
        return make(Op::Atan, {(*this)(depth - 1)});
    }
  }

 private:
  std::mt19937 rng_;
  LeafCache leaves_;
};

// Folding keeps the value, to rounding, of random smooth expressions.
TEST(LinearForm, FoldingKeepsTheValueOfRandomExpressions) {
  RandomSmooth random(20261218);
  const std::vector<double> y = {0.37, -1.21, 2.05};
  for (int k = 0; k < 3000; ++k) {
    const ExprPtr e = random(6);
    const double before = valueAt(e, y);
    EXPECT_NEAR(valueAt(foldLinear(e), y), before, 1e-11 * (1.0 + std::fabs(before)))
        << toString(e);
  }
}

}  // namespace
}  // namespace ergon::expr
