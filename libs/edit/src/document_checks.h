#pragma once
// Checks the commands run in apply() before they change anything, and the helpers they
// share: errors name the component and the element, as the file reader's do.

#include <set>
#include <string>

#include "ergon/edit/session.h"
#include "ergon/model/document.h"

namespace ergon::edit {

/// "#Cell#Sub" for a nested definition, "" for the top component.
std::string pathText(const ComponentPath& path);

/// Throws InputError "component '#Cell': element 'x': message" (parts left out when empty).
[[noreturn]] void failAt(const ComponentPath& path, const std::string& element,
                         const std::string& message);

/// Index of the element `id` in `component`, -1 when there is none.
int elementIndex(const model::Component& component, const std::string& id);

/// The element `id`, or InputError naming it.
model::Element& requireElement(model::Component& component, const ComponentPath& path,
                               const std::string& id);

/// Throws unless `id` is an identifier that no element of `component` uses.
void checkFreeId(const model::Component& component, const ComponentPath& path,
                 const std::string& id);

/// `base`N with the smallest N >= 1 that neither `component` nor `taken` uses.
std::string freshId(const model::Component& component, const std::string& base,
                    const std::set<std::string>& taken = {});

/// The stem of fresh ids of a kind: its file name ("C", "gain"), "zero" and "one" for the
/// junctions (whose names are digits).
std::string idStem(model::ElementKind kind);

/// True for a value of the file's shapes: a number, an expression string, or an array of
/// them nested at most twice (a vector or a matrix).
bool isPropertyValue(const model::Value& value);

/// Checks an element's own fields: properties its kind accepts, value shapes, vector size,
/// input names, the reference of an instance.
void checkElementFields(const model::Element& element, const ComponentPath& path);

/// Checks a bond against `component`: both ends exist and have the named power ports, and a
/// port other than a junction's carries no other bond. Bond number `ignore` is not counted
/// (-1: none).
void checkBond(const model::Component& component, const ComponentPath& path,
               const model::Bond& bond, int ignore = -1);

/// Checks a signal link against `component`: both ends exist, the destination is an input of
/// its element and no other link feeds it.
void checkSignal(const model::Component& component, const ComponentPath& path,
                 const model::SignalLink& link, int ignore = -1);

}  // namespace ergon::edit
