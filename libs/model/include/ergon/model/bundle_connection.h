#pragma once
// Checking a connection between two bundles (model::Connection): what each end names and
// whether the two fit, member by member. The build's lowering of connections
// (libs/dae/src/bundle_lowering.cpp) and the editor's command that adds one
// (edit::addConnection) both check with these, so a connection the editor accepts is one the
// build accepts, with the same messages.

#include <functional>
#include <string>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/model/bundle.h"
#include "ergon/model/document.h"

namespace ergon::model {

/// A refused connection end or pair: the message, and the element it is about (the instance
/// or the bundle; "" for the connection as a whole), so that callers can name it.
class ConnectionError : public InputError {
 public:
  ConnectionError(std::string element, const std::string& message)
      : InputError(message), element_(std::move(element)) {}
  const std::string& element() const { return element_; }

 private:
  std::string element_;
};

/// One end of a connection as the component holding the connection sees it: a bundle of the
/// component itself ("frame") or of one of its instances ("body.a").
struct ConnectionEnd {
  const Element* bundle = nullptr;  ///< the bundle element (in the instance's component)
  std::vector<BundleMember> members;
  bool own = true;       ///< the component's own bundle (seen from inside: directions flip)
  std::string instance;  ///< the instance, for an instance's bundle
  std::string text;      ///< the end as written ("body.a")
  /// The endpoint of member `name` once the bundles are lowered: "frame.v" for an own
  /// bundle, instance "body" port "a.v" for an instance's.
  Endpoint member(const std::string& name) const;
};

/// The component an instance element refers to (throws InputError when it does not resolve).
using InstanceComponentOf = std::function<const Component&(const Element& instance)>;

/// What `end` names in `component` as a connection's end. Throws ConnectionError when it is
/// not a bundle: "\"j\" is a 0-junction, not a bundle; connect it with a bond", "component
/// \"mass\" has no bundle \"nothing\"", a member instead of a whole bundle, malformed members.
ConnectionEnd connectionEnd(const Component& component, const Endpoint& end,
                            const InstanceComponentOf& componentOf);

/// One member a connection joins: the member (as side a declares it) and its direction.
struct JoinedMember {
  const BundleMember* member = nullptr;
  bool fromA = true;  ///< the bond or signal goes from side a to side b
};

/// Checks that two ends fit and returns the members they join, in a's order: the same type
/// (when both have one), the same members (names, kinds, sizes), each member given by one side
/// and taken by the other. Throws ConnectionError naming both ends: "member \"f\" is a 3-bond
/// in spring.end and a 1-bond in mass.flange", "member \"x\": both link1.b and joint2.b give
/// it; ...", "spring.end is a \"flange\" bundle and mass.flange a \"frame\" bundle".
std::vector<JoinedMember> joinedMembers(const ConnectionEnd& a, const ConnectionEnd& b);

}  // namespace ergon::model
