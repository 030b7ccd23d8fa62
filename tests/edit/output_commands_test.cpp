// Declared outputs one at a time: add, edit, rename (plot columns follow), remove; each one
// undo step, refused with a message naming the output.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Session;

TEST(OutputCommands, AddEditRenameRemove) {
  model::Component c = massSpringDamper();
  c.plots.push_back({"motion", "", "", "", {{"x", "t", ""}, {"velocity", "x", ""}}});
  Session session(c);
  const size_t declared = c.outputs.size();

  // Add: at the end, with its unit.
  std::string text = expectUndoRedo(session, edit::addOutput({}, {"force", "force.e", "N"}));
  EXPECT_NE(text.find("\"expr\": \"force.e\""), std::string::npos);
  ASSERT_EQ(session.document().outputs.size(), declared + 1);
  EXPECT_EQ(session.document().outputs.back().unit, "N");
  EXPECT_EQ(session.undoText(), "Add output 'force'");

  // Edit the expression: the name and the plots stay.
  expectUndoRedo(session, edit::editOutput({}, "force", {"force", "2*force.e", "N"}));
  EXPECT_EQ(session.document().outputs.back().expr, "2*force.e");

  // Rename: the plot columns that read "x" (as y of one series, x of another) follow.
  expectUndoRedo(session, edit::renameOutput({}, "x", "position"));
  const model::Component& d = session.document();
  EXPECT_EQ(d.outputs[0].name, "position");
  EXPECT_EQ(d.plots[0].series[0].y, "position");
  EXPECT_EQ(d.plots[0].series[1].x, "position");
  EXPECT_EQ(d.plots[0].series[1].y, "velocity");
  EXPECT_EQ(session.undoText(), "Rename output 'x' to 'position'");

  // Remove: the others keep their order.
  expectUndoRedo(session, edit::removeOutput({}, "velocity"));
  ASSERT_EQ(session.document().outputs.size(), declared);
  EXPECT_EQ(session.document().outputs[0].name, "position");
  EXPECT_EQ(session.document().outputs[1].name, "energy");

  // Undoing everything gives the original outputs and plots back.
  while (session.canUndo())
    session.undo();
  EXPECT_EQ(textOf(session), model::serializeComponent(c));
}

TEST(OutputCommands, RefusedWithTheOutputNamed) {
  Session session(massSpringDamper());
  const std::string before = textOf(session);
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               session.execute(edit::addOutput({}, {"x", "mass.p", ""}));
                             }),
                             "output \"x\" is declared twice"));
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               session.execute(edit::addOutput({}, {"mass.p", "mass.p", ""}));
                             }),
                             "output name \"mass.p\" is not an identifier"));
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([&] { session.execute(edit::renameOutput({}, "nope", "y")); }),
      "there is no output \"nope\""));
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::removeOutput({}, "nope")); }),
                     "there is no output \"nope\""));
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               session.execute(edit::editOutput({}, "x", {"x", "", ""}));
                             }),
                             "output \"x\" needs an expression"));
  EXPECT_EQ(session.historySize(), 0u);
  EXPECT_EQ(textOf(session), before);
}

// Names made from variables are identifiers, and fresh.
TEST(OutputCommands, FreshNamesFromVariables) {
  model::Component c = massSpringDamper();
  EXPECT_EQ(edit::freshOutputName(c, "mass.f"), "mass_f");
  EXPECT_EQ(edit::freshOutputName(c, "link2.body.Irot.p[1]"), "link2_body_Irot_p_1");
  EXPECT_EQ(edit::freshOutputName(c, "x"), "x_2");
  EXPECT_EQ(edit::freshOutputName(c, "1-2.e"), "y1_2_e");
  c.outputs.push_back({"mass_f", "mass.f", ""});
  EXPECT_EQ(edit::freshOutputName(c, "mass.f"), "mass_f_2");
  for (const char* v : {"mass.f", "a.b[3]", "[]", "x"})
    EXPECT_TRUE(model::isIdentifier(edit::freshOutputName(c, v))) << v;
}

}  // namespace
}  // namespace ergon::edit_test
