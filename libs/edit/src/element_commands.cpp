#include "element_commands.h"

#include <cmath>
#include <set>

#include "document_checks.h"
#include "ergon/base/error.h"

namespace ergon::edit {

namespace {

// "element 'x'" or "3 elements", for the menu texts.
std::string elementsText(const std::vector<std::string>& ids) {
  return ids.size() == 1 ? "element '" + ids[0] + "'" : std::to_string(ids.size()) + " elements";
}

// The elements `ids` of `component`, each required to exist.
std::vector<model::Element*> requireElements(model::Component& component, const ComponentPath& path,
                                             const std::vector<std::string>& ids) {
  std::vector<model::Element*> elements;
  for (const auto& id : ids)
    elements.push_back(&requireElement(component, path, id));
  return elements;
}

// An angle brought into [0, 360) degrees.
double normalizedDegrees(double degrees) {
  double a = std::fmod(degrees, 360.0);
  if (a < 0.0) a += 360.0;
  return a == 360.0 ? 0.0 : a;
}

}  // namespace

// Adding ----------------------------------------------------------------------------------

AddElementCommand::AddElementCommand(ComponentPath path, model::Element element)
    : path_(std::move(path)), element_(std::move(element)) {}

std::string AddElementCommand::text() const {
  return "Add " + model::kindName(element_.kind) + (id_.empty() ? "" : " '" + id_ + "'");
}

void AddElementCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  // The id: the element's own when free, else a fresh one from the kind's name.
  model::Element element = element_;
  if (element.id.empty() || component.findElement(element.id))
    element.id = freshId(component, idStem(element.kind));
  checkFreeId(component, path_, element.id);
  checkElementFields(element, path_);
  id_ = element.id;
  component.elements.push_back(std::move(element));
}

void AddElementCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  ERGON_ASSERT(!component.elements.empty() && component.elements.back().id == id_);
  component.elements.pop_back();
}

std::vector<Change> AddElementCommand::changes() const {
  return {Change{Change::Kind::Elements, path_, {id_}}};
}

// Moving ----------------------------------------------------------------------------------

MoveElementsCommand::MoveElementsCommand(ComponentPath path, std::vector<std::string> ids,
                                         model::Point delta, long dragId)
    : path_(std::move(path)), delta_(delta), dragId_(dragId) {
  // Each id once, in the order given.
  std::set<std::string> seen;
  for (auto& id : ids)
    if (seen.insert(id).second) ids_.push_back(std::move(id));
}

std::string MoveElementsCommand::text() const {
  return "Move " + elementsText(ids_);
}

void MoveElementsCommand::plan(const model::Component& component) {
  // Element positions.
  std::set<std::string> moved(ids_.begin(), ids_.end());
  for (const auto& id : ids_) {
    model::Point p = component.findElement(id)->position;
    before_.push_back(p);
    after_.push_back({p.x + delta_.x, p.y + delta_.y});
  }
  // Bend points of the bonds and links whose two ends move.
  auto planLinks = [&](const auto& links, std::vector<Points>& out) {
    for (size_t i = 0; i < links.size(); ++i) {
      const auto& link = links[i];
      if (link.points.empty() || !moved.count(link.from.element) || !moved.count(link.to.element))
        continue;
      Points points{static_cast<int>(i), link.points, link.points};
      for (auto& p : points.after)
        p = {p.x + delta_.x, p.y + delta_.y};
      out.push_back(std::move(points));
    }
  };
  planLinks(component.bonds, bonds_);
  planLinks(component.signals, signals_);
  planned_ = true;
}

void MoveElementsCommand::write(model::Component& component, bool after) const {
  for (size_t i = 0; i < ids_.size(); ++i)
    component.findElement(ids_[i])->position = after ? after_[i] : before_[i];
  for (const auto& points : bonds_)
    component.bonds[static_cast<size_t>(points.index)].points =
        after ? points.after : points.before;
  for (const auto& points : signals_)
    component.signals[static_cast<size_t>(points.index)].points =
        after ? points.after : points.before;
}

void MoveElementsCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  requireElements(component, path_, ids_);
  if (!planned_) plan(component);
  write(component, true);
}

void MoveElementsCommand::revert(model::Component& top) {
  write(componentAt(top, path_), false);
}

std::vector<Change> MoveElementsCommand::changes() const {
  std::vector<Change> changes{Change{Change::Kind::Elements, path_, ids_}};
  if (!bonds_.empty() || !signals_.empty())
    changes.push_back(Change{Change::Kind::Bonds, path_, {}});
  return changes;
}

bool MoveElementsCommand::mergeWith(const Command& next) {
  // Only a later step of the same drag: the same elements, links and component.
  const auto* move = dynamic_cast<const MoveElementsCommand*>(&next);
  if (!move || move->path_ != path_ || move->ids_ != ids_ || !planned_ || !move->planned_)
    return false;
  auto sameLinks = [](const std::vector<Points>& a, const std::vector<Points>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].index != b[i].index) return false;
    return true;
  };
  if (!sameLinks(bonds_, move->bonds_) || !sameLinks(signals_, move->signals_)) return false;

  // Keep the old coordinates, take the newest.
  after_ = move->after_;
  for (size_t i = 0; i < bonds_.size(); ++i)
    bonds_[i].after = move->bonds_[i].after;
  for (size_t i = 0; i < signals_.size(); ++i)
    signals_[i].after = move->signals_[i].after;
  delta_ = {delta_.x + move->delta_.x, delta_.y + move->delta_.y};
  return true;
}

// Rotating --------------------------------------------------------------------------------

RotateElementsCommand::RotateElementsCommand(ComponentPath path, std::vector<std::string> ids,
                                             double degrees)
    : path_(std::move(path)), degrees_(degrees) {
  std::set<std::string> seen;
  for (auto& id : ids)
    if (seen.insert(id).second) ids_.push_back(std::move(id));
}

std::string RotateElementsCommand::text() const {
  return "Rotate " + elementsText(ids_);
}

void RotateElementsCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  if (!std::isfinite(degrees_)) failAt(path_, "", "the rotation angle must be finite");
  auto elements = requireElements(component, path_, ids_);
  // Old angles kept, new ones in [0, 360).
  before_.clear();
  for (model::Element* element : elements) {
    before_.push_back(element->rotation);
    element->rotation = normalizedDegrees(element->rotation + degrees_);
  }
}

void RotateElementsCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  for (size_t i = 0; i < ids_.size(); ++i)
    component.findElement(ids_[i])->rotation = before_[i];
}

std::vector<Change> RotateElementsCommand::changes() const {
  return {Change{Change::Kind::Elements, path_, ids_}};
}

// Replacing fields ------------------------------------------------------------------------

ReplaceElementCommand::ReplaceElementCommand(
    ComponentPath path, std::string id, std::string text,
    std::function<model::Element(const model::Element&)> change)
    : path_(std::move(path)),
      id_(std::move(id)),
      text_(std::move(text)),
      change_(std::move(change)) {}

void ReplaceElementCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  model::Element& element = requireElement(component, path_, id_);
  // The new element keeps the id and the kind; it is checked before it replaces the old.
  if (!after_) {
    model::Element changed = change_(element);
    changed.id = element.id;
    changed.kind = element.kind;
    checkElementFields(changed, path_);
    after_ = std::move(changed);
    before_ = element;
  }
  element = *after_;
}

void ReplaceElementCommand::revert(model::Component& top) {
  requireElement(componentAt(top, path_), path_, id_) = *before_;
}

std::vector<Change> ReplaceElementCommand::changes() const {
  return {Change{Change::Kind::Elements, path_, {id_}}};
}

}  // namespace ergon::edit
