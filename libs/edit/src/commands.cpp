// The factory functions of commands.h: each makes the command class that does the work.

#include "ergon/edit/commands.h"

#include <cctype>
#include <cmath>

#include "component_data_commands.h"
#include "connection_commands.h"
#include "document_checks.h"
#include "element_commands.h"
#include "ergon/base/error.h"
#include "link_commands.h"
#include "make_component.h"
#include "output_commands.h"
#include "paste_command.h"
#include "remove_items.h"
#include "rename_element.h"

namespace ergon::edit {

// Elements --------------------------------------------------------------------------------

std::unique_ptr<Command> addElement(const ComponentPath& path, model::Element element) {
  return std::make_unique<AddElementCommand>(path, std::move(element));
}

std::string addedElementId(const Command& addElementCommand) {
  const auto* add = dynamic_cast<const AddElementCommand*>(&addElementCommand);
  if (!add) throw InternalError("addedElementId: not an addElement command");
  return add->id();
}

std::unique_ptr<Command> removeItems(const ComponentPath& path, const Selection& selection) {
  return std::make_unique<RemoveItemsCommand>(path, selection);
}

std::unique_ptr<Command> moveElements(const ComponentPath& path, std::vector<std::string> ids,
                                      model::Point delta, long dragId) {
  return std::make_unique<MoveElementsCommand>(path, std::move(ids), delta, dragId);
}

std::unique_ptr<Command> alignElements(const ComponentPath& path, std::vector<std::string> ids,
                                       Alignment alignment) {
  const bool distribute = alignment == Alignment::DistributeHorizontally ||
                          alignment == Alignment::DistributeVertically;
  const std::string text =
      std::string(distribute ? "Distribute " : "Align ") + std::to_string(ids.size()) + " elements";
  MoveElementsCommand::Layout layout = [path, alignment,
                                        distribute](const std::vector<model::Point>& positions) {
    if (positions.size() < (distribute ? 3u : 2u))
      failAt(path, "",
             distribute ? "distribute needs at least three elements"
                        : "align needs at least two elements");
    return alignedPositions(positions, alignment);
  };
  return std::make_unique<MoveElementsCommand>(path, std::move(ids), std::move(layout), text);
}

std::unique_ptr<Command> rotateElements(const ComponentPath& path, std::vector<std::string> ids,
                                        double degrees) {
  return std::make_unique<RotateElementsCommand>(path, std::move(ids), degrees);
}

std::unique_ptr<Command> setElementProperty(const ComponentPath& path, const std::string& id,
                                            const std::string& key, model::Value value) {
  // A null value removes the property.
  return std::make_unique<ReplaceElementCommand>(
      path, id, "Set " + key + " of '" + id + "'",
      [key, value = std::move(value)](const model::Element& element) {
        model::Element changed = element;
        if (value.is_null())
          changed.properties.erase(key);
        else
          changed.properties[key] = value;
        return changed;
      });
}

std::unique_ptr<Command> editElement(const ComponentPath& path, const std::string& id,
                                     model::Element element) {
  return std::make_unique<ReplaceElementCommand>(
      path, id, "Edit '" + id + "'",
      [element = std::move(element)](const model::Element&) { return element; });
}

std::unique_ptr<Command> renameElement(const ComponentPath& path, const std::string& id,
                                       const std::string& newId) {
  return std::make_unique<RenameElementCommand>(path, id, newId);
}

// Bonds and signal links ------------------------------------------------------------------

std::unique_ptr<Command> addBond(const ComponentPath& path, model::Bond bond) {
  return std::make_unique<AddBondCommand>(path, std::move(bond));
}

std::unique_ptr<Command> reverseBond(const ComponentPath& path, int bondIndex) {
  return std::make_unique<ReverseBondCommand>(path, bondIndex);
}

std::unique_ptr<Command> setBondPoints(const ComponentPath& path, int bondIndex,
                                       std::vector<model::Point> points) {
  return std::make_unique<SetPointsCommand<model::Bond>>(path, bondIndex, std::move(points));
}

std::unique_ptr<Command> addSignal(const ComponentPath& path, model::SignalLink link) {
  return std::make_unique<AddSignalCommand>(path, std::move(link));
}

std::unique_ptr<Command> setSignalPoints(const ComponentPath& path, int signalIndex,
                                         std::vector<model::Point> points) {
  return std::make_unique<SetPointsCommand<model::SignalLink>>(path, signalIndex,
                                                               std::move(points));
}

// Connections between bundles --------------------------------------------------------------

std::unique_ptr<Command> addConnection(const ComponentPath& path, model::Connection connection,
                                       InstanceResolver resolve) {
  return std::make_unique<AddConnectionCommand>(path, std::move(connection), std::move(resolve));
}

std::unique_ptr<Command> setConnectionPoints(const ComponentPath& path, int connectionIndex,
                                             std::vector<model::Point> points) {
  return std::make_unique<SetPointsCommand<model::Connection>>(path, connectionIndex,
                                                               std::move(points));
}

// Component-level data --------------------------------------------------------------------

std::unique_ptr<Command> setParameters(const ComponentPath& path,
                                       std::vector<model::Parameter> parameters) {
  return std::make_unique<SetComponentDataCommand<std::vector<model::Parameter>>>(
      path, "Edit parameters", std::move(parameters),
      [](const model::Component& c) { return c.parameters; },
      [](model::Component& c, const std::vector<model::Parameter>& v) { c.parameters = v; },
      checkParameters);
}

std::unique_ptr<Command> setOutputs(const ComponentPath& path, std::vector<model::Output> outputs) {
  return std::make_unique<SetComponentDataCommand<std::vector<model::Output>>>(
      path, "Edit outputs", std::move(outputs), [](const model::Component& c) { return c.outputs; },
      [](model::Component& c, const std::vector<model::Output>& v) { c.outputs = v; },
      checkOutputs);
}

namespace {

// Plot columns (x and y of every series) that read `from` read `to` instead.
void renameColumns(std::vector<model::PlotSpec>& plots, const std::string& from,
                   const std::string& to) {
  for (auto& plot : plots)
    for (auto& series : plot.series) {
      if (series.x == from) series.x = to;
      if (series.y == from) series.y = to;
    }
}

}  // namespace

std::unique_ptr<Command> addOutput(const ComponentPath& path, model::Output output) {
  const std::string text = "Add output '" + output.name + "'";
  return std::make_unique<OutputListCommand>(
      path, text,
      [output = std::move(output)](std::vector<model::Output>& outputs,
                                   std::vector<model::PlotSpec>&) { outputs.push_back(output); });
}

std::unique_ptr<Command> editOutput(const ComponentPath& path, const std::string& name,
                                    model::Output output) {
  const std::string text = output.name == name
                               ? "Edit output '" + name + "'"
                               : "Rename output '" + name + "' to '" + output.name + "'";
  return std::make_unique<OutputListCommand>(
      path, text,
      [path, name, output = std::move(output)](std::vector<model::Output>& outputs,
                                               std::vector<model::PlotSpec>& plots) {
        outputs[requireOutput(outputs, path, name)] = output;
        if (output.name != name) renameColumns(plots, name, output.name);
      });
}

std::unique_ptr<Command> renameOutput(const ComponentPath& path, const std::string& name,
                                      const std::string& newName) {
  return std::make_unique<OutputListCommand>(
      path, "Rename output '" + name + "' to '" + newName + "'",
      [path, name, newName](std::vector<model::Output>& outputs,
                            std::vector<model::PlotSpec>& plots) {
        outputs[requireOutput(outputs, path, name)].name = newName;
        renameColumns(plots, name, newName);
      });
}

std::unique_ptr<Command> removeOutput(const ComponentPath& path, const std::string& name) {
  return std::make_unique<OutputListCommand>(
      path, "Remove output '" + name + "'",
      [path, name](std::vector<model::Output>& outputs, std::vector<model::PlotSpec>&) {
        outputs.erase(outputs.begin() +
                      static_cast<std::ptrdiff_t>(requireOutput(outputs, path, name)));
      });
}

std::string freshOutputName(const model::Component& component, const std::string& variable) {
  // Every run of characters that is not part of an identifier becomes one '_'.
  std::string base;
  for (char c : variable) {
    const bool word = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
    if (word)
      base += c;
    else if (!base.empty() && base.back() != '_')
      base += '_';
  }
  while (!base.empty() && base.back() == '_')
    base.pop_back();
  if (base.empty() || std::isdigit(static_cast<unsigned char>(base[0])) != 0) base = "y" + base;
  // The first of base, base_2, base_3, ... that no output uses.
  auto taken = [&](const std::string& name) {
    for (const auto& o : component.outputs)
      if (o.name == name) return true;
    return false;
  };
  std::string name = base;
  for (int n = 2; taken(name); ++n)
    name = base + "_" + std::to_string(n);
  return name;
}

std::unique_ptr<Command> setPlots(const ComponentPath& path, std::vector<model::PlotSpec> plots) {
  return std::make_unique<SetComponentDataCommand<std::vector<model::PlotSpec>>>(
      path, "Edit plots", std::move(plots), [](const model::Component& c) { return c.plots; },
      [](model::Component& c, const std::vector<model::PlotSpec>& v) { c.plots = v; }, checkPlots);
}

std::unique_ptr<Command> setRunSettings(const ComponentPath& path, model::RunSettings run) {
  return std::make_unique<SetComponentDataCommand<model::RunSettings>>(
      path, "Edit run settings", run, [](const model::Component& c) { return c.run; },
      [](model::Component& c, const model::RunSettings& v) { c.run = v; }, checkRunSettings);
}

std::unique_ptr<Command> setNameAndDescription(const ComponentPath& path, std::string name,
                                               std::string description) {
  return std::make_unique<SetComponentDataCommand<Title>>(
      path, "Edit name and description", Title{std::move(name), std::move(description)},
      [](const model::Component& c) {
        return Title{c.name, c.description};
      },
      [](model::Component& c, const Title& v) {
        c.name = v.name;
        c.description = v.description;
      },
      nullptr);
}

std::unique_ptr<Command> setLayout(model::Layout layout) {
  const char* text =
      layout.routing == model::Routing::Orthogonal ? "Orthogonal lines" : "Straight lines";
  return std::make_unique<SetComponentDataCommand<model::Layout>>(
      ComponentPath{}, text, layout, [](const model::Component& c) { return c.layout; },
      [](model::Component& c, const model::Layout& v) { c.layout = v; }, nullptr);
}

// Clipboard -------------------------------------------------------------------------------

std::unique_ptr<Command> paste(const ComponentPath& path, const std::string& text,
                               model::Point offset) {
  return std::make_unique<PasteCommand>(path, parseFragment(text), offset);
}

std::unique_ptr<Command> pasteAt(const ComponentPath& path, const std::string& text,
                                 model::Point centre, double grid) {
  // The move from the fragment's centre to `centre`, in whole grid steps when asked.
  model::Component fragment = parseFragment(text);
  const model::Point from = fragmentCentre(fragment);
  model::Point offset{centre.x - from.x, centre.y - from.y};
  if (grid > 0) offset = {std::round(offset.x / grid) * grid, std::round(offset.y / grid) * grid};
  return std::make_unique<PasteCommand>(path, std::move(fragment), offset);
}

std::vector<std::string> pastedElementIds(const Command& pasteCommand) {
  const auto* paste = dynamic_cast<const PasteCommand*>(&pasteCommand);
  if (!paste) throw InternalError("pastedElementIds: not a paste command");
  return paste->ids();
}

// Hierarchy -------------------------------------------------------------------------------

std::unique_ptr<Command> makeComponent(const ComponentPath& path, const Selection& selection,
                                       const std::string& name, const std::string& instanceId) {
  return std::make_unique<MakeComponentCommand>(path, selection, name, instanceId);
}

}  // namespace ergon::edit
