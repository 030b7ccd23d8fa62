#include "canvas/connection_members.h"

#include <memory>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/model/bundle_connection.h"

namespace ergon::editor {

QString bundleMembersText(const model::Element& bundle) {
  try {
    const std::string type = model::bundleType(bundle);
    std::string text = (type.empty() ? std::string("bundle") : type + " bundle") + ":";
    bool first = true;
    for (const model::BundleMember& m : model::bundleMembers(bundle)) {
      text += std::string(first ? " " : ", ") + m.name + " (" + model::memberText(m) + ", " +
              (m.in ? "in" : "out") + ")";
      first = false;
    }
    return QString::fromStdString(text);
  } catch (const Error& e) {
    return QString::fromStdString(std::string("bundle: ") + e.what());
  }
}

QString connectionMembersText(const model::Component& component, const model::Component& top,
                              const model::Connection& connection,
                              const edit::InstanceResolver& resolve) {
  // The two ends and their members as the build checks them; the components of the instances
  // stay alive while the ends point into them.
  std::vector<std::shared_ptr<const model::Component>> held;
  auto componentOf = [&](const model::Element& instance) -> const model::Component& {
    std::shared_ptr<const model::Component> c = resolve(component, top, instance);
    if (!c) throw InputError("\"" + instance.id + "\" does not resolve");
    held.push_back(std::move(c));
    return *held.back();
  };
  try {
    const model::ConnectionEnd a = model::connectionEnd(component, connection.from, componentOf);
    const model::ConnectionEnd b = model::connectionEnd(component, connection.to, componentOf);
    const std::vector<model::JoinedMember> joined = model::joinedMembers(a, b);
    QString text = QString("members (%1):").arg(joined.size());
    for (const model::JoinedMember& m : joined) {
      const std::string& from = m.fromA ? a.text : b.text;
      const std::string& to = m.fromA ? b.text : a.text;
      text += QString::fromStdString("\n  " + m.member->name + ": " + model::memberText(*m.member) +
                                     ", " + from) +
              QString(" \u2192 ") + QString::fromStdString(to);
    }
    return text;
  } catch (const Error& e) {
    return QString::fromStdString(std::string("joins nothing: ") + e.what());
  }
}

}  // namespace ergon::editor
