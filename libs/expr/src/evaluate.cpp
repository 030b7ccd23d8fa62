// Tree-walking evaluation.

#include "ergon/expr/evaluate.h"

#include "ergon/base/error.h"
#include "ergon/expr/resolve.h"
#include "op_math.h"

namespace ergon::expr {

namespace {

// The table a Table/TableSlope node refers to; InternalError when it is not available.
const Table& tableOf(const Node& n, const EvalContext& context) {
  if (!context.tables || n.index < 0 || n.index >= static_cast<int>(context.tables->size()))
    throw InternalError("internal error: table " + std::to_string(n.index) +
                        " is not available for evaluation");
  return (*context.tables)[static_cast<size_t>(n.index)];
}

// The value of a leaf.
double leafValue(const Node& n, const EvalContext& context) {
  switch (n.op) {
    case Op::Constant:
      return n.value;
    case Op::Time:
      return context.t;
    case Op::Symbol:
      throw InternalError("internal error: evaluating the unresolved name '" + n.name + "'");
    case Op::Variable:
      if (!context.y || n.index < 0)
        throw InternalError("internal error: no value for unknown y[" + std::to_string(n.index) +
                            "]");
      return context.y[n.index];
    case Op::Derivative:
      if (!context.yp || n.index < 0)
        throw InternalError("internal error: no value for derivative y'[" +
                            std::to_string(n.index) + "]");
      return context.yp[n.index];
    case Op::External:
      if (!context.externals || n.index < 0)
        throw InternalError("internal error: no value for the external '" + n.name + "'");
      return context.externals[n.index];
    case Op::Held:
      if (!context.modes || n.index < 0)
        throw InternalError("internal error: no value for the held relation " +
                            std::to_string(n.index));
      return context.modes[n.index];
    default:
      throw InternalError("internal error: malformed expression node");
  }
}

// Evaluation without recursion: an operator waits on `pending` while its operands are
// evaluated onto `values`; `stage` counts the operands taken. if, && and || evaluate only
// the operands their result needs, as a recursive evaluation would.
double eval(const Node& root, const EvalContext& context) {
  struct Pending {
    const Node* node;
    int stage;
  };
  detail::WalkStack<Pending> pending;
  detail::WalkStack<double> values;
  // A leaf's value at once; an operator waits (after checking its operand count).
  auto enter = [&](const Node& n) {
    if (n.args.empty()) {
      values.push_back(leafValue(n, context));
      return;
    }
    if (static_cast<int>(n.args.size()) != detail::arityOf(n.op))
      throw InternalError("internal error: malformed expression node");
    pending.push_back({&n, 0});
  };
  enter(root);
  while (!pending.empty()) {
    Pending& top = pending.back();
    const Node& n = *top.node;
    const int stage = top.stage++;
    // The first operand always comes first.
    if (stage == 0) {
      enter(*n.args[0]);
      continue;
    }
    switch (n.op) {
      case Op::If:
        // The condition chooses the one branch evaluated; its value is the result.
        if (stage == 1) {
          enter(*n.args[detail::truthOf(values.pop()) ? 1 : 2]);
          continue;
        }
        break;
      case Op::And:
      case Op::Or:
        // The second operand only when the first does not decide.
        if (stage == 1) {
          const bool first = detail::truthOf(values.pop());
          if (first == (n.op == Op::Or)) {
            values.push_back(first ? 1.0 : 0.0);
            break;
          }
          enter(*n.args[1]);
          continue;
        }
        values.push_back(detail::truthOf(values.pop()) ? 1.0 : 0.0);
        break;
      case Op::Table:
        values.push_back(tableOf(n, context).value(values.pop()));
        break;
      case Op::TableSlope:
        values.push_back(tableOf(n, context).slope(values.pop()));
        break;
      default:
        if (n.args.size() == 1) {
          values.push_back(detail::applyUnary(n.op, values.pop()));
          break;
        }
        if (stage == 1) {
          enter(*n.args[1]);
          continue;
        }
        {
          const double b = values.pop();
          const double a = values.pop();
          values.push_back(detail::applyBinary(n.op, a, b));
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
  return eval(*e, context);
}

}  // namespace ergon::expr
