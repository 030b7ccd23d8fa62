#include "link_commands.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "document_checks.h"
#include "ergon/base/error.h"

namespace ergon::edit {

namespace {

// The bonds, the connections or the signal links of a component, by the link type.
template <typename Link>
std::vector<Link>& linksOf(model::Component& component) {
  if constexpr (std::is_same_v<Link, model::Bond>) {
    return component.bonds;
  } else if constexpr (std::is_same_v<Link, model::Connection>) {
    return component.connections;
  } else {
    return component.signals;
  }
}

// "bond", "connection" or "signal link", for texts and messages.
template <typename Link>
std::string linkWord() {
  if (std::is_same_v<Link, model::Bond>) return "bond";
  return std::is_same_v<Link, model::Connection> ? "connection" : "signal link";
}

// The link number `index`, or InputError naming it.
template <typename Link>
Link& requireLink(model::Component& component, const ComponentPath& path, int index) {
  auto& links = linksOf<Link>(component);
  if (index < 0 || static_cast<size_t>(index) >= links.size())
    failAt(path, "", "there is no " + linkWord<Link>() + " #" + std::to_string(index + 1));
  return links[static_cast<size_t>(index)];
}

// Bend points are finite.
void checkPoints(const std::vector<model::Point>& points, const ComponentPath& path) {
  for (const auto& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) failAt(path, "", "bend points must be finite");
}

}  // namespace

// Adding a bond ---------------------------------------------------------------------------

AddBondCommand::AddBondCommand(ComponentPath path, model::Bond bond)
    : path_(std::move(path)), bond_(std::move(bond)) {}

std::string AddBondCommand::text() const {
  return "Add bond";
}

void AddBondCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  checkBond(component, path_, bond_);
  checkPoints(bond_.points, path_);
  component.bonds.push_back(bond_);
}

void AddBondCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  ERGON_ASSERT(!component.bonds.empty());
  component.bonds.pop_back();
}

std::vector<Change> AddBondCommand::changes() const {
  return {Change{Change::Kind::Bonds, path_, {}}};
}

// Adding a signal link --------------------------------------------------------------------

AddSignalCommand::AddSignalCommand(ComponentPath path, model::SignalLink link)
    : path_(std::move(path)), link_(std::move(link)) {}

std::string AddSignalCommand::text() const {
  return "Add signal link";
}

void AddSignalCommand::apply(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  checkSignal(component, path_, link_);
  checkPoints(link_.points, path_);
  component.signals.push_back(link_);
}

void AddSignalCommand::revert(model::Component& top) {
  model::Component& component = componentAt(top, path_);
  ERGON_ASSERT(!component.signals.empty());
  component.signals.pop_back();
}

std::vector<Change> AddSignalCommand::changes() const {
  return {Change{Change::Kind::Bonds, path_, {}}};
}

// Reversing a bond ------------------------------------------------------------------------

ReverseBondCommand::ReverseBondCommand(ComponentPath path, int index)
    : path_(std::move(path)), index_(index) {}

void ReverseBondCommand::apply(model::Component& top) {
  model::Bond& bond = requireLink<model::Bond>(componentAt(top, path_), path_, index_);
  std::swap(bond.from, bond.to);
  std::reverse(bond.points.begin(), bond.points.end());
}

std::vector<Change> ReverseBondCommand::changes() const {
  return {Change{Change::Kind::Bonds, path_, {}}};
}

// Bend points -----------------------------------------------------------------------------

template <typename Link>
SetPointsCommand<Link>::SetPointsCommand(ComponentPath path, int index,
                                         std::vector<model::Point> points)
    : path_(std::move(path)), index_(index), after_(std::move(points)) {}

template <typename Link>
std::string SetPointsCommand<Link>::text() const {
  return "Reshape " + linkWord<Link>();
}

template <typename Link>
void SetPointsCommand<Link>::apply(model::Component& top) {
  Link& link = requireLink<Link>(componentAt(top, path_), path_, index_);
  checkPoints(after_, path_);
  before_ = link.points;
  link.points = after_;
}

template <typename Link>
void SetPointsCommand<Link>::revert(model::Component& top) {
  requireLink<Link>(componentAt(top, path_), path_, index_).points = before_;
}

template <typename Link>
std::vector<Change> SetPointsCommand<Link>::changes() const {
  return {Change{Change::Kind::Bonds, path_, {}}};
}

template class SetPointsCommand<model::Bond>;
template class SetPointsCommand<model::SignalLink>;
template class SetPointsCommand<model::Connection>;

}  // namespace ergon::edit
