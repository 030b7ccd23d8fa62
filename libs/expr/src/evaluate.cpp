// Tree-walking evaluation.

#include "ergon/expr/evaluate.h"

#include "ergon/base/error.h"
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

double eval(const Node& n, const EvalContext& context) {
  switch (n.op) {
    case Op::Constant: return n.value;
    case Op::Time: return context.t;
    case Op::Symbol:
      throw InternalError("internal error: evaluating the unresolved name '" + n.name + "'");
    case Op::Variable:
      if (!context.y || n.index < 0)
        throw InternalError("internal error: no value for unknown y[" +
                            std::to_string(n.index) + "]");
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
    case Op::If:
      return detail::truthOf(eval(*n.args[0], context)) ? eval(*n.args[1], context)
                                                         : eval(*n.args[2], context);
    case Op::And:
      if (!detail::truthOf(eval(*n.args[0], context))) return 0.0;
      return detail::truthOf(eval(*n.args[1], context)) ? 1.0 : 0.0;
    case Op::Or:
      if (detail::truthOf(eval(*n.args[0], context))) return 1.0;
      return detail::truthOf(eval(*n.args[1], context)) ? 1.0 : 0.0;
    case Op::Table: return tableOf(n, context).value(eval(*n.args[0], context));
    case Op::TableSlope: return tableOf(n, context).slope(eval(*n.args[0], context));
    default: break;
  }
  const int arity = detail::arityOf(n.op);
  if (static_cast<int>(n.args.size()) != arity)
    throw InternalError("internal error: malformed expression node");
  if (arity == 1) return detail::applyUnary(n.op, eval(*n.args[0], context));
  const double a = eval(*n.args[0], context);
  return detail::applyBinary(n.op, a, eval(*n.args[1], context));
}

}  // namespace

double evaluate(const ExprPtr& e, const EvalContext& context) {
  ERGON_ASSERT(e != nullptr);
  return eval(*e, context);
}

}  // namespace ergon::expr
