// Removing a selection, with the bonds and links of removed elements; undo puts every item
// back at its index.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Selection;
using edit::Session;

// Removing the junction takes its four bonds; undo restores the same order and indices.
TEST(RemoveItems, ElementsTakeTheirBondsAlong) {
  Session session(massSpringDamper());
  Selection selection;
  selection.elements = {"v"};
  expectUndoRedo(session, edit::removeItems({}, selection));
  EXPECT_EQ(session.document().elements.size(), 4u);
  EXPECT_TRUE(session.document().bonds.empty());
  EXPECT_EQ(session.undoText(), "Delete element 'v'");
}

// Elements, bonds and links picked from the middle come back where they were.
TEST(RemoveItems, MixedSelectionComesBackInPlace) {
  Session session(model::loadComponentFile(modelPath("examples/signal-blocks.bgm")));
  Selection selection;
  selection.elements = {"drag", "mass"};
  selection.bonds = {2};
  selection.signals = {0};
  const size_t elements = session.document().elements.size();
  const size_t bonds = session.document().bonds.size();
  expectUndoRedo(session, edit::removeItems({}, selection));
  const model::Component& d = session.document();
  EXPECT_EQ(d.elements.size(), elements - 2);
  EXPECT_EQ(d.findElement("drag"), nullptr);
  EXPECT_EQ(d.bonds.size(), bonds - 2);  // v -> mass and bond #3
  for (const auto& link : d.signals) {
    EXPECT_NE(link.from.element, "mass");
    EXPECT_NE(link.from.element, "drag");
    EXPECT_NE(link.from.element, "ramp");
  }
  EXPECT_EQ(session.undoText(), "Delete 4 items");
}

// A selection naming something that is not there removes nothing.
TEST(RemoveItems, UnknownItemsRemoveNothing) {
  Session session(massSpringDamper());
  const std::string before = textOf(session);
  Selection selection;
  selection.elements = {"mass", "ghost"};
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::removeItems({}, selection)); }),
                     "element 'ghost': no such element"));
  selection.elements = {"mass"};
  selection.bonds = {9};
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::removeItems({}, selection)); }),
                     "there is no bond #10"));
  EXPECT_EQ(textOf(session), before);
  EXPECT_EQ(session.historySize(), 0u);
}

}  // namespace
}  // namespace ergon::edit_test
