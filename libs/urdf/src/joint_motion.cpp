#include "ergon/urdf/joint_motion.h"

#include "ergon/base/error.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/evaluate.h"
#include "ergon/expr/parser.h"
#include "ergon/expr/resolve.h"

namespace ergon::urdf {

namespace {

// `text` parsed with t, pi and e as its only names.
expr::ExprPtr parseMotion(const std::string& joint, const std::string& text) {
  try {
    return expr::resolveSymbols(expr::parse(text),
                                [](const expr::Node&) -> expr::ExprPtr { return nullptr; });
  } catch (const InputError& e) {
    throw InputError("--motion " + joint + "=" + expr::excerpt(text) + ": " + e.what() +
                     " (an expression of t)");
  }
}

// The motion of one joint from its position expression.
JointMotion motionOf(const expr::ExprPtr& position) {
  JointMotion m;
  m.position = expr::toString(position);
  const expr::ExprPtr rate = expr::differentiate(position, [](const expr::Node& leaf) {
    return leaf.op == expr::Op::Time ? expr::constant(1.0) : nullptr;
  });
  m.rate = expr::toString(rate);
  expr::EvalContext at0;
  m.start = expr::evaluate(position, at0);
  m.startRate = expr::evaluate(rate, at0);
  return m;
}

}  // namespace

std::vector<JointMotion> jointMotions(const Robot& robot,
                                      const std::map<std::string, std::string>& given) {
  std::vector<expr::ExprPtr> positions(robot.joints.size(), expr::constant(0.0));
  // The given ones, on moving joints only.
  for (const auto& [name, text] : given) {
    const int j = robot.jointIndex(name);
    if (j < 0) throw InputError("--motion " + name + "=...: the robot has no joint '" + name + "'");
    if (!isMoving(robot.joints[static_cast<size_t>(j)].type))
      throw InputError("--motion " + name + "=...: joint '" + name + "' is fixed");
    positions[static_cast<size_t>(j)] = parseMotion(name, text);
  }
  // Mimic joints without a motion of their own follow theirs.
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    const auto& mimic = robot.joints[j].mimic;
    if (!mimic || given.count(robot.joints[j].name) != 0) continue;
    const auto& master = positions[static_cast<size_t>(robot.jointIndex(mimic->joint))];
    positions[j] = expr::add(expr::mul(expr::constant(mimic->multiplier), master),
                             expr::constant(mimic->offset));
  }
  std::vector<JointMotion> motions;
  motions.reserve(positions.size());
  for (const auto& p : positions)
    motions.push_back(motionOf(p));
  return motions;
}

}  // namespace ergon::urdf
