#pragma once
// Lowering bundle ports and connections (model/bundle.h) to plain ports, bonds and signal
// links before a component is flattened: the rest of the flattening never sees a bundle.

#include <functional>
#include <memory>
#include <string>

#include "ergon/model/document.h"

namespace ergon::dae::detail {

/// The component an instance element refers to (resolved as the flattening resolves it).
using InstanceComponent = std::function<const model::Component&(const model::Element& instance)>;
/// Reports a modelling error about `element` of the component ("" for the component) and
/// does not return (it throws).
using LoweringFailure = std::function<void(const std::string& element, const std::string& message)>;

/// A copy of `c` with its bundles and connections lowered:
///  - each bundle element `b` becomes one port element per member, with the id "b.m": a power
///    port of the member's size, or a signal input or output port with the member's shape;
///  - a bond or signal link naming a member of the component's own bundle ("b.m") goes to
///    that port; one naming a bundle as a whole is refused;
///  - each connection becomes one bond or signal link per member, appended after the
///    component's own, between the members of the two bundles (see model::Connection), after
///    checking that the two bundles have the same type and members (names, kinds, sizes) and
///    that each member is given by one side and taken by the other;
///  - a bond member of an instance's bundle that no bond or connection reaches is free: an
///    effort source of zero ("<instance>.<bundle>.<member>.free") closes it.
/// Returns nullptr when `c` has neither bundles nor connections (nothing to lower).
std::shared_ptr<const model::Component> lowerBundles(const model::Component& c,
                                                     const InstanceComponent& componentOf,
                                                     const LoweringFailure& fail);

}  // namespace ergon::dae::detail
