#pragma once
// Bundle ports: a port of a component that bundles named members (power bonds of given sizes
// and signals of given shapes), so that one connection outside joins all of them. Inside the
// component each member is a port of its own, named "<bundle>.<member>".

#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::model {

/// One member of a bundle, as its "members" entry declares it:
///   {"name": "t", "bond": 3, "direction": "in"}        a power bond of size 3
///   {"name": "R", "signal": [3, 3], "direction": "in"}  a 3x3 matrix signal
/// Directions are the component's: a bond member "in" has its power positive into the
/// component (the outside bond points at it); a signal member "in" is an input of the
/// component, "out" an output.
struct BundleMember {
  std::string name;
  bool isBond = true;      ///< a power bond; false: a signal
  int dim = 1;             ///< bond: vector size
  int rows = 1, cols = 1;  ///< signal: shape (1 x 1 a scalar, n x 1 a vector)
  bool in = true;          ///< into the component (see above)
};

/// The members of bundle element `bundle`, in the order written. Throws InputError (a
/// message naming the member, without the file) for malformed ones: a missing or repeated
/// name, neither or both of "bond" and "signal", sizes that are not positive integers, a
/// direction that is not "in" or "out", unknown keys.
std::vector<BundleMember> bundleMembers(const Element& bundle);

/// The bundle's "type" (a name such as "frame", compared when bundles are connected), or "".
std::string bundleType(const Element& bundle);

/// A member's kind and size as messages write it: "a 3-bond", "a 3x3 matrix signal".
std::string memberText(const BundleMember& member);

}  // namespace ergon::model
