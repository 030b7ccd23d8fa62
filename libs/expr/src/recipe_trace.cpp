// Recipes and guards of one build: recording, evaluation with other values, and the check.

#include "ergon/expr/recipe_trace.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_set>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "node_alloc.h"
#include "op_math.h"

namespace ergon::expr {

namespace detail {
thread_local RecipeTrace* activeRecipeTrace = nullptr;
}  // namespace detail

namespace {

// A double's bit pattern.
std::uint64_t bitsOf(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

// A value in messages, exactly (17 significant digits).
std::string constantText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

TraceScope::TraceScope(RecipeTrace& trace) : previous_(detail::activeRecipeTrace) {
  detail::activeRecipeTrace = &trace;
}

TraceScope::~TraceScope() {
  detail::activeRecipeTrace = previous_;
}

std::size_t RecipeTrace::ArenaKeyHash::operator()(const ArenaKey& k) const {
  return std::hash<const void*>()(k.arena) ^ (std::hash<std::uint64_t>()(k.bits) * 31U);
}

RecipeTrace::RecipeTrace(std::vector<std::string> names)
    : names_(std::move(names)), leaves_(names_.size(), -1) {}

int RecipeTrace::parameterIndex(const std::string& name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return static_cast<int>(k);
  return -1;
}

// Leaves: one recipe per parameter, made on its first use.
int RecipeTrace::leaf(int parameter) {
  ERGON_ASSERT(parameter >= 0 && static_cast<std::size_t>(parameter) < names_.size());
  int& made = leaves_[static_cast<std::size_t>(parameter)];
  if (made < 0) {
    Step s;
    s.parameter = parameter;
    made = static_cast<int>(steps_.size());
    steps_.push_back(s);
  }
  return made;
}

int RecipeTrace::apply(Op op, RecipeOperand a, RecipeOperand b) {
  Step s;
  s.op = op;
  s.a = a;
  s.b = b;
  steps_.push_back(s);
  return static_cast<int>(steps_.size() - 1);
}

void RecipeTrace::guard(RecipeOperand lhs, GuardTest test, RecipeOperand rhs, bool outcome,
                        const char* site) {
  guards_.push_back({lhs, rhs, test, outcome, site});
}

void RecipeTrace::guardChoice(std::function<bool(const std::vector<double>&)> holds,
                              const char* site) {
  choices_.push_back({std::move(holds), site});
}

void RecipeTrace::escape(const std::string& why) {
  if (escaped_.empty()) escaped_ = why;
}

// Tree constants by address (kept alive, so that an address is never reused).
int RecipeTrace::recipeOf(const Node* node) const {
  if (nodeRecipes_.empty()) return -1;
  auto it = nodeRecipes_.find(node);
  return it == nodeRecipes_.end() ? -1 : it->second;
}

bool RecipeTrace::holdsRecipe(const ExprPtr& e) const {
  if (nodeRecipes_.empty() || !e) return false;
  std::vector<const Node*> pending{e.get()};
  std::unordered_set<const Node*> seen;
  while (!pending.empty()) {
    const Node* n = pending.back();
    pending.pop_back();
    if (n->op == Op::Constant && nodeRecipes_.count(n)) return true;
    for (const auto& a : n->args)
      if (seen.insert(a.get()).second) pending.push_back(a.get());
  }
  return false;
}

void RecipeTrace::tag(const ExprPtr& constant, int recipe) {
  if (recipe < 0) return;
  ERGON_ASSERT(constant && constant->op == Op::Constant);
  if (nodeRecipes_.emplace(constant.get(), recipe).second) kept_.push_back(constant);
}

// Arena constants by bit pattern: what the arena interns as one slot.
int RecipeTrace::arenaRecipe(const void* arena, std::uint64_t bits) const {
  auto it = arenaRecipes_.find({arena, bits});
  return it == arenaRecipes_.end() ? -1 : it->second;
}

void RecipeTrace::interned(const void* arena, double value, int recipe) {
  auto [it, made] = arenaRecipes_.emplace(ArenaKey{arena, bitsOf(value)}, recipe);
  if (made || it->second == recipe) return;
  // Two sources of one slot (the first recipe, or a literal, stays the slot's): they must
  // keep the same bits for a build with other values to make them one slot too.
  guard({recipe, value}, GuardTest::SameBits, {it->second, value}, true,
        "a merge of equal constants");
}

const void* RecipeTrace::newSpace() {
  spaces_.push_back(std::make_unique<char>());
  return spaces_.back().get();
}

// Evaluation: the operations of each recipe in the order recorded, with the numeric meaning
// the folding uses (op_math.h), so that the bits are those a build with the values folds.
double RecipeTrace::operandValue(const RecipeOperand& o,
                                 const std::vector<double>& recipeValues) const {
  return o.recipe < 0 ? o.literal : recipeValues[static_cast<std::size_t>(o.recipe)];
}

std::vector<double> RecipeTrace::evaluate(const std::vector<double>& values) const {
  ERGON_ASSERT(values.size() == names_.size());
  std::vector<double> out(steps_.size());
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    if (s.op == Op::Constant) {
      out[i] = values[static_cast<std::size_t>(s.parameter)];
      continue;
    }
    const double a = operandValue(s.a, out);
    out[i] = detail::arityOf(s.op) == 1 ? detail::applyUnary(s.op, a)
                                        : detail::applyBinary(s.op, a, operandValue(s.b, out));
  }
  return out;
}

std::string RecipeTrace::describe(const RecipeOperand& o) const {
  if (o.recipe < 0) return constantText(o.literal);
  const Step& s = steps_[static_cast<std::size_t>(o.recipe)];
  if (s.op == Op::Constant) return names_[static_cast<std::size_t>(s.parameter)];
  return "a constant made from the parameters";
}

std::string RecipeTrace::broken(const std::vector<double>& recipeValues) const {
  ERGON_ASSERT(recipeValues.size() == steps_.size());
  for (const Guard& g : guards_) {
    const double l = operandValue(g.lhs, recipeValues), r = operandValue(g.rhs, recipeValues);
    bool now = false;
    switch (g.test) {
      case GuardTest::Equal:
        now = l == r;
        break;
      case GuardTest::Less:
        now = l < r;
        break;
      case GuardTest::SameBits:
        now = bitsOf(l) == bitsOf(r);
        break;
      case GuardTest::Finite:
        now = std::isfinite(l);
        break;
    }
    if (now == g.outcome) continue;
    return describe(g.lhs) + " = " + constantText(l) + " changes a decision of the build (" +
           g.site + ")";
  }
  for (const ChoiceGuard& c : choices_)
    if (!c.holds(recipeValues))
      return std::string("the values change a choice of the build (") + c.site + ")";
  // Constants the arenas kept apart must stay apart: equal bits would be one slot.
  std::unordered_set<ArenaKey, ArenaKeyHash> seen;
  seen.reserve(arenaRecipes_.size());
  for (const auto& [key, recipe] : arenaRecipes_)
    if (recipe < 0) seen.insert(key);
  for (const auto& [key, recipe] : arenaRecipes_) {
    if (recipe < 0) continue;
    const double v = recipeValues[static_cast<std::size_t>(recipe)];
    if (!seen.insert({key.arena, bitsOf(v)}).second)
      return describe({recipe, 0.0}) + " makes the constant " + constantText(v) +
             " equal to another one of the build, which would merge them";
  }
  return "";
}

// The rewrite: post-order without recursion; a node keeps its identity when none of its
// operands changed.
RecipeRewriter::RecipeRewriter(const RecipeTrace& trace, const std::vector<double>& recipeValues)
    : trace_(trace), values_(recipeValues) {}

ExprPtr RecipeRewriter::operator()(const ExprPtr& e) {
  if (!e) return e;
  std::vector<std::pair<const ExprPtr*, bool>> stack{{&e, false}};
  while (!stack.empty()) {
    auto [p, expanded] = stack.back();
    const Node* n = p->get();
    if (memo_.count(n)) {
      stack.pop_back();
      continue;
    }
    if (!expanded && !n->args.empty()) {
      stack.back().second = true;
      for (const auto& a : n->args)
        if (!memo_.count(a.get())) stack.emplace_back(&a, false);
      continue;
    }
    stack.pop_back();
    ExprPtr out = *p;
    if (n->op == Op::Constant) {
      const int recipe = trace_.recipeOf(n);
      if (recipe >= 0) out = constant(values_[static_cast<std::size_t>(recipe)]);
    } else if (!n->args.empty()) {
      bool changed = false;
      for (const auto& a : n->args)
        changed = changed || memo_.at(a.get()) != a;
      if (changed) {
        detail::NewNode made;
        made->op = n->op;
        made->index = n->index;
        made->symbolIndex = n->symbolIndex;
        made->symbolColumn = n->symbolColumn;
        made->position = n->position;
        made->name = n->name;
        for (const auto& a : n->args)
          made->args.push_back(memo_.at(a.get()));
        out = std::move(made);
      }
    }
    memo_.emplace(n, std::move(out));
  }
  return memo_.at(e.get());
}

// Traced arithmetic and decisions.
namespace traced {

RecipeOperand operandOf(const RecipeTrace& trace, const ExprPtr& constant) {
  return {trace.recipeOf(constant.get()), constant->value};
}

TracedNumber apply(Op op, TracedNumber a, TracedNumber b) {
  const bool unary = detail::arityOf(op) == 1;
  TracedNumber out;
  out.value = unary ? detail::applyUnary(op, a.value) : detail::applyBinary(op, a.value, b.value);
  RecipeTrace* trace = activeTrace();
  if (trace && (a.recipe >= 0 || (!unary && b.recipe >= 0)))
    out.recipe = trace->apply(op, {a.recipe, a.value}, {b.recipe, b.value});
  return out;
}

bool equals(TracedNumber value, double than, const char* site) {
  const bool outcome = value.value == than;
  if (value.recipe >= 0)
    if (RecipeTrace* trace = activeTrace())
      trace->guard({value.recipe, value.value}, GuardTest::Equal, {-1, than}, outcome, site);
  return outcome;
}

bool less(TracedNumber value, double than, const char* site) {
  const bool outcome = value.value < than;
  if (value.recipe >= 0)
    if (RecipeTrace* trace = activeTrace())
      trace->guard({value.recipe, value.value}, GuardTest::Less, {-1, than}, outcome, site);
  return outcome;
}

bool finite(TracedNumber value, const char* site) {
  const bool outcome = std::isfinite(value.value);
  if (value.recipe >= 0)
    if (RecipeTrace* trace = activeTrace())
      trace->guard({value.recipe, value.value}, GuardTest::Finite, {}, outcome, site);
  return outcome;
}

}  // namespace traced

}  // namespace ergon::expr
