#include "remove_items.h"

#include <set>

#include "document_checks.h"

namespace ergon::edit {

namespace {

// Removes the items whose indices `picked` holds (ascending) and returns them with their
// indices.
template <typename T>
std::vector<std::pair<int, T>> takeOut(std::vector<T>& items, const std::set<int>& picked) {
  std::vector<std::pair<int, T>> taken;
  std::vector<T> kept;
  for (size_t i = 0; i < items.size(); ++i) {
    if (picked.count(static_cast<int>(i)))
      taken.emplace_back(static_cast<int>(i), std::move(items[i]));
    else
      kept.push_back(std::move(items[i]));
  }
  items = std::move(kept);
  return taken;
}

// Puts removed items back at their indices (ascending order makes each index right).
template <typename T>
void putBack(std::vector<T>& items, const std::vector<std::pair<int, T>>& taken) {
  for (const auto& [index, item] : taken)
    items.insert(items.begin() + index, item);
}

// The indices of the links that are picked or touch a removed element.
template <typename Link>
std::set<int> linksToRemove(const std::vector<Link>& links, const std::vector<int>& picked,
                            const std::set<std::string>& elements, const ComponentPath& path,
                            const char* word) {
  std::set<int> indices;
  for (int index : picked) {
    if (index < 0 || static_cast<size_t>(index) >= links.size())
      failAt(path, "", std::string("there is no ") + word + " #" + std::to_string(index + 1));
    indices.insert(index);
  }
  for (size_t i = 0; i < links.size(); ++i)
    if (elements.count(links[i].from.element) || elements.count(links[i].to.element))
      indices.insert(static_cast<int>(i));
  return indices;
}

}  // namespace

RemoveItemsCommand::RemoveItemsCommand(ComponentPath path, Selection selection)
    : path_(std::move(path)), selection_(std::move(selection)) {}

std::string RemoveItemsCommand::text() const {
  size_t n = selection_.elements.size() + selection_.bonds.size() + selection_.signals.size() +
             selection_.connections.size();
  if (selection_.elements.size() == 1 && n == 1)
    return "Delete element '" + selection_.elements[0] + "'";
  return "Delete " + std::to_string(n) + (n == 1 ? " item" : " items");
}

void RemoveItemsCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  // Everything named must exist before anything goes.
  std::set<std::string> ids(selection_.elements.begin(), selection_.elements.end());
  std::set<int> elementIndices;
  for (const auto& id : ids) {
    int index = elementIndex(component, id);
    if (index < 0) failAt(path_, id, "no such element");
    elementIndices.insert(index);
  }
  auto bondIndices = linksToRemove(component.bonds, selection_.bonds, ids, path_, "bond");
  auto signalIndices =
      linksToRemove(component.signals, selection_.signals, ids, path_, "signal link");
  auto connectionIndices =
      linksToRemove(component.connections, selection_.connections, ids, path_, "connection");

  // Take them out, keeping each with its index.
  elements_ = takeOut(component.elements, elementIndices);
  bonds_ = takeOut(component.bonds, bondIndices);
  signals_ = takeOut(component.signals, signalIndices);
  connections_ = takeOut(component.connections, connectionIndices);
}

void RemoveItemsCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  putBack(component.elements, elements_);
  putBack(component.bonds, bonds_);
  putBack(component.signals, signals_);
  putBack(component.connections, connections_);
}

std::vector<Change> RemoveItemsCommand::changes() const {
  std::vector<std::string> ids;
  for (const auto& [index, element] : elements_)
    ids.push_back(element.id);
  return {Change{Change::Kind::Elements, path_, ids}, Change{Change::Kind::Bonds, path_, {}}};
}

}  // namespace ergon::edit
