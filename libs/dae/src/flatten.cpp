#include "ergon/dae/flatten.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "bundle_lowering.h"
#include "element_laws.h"
#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/matrix_expression.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"
#include "ergon/model/bundle.h"
#include "text_order.h"

namespace ergon::dae {

using expr::ExprMatrix;
using model::Component;
using model::Element;
using model::ElementKind;
using model::Endpoint;
using model::Value;
namespace ex = ergon::expr;

namespace {

/// An evaluated parameter: scalar, vector (n x 1) or matrix.
struct ParamValue {
  int rows = 1, cols = 1;
  std::vector<double> data;
  /// Under a recipe trace (expr/recipe_trace.h): each entry's recipe, -1 when it has none;
  /// empty when no entry has one.
  std::vector<int> recipes;
  bool isScalar() const { return rows == 1 && cols == 1; }
};

/// The shape of a signal: rows x cols (1 x 1 a scalar, n x 1 a vector).
struct SignalShape {
  int rows = 1, cols = 1;
  int size() const { return rows * cols; }
};

/// Where a bond attaches to a flat node (16 bytes: 120 000 of them for 60 000 bonds).
struct Attachment {
  int bond;
  int sign;  ///< +1 when the bond's power points into the node
  /// "p", "p1", "p2", "" (junction), "inner"/"outer" (component port): a view of a static
  /// name (model::powerPortNames or a literal).
  std::string_view port;
};

/// The parameters of a component by name (Component::findParameter scans the list; a
/// component may have very many).
using ParameterIndex = std::unordered_map<std::string, const model::Parameter*>;

/// One instance of a component during flattening.
struct Instance {
  std::string path;                      ///< "" for the top, "cell1", "cell1.sub"
  const Component* declared = nullptr;   ///< as the file has it (references resolve from it)
  const Component* component = nullptr;  ///< as flattened: `declared` with its bundles lowered
  std::string file;
  Instance* parent = nullptr;
  const Element* element = nullptr;  ///< the instance element in the parent
  std::map<std::string, std::unique_ptr<Instance>> children;  ///< by element id
  const ParameterIndex* parameters = nullptr;  ///< of `component`, shared by its instances
  // Parameters: kUnevaluated, kEvaluating (waiting for those it refers to), kEvaluated.
  std::unordered_map<std::string, ParamValue> params;
  std::unordered_map<std::string, int> paramState;
  /// By element (elementIndex): its flat node (a power element), the first unknown of its
  /// output or state (a block, a C or I); -1 for none.
  std::vector<int> nodeOf;
  std::vector<int> outputOf;
  std::unordered_map<std::string, int> ipcOf;  ///< ipc block id -> FlatModel::ipcBlocks index
  /// Element id (a view of the element's own id) -> element.
  std::unordered_map<std::string_view, const Element*> byId;
  /// Block id -> the shape of its output (see Flattener::blockShape), and the blocks whose
  /// shape is being found.
  std::unordered_map<std::string, SignalShape> shapes;
  std::unordered_set<std::string> shaping;
  /// Signal links by destination element id.
  std::unordered_map<std::string, std::vector<const model::SignalLink*>> linksInto;
  /// The order in which the flattening takes the elements (by id) and the bonds (indices
  /// into component->bonds, by their ends' text, ties in file order), so that the nodes,
  /// unknowns and equations it makes, and with them the reduction's choices and every
  /// run's arithmetic, do not depend on the order in which the file lists them.
  std::vector<const Element*> elementOrder;
  std::vector<int> bondOrder;

  std::string prefix() const { return path.empty() ? "" : path + "."; }
  const model::Parameter* findParameter(const std::string& name) const {
    auto it = parameters->find(name);
    return it == parameters->end() ? nullptr : it->second;
  }
  const Element* find(const std::string& id) const {
    auto it = byId.find(id);
    return it == byId.end() ? nullptr : it->second;
  }
  // The position of one of `component`'s elements in its list.
  size_t elementIndex(const Element& e) const {
    return static_cast<size_t>(&e - component->elements.data());
  }
  // The flat node of a power element, the first unknown of an element's output or state;
  // std::out_of_range when it has none.
  int node(const Element& e) const { return known(nodeOf[elementIndex(e)]); }
  int output(const Element& e) const { return known(outputOf[elementIndex(e)]); }
  static int known(int entry) {
    if (entry < 0) throw std::out_of_range("flattening: no such node or unknown");
    return entry;
  }

  void index() {
    elementOrder.clear();
    nodeOf.assign(component->elements.size(), -1);
    outputOf.assign(component->elements.size(), -1);
    for (const auto& e : component->elements) {
      byId[e.id] = &e;
      elementOrder.push_back(&e);
    }
    for (const auto& l : component->signals)
      linksInto[l.to.element].push_back(&l);
    // Both orders compare the first eight bytes of the leading text as one integer first
    // (orderPrefix), the whole text only when those are equal: the same order, with the
    // same sort, as comparing the strings alone.
    std::vector<std::pair<std::uint64_t, const Element*>> elements;
    elements.reserve(elementOrder.size());
    for (const Element* e : elementOrder)
      elements.emplace_back(detail::orderPrefix(e->id), e);
    std::sort(elements.begin(), elements.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second->id < b.second->id;
    });
    for (size_t i = 0; i < elements.size(); ++i)
      elementOrder[i] = elements[i].second;
    const auto& bonds = component->bonds;
    auto key = [&bonds](int i) {
      const model::Bond& b = bonds[static_cast<size_t>(i)];
      return std::tie(b.from.element, b.from.port, b.to.element, b.to.port);
    };
    std::vector<std::pair<std::uint64_t, int>> bondKeys(bonds.size());
    for (size_t i = 0; i < bonds.size(); ++i)
      bondKeys[i] = {detail::orderPrefix(bonds[i].from.element), static_cast<int>(i)};
    std::stable_sort(bondKeys.begin(), bondKeys.end(), [&key](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : key(a.second) < key(b.second);
    });
    bondOrder.resize(bonds.size());
    for (size_t i = 0; i < bonds.size(); ++i)
      bondOrder[i] = bondKeys[i].second;
  }
};

/// The flattening pass.
class Flattener {
 public:
  Flattener(const std::string& file, model::ComponentLibrary& library,
            const FlattenOptions& options)
      : topFile_(file), library_(library), options_(options) {}

  // `owned`: the top component when it is handed over (the same object as `top`), so that
  // its parts are freed once read; nullptr when the caller keeps it.
  FlatModel run(const Component& top, Component* owned) {
    root_ = std::make_unique<Instance>();
    root_->declared = &top;
    root_->file = topFile_;
    root_->component = &lowered(*root_);
    root_->parameters = &parameterIndex(top);
    std::vector<const Component*> stack;
    buildInstances(*root_, stack);
    evaluateAllParameters(*root_);
    for (const auto& [name, value] : options_.overrides)
      if (!usedOverrides_.count(name))
        throw InputError("--set " + name + ": the model has no parameter of that name");
    for (const auto& [name, value] : options_.arrayOverrides)
      if (!usedOverrides_.count(name))
        throw InputError("--set " + name + ": the model has no parameter of that name");
    // The flat nodes and bonds, in tables of their final size (no growth by doubling); the
    // attachments serve only the check of the ports and are freed after it.
    reserveNodesAndBonds(*root_);
    createNodes(*root_);
    connectBonds(*root_);
    // The bonds are read only to connect them (a flat bond keeps its index in its
    // component for the editor): a top component handed over frees its own.
    if (owned && root_->component == owned) owned->bonds = std::vector<model::Bond>();
    checkAttachments();
    attachments_ = std::vector<std::vector<Attachment>>();
    reserveUnknownsAndEquations(*root_);
    createBondUnknowns();
    createBlockUnknowns(*root_);
    checkSignalLinks(*root_);
    generateEquations(*root_);
    declareOutputs(*root_);
    return std::move(result_);
  }

 private:
  // -------------------------------------------------------------------------------------
  // Errors
  // -------------------------------------------------------------------------------------
  [[noreturn]] void fail(const Instance& inst, const std::string& element, const std::string& msg) {
    std::string where = inst.file + ": ";
    // (Paths and ids are quoted in part when long: the end of a path, the start of an id.)
    if (!inst.path.empty())
      where += "component '" + ex::excerpt(inst.path, static_cast<int>(inst.path.size())) + "': ";
    if (!element.empty()) where += "element '" + ex::excerpt(element) + "': ";
    throw InputError(where + msg);
  }

  // A name from the input as a message quotes it (see expr::excerpt).
  static std::string quoted(const std::string& name) { return ex::excerpt(name); }

  // The parameter index of a component, made on its first instance.
  const ParameterIndex& parameterIndex(const Component& c) {
    auto [it, made] = parameterIndexes_.try_emplace(&c);
    if (made)
      for (const auto& p : c.parameters)
        it->second.emplace(p.name, &p);
    return it->second;
  }

  // -------------------------------------------------------------------------------------
  // Instances: resolve references recursively, refusing recursion.
  // -------------------------------------------------------------------------------------
  void buildInstances(Instance& inst, std::vector<const Component*>& stack) {
    if (stack.size() > 64) fail(inst, "", "components nested more than 64 deep");
    // A bound on the whole hierarchy, so that a small file cannot expand to millions.
    if (++instanceCount_ > kMaxInstances)
      fail(inst, "",
           "the model expands to more than " + std::to_string(kMaxInstances) +
               " component instances");
    stack.push_back(inst.declared);
    inst.index();
    for (const Element* element : inst.elementOrder) {
      const Element& e = *element;
      result_.elementCount++;
      if (e.kind != ElementKind::Component) continue;
      const model::ComponentLibrary::Resolved resolved = resolve(inst, e);
      for (const Component* c : stack)
        if (c == resolved.component.get())
          fail(inst, e.id,
               "component \"" + e.properties.at("ref").get<std::string>() + "\" contains itself");
      auto child = std::make_unique<Instance>();
      child->path = inst.prefix() + e.id;
      child->declared = resolved.component.get();
      child->file = resolved.file;
      child->component = &lowered(*child);
      child->parent = &inst;
      child->element = &e;
      child->parameters = &parameterIndex(*child->component);
      keepAlive_.push_back(resolved.component);
      buildInstances(*child, stack);
      inst.children[e.id] = std::move(child);
    }
    stack.pop_back();
  }

  // The component instance element `e` of `inst` refers to.
  model::ComponentLibrary::Resolved resolve(Instance& inst, const Element& e) {
    try {
      return library_.resolve(e.properties.at("ref").get<std::string>(), *inst.declared, inst.file);
    } catch (const InputError& err) {
      fail(inst, e.id, err.what());
    }
  }

  // The component of `inst` as the flattening reads it: its declared component with bundles
  // and connections lowered to ports, bonds and links (bundle_lowering.h), made once per
  // component; the declared one itself when it has none.
  const Component& lowered(Instance& inst) {
    const Component& c = *inst.declared;
    auto [it, made] = lowered_.try_emplace(&c);
    if (made) {
      detail::InstanceComponent componentOf = [&](const Element& e) -> const Component& {
        model::ComponentLibrary::Resolved resolved = resolve(inst, e);
        keepAlive_.push_back(resolved.component);
        return *resolved.component;
      };
      detail::LoweringFailure failure = [&](const std::string& element, const std::string& m) {
        fail(inst, element, m);
      };
      it->second = detail::lowerBundles(c, componentOf, failure);
    }
    return it->second ? *it->second : c;
  }

  // -------------------------------------------------------------------------------------
  // Parameters: defaults in their own scope, "set" overrides in the parent's scope,
  // --set overrides by hierarchical name on top. Each is evaluated once, after those it
  // refers to, without recursion (a file may chain any number of parameters), and must be
  // finite.
  // -------------------------------------------------------------------------------------
  static constexpr int kUnevaluated = 0, kEvaluating = 1, kEvaluated = 2;

  void evaluateAllParameters(Instance& inst) {
    if (inst.element) {
      for (const auto& [name, value] : inst.element->overrides)
        if (!inst.findParameter(name))
          fail(*inst.parent, inst.element->id,
               "sets \"" + quoted(name) + "\", which component \"" +
                   quoted(inst.element->properties.at("ref").get<std::string>()) +
                   "\" does not have");
    }
    for (const auto& p : inst.component->parameters) {
      // Text ('...', docs/file-format.md) is kept as written; expressions cannot use it.
      const auto text =
          overridden(inst.prefix() + p.name) ? std::nullopt : textOf(effectiveValue(inst, p));
      if (text) {
        result_.textParameters[inst.prefix() + p.name] = *text;
        continue;
      }
      const ParamValue& v = param(inst, p.name, "");
      if (v.isScalar())
        result_.parameters[inst.prefix() + p.name] = v.data[0];
      else
        result_.arrayParameters[inst.prefix() + p.name] = {v.rows, v.cols, v.data};
    }
    for (auto& [id, child] : inst.children)
      evaluateAllParameters(*child);
  }

  // The value a parameter of `inst` has as written: its instance's "set" override, else its
  // own (a --set override is always a number).
  static const Value& effectiveValue(const Instance& inst, const model::Parameter& p) {
    if (inst.element && inst.element->overrides.count(p.name))
      return inst.element->overrides.at(p.name);
    return p.value;
  }

  // The text of a text value: a string in single quotes, "'box 0.1 0.2 0.3'" (no other
  // quote inside); nullopt for numbers, expressions and arrays.
  static std::optional<std::string> textOf(const Value& v) {
    if (!v.is_string()) return std::nullopt;
    const std::string& s = v.get_ref<const std::string&>();
    if (s.size() < 2 || s.front() != '\'' || s.back() != '\'' || s.find('\'', 1) != s.size() - 1)
      return std::nullopt;
    return s.substr(1, s.size() - 2);
  }

  // The value of parameter `name` of `inst`; `user` is the element that refers to it (for
  // messages).
  const ParamValue& param(Instance& inst, const std::string& name, const std::string& user) {
    const int state = inst.paramState[name];
    if (state == kEvaluated) return inst.params.at(name);
    if (state == kEvaluating)
      fail(inst, user, "parameter \"" + quoted(name) + "\" is defined in terms of itself");
    const model::Parameter* p = inst.findParameter(name);
    ERGON_ASSERT(p != nullptr);
    evaluateParameters(inst, *p);
    return inst.params.at(name);
  }

  // A parameter that another one's value refers to; `user` is the element whose value it is
  // ("" for a parameter's own value, the instance for a "set" override).
  struct ParameterUse {
    Instance* inst;
    const model::Parameter* parameter;
    std::string user;
  };

  // Evaluates parameter `p` of `inst` and, first, every parameter it depends on, in dependency
  // order: a parameter waits on the stack (kEvaluating) until those it refers to are evaluated,
  // so that a cycle is met as a parameter that is still waiting.
  void evaluateParameters(Instance& inst, const model::Parameter& p) {
    struct Pending {
      Instance* inst;
      const model::Parameter* parameter;
      bool waiting;  ///< its dependencies are on the stack above it
    };
    std::vector<Pending> pending{{&inst, &p, false}};
    std::vector<ParameterUse> uses;
    while (!pending.empty()) {
      const Pending top = pending.back();
      int& state = top.inst->paramState[top.parameter->name];
      if (state == kEvaluated) {
        pending.pop_back();
        continue;
      }
      // First visit: those it refers to go on top, the first one last so that it comes first.
      if (!top.waiting) {
        state = kEvaluating;
        pending.back().waiting = true;
        uses.clear();
        parameterUses(*top.inst, *top.parameter, uses);
        for (size_t k = uses.size(); k-- > 0;) {
          const ParameterUse& use = uses[k];
          const int used = use.inst->paramState[use.parameter->name];
          if (used == kEvaluating)
            fail(*use.inst, use.user,
                 "parameter \"" + quoted(use.parameter->name) + "\" is defined in terms of itself");
          if (used == kUnevaluated) pending.push_back({use.inst, use.parameter, false});
        }
        continue;
      }
      // Everything it refers to is evaluated: its own value.
      pending.pop_back();
      top.inst->params[top.parameter->name] = evaluateParameter(*top.inst, *top.parameter);
      state = kEvaluated;
    }
  }

  // Whether a --set override (scalar, vector or matrix) names the parameter `full`.
  bool overridden(const std::string& full) const {
    return options_.overrides.count(full) || options_.arrayOverrides.count(full);
  }

  // The value of one parameter whose dependencies are evaluated: a --set override, a "set"
  // override of its instance (in the parent's scope) or its own value. A --set override must
  // have the shape of the value it replaces (a text parameter takes any).
  ParamValue evaluateParameter(Instance& inst, const model::Parameter& p) {
    const std::string full = inst.prefix() + p.name;
    const bool text = textOf(effectiveValue(inst, p)).has_value();
    if (text && !overridden(full))
      fail(inst, "",
           "parameter \"" + quoted(p.name) +
               "\" is text (in single quotes): an expression cannot use it");
    if (!overridden(full)) return writtenValue(inst, p);
    ParamValue value;
    if (auto cli = options_.overrides.find(full); cli != options_.overrides.end()) {
      value.data = {cli->second};
      // A traced parameter's value is a recipe leaf.
      if (ex::RecipeTrace* trace = ex::activeTrace()) {
        const int leaf = trace->parameterIndex(full);
        if (leaf >= 0) value.recipes = {trace->leaf(leaf)};
      }
    } else {
      const ArrayParameter& array = options_.arrayOverrides.at(full);
      value.rows = array.rows;
      value.cols = array.cols;
      value.data = array.data;
    }
    for (double x : value.data)
      if (!std::isfinite(x))
        fail(inst, "", "--set " + quoted(full) + ": " + finiteText(x) + " is not finite");
    if (!text) {
      const ParamValue written = writtenValue(inst, p);
      if (written.rows != value.rows || written.cols != value.cols)
        fail(inst, "",
             "--set " + quoted(full) + ": the value given is " +
                 ex::shapeText(value.rows, value.cols) + " but parameter \"" + quoted(p.name) +
                 "\" is " + ex::shapeText(written.rows, written.cols));
    }
    usedOverrides_.insert(full);
    return value;
  }

  // The value of a parameter as the file writes it: its instance's "set" override (in the
  // parent's scope) or its own value.
  ParamValue writtenValue(Instance& inst, const model::Parameter& p) {
    if (inst.element && inst.element->overrides.count(p.name))
      return evaluateValue(*inst.parent, inst.element->overrides.at(p.name), inst.element->id,
                           "set \"" + quoted(p.name) + "\"", true);
    return evaluateValue(inst, p.value, "", "parameter \"" + quoted(p.name) + "\"", true);
  }

  // The parameters that the value of `p` of `inst` refers to, in the order they are written,
  // appended to `uses` (also when a --set override replaces it: its shape is checked against
  // the written value's; a text value refers to none).
  void parameterUses(Instance& inst, const model::Parameter& p, std::vector<ParameterUse>& uses) {
    if (overridden(inst.prefix() + p.name) && textOf(effectiveValue(inst, p))) return;
    if (inst.element && inst.element->overrides.count(p.name)) {
      valueUses(*inst.parent, inst.element->overrides.at(p.name), inst.element->id, uses);
      return;
    }
    valueUses(inst, p.value, "", uses);
  }

  // The parameters of `inst` that a value refers to: as valueToMatrix() and compileText()
  // resolve them (a string naming a parameter, then the names in each expression). Text that
  // does not parse refers to none; compiling it reports the error.
  void valueUses(Instance& inst, const Value& v, const std::string& user,
                 std::vector<ParameterUse>& uses) {
    auto text = [&](const std::string& t) {
      ex::ExprPtr parsed;
      try {
        parsed = ex::parse(t);
      } catch (const ex::ParseError&) {
        return;
      }
      ex::forEachNode(parsed, [&](const ex::Node& n) {
        if (n.op != ex::Op::Symbol || n.name.find('.') != std::string::npos) return;
        if (const model::Parameter* used = inst.findParameter(n.name))
          uses.push_back({&inst, used, user});
      });
    };
    if (v.is_string()) {
      const std::string& s = v.get_ref<const std::string&>();
      if (const model::Parameter* used = inst.findParameter(s))
        uses.push_back({&inst, used, user});
      else
        text(s);
      return;
    }
    if (!v.is_array()) return;
    for (const auto& x : v) {
      if (x.is_string()) text(x.get_ref<const std::string&>());
      if (!x.is_array()) continue;
      for (const auto& y : x)
        if (y.is_string()) text(y.get_ref<const std::string&>());
    }
  }

  // A value that is not finite, as messages write it.
  static std::string finiteText(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
    std::ostringstream out;
    out.precision(17);
    out << v;
    return out.str();
  }

  // Evaluates a parameter-only value (number, expression, vector or matrix) in `inst`. Under
  // a recipe trace a parameter's value keeps its entries' recipes (`keepRecipes`); any other
  // value made from traced parameters is used as a number (a start value, a setting), which
  // no recipe follows: the trace escapes.
  ParamValue evaluateValue(Instance& inst, const Value& v, const std::string& element,
                           const std::string& what, bool keepRecipes = false) {
    ExprMatrix m = valueToMatrix(inst, v, element, what, LocalLookup());
    ParamValue out;
    out.rows = m.rows;
    out.cols = m.cols;
    ex::RecipeTrace* trace = ex::activeTrace();
    for (const auto& e : m.data) {
      if (!ex::isConstant(e)) fail(inst, element, what + " must not depend on time or variables");
      out.data.push_back(e->value);
      const int recipe = trace ? trace->recipeOf(e.get()) : -1;
      if (recipe < 0) continue;
      if (!keepRecipes)
        trace->escape(inst.prefix() + element + ": " + what + " is a number made from " +
                      "varied parameters");
      out.recipes.resize(m.data.size(), -1);
      out.recipes[out.data.size() - 1] = recipe;
    }
    return out;
  }

  // -------------------------------------------------------------------------------------
  // Expressions
  // -------------------------------------------------------------------------------------
  /// The value of a name in an element's expressions (its locals, its signal inputs, the
  /// variables an output names), or an empty matrix when it is not one of them.
  using LocalLookup = std::function<ExprMatrix(const ex::Node& symbol)>;

  // Whether a constant is finite (a guard under a recipe trace: a value that makes it
  // infinite is refused).
  static bool finiteConstant(const ex::ExprPtr& e) {
    ex::RecipeTrace* trace = ex::activeTrace();
    if (!trace) return std::isfinite(e->value);
    return ex::traced::finite({e->value, trace->recipeOf(e.get())}, "a value must be finite");
  }

  // A parameter's value as a matrix of constants.
  // (Under a recipe trace each constant keeps its entry's recipe.)
  static ExprMatrix parameterMatrix(const ParamValue& p) {
    ExprMatrix m(p.rows, p.cols);
    ex::RecipeTrace* trace = p.recipes.empty() ? nullptr : ex::activeTrace();
    for (size_t k = 0; k < p.data.size(); ++k) {
      m.data[k] = ex::constant(p.data[k]);
      if (trace) trace->tag(m.data[k], p.recipes[k]);
    }
    return m;
  }

  // Parses one expression text and expands it into a matrix of scalar expressions
  // (matrix_expression.h): names are locals first, then parameters, then built-ins. A text
  // without locals means the same wherever its instance uses it (its names are the
  // instance's parameters and built-ins), so it is expanded once per instance and text.
  ExprMatrix compileMatrix(Instance& inst, const std::string& text, const std::string& element,
                           const std::string& what, const LocalLookup& local) {
    if (local) return expand(inst, text, element, what, local);
    if (expandedFor_ != &inst) {
      expanded_.clear();
      expandedFor_ = &inst;
    }
    auto known = expanded_.find(text);
    if (known != expanded_.end()) return known->second;
    ExprMatrix m = expand(inst, text, element, what, local);
    expanded_.emplace(text, m);
    return m;
  }
  ExprMatrix expand(Instance& inst, const std::string& text, const std::string& element,
                    const std::string& what, const LocalLookup& local) {
    try {
      ex::ExprPtr parsed = ex::parse(text);
      return ex::expandMatrix(parsed, [&](const ex::Node& s) -> ExprMatrix {
        if (local) {
          ExprMatrix r = local(s);
          if (!r.empty()) return r;
        }
        if (s.name.find('.') == std::string::npos && inst.findParameter(s.name))
          return parameterMatrix(param(inst, s.name, element));
        return {};
      });
    } catch (const ex::ParseError& e) {
      fail(inst, element, what + " \"" + ex::excerpt(text, e.position()) + "\": " + e.what());
    }
  }

  // One expression text that must have a scalar value.
  ex::ExprPtr compileText(Instance& inst, const std::string& text, const std::string& element,
                          const std::string& what, const LocalLookup& local) {
    ExprMatrix m = compileMatrix(inst, text, element, what, local);
    if (!m.isScalar()) {
      // A name alone: how to write its entries; else what the value is.
      const bool name = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
      });
      fail(inst, element,
           what + " \"" + ex::excerpt(text) + "\" is " + ex::shapeText(m) +
               (name ? ": write " + text + "[1] to " + text + "[" + std::to_string(m.size()) + "]"
                     : ", not a scalar (write one entry, as in x[1])"));
    }
    return m.data[0];
  }

  // Turns a property value into a matrix of expressions: a number gives 1 x 1, a string the
  // value of its expression (a vector or matrix parameter's name, "R*skew(r)"), arrays n x 1
  // or r x c of scalar entries.
  ExprMatrix valueToMatrix(Instance& inst, const Value& v, const std::string& element,
                           const std::string& what, const LocalLookup& local) {
    ExprMatrix m;
    // One entry: of a vector (row, no column), of a matrix (row and column, from 0) or the
    // whole value (neither). An expression that folds to a constant must be finite.
    auto scalar = [&](const Value& x, int row = -1, int column = -1) -> ex::ExprPtr {
      auto entry = [&]() -> std::string {
        if (row < 0) return "";
        if (column < 0) return " entry " + std::to_string(row + 1);
        return " row " + std::to_string(row + 1) + ", column " + std::to_string(column + 1);
      };
      if (x.is_number()) return ex::constant(x.get<double>());
      if (!x.is_string())
        fail(inst, element, what + entry() + ": expected a number or an expression");
      const std::string& text = x.get_ref<const std::string&>();
      ex::ExprPtr e = compileText(inst, text, element, what + entry(), local);
      if (ex::isConstant(e) && !finiteConstant(e))
        fail(inst, element,
             what + entry() + " = \"" + ex::excerpt(text) + "\" is not finite (" +
                 finiteText(e->value) + ")");
      return e;
    };
    if (v.is_string()) {
      const std::string& text = v.get_ref<const std::string&>();
      m = compileMatrix(inst, text, element, what, local);
      for (const auto& e : m.data)
        if (ex::isConstant(e) && !finiteConstant(e))
          fail(inst, element,
               what + " = \"" + ex::excerpt(text) + "\" is not finite (" + finiteText(e->value) +
                   ")");
      return m;
    }
    if (!v.is_array()) {
      m.rows = m.cols = 1;
      m.data.push_back(scalar(v));
      return m;
    }
    if (v.empty()) fail(inst, element, what + ": empty array");
    if (v[0].is_array()) {
      m.rows = static_cast<int>(v.size());
      m.cols = static_cast<int>(v[0].size());
      int r = 0;
      for (const auto& row : v) {
        if (!row.is_array() || static_cast<int>(row.size()) != m.cols)
          fail(inst, element,
               what + ": every row of a matrix needs " + std::to_string(m.cols) + " entries");
        int c = 0;
        for (const auto& x : row)
          m.data.push_back(scalar(x, r, c++));
        ++r;
      }
    } else {
      m.rows = static_cast<int>(v.size());
      m.cols = 1;
      int r = 0;
      for (const auto& x : v)
        m.data.push_back(scalar(x, r++));
    }
    return m;
  }

  // -------------------------------------------------------------------------------------
  // Flat nodes: every power element (ports of instances included), in hierarchy order.
  // -------------------------------------------------------------------------------------
  // Room for every instance's power elements and bonds in the flat graph's tables.
  void reserveNodesAndBonds(const Instance& root) {
    size_t nodes = 0, bonds = 0;
    std::vector<const Instance*> pending{&root};
    while (!pending.empty()) {
      const Instance& inst = *pending.back();
      pending.pop_back();
      for (const Element* e : inst.elementOrder)
        nodes += model::isPowerElement(e->kind) ? 1 : 0;
      bonds += inst.bondOrder.size();
      for (const auto& [id, child] : inst.children)
        pending.push_back(child.get());
    }
    result_.graph.elements.reserve(nodes);
    nodeInfo_.reserve(nodes);
    attachments_.reserve(nodes);
    result_.graph.bonds.reserve(bonds);
  }

  // Room for the flat system: two unknowns per bond component, a state per storage entry, an
  // output per signal block (a block with a vector or matrix output grows the table), and as
  // many equations as unknowns (what a model that is not refused as singular has); an
  // element path per element.
  void reserveUnknownsAndEquations(const Instance& root) {
    size_t unknowns = 0;
    for (const auto& b : result_.graph.bonds)
      unknowns += 2 * static_cast<size_t>(b.dim);
    std::vector<const Instance*> pending{&root};
    while (!pending.empty()) {
      const Instance& inst = *pending.back();
      pending.pop_back();
      for (const Element* e : inst.elementOrder) {
        const bool storage = e->kind == ElementKind::C || e->kind == ElementKind::I;
        if (storage && !detail::isRigidStorage(*e)) unknowns += static_cast<size_t>(e->dim);
        if (e->kind == ElementKind::Expression || e->kind == ElementKind::Gain ||
            e->kind == ElementKind::Sum || e->kind == ElementKind::Table ||
            e->kind == ElementKind::Integrator)
          ++unknowns;
      }
      for (const auto& [id, child] : inst.children)
        pending.push_back(child.get());
    }
    result_.system.unknowns.reserve(unknowns);
    result_.system.equations.reserve(unknowns);
    result_.system.elementPaths.reserve(static_cast<size_t>(result_.elementCount));
  }

  void createNodes(Instance& inst) {
    for (const Element* element : inst.elementOrder) {
      const Element& e = *element;
      if (!model::isPowerElement(e.kind)) continue;
      inst.nodeOf[inst.elementIndex(e)] = static_cast<int>(result_.graph.elements.size());
      result_.graph.elements.push_back({inst.prefix() + e.id, e.kind, {}});
      nodeInfo_.push_back({&inst, &e});
      attachments_.emplace_back();
    }
    for (auto& [id, child] : inst.children)
      createNodes(*child);
  }

  // The vector size of a node's port. A TF/GY family modulus given as a matrix (an array of
  // rows, or an expression with a matrix value) sets its ports' sizes; its signal inputs
  // count by their shapes here (valueShape), since they cannot be resolved before every node
  // exists.
  int portDim(Instance& inst, const Element& e, std::string_view port) {
    if (e.kind == ElementKind::TF || e.kind == ElementKind::MTF || e.kind == ElementKind::GY ||
        e.kind == ElementKind::MGY) {
      const char* key = (e.kind == ElementKind::TF || e.kind == ElementKind::MTF) ? "m" : "r";
      auto it = e.properties.find(key);
      if (it != e.properties.end()) {
        int rows = 1, cols = 1;
        const Value& v = it->second;
        if (v.is_array() && !v.empty() && v[0].is_array()) {
          rows = static_cast<int>(v.size());
          cols = static_cast<int>(v[0].size());
        } else if (v.is_array()) {
          rows = static_cast<int>(v.size());
        } else if (v.is_string()) {
          const SignalShape shape = valueShape(inst, e, key);
          rows = shape.rows;
          cols = shape.cols;
        }
        if (rows != 1 || cols != 1) return port == "p1" ? cols : rows;
      }
    }
    return e.dim;
  }

  // Text naming bond number n of a component, for messages (built only on failure).
  static std::string bondText(int n, const model::Bond& b) {
    return "bond #" + std::to_string(n) + " (" + b.from.text() + " -> " + b.to.text() + ")";
  }

  // Resolves one end of bond number `n` to (node, port); the port is a view of a static name.
  std::pair<int, std::string_view> bondEnd(Instance& inst, const Endpoint& ep, int n,
                                           const model::Bond& b) {
    struct LazyText {
      int n;
      const model::Bond& b;
      std::string operator+(const std::string& rest) const { return bondText(n, b) + rest; }
    } what{n, b};
    const Element* e = inst.find(ep.element);
    if (!e) fail(inst, "", what + ": no element \"" + ep.element + "\"");
    if (e->kind == ElementKind::Component) {
      Instance& child = *inst.children.at(e->id);
      const Element* port = child.find(ep.port);
      if (ep.port.empty() || !port || port->kind != ElementKind::PowerPort)
        fail(inst, e->id, what + ": component has no power port \"" + ep.port + "\"");
      return {child.node(*port), "outer"};
    }
    if (!model::isPowerElement(e->kind))
      fail(inst, e->id, what + ": a " + model::kindName(e->kind) + " block has no power port");
    int node = inst.node(*e);
    if (model::isJunction(e->kind)) {
      if (!ep.port.empty()) fail(inst, e->id, what + ": junction ports have no names");
      return {node, ""};
    }
    if (e->kind == ElementKind::PowerPort) {
      if (!ep.port.empty()) fail(inst, e->id, what + ": a port has no named ports");
      return {node, "inner"};
    }
    const auto& names = model::powerPortNames(e->kind);
    const std::string& port = ep.port.empty() && names.size() == 1 ? names[0] : ep.port;
    const auto named = std::find(names.begin(), names.end(), port);
    if (named == names.end()) {
      std::string list;
      for (const auto& name : names)
        list += (list.empty() ? "" : ", ") + name;
      fail(inst, e->id,
           what + ": " + model::kindName(e->kind) + " has ports " + list +
               (ep.port.empty() ? "; name one" : ", not \"" + ep.port + "\""));
    }
    return {node, *named};
  }

  void connectBonds(Instance& inst) {
    for (int index : inst.bondOrder) {
      const model::Bond& b = inst.component->bonds[static_cast<size_t>(index)];
      const int n = index + 1;  // as messages number the bonds: in file order, from 1
      auto [fromNode, fromPort] = bondEnd(inst, b.from, n, b);
      auto [toNode, toPort] = bondEnd(inst, b.to, n, b);
      if (fromNode == toNode)
        fail(inst, b.from.element, bondText(n, b) + " connects an element to itself");
      int dFrom = portDim(*nodeInfo_[fromNode].instance, *nodeInfo_[fromNode].element, fromPort);
      int dTo = portDim(*nodeInfo_[toNode].instance, *nodeInfo_[toNode].element, toPort);
      if (dFrom != dTo)
        fail(inst, "",
             bondText(n, b) + ": vector sizes differ (" + result_.graph.elements[fromNode].path +
                 " has " + std::to_string(dFrom) + ", " + result_.graph.elements[toNode].path +
                 " has " + std::to_string(dTo) + ")");
      int bond = static_cast<int>(result_.graph.bonds.size());
      FlatBond fb;
      fb.from = fromNode;
      fb.to = toNode;
      fb.dim = dFrom;
      fb.owner = inst.path;
      fb.documentBond = n - 1;
      result_.graph.bonds.push_back(fb);
      attachments_[fromNode].push_back({bond, -1, fromPort});
      attachments_[toNode].push_back({bond, +1, toPort});
    }
    for (auto& [id, child] : inst.children)
      connectBonds(*child);
  }

  // Each port carries exactly one bond; junctions at least one.
  void checkAttachments() {
    for (size_t i = 0; i < attachments_.size(); ++i) {
      Instance& inst = *nodeInfo_[i].instance;
      const Element& e = *nodeInfo_[i].element;
      auto& att = attachments_[i];
      auto count = [&](const std::string& port) {
        int c = 0;
        for (const auto& a : att)
          c += a.port == port;
        return c;
      };
      std::vector<std::string> ports;
      if (model::isJunction(e.kind)) {
        if (att.empty()) fail(inst, e.id, "the junction has no bonds");
        result_.graph.elements[i].bonds.reserve(att.size());
        for (const auto& a : att)
          result_.graph.elements[i].bonds.push_back(a.bond);
        continue;
      }
      if (e.kind == ElementKind::PowerPort) {
        ports = {"inner"};
        if (inst.parent) ports.push_back("outer");
        if (!inst.parent && count("outer") == 0 && count("inner") == 1) {
          fail(inst, e.id,
               "the model's own power port is not connected to anything outside; "
               "open a model that uses this component instead");
        }
      } else {
        ports = model::powerPortNames(e.kind);
      }
      for (const auto& p : ports) {
        int c = count(p);
        std::string label = e.kind == ElementKind::PowerPort
                                ? (p == "inner" ? "inside the component"
                                                : "outside, on '" + inst.path + "." + e.id + "'")
                                : "port " + p;
        if (c == 0) fail(inst, e.id, label + " is not connected (dangling port)");
        if (c > 1)
          fail(inst, e.id, label + " has " + std::to_string(c) + " bonds; a port takes one");
      }
      for (const auto& p : ports)
        for (const auto& a : att)
          if (a.port == p) result_.graph.elements[i].bonds.push_back(a.bond);
    }
  }

  // -------------------------------------------------------------------------------------
  // Unknowns
  // -------------------------------------------------------------------------------------
  // An output's name for entry k of dim (as unknowns are named: "x[1]" .. "x[dim]").
  static std::string indexed(const std::string& name, int k, int dim) {
    return dim == 1 ? name : name + "[" + std::to_string(k + 1) + "]";
  }

  // The entry of a vector variable an unknown is: k + 1 (1-based), 0 for a scalar.
  static std::uint32_t component(int k, int dim) {
    return dim == 1 ? 0 : static_cast<std::uint32_t>(k + 1);
  }

  // A leaf of an unknown or its derivative, made for the tree that uses it: each residual
  // is imported into the arena (which holds one node per leaf) as soon as it is made, so
  // its leaves go with it instead of 140 000 of them staying alive for the whole flattening.
  static ex::ExprPtr var(int i) { return ex::variable(i); }
  static ex::ExprPtr der(int i) { return ex::derivative(i); }

  // An unknown named "element.variable" (entry `comp` of a vector), in the flat system.
  // (`startRecipe`: the start's recipe under a recipe trace, -1 for none.)
  int addUnknown(const std::string& element, const char* variable, std::uint32_t comp,
                 UnknownRole role, double start = 0.0, bool fixed = false,
                 std::int32_t startRecipe = -1) {
    Unknown u = result_.system.names->unknown(element, variable, comp);
    u.role = role;
    u.start = start;
    u.startRecipe = startRecipe;
    u.fixedStart = fixed;
    result_.system.unknowns.push_back(u);
    return static_cast<int>(result_.system.unknowns.size()) - 1;
  }

  // Bond variables are named after the most telling end: an element, then a port,
  // then a junction pair.
  void createBondUnknowns() {
    auto rank = [&](int node) {
      ElementKind k = result_.graph.elements[node].kind;
      if (model::isJunction(k)) return 2;
      if (k == ElementKind::PowerPort) return 1;
      return 0;
    };
    for (size_t b = 0; b < result_.graph.bonds.size(); ++b) {
      FlatBond& fb = result_.graph.bonds[b];
      int node = rank(fb.from) <= rank(fb.to) ? fb.from : fb.to;
      std::string base = result_.graph.elements[node].path;
      const char* effort = "e";
      const char* flow = "f";
      ElementKind k = result_.graph.elements[node].kind;
      if (k == ElementKind::TF || k == ElementKind::MTF || k == ElementKind::GY ||
          k == ElementKind::MGY) {
        const bool first = result_.graph.elements[node].bonds.at(0) == static_cast<int>(b);
        effort = first ? "e1" : "e2";
        flow = first ? "f1" : "f2";
      }
      if (rank(node) == 2) {
        const std::string& a = result_.graph.elements[fb.from].path;
        const std::string& c = result_.graph.elements[fb.to].path;
        size_t dot = c.rfind('.');
        base = a + "-" + (dot == std::string::npos ? c : c.substr(dot + 1));
      }
      for (int kk = 0; kk < fb.dim; ++kk) {
        int e = addUnknown(base, effort, component(kk, fb.dim), UnknownRole::Effort);
        int f = addUnknown(base, flow, component(kk, fb.dim), UnknownRole::Flow);
        result_.system.unknowns[static_cast<size_t>(e)].betweenJunctions = rank(node) == 2;
        result_.system.unknowns[static_cast<size_t>(f)].betweenJunctions = rank(node) == 2;
        if (kk == 0) {
          fb.effort = e;
          fb.flow = f;
        }
      }
    }
  }

  // Block outputs and storage states.
  void createBlockUnknowns(Instance& inst) {
    for (const Element* element : inst.elementOrder) {
      const Element& e = *element;
      std::string path = inst.prefix() + e.id;
      switch (e.kind) {
        case ElementKind::Expression:
        case ElementKind::Gain:
        case ElementKind::Sum:
        case ElementKind::Table:
          inst.outputOf[inst.elementIndex(e)] = addBlockOutputs(inst, e, UnknownRole::Signal);
          break;
        case ElementKind::Ipc:
          inst.ipcOf[e.id] = createIpcBlock(inst, e, path);
          break;
        case ElementKind::Integrator:
          inst.outputOf[inst.elementIndex(e)] = addBlockOutputs(inst, e, UnknownRole::State);
          break;
        case ElementKind::C:
        case ElementKind::I: {
          if (detail::isRigidStorage(e)) break;  // a position-level constraint: no state
          const char* state = e.kind == ElementKind::C ? "q" : "p";
          const char* key0 = e.kind == ElementKind::C ? "q0" : "p0";
          std::vector<double> start(static_cast<size_t>(e.dim), 0.0);
          std::vector<std::int32_t> recipes(static_cast<size_t>(e.dim), -1);
          if (e.has(key0)) {
            ParamValue v = evaluateValue(inst, e.properties.at(key0), e.id, key0, true);
            if (v.isScalar()) {
              std::fill(start.begin(), start.end(), v.data[0]);
              if (!v.recipes.empty()) std::fill(recipes.begin(), recipes.end(), v.recipes[0]);
            } else if (static_cast<int>(v.data.size()) == e.dim && v.cols == 1) {
              start = v.data;
              if (!v.recipes.empty()) recipes.assign(v.recipes.begin(), v.recipes.end());
            } else {
              fail(inst, e.id, std::string(key0) + " needs " + std::to_string(e.dim) + " values");
            }
          }
          int first = -1;
          for (int k = 0; k < e.dim; ++k) {
            int u =
                addUnknown(path, state, component(k, e.dim), UnknownRole::State,
                           start[static_cast<size_t>(k)], true, recipes[static_cast<size_t>(k)]);
            result_.system.unknowns[static_cast<size_t>(u)].storage = true;
            if (k == 0) first = u;
          }
          inst.outputOf[inst.elementIndex(e)] = first;
          break;
        }
        default:
          break;
      }
    }
    for (auto& [id, child] : inst.children)
      createBlockUnknowns(*child);
  }

  // The unknowns of a block's output, one per entry of its shape ("b.out", or "b.out[1]" ..
  // row by row), with an integrator's start values x0 (a scalar fills every entry); returns
  // the first.
  int addBlockOutputs(Instance& inst, const Element& e, UnknownRole role) {
    const std::string path = inst.prefix() + e.id;
    const SignalShape shape = blockShape(inst, e);
    std::vector<double> start(static_cast<size_t>(shape.size()), 0.0);
    std::vector<std::int32_t> recipes(static_cast<size_t>(shape.size()), -1);
    const bool state = role == UnknownRole::State;
    if (state && e.has("x0")) {
      ParamValue v = evaluateValue(inst, e.properties.at("x0"), e.id, "x0", true);
      if (v.isScalar()) {
        std::fill(start.begin(), start.end(), v.data[0]);
        if (!v.recipes.empty()) std::fill(recipes.begin(), recipes.end(), v.recipes[0]);
      } else if (v.rows == shape.rows && v.cols == shape.cols) {
        start = v.data;
        if (!v.recipes.empty()) recipes.assign(v.recipes.begin(), v.recipes.end());
      } else
        fail(inst, e.id,
             "x0 is " + ex::shapeText(v.rows, v.cols) + " but the output is " +
                 ex::shapeText(shape.rows, shape.cols));
    }
    int first = -1;
    for (int k = 0; k < shape.size(); ++k) {
      int u = addUnknown(path, "out", component(k, shape.size()), role,
                         start[static_cast<size_t>(k)], state, recipes[static_cast<size_t>(k)]);
      if (k == 0) first = u;
    }
    return first;
  }

  // An IPC block's names and script; its inputs are filled in with the block equations.
  int createIpcBlock(Instance& inst, const Element& e, const std::string& path) {
    IpcBlock block;
    block.path = path;
    block.inputNames = e.inputs;
    if (block.inputNames.empty())
      fail(inst, e.id, "an ipc block needs \"inputs\" (the values it sends)");
    const Value* returns = e.has("returns") ? &e.properties.at("returns") : nullptr;
    if (!returns || !returns->is_array() || returns->empty())
      fail(inst, e.id, "an ipc block needs \"returns\": the names of the values that come back");
    for (const auto& r : *returns) {
      std::string name = r.is_string() ? r.get<std::string>() : "";
      if (!model::isIdentifier(name)) fail(inst, e.id, "\"returns\" must be an array of names");
      if (std::find(block.returnNames.begin(), block.returnNames.end(), name) !=
          block.returnNames.end())
        fail(inst, e.id, "\"returns\" names \"" + name + "\" twice");
      block.returnNames.push_back(name);
    }
    if (e.has("script")) {
      const Value& s = e.properties.at("script");
      if (!s.is_string() || s.get<std::string>().empty())
        fail(inst, e.id, "\"script\" must be the path of the peer's script");
      block.script = std::filesystem::absolute(std::filesystem::path(inst.file).parent_path() /
                                               s.get<std::string>())
                         .lexically_normal()
                         .string();
    }
    block.firstSlot = result_.externalCount;
    result_.externalCount += static_cast<int>(block.returnNames.size());
    result_.ipcBlocks.push_back(std::move(block));
    return static_cast<int>(result_.ipcBlocks.size()) - 1;
  }

  double scalarParameterValue(Instance& inst, const Element& e, const char* key, double fallback) {
    if (!e.has(key)) return fallback;
    ParamValue v = evaluateValue(inst, e.properties.at(key), e.id, key);
    if (!v.isScalar()) fail(inst, e.id, std::string(key) + " must be a scalar");
    return v.data[0];
  }

  // -------------------------------------------------------------------------------------
  // Names: signal sources, sensed variables, output references.
  // -------------------------------------------------------------------------------------

  // Splits "p[2]" into ("p", 2).
  static std::pair<std::string, int> splitIndex(const std::string& s) {
    size_t open = s.find('[');
    if (open == std::string::npos || s.back() != ']') return {s, 0};
    try {
      return {s.substr(0, open), std::stoi(s.substr(open + 1, s.size() - open - 2))};
    } catch (...) {
      return {s, -1};
    }
  }

  // The element a dotted name starts with, and the rest of the name after it: the first
  // segment, or the first two for the port of a bundle's member ("frame.R", see
  // bundle_lowering.h).
  static const Element* leadingElement(const Instance& inst, const std::string& name,
                                       std::string& rest) {
    const size_t dot = name.find('.');
    if (const Element* e = inst.find(name.substr(0, dot))) {
      rest = dot == std::string::npos ? "" : name.substr(dot + 1);
      return e;
    }
    if (dot == std::string::npos) return nullptr;
    const size_t second = name.find('.', dot + 1);
    rest = second == std::string::npos ? "" : name.substr(second + 1);
    return inst.find(name.substr(0, second));
  }

  // The signal value of `name[index]` seen from `inst`: the whole value for index 0 (a
  // scalar, or a vector or matrix: a vector bond's variable, a block with a shape), else one
  // entry (1-based, row-major); `name` may be dotted ("cell1.spring.q"). Returns an empty
  // matrix when nothing of that name exists; throws (through `error`) when it exists but is
  // used wrongly.
  ExprMatrix reference(Instance& inst, const std::string& name, int index,
                       const std::function<void(const std::string&)>& error, int depth = 0) {
    if (depth > 256) error("signal connections form a loop through component ports");
    std::string rest;
    const Element* e = leadingElement(inst, name, rest);
    if (!e) return {};
    std::string path = inst.prefix() + e->id;

    // Entry `index` of `value`, named `what` in messages (the whole value for index 0).
    auto pick = [&](ExprMatrix value, const std::string& what) -> ExprMatrix {
      if (index == 0 || (index == 1 && value.isScalar())) return value;
      if (index < 1 || index > value.size())
        error(what + " is " + ex::shapeText(value) + ": write " + what + "[1] to " + what + "[" +
              std::to_string(value.size()) + "]");
      return ExprMatrix::scalar(value.data[static_cast<size_t>(index - 1)]);
    };
    // `count` unknowns from `first`, `stride` apart, as an n-vector.
    auto unknowns = [&](int first, int count, int stride) {
      ExprMatrix m(count, 1);
      for (int k = 0; k < count; ++k)
        m.data[static_cast<size_t>(k)] = var(first + stride * k);
      return m;
    };

    // Component instance: an output port or anything inside.
    if (e->kind == ElementKind::Component) {
      Instance& child = *inst.children.at(e->id);
      if (rest.empty()) error("\"" + path + "\" is a component; name something inside it");
      const Element* port = child.find(rest);
      if (port && port->kind == ElementKind::SignalOutput)
        return pick(signalInto(child, port->id, "", depth + 1), path + "." + rest);
      if (!port) refuseBundle(child, rest, path + "." + rest, error);
      return reference(child, rest, index, error, depth + 1);
    }

    // IPC blocks: the values that come back.
    if (e->kind == ElementKind::Ipc) {
      const IpcBlock& block = result_.ipcBlocks[static_cast<size_t>(inst.ipcOf.at(e->id))];
      auto it = std::find(block.returnNames.begin(), block.returnNames.end(), rest);
      if (it == block.returnNames.end()) {
        std::string list;
        for (const auto& r : block.returnNames)
          list += (list.empty() ? "" : ", ") + r;
        error("ipc block \"" + path + "\" returns " + list +
              (rest.empty() ? "; name one" : ", not \"" + rest + "\""));
      }
      int slot = block.firstSlot + static_cast<int>(it - block.returnNames.begin());
      return pick(ExprMatrix::scalar(ex::external(slot, path + "." + rest)), path + "." + rest);
    }

    // Signal blocks: their output.
    if (model::isSignalBlock(e->kind)) {
      if (!rest.empty() && rest != "out")
        error("block \"" + path + "\" has only the output \"out\"");
      if (e->kind == ElementKind::SignalInput) {
        if (!inst.parent) error("input \"" + path + "\" of the model has no source outside it");
        return pick(signalInto(*inst.parent, inst.element->id, e->id, depth + 1), path);
      }
      if (e->kind == ElementKind::SignalOutput)
        return pick(signalInto(inst, e->id, "", depth + 1), path);
      return pick(blockOutput(inst, *e), path);
    }

    // Power elements: states and port variables.
    int node = inst.node(*e);
    const FlatElement& fe = result_.graph.elements[static_cast<size_t>(node)];
    if ((e->kind == ElementKind::C && rest == "q") || (e->kind == ElementKind::I && rest == "p"))
      return pick(unknowns(inst.output(*e), e->dim, 1), path + "." + rest);
    int bond = -1;
    std::string var = rest;
    if (model::isJunction(e->kind) || e->kind == ElementKind::PowerPort) {
      bond = fe.bonds.at(0);
    } else if (rest.size() == 2 && (rest[1] == '1' || rest[1] == '2') &&
               model::powerPortNames(e->kind).size() == 2) {
      bond = fe.bonds.at(rest[1] == '1' ? 0 : 1);
      var = rest.substr(0, 1);
    } else if (model::powerPortNames(e->kind).size() == 1) {
      bond = fe.bonds.at(0);
    }
    if (bond < 0 || (var != "e" && var != "f")) {
      std::string options = e->kind == ElementKind::C                    ? "q, e, f"
                            : e->kind == ElementKind::I                  ? "p, e, f"
                            : model::powerPortNames(e->kind).size() == 2 ? "e1, f1, e2, f2"
                                                                         : "e, f";
      error("\"" + path + "\" has no variable \"" + rest + "\" (it has " + options + ")");
    }
    const FlatBond& fb = result_.graph.bonds[static_cast<size_t>(bond)];
    return pick(unknowns(var == "e" ? fb.effort : fb.flow, fb.dim, 2), path + "." + rest);
  }

  // A name that is a bundle of `inst` as declared (lowered, it is one port per member) has no
  // value of its own: refused through `error`, listing its members and how to name one.
  static void refuseBundle(const Instance& inst, const std::string& id, const std::string& path,
                           const std::function<void(const std::string&)>& error) {
    const Element* bundle = inst.declared->findElement(id);
    if (!bundle || bundle->kind != ElementKind::Bundle) return;
    std::string members, signal, bond;
    for (const model::BundleMember& m : model::bundleMembers(*bundle)) {
      members += (members.empty() ? "" : ", ") + m.name + " " + model::memberText(m);
      if (!m.isBond && signal.empty()) signal = path + "." + m.name;
      if (m.isBond && bond.empty()) bond = path + "." + m.name + ".f";
    }
    std::string example = signal.empty() ? bond : bond.empty() ? signal : signal + ", " + bond;
    error("\"" + path + "\" is a bundle (" + members +
          "), not a value: name a signal member or a bond member's effort or flow (" + example +
          ")");
  }

  // The signal link into input `port` of element `element` in `inst` (port empty: the
  // element's only input), or nullptr when none is; two are an error.
  const model::SignalLink* linkInto(Instance& inst, const std::string& element,
                                    const std::string& port) {
    const model::SignalLink* found = nullptr;
    auto links = inst.linksInto.find(element);
    if (links == inst.linksInto.end()) return nullptr;
    for (const model::SignalLink* link : links->second) {
      bool match = link->to.element == element &&
                   (link->to.port == port || (port.empty() && link->to.port == "in") ||
                    (port == "in" && link->to.port.empty()));
      if (!match) continue;
      if (found)
        fail(inst, element,
             "input \"" + (port.empty() ? std::string("in") : port) +
                 "\" has more than one signal connected");
      found = link;
    }
    return found;
  }

  // The source connected to input `port` of element `element` in `inst` (port empty: the
  // element's only input).
  ExprMatrix signalInto(Instance& inst, const std::string& element, const std::string& port,
                        int depth) {
    const model::SignalLink* found = linkInto(inst, element, port);
    if (!found) {
      std::string what = port.empty() ? "the input" : "input \"" + port + "\"";
      fail(inst, element, what + " is not connected");
    }
    auto [name, idx] = splitIndex(found->from.port);
    std::string full =
        found->from.port.empty() ? found->from.element : found->from.element + "." + name;
    ExprMatrix r = reference(
        inst, full, idx,
        [&](const std::string& m) {
          fail(inst, element, "signal from \"" + found->from.text() + "\": " + m);
        },
        depth);
    if (r.empty())
      fail(inst, element, "signal from \"" + found->from.text() + "\": no such element");
    return r;
  }

  // -------------------------------------------------------------------------------------
  // Signal shapes: a block's output is a scalar, a vector or a matrix. A block declares it
  // ("shape") or has the shape of what it computes, found here from the declared shapes
  // and the sizes of bonds before any equation is written.
  // -------------------------------------------------------------------------------------
  // The block's "shape": a size n (an n-vector) or [rows, columns]; none when not declared.
  std::optional<SignalShape> declaredShape(Instance& inst, const Element& e) {
    auto it = e.properties.find("shape");
    if (it == e.properties.end()) return std::nullopt;
    const Value& v = it->second;
    auto size = [&](const Value& x) {
      const bool whole = x.is_number() && x.get<double>() >= 1 && x.get<double>() <= 100000 &&
                         x.get<double>() == std::floor(x.get<double>());
      if (!whole)
        fail(inst, e.id, "\"shape\" must be a size n or [rows, columns], of positive integers");
      return static_cast<int>(x.get<double>());
    };
    if (v.is_number()) return SignalShape{size(v), 1};
    if (v.is_array() && (v.size() == 1 || v.size() == 2))
      return SignalShape{size(v[0]), v.size() == 2 ? size(v[1]) : 1};
    fail(inst, e.id, "\"shape\" must be a size n or [rows, columns], of positive integers");
  }

  // The shape of a block's output: declared, or found from its expression or inputs. A
  // block met again while its own shape is being found (a signal loop) counts as a scalar
  // there; its law then checks that this was right.
  SignalShape blockShape(Instance& inst, const Element& e) {
    if (auto it = inst.shapes.find(e.id); it != inst.shapes.end()) return it->second;
    if (auto declared = declaredShape(inst, e)) return inst.shapes[e.id] = *declared;
    if (!inst.shaping.insert(e.id).second) return {};
    SignalShape shape;
    switch (e.kind) {
      case ElementKind::Expression:
        if (e.has("expr")) shape = valueShape(inst, e, "expr");
        break;
      case ElementKind::Gain: {
        const SignalShape k = e.has("k") ? valueShape(inst, e, "k") : SignalShape{};
        const SignalShape in = inputShape(inst, e, "");
        if (k.size() != 1 && in.size() != 1 && k.cols != in.rows)
          fail(inst, e.id,
               "the gain is " + ex::shapeText(k.rows, k.cols) + " and the input " +
                   ex::shapeText(in.rows, in.cols) + ": the sizes do not fit k * in");
        shape = k.size() == 1 ? in : in.size() == 1 ? k : SignalShape{k.rows, in.cols};
        break;
      }
      case ElementKind::Sum:
        shape = inputShape(inst, e, e.inputs.empty() ? "in1" : e.inputs[0]);
        break;
      case ElementKind::Integrator:
        if (e.has("x0")) shape = valueShape(inst, e, "x0");
        break;
      case ElementKind::SignalOutput:
        shape = inputShape(inst, e, "");
        break;
      default:
        break;
    }
    inst.shaping.erase(e.id);
    return inst.shapes[e.id] = shape;
  }

  // The shape of property `key` of `e`, its signal inputs standing for values of their shapes.
  SignalShape valueShape(Instance& inst, const Element& e, const std::string& key) {
    LocalLookup placeholders = [&](const ex::Node& s) -> ExprMatrix {
      if (std::find(e.inputs.begin(), e.inputs.end(), s.name) == e.inputs.end()) return {};
      const SignalShape in = inputShape(inst, e, s.name);
      ExprMatrix m(in.rows, in.cols);
      for (auto& x : m.data)
        x = ex::symbol(s.name);
      return m;
    };
    ExprMatrix m = valueToMatrix(inst, e.properties.at(key), e.id, key, placeholders);
    return {m.rows, m.cols};
  }

  // The shape of what is connected to input `port` of `e` (a scalar when nothing is).
  SignalShape inputShape(Instance& inst, const Element& e, const std::string& port) {
    const model::SignalLink* link = linkInto(inst, e.id, port);
    if (!link) return {};
    auto [name, idx] = splitIndex(link->from.port);
    if (idx != 0) return {};
    return sourceShape(
        inst, link->from.port.empty() ? link->from.element : link->from.element + "." + name);
  }

  // The shape of the signal source `name` seen from `inst` (as reference() resolves it; a
  // name that does not resolve counts as a scalar: reference() reports it).
  SignalShape sourceShape(Instance& inst, const std::string& name) {
    struct Depth {
      int& depth;
      explicit Depth(int& d) : depth(++d) {}
      ~Depth() { --depth; }
    } guard(shapeDepth_);
    if (shapeDepth_ > 256) fail(inst, "", "signal connections form a loop through component ports");
    std::string rest;
    const Element* e = leadingElement(inst, name, rest);
    if (!e) return {};
    if (e->kind == ElementKind::Component) {
      Instance& child = *inst.children.at(e->id);
      const Element* port = child.find(rest);
      if (port && port->kind == ElementKind::SignalOutput) return blockShape(child, *port);
      return rest.empty() ? SignalShape{} : sourceShape(child, rest);
    }
    if (e->kind == ElementKind::Ipc) return {};
    if (model::isSignalBlock(e->kind)) return blockShape(inst, *e);
    if (model::powerPortNames(e->kind).size() == 2 && rest.size() == 2)
      return {portDim(inst, *e, rest[1] == '2' ? "p2" : "p1"), 1};
    return {e->dim, 1};
  }

  // A block's output unknowns as a matrix of its shape.
  ExprMatrix blockOutput(Instance& inst, const Element& e) {
    const SignalShape shape = blockShape(inst, e);
    ExprMatrix m(shape.rows, shape.cols);
    const int first = inst.output(e);
    for (int k = 0; k < shape.size(); ++k)
      m.data[static_cast<size_t>(k)] = var(first + k);
    return m;
  }

  // Every signal link ends at a real input and starts at a real source, of the shape the
  // input declares.
  void checkSignalLinks(Instance& inst) {
    for (const auto& link : inst.component->signals) {
      std::string what = "signal " + link.from.text() + " -> " + link.to.text();
      const Element* to = inst.find(link.to.element);
      if (!to) fail(inst, "", what + ": no element \"" + link.to.element + "\"");
      bool ok = false;
      const std::string& port = link.to.port;
      const Element* declaring = nullptr;  ///< the port block whose "shape" the link must have
      Instance* declaringInstance = &inst;
      switch (to->kind) {
        case ElementKind::Component: {
          Instance& child = *inst.children.at(to->id);
          const Element* in = child.find(port);
          ok = in && in->kind == ElementKind::SignalInput;
          declaring = in;
          declaringInstance = &child;
          break;
        }
        case ElementKind::SignalOutput:
          ok = port.empty() || port == "in";
          declaring = to;
          break;
        case ElementKind::Gain:
        case ElementKind::Integrator:
        case ElementKind::Table:
          ok = port.empty() || port == "in";
          break;
        case ElementKind::Sum: {
          std::string signs = to->has("signs") && to->properties.at("signs").is_string()
                                  ? to->properties.at("signs").get<std::string>()
                                  : "";
          ok = std::find(to->inputs.begin(), to->inputs.end(), port) != to->inputs.end();
          for (size_t i = 0; i < signs.size() && to->inputs.empty(); ++i)
            ok |= port == "in" + std::to_string(i + 1);
          break;
        }
        default:
          ok = std::find(to->inputs.begin(), to->inputs.end(), port) != to->inputs.end();
      }
      if (!ok)
        fail(inst, to->id,
             what + ": \"" + (port.empty() ? to->id : port) + "\" is not an input of " +
                 model::kindName(to->kind) + " '" + to->id + "'");
      auto [name, idx] = splitIndex(link.from.port);
      std::string full =
          link.from.port.empty() ? link.from.element : link.from.element + "." + name;
      ExprMatrix r = reference(inst, full, idx,
                               [&](const std::string& m) { fail(inst, to->id, what + ": " + m); });
      if (r.empty()) fail(inst, to->id, what + ": no element \"" + link.from.element + "\"");
      if (declaring) {
        const std::optional<SignalShape> shape = declaredShape(*declaringInstance, *declaring);
        const SignalShape want = shape ? *shape : SignalShape{};
        if ((shape || declaring->kind == ElementKind::SignalInput) &&
            (r.rows != want.rows || r.cols != want.cols))
          fail(inst, to->id,
               what + ": " + link.to.text() + " takes " + ex::shapeText(want.rows, want.cols) +
                   ", " + link.from.text() + " gives " + ex::shapeText(r));
      }
    }
    for (auto& [id, child] : inst.children)
      checkSignalLinks(*child);
  }

  // A lookup for an element's expressions: its own variables ("q" of a C), then its named
  // signal inputs.
  LocalLookup elementLookup(Instance& inst, const Element& e,
                            const std::map<std::string, std::vector<ex::ExprPtr>>& locals) {
    return [this, &inst, &e, locals](const ex::Node& s) -> ExprMatrix {
      auto it = locals.find(s.name);
      if (it != locals.end()) {
        ExprMatrix m(static_cast<int>(it->second.size()), 1);
        m.data.assign(it->second.begin(), it->second.end());
        return m;
      }
      if (std::find(e.inputs.begin(), e.inputs.end(), s.name) != e.inputs.end())
        return signalInto(inst, e.id, s.name, 0);
      return {};
    };
  }

  // -------------------------------------------------------------------------------------
  // Equations: each element's law (element_laws.h) through a context over this flattening,
  // written straight into the model's arena.
  // -------------------------------------------------------------------------------------
  class LawContext : public detail::ElementLawContext {
   public:
    LawContext(Flattener& f, Instance& inst, const Element& e, const std::string& path)
        : f_(f), inst_(inst), e_(e), path_(path), g_(*f.result_.system.graph) {
      if (model::isPowerElement(e.kind)) node_ = inst.node(e);
    }
    const Element& element() const override { return e_; }
    ex::Graph& graph() override { return g_; }
    int bondCount() const override { return static_cast<int>(bonds().size()); }
    int bondDim(int port) const override { return bond(port).dim; }
    ex::NodeId effort(int port, int k) override { return g_.variable(bond(port).effort + 2 * k); }
    ex::NodeId flow(int port, int k) override { return g_.variable(bond(port).flow + 2 * k); }
    double powerSign(int port) const override { return bond(port).to == node_ ? 1.0 : -1.0; }
    ex::NodeId own(int k) override { return g_.variable(inst_.output(e_) + k); }
    ex::NodeId ownRate(int k) override { return g_.derivative(inst_.output(e_) + k); }
    // A property's expressions see the locals as trees (the laws' nodes written out: leaves
    // and signed leaves), and come back into the arena.
    detail::NodeMatrix matrix(const std::string& key, const detail::LocalValues& locals,
                              bool withInputs) override {
      LocalLookup lookup;
      if (withInputs) {
        std::map<std::string, std::vector<ex::ExprPtr>> trees;
        ex::TreeExporter exporter(g_);
        for (const auto& [name, nodes] : locals)
          for (ex::NodeId n : nodes)
            trees[name].push_back(exporter.tree(n));
        lookup = f_.elementLookup(inst_, e_, trees);
      }
      return nodes(f_.valueToMatrix(inst_, e_.properties.at(key), e_.id, key, lookup));
    }
    detail::NodeMatrix input(const std::string& name) override {
      return nodes(f_.signalInto(inst_, e_.id, name, 0));
    }
    detail::NodeMatrix signalOutput(bool rates) override {
      const SignalShape shape = f_.blockShape(inst_, e_);
      detail::NodeMatrix out(shape.rows, shape.cols);
      const int first = inst_.output(e_);
      for (int k = 0; k < shape.size(); ++k)
        out.data[static_cast<size_t>(k)] =
            rates ? g_.derivative(first + k) : g_.variable(first + k);
      return out;
    }
    bool hasInputConnected() const override { return inst_.linksInto.count(e_.id) != 0; }
    int table() override { return f_.loadTable(inst_, e_); }
    void equation(ex::NodeId residual, const char* what) override {
      f_.result_.system.addEquation(residual, path_, what);
    }
    [[noreturn]] void fail(const std::string& message) override { f_.fail(inst_, e_.id, message); }

   private:
    const std::vector<int>& bonds() const {
      return f_.result_.graph.elements[static_cast<size_t>(node_)].bonds;
    }
    const FlatBond& bond(int port) const {
      return f_.result_.graph.bonds[static_cast<size_t>(bonds()[static_cast<size_t>(port)])];
    }
    // A matrix of expression trees in the arena, entry by entry.
    detail::NodeMatrix nodes(const ExprMatrix& m) {
      detail::NodeMatrix out(m.rows, m.cols);
      for (size_t k = 0; k < m.data.size(); ++k)
        out.data[k] = f_.importer_.node(m.data[k]);
      return out;
    }
    Flattener& f_;
    Instance& inst_;
    const Element& e_;
    const std::string& path_;
    ex::Graph& g_;
    int node_ = -1;  ///< the flat node of a power element
  };

  void generateEquations(Instance& inst) {
    for (const Element* element : inst.elementOrder) {
      const Element& e = *element;
      std::string path = inst.prefix() + e.id;
      if (detail::ElementLaw law = detail::elementLaw(e.kind)) {
        LawContext context(*this, inst, e, path);
        law(context);
      } else if (e.kind == ElementKind::Ipc) {
        // An ipc block's inputs are sent, not solved for: they go to the block, not into
        // equations.
        IpcBlock& block = result_.ipcBlocks[static_cast<size_t>(inst.ipcOf.at(e.id))];
        for (const auto& name : block.inputNames) {
          ExprMatrix value = signalInto(inst, e.id, name, 0);
          if (!value.isScalar())
            fail(inst, e.id,
                 "input \"" + name + "\" is " + ex::shapeText(value) +
                     "; an ipc block sends scalars (connect one entry, as in x[1])");
          block.inputs.push_back(value.data[0]);
        }
      }
    }
    for (auto& [id, child] : inst.children)
      generateEquations(*child);
  }

  // Table data, inline ("data": [[x, y], ...]) or from a two-column CSV file.
  int loadTable(Instance& inst, const Element& e) {
    ex::Table table;
    if (e.has("data")) {
      const Value& d = e.properties.at("data");
      for (const auto& row : d) {
        if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number())
          fail(inst, e.id, "\"data\" must be rows [x, y] of numbers");
        table.x.push_back(row[0].get<double>());
        table.y.push_back(row[1].get<double>());
      }
    } else if (e.has("file") && e.properties.at("file").is_string()) {
      std::string rel = e.properties.at("file").get<std::string>();
      std::string path = (std::filesystem::path(inst.file).parent_path() / rel).string();
      std::string text;
      try {
        text = readFile(path);
      } catch (const InputError& err) {
        fail(inst, e.id, err.what());
      }
      std::istringstream in(text);
      std::string line;
      int lineNo = 0;
      while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        for (char& c : line)
          if (c == ';' || c == '\t') c = ',';
        size_t comma = line.find(',');
        char* end1 = nullptr;
        char* end2 = nullptr;
        double x = std::strtod(line.c_str(), &end1);
        double y = comma == std::string::npos ? 0.0 : std::strtod(line.c_str() + comma + 1, &end2);
        bool ok =
            comma != std::string::npos && end1 != line.c_str() && end2 != line.c_str() + comma + 1;
        if (!ok) {
          if (table.x.empty() && lineNo == 1) continue;  // a header line
          fail(inst, e.id, path + ":" + std::to_string(lineNo) + ": expected two numbers \"x,y\"");
        }
        table.x.push_back(x);
        table.y.push_back(y);
      }
    } else {
      fail(inst, e.id, "needs \"data\" or \"file\"");
    }
    if (table.x.empty()) fail(inst, e.id, "the table is empty");
    for (size_t i = 1; i < table.x.size(); ++i)
      if (!(table.x[i] > table.x[i - 1]))
        fail(inst, e.id,
             "table abscissae must increase strictly (row " + std::to_string(i + 1) + ")");
    for (size_t i = 0; i < table.x.size(); ++i)
      if (!std::isfinite(table.x[i]) || !std::isfinite(table.y[i]))
        fail(inst, e.id, "table value is not finite (row " + std::to_string(i + 1) + ")");
    // Interpolation between the rows: "linear" (the default) or "cubic" (the not-a-knot spline).
    if (e.has("interpolation")) {
      const Value& kind = e.properties.at("interpolation");
      const std::string name = kind.is_string() ? kind.get<std::string>() : kind.dump();
      if (name == "cubic")
        table.makeCubic();
      else if (name != "linear")
        fail(inst, e.id, "\"interpolation\" must be \"linear\" or \"cubic\", not \"" + name + "\"");
    }
    result_.system.tables.push_back(std::move(table));
    return static_cast<int>(result_.system.tables.size()) - 1;
  }

  // -------------------------------------------------------------------------------------
  // Outputs of the top component: expressions over hierarchical variable names.
  // -------------------------------------------------------------------------------------
  void declareOutputs(Instance& inst) {
    LocalLookup lookup = [&](const ex::Node& s) -> ExprMatrix {
      if (inst.findParameter(s.name)) return {};
      return reference(inst, s.name, 0,
                       [&](const std::string& m) { throw ex::ParseError(s.position, m); });
    };
    // An output of a vector or matrix is one column per entry, named as the entries of a
    // vector unknown are: "xC[1]" .. "xC[3]", a matrix's row by row (docs/file-format.md).
    for (const auto& o : inst.component->outputs) {
      const ExprMatrix m = compileMatrix(inst, o.expr, "", "output \"" + o.name + "\"", lookup);
      for (int k = 0; k < m.size(); ++k)
        result_.outputs.push_back({indexed(o.name, k, m.size()), m.data[static_cast<size_t>(k)]});
    }
    // Events: the condition, and each reinitialised state with its new value (docs/file-format.md).
    for (const auto& event : inst.component->events) {
      const std::string what = "event \"" + ex::excerpt(event.when) + "\"";
      FlatEvent flat;
      flat.when = event.when;
      flat.condition = compileText(inst, event.when, "", what, lookup);
      for (const auto& [state, value] : event.reinit) {
        const ex::ExprPtr target = compileText(inst, state, "", what, lookup);
        if (target->op != ex::Op::Variable)
          fail(inst, "", what + ": \"" + ex::excerpt(state) + "\" is not a variable");
        flat.reinit.push_back({target->index, compileText(inst, value, "", what, lookup)});
      }
      result_.events.push_back(std::move(flat));
    }
  }

  struct NodeInfo {
    Instance* instance;
    const Element* element;
  };

  std::string topFile_;
  model::ComponentLibrary& library_;
  FlattenOptions options_;
  std::unique_ptr<Instance> root_;
  std::vector<std::shared_ptr<const Component>> keepAlive_;
  std::vector<NodeInfo> nodeInfo_;
  std::vector<std::vector<Attachment>> attachments_;
  std::set<std::string> usedOverrides_;
  std::unordered_map<const Component*, ParameterIndex> parameterIndexes_;
  /// Declared component -> its lowered copy (nullptr: it has no bundles, see lowered()).
  std::unordered_map<const Component*, std::shared_ptr<const Component>> lowered_;
  static constexpr int kMaxInstances = 100000;
  int instanceCount_ = 0;
  FlatModel result_;
  // The texts without locals expanded in one instance (compileMatrix), and that instance.
  std::unordered_map<std::string, ExprMatrix> expanded_;
  const Instance* expandedFor_ = nullptr;
  // Property and signal expressions into the arena.
  ex::TreeImporter importer_{*result_.system.graph};
  int shapeDepth_ = 0;  ///< sourceShape() calls in progress (a bound on signal loops)
};

}  // namespace

FlatModel flatten(const Component& top, const std::string& file, model::ComponentLibrary& library,
                  const FlattenOptions& options) {
  return Flattener(file, library, options).run(top, nullptr);
}

FlatModel flatten(Component&& top, const std::string& file, model::ComponentLibrary& library,
                  const FlattenOptions& options) {
  return Flattener(file, library, options).run(top, &top);
}

}  // namespace ergon::dae
