// Linear combinations: collecting, rebuilding and folding them (see linear_form.h).

#include "ergon/expr/linear_form.h"

#include <unordered_map>
#include <utility>

#include "ergon/expr/builders.h"
#include "ergon/expr/recipe_trace.h"

namespace ergon::expr {

namespace {

// True for the operators a linear combination is made of: +, -, unary minus, and a product
// or quotient with a constant factor (the quotient by a constant denominator only).
bool isLinearOperator(const Node& n) {
  switch (n.op) {
    case Op::Add:
    case Op::Sub:
    case Op::Neg:
      return true;
    case Op::Mul:
      return n.args[0]->op == Op::Constant || n.args[1]->op == Op::Constant;
    case Op::Div:
      return n.args[1]->op == Op::Constant;
    default:
      return false;
  }
}

// Sums coefficients per distinct term: leaves by what they stand for (the same unknown,
// derivative, time or external slot), other nodes by identity. Small forms search linearly;
// large ones (long junction sums) through a hash map.
class TermAccumulator {
 public:
  explicit TermAccumulator(LinearForm& form) : form_(form), keys_(scratchKeys()) { keys_.clear(); }

  void add(const ExprPtr& term, double coefficient, int recipe = -1) {
    const Key key = keyOf(*term);
    size_t at = find(key);
    if (at == kAbsent) {
      at = form_.terms.size();
      form_.terms.push_back({term, 0.0});
      keys_.push_back(key);
      if (!index_.empty() || keys_.size() > kLinearSearch) indexAll();
    }
    LinearTerm& t = form_.terms[at];
    if (t.recipe >= 0 || recipe >= 0) {  // (only under a recipe trace)
      const TracedNumber sum =
          traced::apply(Op::Add, {t.coefficient, t.recipe}, {coefficient, recipe});
      t.coefficient = sum.value;
      t.recipe = sum.recipe;
      return;
    }
    t.coefficient += coefficient;
  }

  /// Drops the terms whose coefficients cancelled, keeping the order of the others.
  void dropCancelled() {
    size_t kept = 0;
    for (auto& t : form_.terms)
      if (!traced::equals({t.coefficient, t.recipe}, 0.0, "a linear coefficient"))
        form_.terms[kept++] = std::move(t);
    form_.terms.resize(kept);
  }

 private:
  // (op, index) for Variable, Derivative, External and Time leaves; the node otherwise.
  struct Key {
    const Node* node;
    int op;
    int index;
    bool operator==(const Key& o) const { return node == o.node && op == o.op && index == o.index; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return std::hash<const void*>()(k.node) ^
             (static_cast<size_t>(k.op) * 0x9e3779b97f4a7c15ULL) ^
             (static_cast<size_t>(static_cast<unsigned>(k.index)) << 7);
    }
  };
  static constexpr size_t kAbsent = static_cast<size_t>(-1);
  static constexpr size_t kLinearSearch = 16;

  static Key keyOf(const Node& n) {
    switch (n.op) {
      case Op::Variable:
      case Op::Derivative:
      case Op::External:
        return {nullptr, static_cast<int>(n.op), n.index};
      case Op::Time:
        return {nullptr, static_cast<int>(n.op), 0};
      default:
        return {&n, -1, 0};
    }
  }

  size_t find(const Key& key) const {
    if (!index_.empty()) {
      auto it = index_.find(key);
      return it == index_.end() ? kAbsent : it->second;
    }
    for (size_t k = 0; k < keys_.size(); ++k)
      if (keys_[k] == key) return k;
    return kAbsent;
  }

  // Moves from linear search to the hash map once the form has grown past kLinearSearch,
  // and keeps the map complete from then on.
  void indexAll() {
    for (size_t k = index_.size(); k < keys_.size(); ++k)
      index_.emplace(keys_[k], k);
  }

  // The keys' buffer, kept per thread between calls (an accumulator lives inside one call of
  // collect(), which never runs inside another on the same thread).
  static std::vector<Key>& scratchKeys() {
    static thread_local std::vector<Key> keys;
    return keys;
  }

  LinearForm& form_;
  std::vector<Key>& keys_;
  std::unordered_map<Key, size_t, KeyHash> index_;
};

// What collect() met on its way, to tell whether rebuilding from the form would change the
// tree at all.
struct CollectCensus {
  int termUses = 0;         ///< terms met (a term met twice counts twice)
  int constants = 0;        ///< constant operands met outside products and quotients
  int scaledSums = 0;       ///< products or quotients by a constant whose other operand is a sum
  bool mappedTerm = false;  ///< some term came back from mapTerm as another node
};

// Collects the linear structure of `e` into `form`; every term passes through `mapTerm`
// (identity for linearForm, the folded term for foldLinear). Iterative: a stack of
// (node, scale) pairs.
template <class MapTerm>
void collect(const ExprPtr& e, LinearForm& form, const MapTerm& mapTerm,
             CollectCensus* census = nullptr) {
  TermAccumulator terms(form);
  // (node, scale, the scale's recipe under a recipe trace), reused per thread.
  struct Pending {
    const ExprPtr* node;
    double scale;
    int recipe;
  };
  static thread_local std::vector<Pending> pending;
  const RecipeTrace* trace = activeTrace();
  auto recipeOf = [&](const ExprPtr& c) { return trace ? trace->recipeOf(c.get()) : -1; };
  // scale op value, the result's recipe alongside (-1 without a trace).
  auto scaled = [&](Op op, const Pending& s, double value, int recipe) -> Pending {
    if (s.recipe < 0 && recipe < 0)
      return {nullptr, op == Op::Mul ? s.scale * value : s.scale / value, -1};
    const TracedNumber r = traced::apply(op, {s.scale, s.recipe}, {value, recipe});
    return {nullptr, r.value, r.recipe};
  };
  auto negated = [&](const ExprPtr* node, const Pending& s) -> Pending {
    if (s.recipe < 0) return {node, -s.scale, -1};
    return {node, -s.scale, traced::apply(Op::Neg, {s.scale, s.recipe}).recipe};
  };
  pending.assign(1, {&e, 1.0, -1});
  while (!pending.empty()) {
    const Pending top = pending.back();
    pending.pop_back();
    const Node& n = **top.node;
    if (n.op == Op::Constant) {
      const Pending product = scaled(Op::Mul, top, n.value, recipeOf(*top.node));
      if (form.constantRecipe >= 0 || product.recipe >= 0) {
        const TracedNumber sum = traced::apply(Op::Add, {form.constant, form.constantRecipe},
                                               {product.scale, product.recipe});
        form.constant = sum.value;
        form.constantRecipe = sum.recipe;
      } else {
        form.constant += product.scale;
      }
      if (census) ++census->constants;
      continue;
    }
    if (!isLinearOperator(n)) {
      const ExprPtr& mapped = mapTerm(*top.node);
      if (census) {
        ++census->termUses;
        census->mappedTerm = census->mappedTerm || mapped != *top.node;
      }
      terms.add(mapped, top.scale, top.recipe);
      continue;
    }
    if (census && (n.op == Op::Mul || n.op == Op::Div)) {
      const ExprPtr& other =
          n.op == Op::Mul && n.args[0]->op == Op::Constant ? n.args[1] : n.args[0];
      if (isLinearOperator(*other)) ++census->scaledSums;
    }
    // Pushed right operand first, so that terms come out in written order.
    switch (n.op) {
      case Op::Add:
        pending.push_back({&n.args[1], top.scale, top.recipe});
        pending.push_back({&n.args[0], top.scale, top.recipe});
        break;
      case Op::Sub:
        pending.push_back(negated(&n.args[1], top));
        pending.push_back({&n.args[0], top.scale, top.recipe});
        break;
      case Op::Neg:
        pending.push_back(negated(&n.args[0], top));
        break;
      case Op::Mul: {
        const bool left = n.args[0]->op == Op::Constant;
        const ExprPtr& c = left ? n.args[0] : n.args[1];
        Pending next = scaled(Op::Mul, top, c->value, recipeOf(c));
        next.node = left ? &n.args[1] : &n.args[0];
        pending.push_back(next);
        break;
      }
      default: {  // Div by a constant
        Pending next = scaled(Op::Div, top, n.args[1]->value, recipeOf(n.args[1]));
        next.node = &n.args[0];
        pending.push_back(next);
        break;
      }
    }
  }
  terms.dropCancelled();
}

// The operator nodes whose folded versions `n`'s folded version is made of: the terms of a
// linear combination, or the operands of any other operator (leaves need no folding).
void foldInputs(const ExprPtr& n, std::vector<const ExprPtr*>& out) {
  out.clear();
  if (!isLinearOperator(*n)) {
    for (const auto& a : n->args)
      if (!a->args.empty()) out.push_back(&a);
    return;
  }
  static thread_local std::vector<const ExprPtr*> pending;  // reused per thread
  pending.assign(1, &n);
  while (!pending.empty()) {
    const ExprPtr& x = *pending.back();
    pending.pop_back();
    if (x->args.empty()) continue;
    if (!isLinearOperator(*x)) {
      out.push_back(&x);
      continue;
    }
    for (const auto& a : x->args)
      pending.push_back(&a);
  }
}

}  // namespace

LinearForm linearForm(const ExprPtr& e) {
  LinearForm form;
  collect(e, form, [](const ExprPtr& term) -> const ExprPtr& { return term; });
  return form;
}

namespace {

// A coefficient as a constant: under a recipe trace with its recipe (negated by `negate`).
ExprPtr coefficientNode(double c, int recipe, bool negate) {
  RecipeTrace* trace = recipe >= 0 ? activeTrace() : nullptr;
  if (!trace) return constant(negate ? -c : c);
  const TracedNumber r = negate ? traced::apply(Op::Neg, {c, recipe}) : TracedNumber{c, recipe};
  ExprPtr out = constant(r.value);
  trace->tag(out, r.recipe);
  return out;
}

}  // namespace

// (Under a recipe trace each comparison of a coefficient with a recipe is a guard.)
ExprPtr fromLinearForm(const LinearForm& form) {
  std::vector<ExprPtr> parts;
  parts.reserve(form.terms.size() + 1);
  const char* site = "a linear coefficient";
  for (const auto& [term, c, recipe] : form.terms) {
    const TracedNumber n{c, recipe};
    if (traced::equals(n, 1.0, site))
      parts.push_back(term);
    else if (traced::equals(n, -1.0, site))
      parts.push_back(neg(term));
    else if (traced::less(n, 0.0, site))
      parts.push_back(neg(mul(coefficientNode(c, recipe, true), term)));
    else
      parts.push_back(mul(coefficientNode(c, recipe, false), term));
  }
  const TracedNumber c0{form.constant, form.constantRecipe};
  if (!traced::equals(c0, 0.0, site) || parts.empty())
    parts.push_back(coefficientNode(form.constant, form.constantRecipe, false));
  return sum(parts);
}

namespace {

// The folded version of each operator node met, by node: a short list searched linearly for
// the small trees of most equations, a hash map once it grows.
class FoldMemo {
 public:
  const ExprPtr* find(const Node* n) const {
    if (!map_.empty()) {
      auto it = map_.find(n);
      return it == map_.end() ? nullptr : &it->second;
    }
    for (const auto& [node, result] : list_)
      if (node == n) return &result;
    return nullptr;
  }
  void add(const Node* n, ExprPtr result) {
    if (map_.empty() && list_.size() < kLinearSearch) {
      list_.emplace_back(n, std::move(result));
      return;
    }
    if (map_.empty())
      for (auto& [node, r] : list_)
        map_.emplace(node, std::move(r));
    map_.emplace(n, std::move(result));
  }

 private:
  static constexpr size_t kLinearSearch = 32;
  std::vector<std::pair<const Node*, ExprPtr>> list_;
  std::unordered_map<const Node*, ExprPtr> map_;
};

}  // namespace

ExprPtr foldLinear(const ExprPtr& e) {
  if (e->args.empty()) return e;
  // Post-order over the operator nodes, iteratively; each node folded once (memo by node).
  FoldMemo folded;
  auto foldedOf = [&](const ExprPtr& x) -> const ExprPtr& {
    if (x->args.empty()) return x;
    return *folded.find(x.get());
  };
  // (The work lists are kept per thread between calls: foldLinear never runs inside itself.)
  static thread_local std::vector<std::pair<const ExprPtr*, bool>> stack;
  static thread_local std::vector<const ExprPtr*> inputs;
  stack.assign(1, {&e, false});
  while (!stack.empty()) {
    auto& [p, expanded] = stack.back();
    const ExprPtr& n = *p;
    if (folded.find(n.get())) {
      stack.pop_back();
      continue;
    }
    if (!expanded) {
      expanded = true;
      foldInputs(n, inputs);
      for (const ExprPtr* input : inputs)
        if (!folded.find(input->get())) stack.push_back({input, false});
      continue;
    }
    stack.pop_back();
    // A linear combination is rebuilt from its folded terms; another operator is rebuilt
    // when one of its operands folded.
    ExprPtr result;
    if (isLinearOperator(*n)) {
      // Kept as it is when the form has nothing to merge, fold or distribute.
      LinearForm form;
      CollectCensus census;
      collect(n, form, foldedOf, &census);
      const bool same =
          !census.mappedTerm && census.scaledSums == 0 && census.constants <= 1 &&
          static_cast<int>(form.terms.size()) == census.termUses &&
          (census.constants == 0 || !traced::equals({form.constant, form.constantRecipe}, 0.0,
                                                    "a linear combination's constant"));
      result = same ? n : fromLinearForm(form);
    } else {
      std::vector<ExprPtr> args;
      bool changed = false;
      for (const auto& a : n->args) {
        args.push_back(foldedOf(a));
        changed = changed || args.back() != a;
      }
      result = changed ? make(n->op, std::move(args), n->index) : n;
    }
    folded.add(n.get(), std::move(result));
  }
  return *folded.find(e.get());
}

}  // namespace ergon::expr
