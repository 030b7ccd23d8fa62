// libFuzzer entry point for the expression library: parse arbitrary bytes and, when they
// parse, push the tree through resolution, evaluation, differentiation, a tape and a
// print/parse round trip. Only InputError (ParseError included) is an acceptable failure;
// any other exception, a crash or a mismatch aborts.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/matrix_expression.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"
#include "ergon/expr/tape.h"

namespace {

using namespace ergon::expr;

// Aborts with a message: libFuzzer records the input.
[[noreturn]] void fail(const std::string& what, const std::string& text) {
  std::fprintf(stderr, "fuzz_parser: %s\ninput: %s\n", what.c_str(), text.c_str());
  std::abort();
}

// Equal values, NaN equal to NaN.
bool sameValue(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// The time leaf that step, pulse and ramp make prints as t, which parses as the symbol t (the
// time unless a parameter of that name shadows it): the two are the same node here.
bool isTimeSpelling(const Node& n) {
  return n.op == Op::Time || (n.op == Op::Symbol && n.name == "t" && n.symbolIndex == 0);
}
bool isTimeSpelling(const ExprPtr& e) {
  return isTimeSpelling(*e);
}

// Structural equality ignoring positions.
bool sameTree(const ExprPtr& a, const ExprPtr& b) {
  if (isTimeSpelling(a) && isTimeSpelling(b)) return true;
  if (a->op != b->op || a->index != b->index || a->name != b->name ||
      a->symbolIndex != b->symbolIndex || a->symbolColumn != b->symbolColumn ||
      a->args.size() != b->args.size())
    return false;
  if (a->op == Op::Constant && !sameValue(a->value, b->value)) return false;
  for (size_t i = 0; i < a->args.size(); ++i)
    if (!sameTree(a->args[i], b->args[i])) return false;
  return true;
}

// Every name but t (the time, as the model's resolver has it) becomes the constant 1, or (in
// the second variant) one of three unknowns.
// The shape a name stands for in the harness: names starting with 'v' are 3-vectors, with 'M'
// 3x3 matrices, others scalars (so that the matrix functions and products are exercised).
ExprMatrix shaped(const Node& s, const std::function<ExprPtr(int entry)>& entry) {
  const int rows = (s.name[0] == 'v' || s.name[0] == 'M') ? 3 : 1;
  const int cols = s.name[0] == 'M' ? 3 : 1;
  ExprMatrix m(rows, cols);
  for (int k = 0; k < rows * cols; ++k)
    m.data[static_cast<size_t>(k)] = entry(k);
  return m;
}

// Entry 0 of the expanded tree (a shape error or an unknown name rejects the input, as in
// models).
ExprPtr firstEntry(const ExprMatrix& m) {
  return m.data.at(0);
}

ExprMatrix constantsOf(const ExprPtr& e) {
  return expandMatrix(e, [](const Node& s) {
    if (isTimeSpelling(s)) return ExprMatrix::scalar(timeNode());
    return shaped(s, [](int k) { return constant(1.0 + 0.25 * k); });
  });
}
ExprMatrix variablesOf(const ExprPtr& e) {
  return expandMatrix(e, [](const Node& s) {
    if (isTimeSpelling(s)) return ExprMatrix::scalar(timeNode());
    const int base = static_cast<int>(s.name.size() + static_cast<size_t>(s.symbolIndex));
    return shaped(s, [base](int k) { return variable((base + k) % 3); });
  });
}
ExprPtr toConstants(const ExprPtr& e) {
  return firstEntry(constantsOf(e));
}

// The entries of a vector or matrix value (a literal, a product) that are checked: the first
// few, so that a large literal costs no more than a few scalars.
constexpr size_t kCheckedEntries = 4;

// One entry: `folded` with constants for the names, `e` with unknowns.
void exerciseEntry(const ExprPtr& folded, const ExprPtr& e, const std::string& text) {
  // Constant version: evaluation, tape and folded round trip agree.
  const EvalContext none;
  const double direct = evaluate(folded, none);
  const Tape constantTape({folded});
  std::vector<double> scratch(static_cast<size_t>(constantTape.registerCount()));
  double taped = 0.0;
  constantTape.evaluate(0.0, nullptr, nullptr, scratch.data(), &taped);
  if (!sameValue(direct, taped)) fail("tape differs from evaluate on constants", text);
  const double reread = evaluate(toConstants(parse(toString(folded))), none);
  if (!sameValue(direct, reread)) fail("folded round trip changed the value", text);

  // Variable version: value, derivatives and a tape of both.
  const double y[3] = {0.7, -1.3, 2.1};
  EvalContext context;
  context.y = y;
  const double value = evaluate(e, context);
  const ExprPtr d0 = partial(e, 0, false);
  const ExprPtr d1 = differentiate(e, [](const Node& leaf) -> ExprPtr {
    if (leaf.op == Op::Variable) return derivative(leaf.index);
    return nullptr;
  });
  const double yp[3] = {1.0, 0.5, -2.0};
  context.yp = yp;
  const double v0 = evaluate(d0, context);
  const double v1 = evaluate(d1, context);
  const Tape tape({e, d0, d1});
  scratch.assign(static_cast<size_t>(tape.registerCount()), 0.0);
  double out[3];
  tape.evaluate(0.0, y, yp, scratch.data(), out);
  if (!sameValue(out[0], value) || !sameValue(out[1], v0) || !sameValue(out[2], v1))
    fail("tape differs from evaluate", text);
  (void)toString(d1);
  (void)nodeCount(d0);
}

void exercise(const std::string& text) {
  const ExprPtr parsed = parse(text);

  // Printing and parsing again gives the same tree.
  const std::string printed = toString(parsed);
  ExprPtr reparsed;
  try {
    reparsed = parse(printed);
  } catch (const ParseError& error) {
    fail(std::string("printed text does not parse: ") + error.what() + "\nprinted: " + printed,
         text);
  }
  if (!sameTree(parsed, reparsed)) fail("round trip changed the tree: " + printed, text);

  // Every checked entry of the value, with constants and with unknowns for its names.
  const ExprMatrix constants = constantsOf(parsed);
  const ExprMatrix variables = variablesOf(parsed);
  if (!constants.sameShape(variables)) fail("the two expansions differ in shape", text);
  for (size_t k = 0; k < constants.data.size() && k < kCheckedEntries; ++k)
    exerciseEntry(constants.data[k], variables.data[k], text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    exercise(text);
  } catch (const ergon::InputError&) {
    // Rejected input (ParseError is an InputError): fine.
  }
  return 0;
}
