// Lowering bundle ports and connections to plain ports, bonds and signal links (see
// bundle_lowering.h).

#include "bundle_lowering.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/model/bundle.h"
#include "ergon/model/bundle_connection.h"

namespace ergon::dae::detail {

using model::BundleMember;
using model::Component;
using model::Element;
using model::ElementKind;
using model::Endpoint;

namespace {

const Element* bundleOf(const Component& c, const std::string& id) {
  const Element* e = c.findElement(id);
  return e && e->kind == ElementKind::Bundle ? e : nullptr;
}

class Lowering {
 public:
  Lowering(const Component& c, const InstanceComponent& componentOf, const LoweringFailure& fail)
      : c_(c), componentOf_(componentOf), fail_(fail) {}

  // Whether the component has anything to lower: bundles, connections, or instances with
  // bundles (whose free members it closes).
  bool needed() {
    if (!c_.connections.empty()) return true;
    for (const Element& e : c_.elements) {
      if (e.kind == ElementKind::Bundle) return true;
      if (e.kind == ElementKind::Component && hasBundle(child(e))) return true;
    }
    return false;
  }

  std::shared_ptr<const Component> run() {
    auto out = std::make_shared<Component>(c_);
    out->elements.clear();
    out->connections.clear();
    // Bundles become one port per member.
    for (const Element& e : c_.elements) {
      if (e.kind != ElementKind::Bundle) {
        out->elements.push_back(e);
        continue;
      }
      for (const BundleMember& m : members(e)) {
        Element port;
        port.id = e.id + "." + m.name;
        port.position = e.position;
        if (m.isBond) {
          port.kind = ElementKind::PowerPort;
          port.dim = m.dim;
        } else {
          port.kind = m.in ? ElementKind::SignalInput : ElementKind::SignalOutput;
          port.properties["shape"] = model::Value::array({m.rows, m.cols});
        }
        out->elements.push_back(std::move(port));
      }
    }
    // Bonds and signal links: members of the own bundles by their ports' ids.
    int n = 0;
    for (model::Bond& b : out->bonds) {
      ++n;
      const std::string what =
          "bond #" + std::to_string(n) + " (" + b.from.text() + " -> " + b.to.text() + ")";
      b.from = memberEnd(b.from, what);
      b.to = memberEnd(b.to, what);
    }
    n = 0;
    for (model::SignalLink& l : out->signals) {
      ++n;
      const std::string what = "signal " + l.from.text() + " -> " + l.to.text();
      l.from = memberEnd(l.from, what);
      l.to = memberEnd(l.to, what);
    }
    // Connections: one bond or link per member.
    n = 0;
    for (const model::Connection& k : c_.connections) {
      ++n;
      connect(
          k, "connection #" + std::to_string(n) + " (" + k.from.text() + " -> " + k.to.text() + ")",
          *out);
    }
    closeFreeMembers(*out);
    return out;
  }

  // A bond member of an instance's bundle that nothing outside connects to is free: a zero
  // effort closes it (as an unconnected flow variable is zero in Modelica), so that a body's
  // unused frames need no terminating element.
  void closeFreeMembers(Component& out) {
    std::set<std::pair<std::string, std::string>> connected;
    for (const model::Bond& b : out.bonds)
      for (const Endpoint* ep : {&b.from, &b.to})
        connected.insert({ep->element, ep->port});
    std::vector<model::Element> free;
    for (const Element& e : c_.elements) {
      if (e.kind != ElementKind::Component) continue;
      for (const Element& port : child(e).elements) {
        if (port.kind != ElementKind::Bundle) continue;
        for (const BundleMember& m : members(port)) {
          const std::string member = port.id + "." + m.name;
          if (!m.isBond || connected.count({e.id, member})) continue;
          model::Element zero;
          zero.id = e.id + "." + member + ".free";
          zero.kind = ElementKind::Se;
          zero.dim = m.dim;
          zero.properties["e"] = 0.0;
          zero.position = e.position;
          free.push_back(zero);
          out.bonds.push_back({{zero.id, ""}, {e.id, member}, {}});
        }
      }
    }
    out.elements.insert(out.elements.end(), free.begin(), free.end());
  }

 private:
  static bool hasBundle(const Component& c) {
    return std::any_of(c.elements.begin(), c.elements.end(),
                       [](const Element& e) { return e.kind == ElementKind::Bundle; });
  }

  // The component of an instance, resolved once per reference text.
  const Component& child(const Element& instance) {
    const auto& ref = instance.properties.at("ref");
    const std::string key = ref.is_string() ? ref.get<std::string>() : std::string();
    auto it = children_.find(key);
    if (it == children_.end()) it = children_.emplace(key, &componentOf_(instance)).first;
    return *it->second;
  }

  std::vector<BundleMember> members(const Element& bundle) {
    try {
      return model::bundleMembers(bundle);
    } catch (const InputError& e) {
      fail_(bundle.id, e.what());
    }
    return {};
  }

  // An endpoint of a bond or link: "b.m" of an own bundle becomes the member's port; a
  // bundle as a whole (own or an instance's) is refused.
  Endpoint memberEnd(const Endpoint& ep, const std::string& what) {
    const Element* e = c_.findElement(ep.element);
    if (!e) return ep;  // the flattening reports it
    if (e->kind == ElementKind::Bundle) {
      if (ep.port.empty() || ep.port.find('.') != std::string::npos)
        fail_(e->id, what + ": \"" + ep.text() +
                         "\" is a bundle; connect it to another bundle with a connection, or "
                         "name one of its members (" +
                         memberList(*e) + ")");
      for (const BundleMember& m : members(*e))
        if (m.name == ep.port) return {e->id + "." + ep.port, ""};
      fail_(e->id, what + ": bundle \"" + e->id + "\" has no member \"" + ep.port + "\" (it has " +
                       memberList(*e) + ")");
    }
    if (e->kind == ElementKind::Component && !ep.port.empty() &&
        ep.port.find('.') == std::string::npos) {
      if (const Element* b = bundleOf(child(*e), ep.port))
        fail_(e->id, what + ": \"" + ep.text() +
                         "\" is a bundle; connect it to another bundle with a connection, or "
                         "name one of its members (" +
                         memberList(*b) + ")");
    }
    return ep;
  }

  std::string memberList(const Element& bundle) {
    std::string list;
    for (const BundleMember& m : members(bundle))
      list += (list.empty() ? "" : ", ") + m.name;
    return list;
  }

  // The bonds and links of one connection, after checking that the two ends fit (the checks
  // the editor's edit::addConnection makes too: model/bundle_connection.h).
  void connect(const model::Connection& k, const std::string& what, Component& out) {
    try {
      auto componentOf = [this](const Element& instance) -> const Component& {
        return child(instance);
      };
      const model::ConnectionEnd a = model::connectionEnd(c_, k.from, componentOf);
      const model::ConnectionEnd b = model::connectionEnd(c_, k.to, componentOf);
      for (const model::JoinedMember& m : model::joinedMembers(a, b)) {
        const Endpoint from = m.fromA ? a.member(m.member->name) : b.member(m.member->name);
        const Endpoint to = m.fromA ? b.member(m.member->name) : a.member(m.member->name);
        if (m.member->isBond)
          out.bonds.push_back({from, to, {}});
        else
          out.signals.push_back({from, to, {}});
      }
    } catch (const model::ConnectionError& e) {
      fail_(e.element(), what + ": " + e.what());
    }
  }

  const Component& c_;
  const InstanceComponent& componentOf_;
  const LoweringFailure& fail_;
  std::map<std::string, const Component*> children_;  ///< by reference text
};

}  // namespace

std::shared_ptr<const Component> lowerBundles(const Component& c,
                                              const InstanceComponent& componentOf,
                                              const LoweringFailure& fail) {
  Lowering lowering(c, componentOf, fail);
  if (!lowering.needed()) return nullptr;
  return lowering.run();
}

}  // namespace ergon::dae::detail
