#include "ergon/dae/reduction.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/graph_rewrite.h"
#include "ergon/expr/leaf_form.h"
#include "ergon/expr/linear_form.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"

namespace ergon::dae {

namespace ex = ergon::expr;

namespace {

// The leaves of a residual, counted at each use in the tree (as countUpTo counts nodes), to
// bound the size of a definition solved from it without building one.
struct LeafCensus {
  std::vector<int> vars;       ///< Variable indices, one per use
  std::vector<int> ders;       ///< Derivative indices, one per use
  int others = 0;              ///< Time and External leaves
  bool othersDistinct = true;  ///< no Time or External leaf used twice, no Symbol

  /// Empties the census (keeping its buffers) for another residual.
  void clear() {
    vars.clear();
    ders.clear();
    others = 0;
    othersDistinct = true;
    otherLeaves_.clear();
  }

  /// Counts the leaves of the residual `root` (as a tree: a leaf used twice counts twice).
  void collect(const ex::Graph& g, ex::NodeId root) {
    ex::forEachUse(g, root, [&](ex::NodeId id) {
      switch (g.op(id)) {
        case ex::Op::Variable:
          vars.push_back(g.index(id));
          return;
        case ex::Op::Derivative:
          ders.push_back(g.index(id));
          return;
        case ex::Op::Time:
        case ex::Op::External:
          // (Interned: the same leaf is the same node.)
          for (ex::NodeId seen : otherLeaves_)
            if (seen == id) othersDistinct = false;
          otherLeaves_.push_back(id);
          ++others;
          return;
        case ex::Op::Symbol:
          othersDistinct = false;
          return;
        default:  // constants and operators
          return;
      }
    });
  }

  /// A lower bound on the size of every definition of `v` solved from the residual by
  /// substituting 0 for v and folding, valid when v is linear in the residual (then v lies
  /// only under +, -, unary minus and products or quotients by constants, where a zero drops
  /// nothing but constants, so only a difference of two equal leaves could remove a leaf).
  /// When no other leaf is used twice, the definition keeps all k other leaf uses, and a tree
  /// with k leaves and operators of at most three operands has at least k/2 operators more;
  /// else 0 (no bound). `sortedVars` is `vars` sorted, `sortedDers` is `ders` sorted.
  int definitionSizeBound(int v, const std::vector<int>& sortedVars,
                          const std::vector<int>& sortedDers) const {
    if (!othersDistinct) return 0;
    for (size_t k = 1; k < sortedDers.size(); ++k)
      if (sortedDers[k] == sortedDers[k - 1]) return 0;
    int uses = 0;
    for (size_t k = 0; k < sortedVars.size(); ++k) {
      if (sortedVars[k] == v) continue;
      if (k > 0 && sortedVars[k] == sortedVars[k - 1]) return 0;
      ++uses;
    }
    const int leaves = uses + static_cast<int>(sortedDers.size()) + others;
    return leaves + leaves / 2;
  }

 private:
  std::vector<ex::NodeId> otherLeaves_;
};

// The equations that use each unknown: each unknown's list is a chain of entries in one pool
// (a head of 4 bytes per unknown, 8 bytes per use, no allocation per unknown: most unknowns of
// a large model are aliases whose lists stay empty). An emptied list's entries are reused.
// Lists may repeat an equation or hold stale ones (rewritten or dropped since); readers check.
class OccurrenceLists {
 public:
  /// `unknowns` empty lists.
  void reset(size_t unknowns) {
    head_.assign(unknowns, kEnd);
    entries_.clear();
    free_ = kEnd;
  }
  /// Records that `equation` uses unknown v.
  void add(int v, int equation) {
    int& head = head_[static_cast<size_t>(v)];
    int at = free_;
    if (at != kEnd) {
      free_ = entries_[static_cast<size_t>(at)].next;
      entries_[static_cast<size_t>(at)] = {equation, head};
    } else {
      at = static_cast<int>(entries_.size());
      entries_.push_back({equation, head});
    }
    head = at;
  }
  /// Whether pred(equation) holds for every entry of v's list (stops at the first that fails).
  template <class Pred>
  bool all(int v, Pred&& pred) const {
    for (int at = head_[static_cast<size_t>(v)]; at != kEnd;) {
      const Entry& e = entries_[static_cast<size_t>(at)];
      if (!pred(e.equation)) return false;
      at = e.next;
    }
    return true;
  }
  /// Empties v's list into `out` (replacing its content; newest first).
  void take(int v, std::vector<int>& out) {
    out.clear();
    int& head = head_[static_cast<size_t>(v)];
    int at = head;
    while (at != kEnd) {
      Entry& e = entries_[static_cast<size_t>(at)];
      out.push_back(e.equation);
      const int next = e.next;
      e.next = free_;
      free_ = at;
      at = next;
    }
    head = kEnd;
  }
  /// Frees everything.
  void release() {
    std::vector<int>().swap(head_);
    std::vector<Entry>().swap(entries_);
    free_ = kEnd;
  }

 private:
  struct Entry {
    int equation;
    int next;  ///< the list's next entry, or the free list's (kEnd: none)
  };
  static constexpr int kEnd = -1;
  std::vector<int> head_;  ///< first entry of each unknown's list (kEnd: empty)
  std::vector<Entry> entries_;
  int free_ = kEnd;  ///< first reusable entry
};

// How strongly we want to keep an unknown's name: states and element variables are kept in
// preference to junction and port variables, which are eliminated first.
int eliminationPreference(const Unknown& u) {
  if (u.role == UnknownRole::State) return 0;
  if (u.betweenJunctions) return 3;
  return 1;
}

class Reducer {
 public:
  Reducer(const FlatSystem& full, const ReductionOptions& options)
      : full_(full),
        options_(options),
        n_(static_cast<int>(full.unknowns.size())),
        graph_(full.graph),
        g_(*graph_),
        folder_(std::in_place, g_) {}

  ReducedSystem run() {
    // Every rewrite below makes its nodes in the flat system's arena.
    residual_.reserve(full_.equations.size());
    for (const auto& eq : full_.equations)
      residual_.push_back(eq.residual);
    alive_.assign(residual_.size(), true);
    countedResidual_.assign(residual_.size(), ex::kNoNode);
    residualSize_.assign(residual_.size(), 0);
    definition_.assign(static_cast<size_t>(n_), ex::kNoNode);
    differential_.assign(static_cast<size_t>(n_), false);
    occurrences_.reset(static_cast<size_t>(n_));
    preference_.reserve(static_cast<size_t>(n_));
    for (const auto& u : full_.unknowns)
      preference_.push_back(eliminationPreference(u));
    // Which unknowns are differential, before anything is eliminated.
    for (ex::NodeId r : residual_)
      ex::forEachUse(g_, r, [&](ex::NodeId id) {
        if (g_.op(id) == ex::Op::Derivative)
          differential_[static_cast<size_t>(g_.index(id))] = true;
      });

    // First aliases and constants in one sweep (union-find, each equation rewritten once),
    // then the remaining tiny definitions, then general substitution.
    eliminateAliases();
    for (size_t i = 0; i < residual_.size(); ++i)
      if (alive_[i]) index(static_cast<int>(i));
    pass(3);
    pass(options_.maxDefinitionSize);
    return finish();
  }

  // x = sign * y + offset as found in one equation of the form +-x +-y + c = 0 or +-x + c = 0.
  struct AliasTerm {
    int var;
    double coefficient;
  };
  // The offsets of aliases are numbers with their recipes under a recipe trace
  // (recipe_trace.h): the same operations, recorded when an operand has a recipe (numbers
  // without recipes, all of them outside a trace, computed at once: the same arithmetic).
  using Number = ex::TracedNumber;
  static Number times(double a, Number b) {
    return b.recipe < 0 ? Number{a * b.value, -1} : ex::traced::apply(ex::Op::Mul, {a, -1}, b);
  }
  static Number plus(Number a, Number b) {
    return a.recipe < 0 && b.recipe < 0 ? Number{a.value + b.value, -1}
                                        : ex::traced::apply(ex::Op::Add, a, b);
  }
  static Number minus(Number a, Number b) {
    return a.recipe < 0 && b.recipe < 0 ? Number{a.value - b.value, -1}
                                        : ex::traced::apply(ex::Op::Sub, a, b);
  }
  static Number over(Number a, double b) {
    return a.recipe < 0 ? Number{a.value / b, -1} : ex::traced::apply(ex::Op::Div, a, {b, -1});
  }
  static Number negated(Number a) {
    return a.recipe < 0 ? Number{-a.value, -1} : ex::traced::apply(ex::Op::Neg, a);
  }

  // (Iterative: a stack of (node, scale), operands in written order.)
  bool aliasForm(ex::NodeId root, std::vector<AliasTerm>& terms, Number& constantPart) {
    aliasPending_.assign(1, {root, 1.0});
    while (!aliasPending_.empty()) {
      const auto [id, scale] = aliasPending_.back();
      aliasPending_.pop_back();
      switch (g_.op(id)) {
        case ex::Op::Variable:
          if (terms.size() >= 2) return false;
          terms.push_back({g_.index(id), scale});
          break;
        case ex::Op::Constant:
          constantPart = plus(constantPart, times(scale, {g_.value(id), g_.recipeOf(id)}));
          break;
        case ex::Op::Neg:
          aliasPending_.emplace_back(g_.arg(id, 0), -scale);
          break;
        case ex::Op::Add:
        case ex::Op::Sub:
          aliasPending_.emplace_back(g_.arg(id, 1), g_.op(id) == ex::Op::Add ? scale : -scale);
          aliasPending_.emplace_back(g_.arg(id, 0), scale);
          break;
        default:
          return false;
      }
    }
    return true;
  }

  // Weighted union-find: value(x) = sign[x] * value(parent[x]) + offset[x]; a root that
  // is a constant has the value offset[root]. Returns the root of x with x = s * root + o,
  // compressing the path on the way.
  int relation(int x, double& s, Number& o) {
    path_.clear();
    int r = x;
    while (parent_[static_cast<size_t>(r)] != r) {
      path_.push_back(r);
      r = parent_[static_cast<size_t>(r)];
    }
    s = 1.0;
    o = Number{};
    for (size_t k = path_.size(); k-- > 0;) {
      int node = path_[k];
      // node = sign * (S * root + O) + offset
      s = sign_[static_cast<size_t>(node)] * s;
      o = plus(times(sign_[static_cast<size_t>(node)], o), offset_[static_cast<size_t>(node)]);
      parent_[static_cast<size_t>(node)] = r;
      sign_[static_cast<size_t>(node)] = s;
      offset_[static_cast<size_t>(node)] = o;
    }
    return r;
  }

  void eliminateAliases() {
    parent_.resize(static_cast<size_t>(n_));
    sign_.assign(static_cast<size_t>(n_), 1.0);
    offset_.assign(static_cast<size_t>(n_), Number{});
    isConstant_.assign(static_cast<size_t>(n_), false);
    for (int v = 0; v < n_; ++v)
      parent_[static_cast<size_t>(v)] = v;

    std::vector<AliasTerm> terms;
    for (size_t i = 0; i < residual_.size(); ++i) {
      terms.clear();
      Number c;
      if (!aliasForm(residual_[i], terms, c)) continue;
      if (terms.empty()) continue;
      if (terms.size() == 2 && terms[0].var == terms[1].var) continue;
      bool unit = true;
      for (const auto& t : terms)
        unit = unit && std::fabs(t.coefficient) == 1.0;
      if (!unit) continue;

      if (terms.size() == 1) {
        // a x + c = 0: x is the constant -c / a, through its root.
        double s;
        Number o;
        int r = relation(terms[0].var, s, o);
        if (isConstant_[static_cast<size_t>(r)] || differential_[static_cast<size_t>(r)]) continue;
        const Number value = over(negated(c), terms[0].coefficient);  // x = value = s * r + o
        parent_[static_cast<size_t>(r)] = r;
        isConstant_[static_cast<size_t>(r)] = true;
        offset_[static_cast<size_t>(r)] = over(minus(value, o), s);  // r = (value - o) / s
        alive_[i] = false;
        removed_++;
        aliasCount_++;
        continue;
      }

      // a x + b y + c = 0 with |a| = |b| = 1: x = -(b/a) y - c/a. Join the two classes.
      double sx, sy;
      Number ox, oy;
      int rx = relation(terms[0].var, sx, ox);
      int ry = relation(terms[1].var, sy, oy);
      if (rx == ry) continue;  // already related: the equation stays (checked by reduction)
      if (isConstant_[static_cast<size_t>(rx)] || isConstant_[static_cast<size_t>(ry)]) continue;
      bool dx = differential_[static_cast<size_t>(rx)], dy = differential_[static_cast<size_t>(ry)];
      if (dx && dy) continue;
      // Keep the better root: differential first, then the more telling name.
      bool keepX =
          dx || (!dy && eliminationPreference(full_.unknowns[static_cast<size_t>(rx)]) <
                            eliminationPreference(full_.unknowns[static_cast<size_t>(ry)]));
      double a = terms[0].coefficient, b = terms[1].coefficient;
      // x = sx rx + ox, y = sy ry + oy, a x + b y + c = 0.
      if (keepX) {
        // ry = (-(a (sx rx + ox) + c)/b - oy) / sy
        parent_[static_cast<size_t>(ry)] = rx;
        sign_[static_cast<size_t>(ry)] = -a * sx / (b * sy);
        offset_[static_cast<size_t>(ry)] =
            over(minus(over(negated(plus(times(a, ox), c)), b), oy), sy);
      } else {
        parent_[static_cast<size_t>(rx)] = ry;
        sign_[static_cast<size_t>(rx)] = -b * sy / (a * sx);
        offset_[static_cast<size_t>(rx)] =
            over(minus(over(negated(plus(times(b, oy), c)), a), ox), sx);
      }
      alive_[i] = false;
      removed_++;
      aliasCount_++;
    }

    // Definitions of the eliminated unknowns, and one rewrite of every remaining equation.
    std::vector<ex::NodeId> replacement(static_cast<size_t>(n_), ex::kNoNode);
    for (int v = 0; v < n_; ++v) {
      double s;
      Number o;
      int r = relation(v, s, o);
      if (r == v && !isConstant_[static_cast<size_t>(v)]) continue;
      const Number value = plus(times(s, offset_[static_cast<size_t>(r)]), o);
      const ex::NodeId def =
          isConstant_[static_cast<size_t>(r)]
              ? g_.constant(value.value, value.recipe)
              : g_.add(g_.mul(g_.constant(s), g_.variable(r)), g_.constant(o.value, o.recipe));
      definition_[static_cast<size_t>(v)] = def;
      order_.push_back(v);
      replacement[static_cast<size_t>(v)] = def;
    }
    // (Each equation's linear combinations folded, so that later substitutions start small;
    // in a draft of the arena, which keeps the folded residual and not the substitution's
    // intermediate nodes.)
    for (size_t i = 0; i < residual_.size(); ++i) {
      if (!alive_[i]) continue;
      g_.beginDraft();
      const ex::NodeId substituted = ex::substitute(g_, residual_[i], [&](ex::NodeId leaf) {
        return g_.op(leaf) == ex::Op::Variable ? replacement[static_cast<size_t>(g_.index(leaf))]
                                               : ex::kNoNode;
      });
      residual_[i] = g_.commitDraft(folder_->fold(substituted));
      checkContradiction(static_cast<int>(i));
    }
  }

  // An equation that became constant: 0 = 0 is dropped, 0 = c is a contradiction.
  void checkContradiction(int j) {
    const FlatEquation& eq = full_.equations[static_cast<size_t>(j)];
    const ex::NodeId r = residual_[static_cast<size_t>(j)];
    if (!g_.isConstant(r)) return;
    double c = g_.value(r);
    if (g_.recipeOf(r) >= 0)
      if (ex::RecipeTrace* trace = ex::activeTrace())
        trace->escape("the reduction: an equation of element '" + full_.elementOf(eq) +
                      "' reduced to a constant made from varied parameters");
    if (c != 0.0 && !(std::fabs(c) < 1e-300))
      throw InputError("equations of element '" + full_.elementOf(eq) +
                       "' contradict the rest of the model (" + full_.descriptionOf(eq) +
                       " reduces to 0 = " + std::to_string(c) + ")");
    alive_[static_cast<size_t>(j)] = false;
    removed_++;
  }

 private:
  // Records which unknowns equation i uses.
  void index(int i) {
    census_.clear();
    census_.collect(g_, residual_[static_cast<size_t>(i)]);
    for (int v : census_.vars)
      occurrences_.add(v, i);
    for (int v : census_.ders) {
      occurrences_.add(v, i);
      differential_[static_cast<size_t>(v)] = true;
    }
  }

  // Tries to eliminate one unknown with each live equation, defining it by the equation;
  // equations changed by a substitution are tried again.
  void pass(int maxSize) {
    std::vector<int> work;
    for (size_t i = residual_.size(); i-- > 0;)
      if (alive_[i]) work.push_back(static_cast<int>(i));
    queued_.assign(residual_.size(), true);
    while (!work.empty()) {
      int i = work.back();
      work.pop_back();
      queued_[static_cast<size_t>(i)] = false;
      if (!alive_[static_cast<size_t>(i)]) continue;
      touched_.clear();
      if (!eliminateWith(i, maxSize)) continue;
      for (int j : touched_)
        if (alive_[static_cast<size_t>(j)] && !queued_[static_cast<size_t>(j)]) {
          queued_[static_cast<size_t>(j)] = true;
          work.push_back(j);
        }
    }
  }

  bool eliminateWith(int i, int maxSize) {
    const ex::NodeId r = residual_[static_cast<size_t>(i)];
    if (pastSizeLimit(i)) return false;
    LeafCensus& census = census_;
    census.clear();
    census.collect(g_, r);
    std::vector<int>& sortedVars = census.vars;
    std::sort(sortedVars.begin(), sortedVars.end());
    std::sort(census.ders.begin(), census.ders.end());
    const std::vector<int>& ders = census.ders;
    std::vector<int>& vars = candidates_;
    vars.assign(sortedVars.begin(), sortedVars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());

    // A residual that is a linear combination of leaves tells what each definition would
    // be at least, before it is built (not under a recipe trace, whose guards the folding
    // of a built definition records).
    const bool leafForm =
        ex::activeTrace() == nullptr && ex::collectLeafLinearForm(g_, r, leafForm_);

    // Candidates: algebraic unknowns in which the residual is linear with a constant
    // coefficient; the least telling name goes first.
    std::sort(vars.begin(), vars.end(), [&](int a, int b) {
      int pa = preference_[static_cast<size_t>(a)];
      int pb = preference_[static_cast<size_t>(b)];
      return pa != pb ? pa > pb : a > b;
    });
    for (int v : vars) {
      if (differential_[static_cast<size_t>(v)]) continue;
      // Definitions that could not fit are not built.
      if (census.definitionSizeBound(v, sortedVars, ders) > maxSize) continue;
      if (!usersFit(v, i)) continue;
      // Definitions that surely could not fit, or would hold a derivative (both refused
      // below), are not built either.
      if (leafForm) {
        const ex::SolvedFormBound bound = ex::solvedFormBound(g_, leafForm_, v);
        if (bound.known && (bound.minSize > maxSize || (bound.holdsDerivative && !ders.empty())))
          continue;
      }
      ex::LinearDependence lin = ex::linearDependence(g_, r, v, false);
      if (!lin.contains || !lin.linear) continue;
      const ex::TracedNumber coefficient{lin.coefficient, lin.recipe};
      if (ex::traced::equals(coefficient, 0.0, "a definition's coefficient") ||
          !ex::traced::finite(coefficient, "a definition's coefficient") ||
          isRoundingResidue(r, v, coefficient, vars, ders))
        continue;
      // The definition tried in a draft of the arena: only the folded definition stays, and
      // only when it is taken.
      g_.beginDraft();
      const ex::NodeId slope = g_.constant(lin.coefficient, lin.recipe);
      const ex::NodeId zero = g_.constant(0.0);
      const ex::NodeId leafV = g_.variable(v);
      const ex::NodeId rest = ex::substitute(
          g_, r, [&](ex::NodeId leaf) { return leaf == leafV ? zero : ex::kNoNode; });
      const ex::NodeId def = folder_->fold(g_.div(g_.neg(rest), slope));
      // A definition holding derivatives would carry them out of the equations, hiding
      // from the solver which unknowns are differential: such equations stay.
      if (ex::countUpTo(g_, def, maxSize) > maxSize ||
          (!ders.empty() && ex::containsOp(g_, def, ex::Op::Derivative))) {
        g_.discardDraft();
        continue;
      }
      eliminate(v, g_.commitDraft(def), i);
      return true;
    }
    return false;
  }

  // Whether v's coefficient in residual r is rounding beside the other unknowns' (below
  // kResidueRatio of the largest): solving for v would divide by it (2.2e-16 left by the cosine
  // of a quarter turn makes a definition 2^52 times the equation), so v stays an unknown and
  // the equation a residual, which Newton solves with pivoting. Only a coefficient below
  // kSuspicious is compared, so the other coefficients are rarely looked at.
  bool isRoundingResidue(ex::NodeId r, int v, const ex::TracedNumber& coefficient,
                         const std::vector<int>& others, const std::vector<int>& ders) const {
    constexpr double kSuspicious = 1e-10;
    constexpr double kResidueRatio = 1e-13;
    const ex::TracedNumber size = ex::traced::apply(ex::Op::Abs, coefficient);
    if (!ex::traced::less(size, kSuspicious, "a definition's coefficient's size")) return false;
    double largest = 0.0;
    auto compare = [&](int u, bool isDerivative) {
      const ex::LinearDependence lin = ex::linearDependence(g_, r, u, isDerivative);
      if (!lin.contains) return;
      // A coefficient that varies (sin(q) f) counts as one: its size is not known here.
      if (!lin.linear || !std::isfinite(lin.coefficient)) {
        largest = std::max(largest, 1.0);
        return;
      }
      if (lin.recipe >= 0 && ex::activeTrace() != nullptr)
        ex::activeTrace()->escape("the scale of a definition's coefficient");
      largest = std::max(largest, std::fabs(lin.coefficient));
    };
    for (int u : others)
      if (u != v) compare(u, false);
    for (int u : ders)
      compare(u, true);
    return ex::traced::less(size, kResidueRatio * largest, "a definition's coefficient's size");
  }

  // Whether every other live equation that uses v is within the size limit: substituting into
  // one past it would grow it without bound (a chain of blocks collapsing into one residual,
  // N deep, in quadratic time), so such unknowns stay.
  bool usersFit(int v, int definingEquation) {
    return occurrences_.all(v, [&](int j) {
      return j == definingEquation || !alive_[static_cast<size_t>(j)] || !pastSizeLimit(j);
    });
  }

  // Whether equation j's residual is past the size limit, counted once for each residual it
  // has (usersFit asks it of the same equations for every candidate).
  bool pastSizeLimit(int j) {
    const auto k = static_cast<size_t>(j);
    if (countedResidual_[k] != residual_[k]) {
      residualSize_[k] = ex::countUpTo(g_, residual_[k], options_.maxEquationSize);
      countedResidual_[k] = residual_[k];
    }
    return residualSize_[k] > options_.maxEquationSize;
  }

  void eliminate(int v, ex::NodeId def, int definingEquation) {
    definition_[static_cast<size_t>(v)] = def;
    order_.push_back(v);
    bool alias = ex::countUpTo(g_, def, 3) <= 3;
    (alias ? aliasCount_ : substitutedCount_)++;
    alive_[static_cast<size_t>(definingEquation)] = false;
    removed_++;

    // Substitute into every other equation that uses v.
    std::vector<int>& users = users_;
    occurrences_.take(v, users);
    std::sort(users.begin(), users.end());
    users.erase(std::unique(users.begin(), users.end()), users.end());
    const ex::NodeId leafV = g_.variable(v);
    for (int j : users) {
      if (!alive_[static_cast<size_t>(j)]) continue;
      ex::NodeId& r = residual_[static_cast<size_t>(j)];
      // The sums of sums that substitution makes are folded (1 - (1 - q/C)) = q/C, so that
      // equations and the definitions made from them stay small; in a draft, so that only
      // the folded residual stays.
      g_.beginDraft();
      const ex::NodeId substituted =
          ex::substitute(g_, r, [&](ex::NodeId leaf) { return leaf == leafV ? def : ex::kNoNode; });
      r = g_.commitDraft(folder_->fold(substituted));
      checkContradiction(j);
      if (!alive_[static_cast<size_t>(j)]) continue;
      index(j);
      touched_.push_back(j);
    }
  }

  ReducedSystem finish() {
    ReducedSystem out;
    out.aliasCount = aliasCount_;
    out.substitutedCount = substitutedCount_;
    out.removedEquations = removed_;
    out.system.tables = full_.tables;
    out.system.names = full_.names;

    // Renumber the kept unknowns.
    out.reducedIndex.assign(static_cast<size_t>(n_), -1);
    for (int v = 0; v < n_; ++v) {
      if (definition_[static_cast<size_t>(v)] != ex::kNoNode) continue;
      out.reducedIndex[static_cast<size_t>(v)] = static_cast<int>(out.system.unknowns.size());
      out.system.unknowns.push_back(full_.unknowns[static_cast<size_t>(v)]);
    }
    // The remaining residuals renumbered in the arena (the system a run compiles from),
    // then as trees when asked (one exporter: they share their leaves).
    auto renumber = [&](ex::NodeId e) {
      return ex::substitute(g_, e, [&](ex::NodeId leaf) {
        const ex::Op op = g_.op(leaf);
        if (op != ex::Op::Variable && op != ex::Op::Derivative) return ex::kNoNode;
        const int to = out.reducedIndex[static_cast<size_t>(g_.index(leaf))];
        return op == ex::Op::Variable ? g_.variable(to) : g_.derivative(to);
      });
    };
    FlatSystem& remaining = out.remaining;
    remaining.graph = graph_;
    for (size_t i = 0; i < residual_.size(); ++i)
      if (alive_[i])
        remaining.equations.push_back(
            {renumber(residual_[i]), full_.equations[i].element, full_.equations[i].description});
    releaseScratch();
    // (The tables copied once the scratch is freed, into its memory.)
    remaining.unknowns = out.system.unknowns;
    remaining.names = full_.names;
    remaining.tables = full_.tables;
    remaining.elementPaths = full_.elementPaths;
    remaining.descriptions = full_.descriptions;
    if (options_.treeResiduals) out.system = treesOf(remaining);
    out.definition = std::move(definition_);
    out.graph = graph_;
    return out;
  }

  // Once the arena makes no more nodes (the residuals renumbered): frees the linear folder's
  // table by node, the occurrence lists, the other working vectors and the arena's index
  // (graph.h: releaseIndex), so that exporting the reduced system's trees, the peak of a
  // large build, reuses their memory. Node ids stay as they are.
  void releaseScratch() {
    folder_.reset();
    occurrences_.release();
    std::vector<int>().swap(users_);
    std::vector<int>().swap(order_);
    std::vector<int>().swap(parent_);
    std::vector<double>().swap(sign_);
    std::vector<Number>().swap(offset_);
    std::vector<bool>().swap(isConstant_);
    std::vector<int>().swap(path_);
    std::vector<bool>().swap(queued_);
    std::vector<int>().swap(touched_);
    std::vector<int>().swap(preference_);
    std::vector<int>().swap(candidates_);
    std::vector<ex::NodeId>().swap(countedResidual_);
    std::vector<int>().swap(residualSize_);
    leafForm_ = ex::LeafLinearForm();
    std::vector<std::pair<ex::NodeId, double>>().swap(aliasPending_);
    census_ = LeafCensus();
    g_.releaseIndex();
  }

  const FlatSystem& full_;
  ReductionOptions options_;
  int n_;
  std::shared_ptr<ex::Graph> graph_;  ///< the arena of every expression the reduction makes
  ex::Graph& g_;
  /// What each node folds to, kept for the whole reduction (released by finish()).
  std::optional<ex::LinearFolder> folder_;
  std::vector<ex::NodeId> residual_;  ///< current residual of each full-system equation
  std::vector<bool> alive_;
  std::vector<ex::NodeId> definition_;                       ///< kNoNode for a kept unknown
  std::vector<std::pair<ex::NodeId, double>> aliasPending_;  ///< scratch of aliasForm()
  std::vector<bool> differential_;
  OccurrenceLists occurrences_;  ///< may hold duplicates and stale entries
  std::vector<int> users_;       ///< scratch of eliminate()
  std::vector<int> order_;
  std::vector<int> parent_;
  std::vector<double> sign_;
  std::vector<Number> offset_;
  std::vector<bool> isConstant_;
  std::vector<int> path_;
  std::vector<bool> queued_;
  std::vector<int> touched_;
  int aliasCount_ = 0, substitutedCount_ = 0, removed_ = 0;
  std::vector<int> preference_;  ///< eliminationPreference of each unknown, computed once
  LeafCensus census_;            ///< scratch of index() and eliminateWith()
  std::vector<int> candidates_;  ///< scratch of eliminateWith()
  ex::LeafLinearForm leafForm_;  ///< scratch of eliminateWith()
  /// Of each equation: the residual last counted (kNoNode: none yet) and its node count,
  /// counting stops past the size limit (pastSizeLimit()).
  std::vector<ex::NodeId> countedResidual_;
  std::vector<int> residualSize_;
};

}  // namespace

ReducedSystem reduce(const FlatSystem& full, const ReductionOptions& options) {
  return Reducer(full, options).run();
}

ReducedSystem reduce(const EquationSystem& full, const ReductionOptions& options) {
  return reduce(flatSystemOf(full), options);
}

ex::ExprPtr ReducedSystem::valueOf(int v) const {
  return valuesOf({v}).front();
}

// Original-numbered definitions resolved through the other eliminated unknowns they use,
// renumbered; one memo for the whole batch. Iterative (a work stack), since chains of
// definitions can be as long as the model is large.
std::vector<ex::ExprPtr> ReducedSystem::valuesOf(const std::vector<int>& unknowns) const {
  ex::LeafCache leaves;  // shared leaves, reduced numbering
  std::unordered_map<int, ex::ExprPtr> resolved;
  auto known = [&](int u) -> const ex::ExprPtr* {
    const int r = reducedIndex[static_cast<size_t>(u)];
    if (r >= 0) return &leaves.variable(r);
    auto it = resolved.find(u);
    return it == resolved.end() ? nullptr : &it->second;
  };
  // Definitions as trees, made on request (they share their subtrees as the arena does).
  ex::TreeExporter exporter(*graph);
  std::vector<int> work;
  std::vector<int> missing;
  std::vector<ex::ExprPtr> out;
  out.reserve(unknowns.size());
  for (int v : unknowns) {
    work.push_back(v);
    while (!work.empty()) {
      const int u = work.back();
      if (known(u)) {
        work.pop_back();
        continue;
      }
      // Resolve the eliminated unknowns the definition uses first.
      const ex::ExprPtr def = exporter.tree(definition[static_cast<size_t>(u)]);
      missing.clear();
      ex::forEachNode(def, [&](const ex::Node& leaf) {
        if (leaf.op == ex::Op::Variable && !known(leaf.index)) missing.push_back(leaf.index);
      });
      if (!missing.empty()) {
        work.insert(work.end(), missing.begin(), missing.end());
        continue;
      }
      work.pop_back();
      ex::ExprPtr value =
          ex::foldLinear(ex::substitute(def, [&](const ex::Node& leaf) -> ex::ExprPtr {
            if (leaf.op == ex::Op::Variable) return *known(leaf.index);
            if (leaf.op == ex::Op::Derivative)
              return leaves.derivative(reducedIndex[static_cast<size_t>(leaf.index)]);
            return nullptr;
          }));
      resolved.emplace(u, std::move(value));
    }
    out.push_back(*known(v));
  }
  return out;
}

}  // namespace ergon::dae
