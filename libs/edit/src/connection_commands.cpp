#include "connection_commands.h"

#include <cmath>
#include <memory>

#include "document_checks.h"
#include "ergon/base/error.h"
#include "ergon/model/bundle_connection.h"
#include "ergon/model/component_library.h"

namespace ergon::edit {

namespace {

// "connection joint1.b -> link1.a" for texts and messages.
std::string connectionText(const model::Connection& k) {
  return "connection " + k.from.text() + " -> " + k.to.text();
}

// True when the bundle has a member that one connection alone may reach: a bond (a port takes
// one bond) or a signal the holding component feeds into it (an input is fed once). A bundle
// that only gives signals may fan out.
bool takesOneConnection(const model::ConnectionEnd& end) {
  for (const model::BundleMember& m : end.members) {
    const bool taken = end.own ? !m.in : m.in;
    if (m.isBond || taken) return true;
  }
  return false;
}

// The same end: element and port.
bool sameEnd(const model::Endpoint& a, const model::Endpoint& b) {
  return a.element == b.element && a.port == b.port;
}

}  // namespace

InstanceResolver libraryResolver(std::string file, std::vector<std::string> libraryDirs) {
  return [file = std::move(file), dirs = std::move(libraryDirs)](
             const model::Component& component, const model::Component& top,
             const model::Element& instance) -> std::shared_ptr<const model::Component> {
    auto ref = instance.properties.find("ref");
    if (ref == instance.properties.end() || !ref->second.is_string())
      throw InputError("element '" + instance.id + "': a component instance needs \"ref\"");
    const std::string text = ref->second.get<std::string>();
    // From the edited component's definitions, then from the top document's.
    model::ComponentLibrary library(dirs);
    const std::string referring = file.empty() ? "./unsaved.bgm" : file;
    std::string firstError;
    for (const model::Component* scope : {&component, &top}) {
      try {
        return library.resolve(text, *scope, referring).component;
      } catch (const InputError& e) {
        if (firstError.empty()) firstError = e.what();
      }
    }
    throw InputError(firstError);
  };
}

AddConnectionCommand::AddConnectionCommand(ComponentPath path, model::Connection connection,
                                           InstanceResolver resolve)
    : path_(std::move(path)), connection_(std::move(connection)), resolve_(std::move(resolve)) {}

std::string AddConnectionCommand::text() const {
  return "Connect " + connection_.from.text() + " to " + connection_.to.text();
}

void AddConnectionCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  const std::string what = connectionText(connection_);
  for (const auto& p : connection_.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) failAt(path_, "", "bend points must be finite");
  if (sameEnd(connection_.from, connection_.to))
    failAt(path_, connection_.from.element, what + ": both ends are the same bundle");

  // Both ends are bundles that fit (the build's checks); the components of the instances
  // stay alive while the ends point into them.
  std::vector<std::shared_ptr<const model::Component>> held;
  auto componentOf = [&](const model::Element& instance) -> const model::Component& {
    std::shared_ptr<const model::Component> c;
    try {
      c = resolve_(component, top, instance);
    } catch (const InputError& e) {
      failAt(path_, instance.id, what + ": " + e.what());
    }
    if (!c) failAt(path_, instance.id, what + ": its component does not resolve");
    held.push_back(c);
    return *held.back();
  };
  model::ConnectionEnd from, to;
  try {
    from = model::connectionEnd(component, connection_.from, componentOf);
    to = model::connectionEnd(component, connection_.to, componentOf);
    (void)model::joinedMembers(from, to);
  } catch (const model::ConnectionError& e) {
    failAt(path_, e.element(), what + ": " + e.what());
  }

  // A bundle whose bonds or taken signals a connection reaches takes one connection.
  for (const model::ConnectionEnd* end : {&from, &to}) {
    const model::Endpoint& written = end == &from ? connection_.from : connection_.to;
    if (!takesOneConnection(*end)) continue;
    for (size_t i = 0; i < component.connections.size(); ++i) {
      const model::Connection& other = component.connections[i];
      if (sameEnd(other.from, written) || sameEnd(other.to, written))
        failAt(path_, written.element,
               what + ": " + written.text() + " is connected already (" + connectionText(other) +
                   "); a bundle takes one connection");
    }
  }
  component.connections.push_back(connection_);
}

void AddConnectionCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  ERGON_ASSERT(!component.connections.empty());
  component.connections.pop_back();
}

std::vector<Change> AddConnectionCommand::changes() const {
  return {Change{Change::Kind::Bonds, path_, {}}};
}

}  // namespace ergon::edit
