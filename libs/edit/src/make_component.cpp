#include "make_component.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "document_checks.h"
#include "expression_names.h"
#include "local_definitions.h"

namespace ergon::edit {

namespace {

bool isTwoPortFamily(model::ElementKind kind) {
  return model::powerPortNames(kind).size() == 2;
}

// The vector size of a power port made for a bond between `inside` and `outside`: the size
// of the end that states it plainly (not an instance, not a transformer family element,
// whose port sizes may come from their moduli).
int portDim(const model::Element& inside, const model::Element* outside) {
  auto plain = [](const model::Element& e) {
    return e.kind != model::ElementKind::Component && !isTwoPortFamily(e.kind);
  };
  if (plain(inside)) return inside.dim;
  if (outside && plain(*outside)) return outside->dim;
  return inside.dim;
}

// "force" or "tf_p2": a port name after the end outside the selection.
std::string nameAfter(const model::Endpoint& end) {
  return end.port.empty() ? end.element : end.element + "_" + end.port;
}

}  // namespace

MakeComponentCommand::MakeComponentCommand(ComponentPath path, Selection selection,
                                           std::string name, std::string instanceId)
    : path_(std::move(path)),
      selection_(std::move(selection)),
      name_(std::move(name)),
      instanceId_(std::move(instanceId)) {}

std::string MakeComponentCommand::text() const {
  return "Make component '" + name_ + "'";
}

model::Component MakeComponentCommand::build(const model::Component& component) const {
  // Checks: a new definition name, existing elements, a free instance id.
  if (!model::isIdentifier(name_))
    failAt(path_, "", "component name \"" + name_ + "\" is not an identifier");
  if (component.definitions.count(name_))
    failAt(path_, "", "there is a definition \"" + name_ + "\" already");
  if (selection_.elements.empty()) failAt(path_, "", "no elements selected to make a component of");
  std::set<std::string> ids(selection_.elements.begin(), selection_.elements.end());
  for (const auto& id : ids) {
    const model::Element* element = component.findElement(id);
    if (!element) failAt(path_, id, "no such element");
    // A definition's own ports stay where its instances connect to them.
    const bool port = element->kind == model::ElementKind::PowerPort ||
                      element->kind == model::ElementKind::SignalInput ||
                      element->kind == model::ElementKind::SignalOutput;
    if (port && !path_.empty())
      failAt(path_, id, "a port of the component cannot move into a new component");
  }
  if (!model::isIdentifier(instanceId_))
    failAt(path_, "", "element id \"" + instanceId_ + "\" is not an identifier");
  if (component.findElement(instanceId_) && !ids.count(instanceId_))
    failAt(path_, instanceId_, "the id is already used");

  // The definition holds the selected elements in their order; the outer component keeps the
  // others, with the instance where the first selected element was.
  model::Component definition;
  definition.name = name_;
  model::Component outer = component;
  outer.elements.clear();
  outer.bonds.clear();
  outer.signals.clear();
  model::Element instance;
  instance.id = instanceId_;
  instance.kind = model::ElementKind::Component;
  instance.properties["ref"] = "#" + name_;
  int instanceIndex = -1;
  for (const auto& element : component.elements) {
    if (!ids.count(element.id)) {
      outer.elements.push_back(element);
      continue;
    }
    if (instanceIndex < 0) instanceIndex = static_cast<int>(outer.elements.size());
    definition.elements.push_back(element);
  }

  // Port names: after the element outside, unique among the definition's ids.
  std::set<std::string> taken(ids.begin(), ids.end());
  auto uniqueName = [&](const std::string& base) {
    std::string name = base;
    for (int n = 2; taken.count(name); ++n)
      name = base + std::to_string(n);
    taken.insert(name);
    return name;
  };
  std::vector<model::Element> ports;
  auto makePort = [&](model::ElementKind kind, const model::Endpoint& outside, int dim) {
    model::Element port;
    port.id = uniqueName(nameAfter(outside));
    port.kind = kind;
    port.dim = dim;
    if (const model::Element* e = component.findElement(outside.element))
      port.position = e->position;
    ports.push_back(port);
    return port.id;
  };

  // Bonds: inside ones move; a crossing one becomes a bond to a power port inside and a bond
  // to "instance.port" outside, pointing the same way.
  for (const auto& bond : component.bonds) {
    bool from = ids.count(bond.from.element), to = ids.count(bond.to.element);
    if (from && to) {
      definition.bonds.push_back(bond);
    } else if (!from && !to) {
      outer.bonds.push_back(bond);
    } else {
      const model::Endpoint& in = from ? bond.from : bond.to;
      const model::Endpoint& out = from ? bond.to : bond.from;
      std::string port =
          makePort(model::ElementKind::PowerPort, out,
                   portDim(*component.findElement(in.element), component.findElement(out.element)));
      model::Bond inner{bond.from, bond.to, {}};
      (from ? inner.to : inner.from) = model::Endpoint{port, ""};
      model::Bond outside = bond;
      (from ? outside.from : outside.to) = model::Endpoint{instanceId_, port};
      definition.bonds.push_back(std::move(inner));
      outer.bonds.push_back(std::move(outside));
    }
  }

  // Signal links: a crossing one goes through an input or output block of the definition,
  // one per source (a source feeding several inputs needs one port).
  std::map<std::string, std::string> inputFor, outputFor;  // by source text
  for (const auto& link : component.signals) {
    bool from = ids.count(link.from.element), to = ids.count(link.to.element);
    if (from && to) {
      definition.signals.push_back(link);
    } else if (!from && !to) {
      outer.signals.push_back(link);
    } else if (to) {
      // From outside: the source feeds an input port of the instance.
      auto [it, made] = inputFor.try_emplace(link.from.text());
      if (made) it->second = makePort(model::ElementKind::SignalInput, link.from, 1);
      definition.signals.push_back({{it->second, ""}, link.to, {}});
      outer.signals.push_back({link.from, {instanceId_, it->second}, link.points});
    } else {
      // To outside: the inside source leaves through an output port.
      auto [it, made] = outputFor.try_emplace(link.from.text());
      if (made) {
        it->second = makePort(model::ElementKind::SignalOutput, link.to, 1);
        definition.signals.push_back({link.from, {it->second, ""}, {}});
      }
      outer.signals.push_back({{instanceId_, it->second}, link.to, link.points});
    }
  }
  definition.elements.insert(definition.elements.end(), ports.begin(), ports.end());

  // Parameters the moved elements use, set from the outer ones by the instance.
  definition.parameters = parametersUsedBy(component, definition.elements);
  for (const auto& p : definition.parameters)
    instance.overrides[p.name] = p.name;

  // Local definitions the moved instances refer to ("#Name") go with them.
  definition.definitions = localDefinitionsUsedBy(component, definition.elements);

  // The instance at the centre of the selection's bounding box.
  double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, y0 = inf, x1 = -inf, y1 = -inf;
  for (const auto& id : ids) {
    const model::Point& p = component.findElement(id)->position;
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  instance.position = {(x0 + x1) / 2, (y0 + y1) / 2};
  outer.elements.insert(outer.elements.begin() + instanceIndex, std::move(instance));

  // Outputs and plot columns name the moved elements through the instance.
  auto isParameter = [&](const std::string& n) { return component.findParameter(n) != nullptr; };
  auto always = [](const std::string&) { return true; };
  for (const auto& id : ids) {
    const std::string through = instanceId_ + "." + id;
    for (auto& output : outer.outputs)
      output.expr = renameReferences(output.expr, id, through, isParameter);
    for (auto& plot : outer.plots)
      for (auto& series : plot.series) {
        series.y = renameReferences(series.y, id, through, always);
        series.x = renameReferences(series.x, id, through, always);
      }
  }

  outer.definitions[name_] = std::make_shared<model::Component>(std::move(definition));
  return outer;
}

void MakeComponentCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  if (!after_) {
    model::Component made = build(component);
    // Inside a definition, the top's outputs and plot columns that name moved elements
    // through instances ("cell.spring.q") go through the new one ("cell.wall.spring.q").
    if (!path_.empty()) {
      topBefore_ = TopNames{top.outputs, top.plots};
      TopNames names = *topBefore_;
      for (const auto& instance : instanceNames(top, path_))
        for (const auto& id : selection_.elements) {
          const std::string from = instance + "." + id;
          const std::string to = instance + "." + instanceId_ + "." + id;
          for (auto& output : names.outputs)
            output.expr = renameReferences(output.expr, from, to);
          for (auto& plot : names.plots)
            for (auto& series : plot.series) {
              series.y = renameReferences(series.y, from, to);
              series.x = renameReferences(series.x, from, to);
            }
        }
      topAfter_ = std::move(names);
    }
    before_ = component;
    after_ = std::move(made);
  }
  component = *after_;
  if (topAfter_) {
    top.outputs = topAfter_->outputs;
    top.plots = topAfter_->plots;
  }
}

void MakeComponentCommand::revert(model::Component& top) {
  componentAt(top, path_) = *before_;
  if (topBefore_) {
    top.outputs = topBefore_->outputs;
    top.plots = topBefore_->plots;
  }
}

std::vector<Change> MakeComponentCommand::changes() const {
  std::vector<std::string> ids = selection_.elements;
  ids.push_back(instanceId_);
  return {Change{Change::Kind::Elements, path_, ids}, Change{Change::Kind::Bonds, path_, {}},
          Change{Change::Kind::Component, path_, {}}, Change{Change::Kind::Definitions, path_, {}}};
}

}  // namespace ergon::edit
