// Tree-walking evaluation.

#include "ergon/expr/evaluate.h"

#include "ergon/base/error.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/resolve.h"
#include "node_views.h"
#include "op_math.h"

namespace ergon::expr {

namespace {

// A tree and an arena's nodes as the evaluation reads them: the same walk either way.
using detail::GraphView;
using detail::TreeView;

// The table a Table/TableSlope node refers to; InternalError when it is not available.
const Table& tableOf(int index, const EvalContext& context) {
  if (!context.tables || index < 0 || index >= static_cast<int>(context.tables->size()))
    throw InternalError("internal error: table " + std::to_string(index) +
                        " is not available for evaluation");
  return (*context.tables)[static_cast<size_t>(index)];
}

// The value of a leaf.
template <class View>
double leafValue(const View& view, typename View::Ref n, const EvalContext& context) {
  const int index = view.index(n);
  switch (view.op(n)) {
    case Op::Constant:
      return view.value(n);
    case Op::Time:
      return context.t;
    case Op::Symbol:
      throw InternalError("internal error: evaluating the unresolved name '" + view.name(n) + "'");
    case Op::Variable:
      if (!context.y || index < 0)
        throw InternalError("internal error: no value for unknown y[" + std::to_string(index) +
                            "]");
      return context.y[index];
    case Op::Derivative:
      if (!context.yp || index < 0)
        throw InternalError("internal error: no value for derivative y'[" + std::to_string(index) +
                            "]");
      return context.yp[index];
    case Op::External:
      if (!context.externals || index < 0)
        throw InternalError("internal error: no value for the external '" + view.name(n) + "'");
      return context.externals[index];
    case Op::Held:
      if (!context.modes || index < 0)
        throw InternalError("internal error: no value for the held relation " +
                            std::to_string(index));
      return context.modes[index];
    default:
      throw InternalError("internal error: malformed expression node");
  }
}

// Evaluation without recursion: an operator waits on `pending` while its operands are
// evaluated onto `values`; `stage` counts the operands taken. if, && and || evaluate only
// the operands their result needs, as a recursive evaluation would.
template <class View>
double eval(const View& view, typename View::Ref root, const EvalContext& context) {
  using Ref = typename View::Ref;
  struct Pending {
    Ref node;
    int stage;
  };
  detail::WalkStack<Pending> pending;
  detail::WalkStack<double> values;
  // A leaf's value at once; an operator waits (after checking its operand count).
  auto enter = [&](Ref n) {
    if (view.arity(n) == 0) {
      values.push_back(leafValue(view, n, context));
      return;
    }
    if (static_cast<int>(view.arity(n)) != detail::arityOf(view.op(n)))
      throw InternalError("internal error: malformed expression node");
    pending.push_back({n, 0});
  };
  enter(root);
  while (!pending.empty()) {
    Pending& top = pending.back();
    const Ref n = top.node;
    const Op op = view.op(n);
    const int stage = top.stage++;
    // The first operand always comes first.
    if (stage == 0) {
      enter(view.arg(n, 0));
      continue;
    }
    switch (op) {
      case Op::If:
        // The condition chooses the one branch evaluated; its value is the result.
        if (stage == 1) {
          enter(view.arg(n, detail::truthOf(values.pop()) ? 1 : 2));
          continue;
        }
        break;
      case Op::And:
      case Op::Or:
        // The second operand only when the first does not decide.
        if (stage == 1) {
          const bool first = detail::truthOf(values.pop());
          if (first == (op == Op::Or)) {
            values.push_back(first ? 1.0 : 0.0);
            break;
          }
          enter(view.arg(n, 1));
          continue;
        }
        values.push_back(detail::truthOf(values.pop()) ? 1.0 : 0.0);
        break;
      case Op::Table:
        values.push_back(tableOf(view.index(n), context).value(values.pop()));
        break;
      case Op::TableSlope:
        values.push_back(tableOf(view.index(n), context).slope(values.pop()));
        break;
      default:
        if (view.arity(n) == 1) {
          values.push_back(detail::applyUnary(op, values.pop()));
          break;
        }
        if (stage == 1) {
          enter(view.arg(n, 1));
          continue;
        }
        {
          const double b = values.pop();
          const double a = values.pop();
          values.push_back(detail::applyBinary(op, a, b));
        }
        break;
    }
    pending.pop();
  }
  return values.pop();
}

}  // namespace

double evaluate(const ExprPtr& e, const EvalContext& context) {
  ERGON_ASSERT(e != nullptr);
  return eval(TreeView{}, e.get(), context);
}

double evaluate(const Graph& g, NodeId root, const EvalContext& context) {
  return eval(GraphView{&g}, root, context);
}

}  // namespace ergon::expr
