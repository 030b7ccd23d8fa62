// The laws of the element kinds (see element_laws.h): junctions and component ports,
// sources, storages, resistors, transformers and gyrators, and the signal blocks.

#include "element_laws.h"

#include "ergon/expr/matrix_expression.h"

namespace ergon::dae::detail {

namespace ex = ergon::expr;
using ex::NodeId;
using model::Element;
using model::ElementKind;

namespace {

// ---------------------------------------------------------------------------------------
// Bond variables and properties as expressions
// ---------------------------------------------------------------------------------------

// `x` times the bond's power sign at `port`: positive when power flows into the element.
// (For an x that is no constant, the product folds to x or -x: made so at once.)
NodeId signedInto(ElementLawContext& c, int port, NodeId x) {
  ex::Graph& g = c.graph();
  const double sign = c.powerSign(port);
  if (g.isConstant(x)) return g.mul(g.constant(sign), x);
  return sign > 0 ? x : g.neg(x);
}
// The flow into the element through `port` (component k).
NodeId flowIn(ElementLawContext& c, int port, int k) {
  return signedInto(c, port, c.flow(port, k));
}

// The values of property `key` for a vector of `dim`: one expression each (a scalar is
// repeated for every component). They see `locals` and the signal inputs.
std::vector<NodeId> vectorProperty(ElementLawContext& c, const std::string& key,
                                   const LocalValues& locals, int dim) {
  NodeMatrix m = c.matrix(key, locals, true);
  if (m.isScalar()) return std::vector<NodeId>(static_cast<size_t>(dim), m.data[0]);
  if (m.cols != 1 || m.rows != dim)
    c.fail("\"" + key + "\" needs " + std::to_string(dim) + " values, one per component");
  return m.data;
}

// lhs_k = sum_j K_kj x_j with K property `key`: a scalar (isotropic) or a dim x dim matrix.
// K sees the signal inputs when the element declares some (it is modulated).
std::vector<NodeId> linearMap(ElementLawContext& c, const std::string& key,
                              const std::vector<NodeId>& x) {
  ex::Graph& g = c.graph();
  const int dim = static_cast<int>(x.size());
  NodeMatrix K = c.matrix(key, {}, !c.element().inputs.empty());
  std::vector<NodeId> out;
  if (K.isScalar()) {
    for (NodeId xi : x)
      out.push_back(g.mul(K.data[0], xi));
    return out;
  }
  if (K.rows != dim || K.cols != dim)
    c.fail("\"" + key + "\" must be a scalar or a " + std::to_string(dim) + "x" +
           std::to_string(dim) + " matrix");
  for (int r = 0; r < dim; ++r) {
    std::vector<NodeId> terms;
    for (int col = 0; col < dim; ++col)
      terms.push_back(g.mul(K.at(r, col), x[static_cast<size_t>(col)]));
    out.push_back(g.sum(terms));
  }
  return out;
}

// The modulus of a two-port ("m" of a transformer, "r" of a gyrator): constant unless the
// kind is modulated.
NodeMatrix modulus(ElementLawContext& c) {
  const Element& e = c.element();
  const char* key = (e.kind == ElementKind::TF || e.kind == ElementKind::MTF) ? "m" : "r";
  if (!e.has(key)) c.fail(std::string("needs its modulus \"") + key + "\"");
  const bool modulated = e.kind == ElementKind::MTF || e.kind == ElementKind::MGY;
  NodeMatrix m = c.matrix(key, {}, modulated);
  if (!modulated)
    for (NodeId x : m.data)
      if (!c.graph().isConstant(x))
        c.fail(std::string("the modulus of a ") + model::kindName(e.kind) + " is constant; use M" +
               model::kindName(e.kind) + " to modulate it");
  return m;
}

// ---------------------------------------------------------------------------------------
// Power elements
// ---------------------------------------------------------------------------------------

// Junctions and component ports: a common effort (0-junction, port) or flow (1-junction)
// and a signed sum of the other variable, for every component of the bonds.
void junctionLaw(ElementLawContext& c) {
  ex::Graph& g = c.graph();
  const bool zero = c.element().kind != ElementKind::OneJunction;
  const int dim = c.bondDim(0);
  for (int i = 0; i < c.bondCount(); ++i)
    if (c.bondDim(i) != dim) c.fail("bonds of different vector sizes meet at this junction");
  std::vector<NodeId> terms;
  terms.reserve(static_cast<size_t>(c.bondCount()));
  for (int k = 0; k < dim; ++k) {
    terms.clear();
    for (int i = 0; i < c.bondCount(); ++i) {
      const NodeId common = zero ? c.effort(i, k) : c.flow(i, k);
      const NodeId other = zero ? c.flow(i, k) : c.effort(i, k);
      if (i > 0)
        c.equation(g.sub(common, zero ? c.effort(0, k) : c.flow(0, k)),
                   zero ? "0-junction: equal efforts" : "1-junction: equal flows");
      terms.push_back(signedInto(c, i, other));
    }
    c.equation(g.sum(terms),
               zero ? "0-junction: flows sum to zero" : "1-junction: efforts sum to zero");
  }
}

// Sources: e = value (Se) or a flow value leaving the source (Sf), per component.
void sourceLaw(ElementLawContext& c) {
  ex::Graph& g = c.graph();
  const bool effortSource = c.element().kind == ElementKind::Se;
  const int dim = c.bondDim(0);
  const char* key = effortSource ? "e" : "f";
  if (!c.element().has(key)) c.fail(std::string("needs its value \"") + key + "\"");
  auto value = vectorProperty(c, key, {}, dim);
  for (int k = 0; k < dim; ++k) {
    if (effortSource)
      c.equation(g.sub(c.effort(0, k), value[static_cast<size_t>(k)]), "source: e = value");
    else  // the flow leaving the source is the value
      c.equation(g.add(flowIn(c, 0, k), value[static_cast<size_t>(k)]), "source: f = value");
  }
}

// Rigid storage (a position-level constraint): a C whose displacement "q" is an expression of
// its signal inputs, with compliance 0 (or none given). Per component k: q_k(inputs) = 0. The
// bond's effort (the constraint force, [N] for a length) is an unknown that the index
// reduction determines; its flow is whatever the bonded network gives (for a workless
// constraint the moduli that bring the flows to it are the gradient of q). No state.
void rigidStorageLaw(ElementLawContext& c) {
  const Element& e = c.element();
  if (e.has("C")) {
    NodeMatrix K = c.matrix("C", {}, false);
    for (NodeId k : K.data)
      if (!c.graph().isConstant(k, 0.0))
        c.fail("a C with a displacement \"q\" is rigid: its \"C\" must be 0 or left out");
  }
  if (e.has("e"))
    c.fail("a rigid C (with \"q\") has no relation \"e\": its effort is the constraint force");
  if (e.has("q0")) c.fail("a rigid C (with \"q\") has no state: \"q0\" does not apply");
  if (e.inputs.empty()) c.fail("a rigid C needs signal \"inputs\" for its displacement \"q\"");
  const int dim = c.bondDim(0);
  auto q = vectorProperty(c, "q", {}, dim);
  for (int k = 0; k < dim; ++k)
    c.equation(q[static_cast<size_t>(k)], kRigidConstraint);
}

// Storages: C q' = f, e = e(q) (or e = q/C, C e = q); I p' = e, f = f(p) (or f = p/I, I f = p).
void storageLaw(ElementLawContext& c) {
  const Element& e = c.element();
  if (isRigidStorage(e)) {
    rigidStorageLaw(c);
    return;
  }
  ex::Graph& g = c.graph();
  const int dim = e.dim;
  const bool isC = e.kind == ElementKind::C;
  std::vector<NodeId> x, across;
  for (int k = 0; k < dim; ++k) {
    x.push_back(c.own(k));
    const NodeId rate = isC ? flowIn(c, 0, k) : c.effort(0, k);
    c.equation(g.sub(c.ownRate(k), rate), isC ? "storage: q' = f" : "storage: p' = e");
    across.push_back(isC ? c.effort(0, k) : flowIn(c, 0, k));
  }
  const char* relationKey = isC ? "e" : "f";
  const char* linearKey = isC ? "C" : "I";
  if (e.has(relationKey)) {
    auto value = vectorProperty(c, relationKey, {{isC ? "q" : "p", x}}, dim);
    for (int k = 0; k < dim; ++k)
      c.equation(g.sub(across[static_cast<size_t>(k)], value[static_cast<size_t>(k)]),
                 isC ? "constitutive: e = e(q)" : "constitutive: f = f(p)");
  } else if (e.has(linearKey) && dim == 1) {
    // Scalar: e = q / C, f = p / I (solved form, so that reduction can substitute).
    NodeMatrix K = c.matrix(linearKey, {}, !e.inputs.empty());
    if (!K.isScalar())
      c.fail("\"" + std::string(linearKey) + "\" must be a scalar or a 1x1 matrix");
    c.equation(g.sub(across[0], g.div(x[0], K.data[0])),
               isC ? "constitutive: e = q/C" : "constitutive: f = p/I");
  } else if (e.has(linearKey)) {
    // Linear: q = C e and p = I f, written implicitly (no matrix inverse needed).
    auto value = linearMap(c, linearKey, across);
    for (int k = 0; k < dim; ++k)
      c.equation(g.sub(value[static_cast<size_t>(k)], x[static_cast<size_t>(k)]),
                 isC ? "constitutive: C e = q" : "constitutive: I f = p");
  } else {
    c.fail(std::string("needs \"") + linearKey + "\" or a relation \"" + relationKey + "\"");
  }
}

// Resistors: e = e(f), f = f(e) or e = R f, per component.
void resistorLaw(ElementLawContext& c) {
  ex::Graph& g = c.graph();
  const Element& e = c.element();
  const int dim = c.bondDim(0);
  std::vector<NodeId> ev, fv;
  for (int k = 0; k < dim; ++k) {
    ev.push_back(c.effort(0, k));
    fv.push_back(flowIn(c, 0, k));
  }
  if (e.has("e")) {
    auto value = vectorProperty(c, "e", {{"f", fv}}, dim);
    for (int k = 0; k < dim; ++k)
      c.equation(g.sub(ev[static_cast<size_t>(k)], value[static_cast<size_t>(k)]),
                 "resistance: e = e(f)");
  } else if (e.has("f")) {
    auto value = vectorProperty(c, "f", {{"e", ev}}, dim);
    for (int k = 0; k < dim; ++k)
      c.equation(g.sub(fv[static_cast<size_t>(k)], value[static_cast<size_t>(k)]),
                 "conductance: f = f(e)");
  } else if (e.has("R")) {
    auto value = linearMap(c, "R", fv);
    for (int k = 0; k < dim; ++k)
      c.equation(g.sub(ev[static_cast<size_t>(k)], value[static_cast<size_t>(k)]),
                 "resistance: e = R f");
  } else {
    c.fail("needs \"R\" or a relation \"e\" or \"f\"");
  }
}

// Transformers (f2 = M f1, e1 = M^T e2) and gyrators (e2 = G f1, e1 = G^T f2), with port 1's
// flow into the element and port 2's out of it; a scalar modulus is M times the identity.
void twoPortLaw(ElementLawContext& c) {
  ex::Graph& g = c.graph();
  const ElementKind kind = c.element().kind;
  const bool tf = kind == ElementKind::TF || kind == ElementKind::MTF;
  NodeMatrix M = modulus(c);
  const int n1 = c.bondDim(0);
  const int n2 = c.bondDim(1);
  auto f1 = [&](int j) { return flowIn(c, 0, j); };
  auto f2 = [&](int i) { return g.neg(flowIn(c, 1, i)); };
  auto entry = [&](int i, int j) -> NodeId {
    if (M.isScalar()) return i == j ? M.data[0] : g.constant(0.0);
    return M.at(i, j);
  };
  for (int i = 0; i < n2; ++i) {
    std::vector<NodeId> terms;
    for (int j = 0; j < n1; ++j)
      terms.push_back(g.mul(entry(i, j), f1(j)));
    c.equation(g.sub(tf ? f2(i) : c.effort(1, i), g.sum(terms)),
               tf ? "transformer: f2 = m f1" : "gyrator: e2 = r f1");
  }
  for (int j = 0; j < n1; ++j) {
    std::vector<NodeId> terms;
    for (int i = 0; i < n2; ++i)
      terms.push_back(g.mul(entry(i, j), tf ? c.effort(1, i) : f2(i)));
    c.equation(g.sub(c.effort(0, j), g.sum(terms)),
               tf ? "transformer: e1 = m e2" : "gyrator: e1 = r f2");
  }
}

// ---------------------------------------------------------------------------------------
// Signal blocks
// ---------------------------------------------------------------------------------------

// A block's value must have the shape of its output (declared, or found from its inputs).
void requireOutputShape(ElementLawContext& c, const NodeMatrix& value, const NodeMatrix& out,
                        const std::string& what) {
  if (!value.sameShape(out))
    c.fail(what + " is " + ex::shapeText(value.rows, value.cols) + " but the output is " +
           ex::shapeText(out.rows, out.cols) + " (its \"shape\")");
}

// One equation out[k] - value[k] (or out'[k] - value[k]) per entry.
void entryEquations(ElementLawContext& c, const NodeMatrix& out, const NodeMatrix& value,
                    const char* what) {
  for (size_t k = 0; k < out.data.size(); ++k)
    c.equation(c.graph().sub(out.data[k], value.data[k]), what);
}

// out = expr (of the named inputs and parameters): a scalar, vector or matrix.
void expressionLaw(ElementLawContext& c) {
  if (!c.element().has("expr")) c.fail("needs \"expr\"");
  const NodeMatrix value = c.matrix("expr", {}, true);
  const NodeMatrix out = c.signalOutput(false);
  requireOutputShape(c, value, out, "its expression");
  entryEquations(c, out, value, "block: out = expr");
}

// k * in: a scalar times a matrix (either way round) or the matrix product, with the
// operands in the order expr::multiply gives them (so that the equations print the same).
NodeMatrix product(ex::Graph& g, const NodeMatrix& k, const NodeMatrix& in) {
  if (k.isScalar() || in.isScalar()) {
    const NodeMatrix& m = k.isScalar() ? in : k;
    NodeMatrix out(m.rows, m.cols);
    for (size_t i = 0; i < m.data.size(); ++i)
      out.data[i] = k.isScalar() ? g.mul(k.data[0], m.data[i]) : g.mul(m.data[i], in.data[0]);
    return out;
  }
  NodeMatrix out(k.rows, in.cols);
  for (int r = 0; r < k.rows; ++r)
    for (int col = 0; col < in.cols; ++col) {
      std::vector<NodeId> terms;
      for (int j = 0; j < k.cols; ++j)
        terms.push_back(g.mul(k.at(r, j), in.at(j, col)));
      out.data[static_cast<size_t>(r * out.cols + col)] = g.sum(terms);
    }
  return out;
}

// out = k in (k a scalar, or a matrix times a vector or matrix input).
void gainLaw(ElementLawContext& c) {
  if (!c.element().has("k")) c.fail("needs its gain \"k\"");
  const NodeMatrix k = c.matrix("k", {}, true);
  const NodeMatrix in = c.input("");
  if (!k.isScalar() && !in.isScalar() && k.cols != in.rows)
    c.fail("the gain is " + ex::shapeText(k.rows, k.cols) + " and the input " +
           ex::shapeText(in.rows, in.cols) + ": the sizes do not fit k * in");
  const NodeMatrix out = c.signalOutput(false);
  const NodeMatrix value = product(c.graph(), k, in);
  requireOutputShape(c, value, out, "k * in");
  entryEquations(c, out, value, "block: out = k in");
}

// out = the inputs with their signs ("signs": one + or - per input; inputs named by
// "inputs", or in1, in2, ... one per sign), entry by entry.
void sumLaw(ElementLawContext& c) {
  ex::Graph& g = c.graph();
  const Element& e = c.element();
  std::string signs = e.has("signs") && e.properties.at("signs").is_string()
                          ? e.properties.at("signs").get<std::string>()
                          : "";
  std::vector<std::string> names = e.inputs;
  if (names.empty())
    for (size_t i = 0; i < signs.size(); ++i)
      names.push_back("in" + std::to_string(i + 1));
  if (signs.empty()) signs = std::string(names.size(), '+');
  if (signs.size() != names.size() || signs.find_first_not_of("+-") != std::string::npos)
    c.fail("\"signs\" needs one + or - per input");
  const NodeMatrix out = c.signalOutput(false);
  std::vector<std::vector<NodeId>> terms(out.data.size());
  for (size_t i = 0; i < names.size(); ++i) {
    const NodeMatrix in = c.input(names[i]);
    requireOutputShape(c, in, out, "input \"" + names[i] + "\"");
    for (size_t k = 0; k < in.data.size(); ++k)
      terms[k].push_back(signs[i] == '-' ? g.neg(in.data[k]) : in.data[k]);
  }
  NodeMatrix value(out.rows, out.cols);
  for (size_t k = 0; k < terms.size(); ++k)
    value.data[k] = g.sum(terms[k]);
  entryEquations(c, out, value, "block: out = sum");
}

// out' = in, entry by entry.
void integratorLaw(ElementLawContext& c) {
  const NodeMatrix in = c.input("");
  const NodeMatrix rates = c.signalOutput(true);
  requireOutputShape(c, in, rates, "the input");
  entryEquations(c, rates, in, "block: out' = in");
}

// out = table(in), or table(t) when no signal is connected.
void tableLaw(ElementLawContext& c) {
  ex::Graph& g = c.graph();
  const int id = c.table();
  NodeId x = g.time();
  if (c.hasInputConnected()) {
    const NodeMatrix in = c.input("");
    if (!in.isScalar())
      c.fail("a table's input is a scalar, not " + ex::shapeText(in.rows, in.cols));
    x = in.data[0];
  }
  c.equation(g.sub(c.own(0), g.make(ex::Op::Table, &x, 1, id)), "block: out = table(in)");
}

}  // namespace

bool isRigidStorage(const Element& e) {
  return e.kind == ElementKind::C && e.has("q");
}

// The table: one law per kind.
ElementLaw elementLaw(ElementKind kind) {
  switch (kind) {
    case ElementKind::ZeroJunction:
    case ElementKind::OneJunction:
    case ElementKind::PowerPort:
      return junctionLaw;
    case ElementKind::Se:
    case ElementKind::Sf:
      return sourceLaw;
    case ElementKind::C:
    case ElementKind::I:
      return storageLaw;
    case ElementKind::R:
      return resistorLaw;
    case ElementKind::TF:
    case ElementKind::MTF:
    case ElementKind::GY:
    case ElementKind::MGY:
      return twoPortLaw;
    case ElementKind::Expression:
      return expressionLaw;
    case ElementKind::Gain:
      return gainLaw;
    case ElementKind::Sum:
      return sumLaw;
    case ElementKind::Integrator:
      return integratorLaw;
    case ElementKind::Table:
      return tableLaw;
    case ElementKind::SignalInput:
    case ElementKind::SignalOutput:
    case ElementKind::Ipc:
    case ElementKind::Component:
    case ElementKind::Bundle:  // lowered to ports before the laws (bundle_lowering.h)
      return nullptr;
  }
  return nullptr;
}

}  // namespace ergon::dae::detail
