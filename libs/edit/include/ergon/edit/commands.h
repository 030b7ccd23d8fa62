#pragma once
// The editor's commands, one per user action. Each returns a Command for Session::execute;
// ids and indices refer to the component at `path`. Checks that the result is a valid
// document (unique ids, existing elements and ports, one bond per port) happen in apply()
// and fail with InputError naming the element.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/edit/session.h"

namespace ergon::edit {

/// Items of one component picked together (the canvas selection).
struct Selection {
  std::vector<std::string> elements;  ///< element ids
  std::vector<int> bonds;             ///< indices into Component::bonds
  std::vector<int> signals;           ///< indices into Component::signals
  std::vector<int> connections;       ///< indices into Component::connections
  bool empty() const {
    return elements.empty() && bonds.empty() && signals.empty() && connections.empty();
  }
};

// Elements -------------------------------------------------------------------------------

/// Adds `element`; an empty or taken id is replaced by a fresh one from the kind's name
/// ("C1", "C2", ...). The id used is available from addedElementId() after execute.
std::unique_ptr<Command> addElement(const ComponentPath& path, model::Element element);
/// The id the last apply() of an addElement command gave the element.
std::string addedElementId(const Command& addElementCommand);

/// Removes the selection; bonds and signal links attached to removed elements go too.
/// Undo restores everything at the same indices (a serialized memento).
std::unique_ptr<Command> removeItems(const ComponentPath& path, const Selection& selection);

/// Moves elements (and the bend points of bonds between two moved elements) by `delta`
/// [scene units]. Moves with the same non-zero `dragId` merge into one command: a drag is
/// one undo step.
std::unique_ptr<Command> moveElements(const ComponentPath& path, std::vector<std::string> ids,
                                      model::Point delta, long dragId = 0);

/// How alignElements lines elements up, on their positions (the symbols' centres).
enum class Alignment {
  Left,                    ///< to the smallest x
  Centre,                  ///< to the middle of the smallest and largest x
  Right,                   ///< to the largest x
  Top,                     ///< to the smallest y
  Middle,                  ///< to the middle of the smallest and largest y
  Bottom,                  ///< to the largest y
  DistributeHorizontally,  ///< x evenly spaced between the outermost, in their x order
  DistributeVertically,    ///< y evenly spaced between the outermost, in their y order
};
/// Aligns (at least two) or distributes (at least three) elements in one command, as a move of
/// each: the bend points of a bond or link whose two ends move alike move with them. Undo restores
/// them.
std::unique_ptr<Command> alignElements(const ComponentPath& path, std::vector<std::string> ids,
                                       Alignment alignment);

/// Rotates elements by `degrees` (clockwise) about their own positions.
std::unique_ptr<Command> rotateElements(const ComponentPath& path, std::vector<std::string> ids,
                                        double degrees);

/// Sets (or, with a null value, removes) one property ("C", "expr", "ref", ...).
std::unique_ptr<Command> setElementProperty(const ComponentPath& path, const std::string& id,
                                            const std::string& key, model::Value value);
/// Sets the label, vector size, signal inputs or overrides: the whole element except its id
/// and kind is replaced by `element`'s.
std::unique_ptr<Command> editElement(const ComponentPath& path, const std::string& id,
                                     model::Element element);
/// Renames an element; bonds, signal links and outputs that name it follow.
std::unique_ptr<Command> renameElement(const ComponentPath& path, const std::string& id,
                                       const std::string& newId);

// Bonds and signal links ----------------------------------------------------------------

std::unique_ptr<Command> addBond(const ComponentPath& path, model::Bond bond);
/// Swaps from and to (the half-arrow's direction) and reverses the bend points.
std::unique_ptr<Command> reverseBond(const ComponentPath& path, int bondIndex);
std::unique_ptr<Command> setBondPoints(const ComponentPath& path, int bondIndex,
                                       std::vector<model::Point> points);
std::unique_ptr<Command> addSignal(const ComponentPath& path, model::SignalLink link);
std::unique_ptr<Command> setSignalPoints(const ComponentPath& path, int signalIndex,
                                         std::vector<model::Point> points);

// Connections between bundles ------------------------------------------------------------

/// The component an instance element of `component` (inside the document `top`) refers to,
/// for the checks that need it (a connection's bundles). Throws InputError naming the
/// reference when it does not resolve.
using InstanceResolver = std::function<std::shared_ptr<const model::Component>(
    const model::Component& component, const model::Component& top,
    const model::Element& instance)>;
/// Resolves as the build does: "#Name" from the definitions of `component` (then of `top`),
/// "library:" references under `libraryDirs`, other paths relative to `file` (the document's
/// file, "" when unsaved).
InstanceResolver libraryResolver(std::string file, std::vector<std::string> libraryDirs);

/// Adds a connection between two bundles ("instance.bundle", or an own bundle's id), checked
/// as the build checks it (model/bundle_connection.h: both ends are bundles of one type with
/// the same members, each member given by one side and taken by the other) and refused when a
/// bundle whose bonds or inputs it reaches is connected already; the message names both ends.
/// `resolve` finds the instances' components (for the checks, at every apply).
std::unique_ptr<Command> addConnection(const ComponentPath& path, model::Connection connection,
                                       InstanceResolver resolve);
std::unique_ptr<Command> setConnectionPoints(const ComponentPath& path, int connectionIndex,
                                             std::vector<model::Point> points);

// Component-level data ------------------------------------------------------------------

/// Replaces the parameter list (the parameter dialog edits them together).
std::unique_ptr<Command> setParameters(const ComponentPath& path,
                                       std::vector<model::Parameter> parameters);
std::unique_ptr<Command> setOutputs(const ComponentPath& path, std::vector<model::Output> outputs);
/// Adds output `output` at the end of the list ("Add output 'x'").
std::unique_ptr<Command> addOutput(const ComponentPath& path, model::Output output);
/// Replaces output `name` by `output` (expression, unit, and name: plot columns that name
/// the output follow a new name).
std::unique_ptr<Command> editOutput(const ComponentPath& path, const std::string& name,
                                    model::Output output);
/// Renames output `name`; plot columns (x and y of every series) that name it follow.
std::unique_ptr<Command> renameOutput(const ComponentPath& path, const std::string& name,
                                      const std::string& newName);
/// Removes output `name` (plots that use it keep their series, shown as missing).
std::unique_ptr<Command> removeOutput(const ComponentPath& path, const std::string& name);
/// An output name for the variable `variable` ("mass.f" -> "mass_f", "b.p[1]" -> "b_p_1")
/// that no output of `component` uses yet.
std::string freshOutputName(const model::Component& component, const std::string& variable);
std::unique_ptr<Command> setPlots(const ComponentPath& path, std::vector<model::PlotSpec> plots);
std::unique_ptr<Command> setRunSettings(const ComponentPath& path, model::RunSettings run);
std::unique_ptr<Command> setNameAndDescription(const ComponentPath& path, std::string name,
                                               std::string description);
/// Sets the document's drawing settings (the top component's layout, saved in its file): View >
/// Orthogonal lines. Announced as a Change::Kind::Component of the top component.
std::unique_ptr<Command> setLayout(model::Layout layout);

// Clipboard -----------------------------------------------------------------------------

/// The media type of copied fragments on the clipboard (beside the same text as plain text).
inline constexpr const char* kFragmentMimeType = "application/x-ergon-bgm-fragment";
/// The selection as text (a .bgm document holding the selected elements, the bonds, signal
/// links and connections between bundles with both ends among them, and the parameters and
/// local definitions they use), for the clipboard; works between documents.
std::string copyToText(const model::Component& component, const Selection& selection);
/// Pastes clipboard text, moving the pasted elements by `offset`; clashing ids are renamed
/// (the bonds, links and connections follow). One command. Throws InputError when the text
/// is not a copied fragment.
std::unique_ptr<Command> paste(const ComponentPath& path, const std::string& text,
                               model::Point offset);
/// Pastes clipboard text so that the centre of its elements' positions (the middle of their
/// box) lands at `centre` [scene units]; with `grid` > 0 the move is a whole number of grid
/// steps (elements on the grid stay on it), the nearest to that.
std::unique_ptr<Command> pasteAt(const ComponentPath& path, const std::string& text,
                                 model::Point centre, double grid = 0.0);
/// Ids the last apply() of a paste command created (to select them).
std::vector<std::string> pastedElementIds(const Command& pasteCommand);

// Hierarchy -----------------------------------------------------------------------------

/// Makes a component from the selected elements: a new definition `name` (in the
/// definitions of the component at `path`, where the instance's "#name" is looked up; the
/// top document's for the top component) holds them and the bonds and links among them; each
/// bond or link to an unselected element becomes an external port of the definition
/// (PowerPort, SignalInput or SignalOutput, named after the element outside) and a
/// connection to the new instance `instanceId` placed at the selection's centre, with the
/// same power direction. Parameters the moved elements use are copied into the definition
/// and set from the outer values through the instance's overrides; outputs that name moved
/// elements ("spring.q") name them through the instance ("cell.spring.q").
std::unique_ptr<Command> makeComponent(const ComponentPath& path, const Selection& selection,
                                       const std::string& name, const std::string& instanceId);

}  // namespace ergon::edit
