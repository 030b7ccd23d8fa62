// Checking a connection between two bundles (see bundle_connection.h).

#include "ergon/model/bundle_connection.h"

namespace ergon::model {

namespace {

// A kind as messages name it: "a power port", "a 0-junction", "a C".
std::string kindText(ElementKind kind) {
  switch (kind) {
    case ElementKind::PowerPort:
      return "a power port";
    case ElementKind::SignalInput:
      return "a signal input";
    case ElementKind::SignalOutput:
      return "a signal output";
    case ElementKind::ZeroJunction:
      return "a 0-junction";
    case ElementKind::OneJunction:
      return "a 1-junction";
    default:
      return "a " + kindName(kind);
  }
}

// The members of `bundle`; malformed ones are refused naming the bundle.
std::vector<BundleMember> membersOf(const Element& bundle) {
  try {
    return bundleMembers(bundle);
  } catch (const InputError& e) {
    throw ConnectionError(bundle.id, e.what());
  }
}

// The member `name` of `side`, nullptr when it has none.
const BundleMember* findMember(const ConnectionEnd& side, const std::string& name) {
  for (const BundleMember& m : side.members)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace

Endpoint ConnectionEnd::member(const std::string& name) const {
  if (own) return {bundle->id + "." + name, ""};
  return {instance, bundle->id + "." + name};
}

ConnectionEnd connectionEnd(const Component& component, const Endpoint& end,
                            const InstanceComponentOf& componentOf) {
  ConnectionEnd out;
  out.text = end.text();
  const Element* e = component.findElement(end.element);
  if (!e) throw ConnectionError("", "no element \"" + end.element + "\"");

  // An instance's bundle: "instance.bundle", a Bundle element of its component.
  if (e->kind == ElementKind::Component) {
    if (end.port.empty())
      throw ConnectionError(e->id, "\"" + e->id + "\" is a component; name one of its bundles");
    const Element* port = componentOf(*e).findElement(end.port);
    if (!port)
      throw ConnectionError(e->id,
                            "component \"" + e->id + "\" has no bundle \"" + end.port + "\"");
    if (port->kind != ElementKind::Bundle)
      throw ConnectionError(e->id,
                            "\"" + end.text() + "\" is " + kindText(port->kind) +
                                ", not a bundle; connect it with a " +
                                (port->kind == ElementKind::PowerPort ? "bond" : "signal link"));
    out.bundle = port;
    out.own = false;
    out.instance = e->id;
    out.members = membersOf(*port);
    return out;
  }

  // The component's own bundle: the element itself, as a whole.
  if (e->kind != ElementKind::Bundle)
    throw ConnectionError(e->id, "\"" + end.text() + "\" is " + kindText(e->kind) +
                                     ", not a bundle; connect it with a " +
                                     (isPowerElement(e->kind) ? "bond" : "signal link"));
  if (!end.port.empty())
    throw ConnectionError(
        e->id, "a connection joins a whole bundle; write \"" + e->id + "\", not a member");
  out.bundle = e;
  out.members = membersOf(*e);
  return out;
}

std::vector<JoinedMember> joinedMembers(const ConnectionEnd& a, const ConnectionEnd& b) {
  // Types, when both bundles have one.
  const std::string typeA = bundleType(*a.bundle), typeB = bundleType(*b.bundle);
  if (!typeA.empty() && !typeB.empty() && typeA != typeB)
    throw ConnectionError("", a.text + " is a \"" + typeA + "\" bundle and " + b.text + " a \"" +
                                  typeB + "\" bundle");

  // The same member names on both sides.
  for (const BundleMember& m : b.members)
    if (!findMember(a, m.name))
      throw ConnectionError("", "member \"" + m.name + "\" of " + b.text + " is not in " + a.text);
  std::vector<JoinedMember> joined;
  for (const BundleMember& ma : a.members) {
    const BundleMember* mb = findMember(b, ma.name);
    if (!mb)
      throw ConnectionError("", "member \"" + ma.name + "\" of " + a.text + " is not in " + b.text);

    // The same kind and size.
    const bool sameKind =
        ma.isBond == mb->isBond &&
        (ma.isBond ? ma.dim == mb->dim : ma.rows == mb->rows && ma.cols == mb->cols);
    if (!sameKind)
      throw ConnectionError("", "member \"" + ma.name + "\" is " + memberText(ma) + " in " +
                                    a.text + " and " + memberText(*mb) + " in " + b.text);

    // One side gives, the other takes; seen from the holding component, an own bundle's
    // member points the other way.
    const bool aIn = a.own ? !ma.in : ma.in;
    const bool bIn = b.own ? !mb->in : mb->in;
    if (aIn == bIn) {
      const std::string both = a.text + " and " + b.text;
      if (ma.isBond)
        throw ConnectionError("", "member \"" + ma.name + "\": power is positive into both " +
                                      both +
                                      "; a bond goes from one side (\"direction\": \"out\") to "
                                      "the other");
      throw ConnectionError(
          "", "member \"" + ma.name +
                  "\": " + (aIn ? "both " + both + " take it in" : "both " + both + " give it") +
                  "; a signal goes from the side that gives it to the side "
                  "that takes it");
    }
    joined.push_back({&ma, !aIn});
  }
  return joined;
}

}  // namespace ergon::model
