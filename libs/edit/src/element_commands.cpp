#include "element_commands.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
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

MoveElementsCommand::MoveElementsCommand(ComponentPath path, std::vector<std::string> ids,
                                         Layout layout, std::string text)
    : MoveElementsCommand(std::move(path), std::move(ids), {}, 0) {
  layout_ = std::move(layout);
  text_ = std::move(text);
}

std::string MoveElementsCommand::text() const {
  return layout_ ? text_ : "Move " + elementsText(ids_);
}

void MoveElementsCommand::plan(const model::Component& component) {
  // Element positions: moved by delta_, or where the layout puts them.
  for (const auto& id : ids_)
    before_.push_back(component.findElement(id)->position);
  after_ = layout_ ? layout_(before_) : before_;
  ERGON_ASSERT(after_.size() == before_.size());
  std::map<std::string, model::Point> moved;  // each element's own move
  for (size_t i = 0; i < ids_.size(); ++i) {
    if (!layout_) after_[i] = {before_[i].x + delta_.x, before_[i].y + delta_.y};
    moved[ids_[i]] = {after_[i].x - before_[i].x, after_[i].y - before_[i].y};
  }
  // Bend points of the bonds and links whose two ends move alike.
  auto planLinks = [&](const auto& links, std::vector<Points>& out) {
    for (size_t i = 0; i < links.size(); ++i) {
      const auto& link = links[i];
      auto from = moved.find(link.from.element), to = moved.find(link.to.element);
      if (link.points.empty() || from == moved.end() || to == moved.end()) continue;
      const model::Point d = from->second;
      if (d.x != to->second.x || d.y != to->second.y || (d.x == 0 && d.y == 0)) continue;
      Points points{static_cast<int>(i), link.points, link.points};
      for (auto& p : points.after)
        p = {p.x + d.x, p.y + d.y};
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

// Aligning --------------------------------------------------------------------------------

std::vector<model::Point> alignedPositions(std::vector<model::Point> positions,
                                           Alignment alignment) {
  if (positions.size() < 2) return positions;
  const bool horizontal = alignment == Alignment::Left || alignment == Alignment::Centre ||
                          alignment == Alignment::Right ||
                          alignment == Alignment::DistributeHorizontally;
  auto coordinate = [horizontal](model::Point& p) -> double& { return horizontal ? p.x : p.y; };
  double low = coordinate(positions.front()), high = low;
  for (model::Point& p : positions) {
    low = std::min(low, coordinate(p));
    high = std::max(high, coordinate(p));
  }
  switch (alignment) {
    case Alignment::Left:
    case Alignment::Top:
      for (model::Point& p : positions)
        coordinate(p) = low;
      break;
    case Alignment::Centre:
    case Alignment::Middle:
      for (model::Point& p : positions)
        coordinate(p) = (low + high) / 2;
      break;
    case Alignment::Right:
    case Alignment::Bottom:
      for (model::Point& p : positions)
        coordinate(p) = high;
      break;
    case Alignment::DistributeHorizontally:
    case Alignment::DistributeVertically: {
      // In their order along the axis (ties in the order given), the outermost staying.
      std::vector<size_t> order(positions.size());
      std::iota(order.begin(), order.end(), size_t(0));
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return coordinate(positions[a]) < coordinate(positions[b]);
      });
      const double step = (high - low) / static_cast<double>(positions.size() - 1);
      for (size_t k = 0; k < order.size(); ++k)
        coordinate(positions[order[k]]) =
            k + 1 == order.size() ? high : low + step * static_cast<double>(k);
      break;
    }
  }
  return positions;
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
