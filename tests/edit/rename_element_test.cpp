// Renaming an element: bonds, links, outputs, plots and fed inputs follow.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Session;
using model::ElementKind;

// Bonds and outputs that name the element follow it; the parameter m does not.
TEST(RenameElement, BondsAndOutputsFollow) {
  model::Component c = massSpringDamper();
  c.plots.push_back({"motion", "", "", "", {{"mass.p", "t", ""}, {"x", "mass.f", ""}}});
  Session session(c);
  std::string text = expectUndoRedo(session, edit::renameElement({}, "mass", "body"));
  EXPECT_EQ(text.find("\"id\": \"mass\""), std::string::npos);
  EXPECT_EQ(text.find("\"to\": \"mass\""), std::string::npos);
  const model::Component& d = session.document();
  EXPECT_EQ(d.bonds[1].to.element, "body");
  EXPECT_EQ(d.outputs[1].expr, "body.f");
  EXPECT_EQ(d.outputs[2].expr, "body.p^2/(2*m) + spring.q^2*k/2");
  EXPECT_EQ(d.plots[0].series[0].y, "body.p");
  EXPECT_EQ(d.plots[0].series[1].x, "body.f");
  EXPECT_EQ(d.plots[0].series[1].y, "x");
  EXPECT_EQ(session.undoText(), "Rename 'mass' to 'body'");
}

// Token-aware: "m.p" is element m, "mm.p" and "a.m" are not; bare "m" is the parameter.
TEST(RenameElement, RenamesWholeLeadingNamesOnly) {
  model::Component c = massSpringDamper();
  c.elements.push_back(element("m", ElementKind::I, {}, {{"I", "m"}}));
  c.elements.push_back(element("mm", ElementKind::I, {}, {{"I", "m"}}));
  c.outputs.push_back({"mix", "m.p + mm.p + 2*m + cell.m.p + m.p[2]", ""});
  Session session(c);
  expectUndoRedo(session, edit::renameElement({}, "m", "mass2"));
  EXPECT_EQ(session.document().outputs.back().expr, "mass2.p + mm.p + 2*m + cell.m.p + mass2.p[2]");
  EXPECT_EQ(session.document().findElement("mass2")->properties.at("I"), "m");
}

// A block's bare output name follows, and an input named after the block feeding it too.
TEST(RenameElement, BlockOutputsAndInputsNamedAfterTheBlockFollow) {
  Session session(model::loadComponentFile(modelPath("examples/signal-blocks.bgm")));
  expectUndoRedo(session, edit::renameElement({}, "drag", "damping"));
  const model::Component& d = session.document();
  EXPECT_EQ(d.findElement("net")->inputs, (std::vector<std::string>{"drive", "damping"}));
  bool found = false;
  for (const auto& link : d.signals) {
    if (link.from.element == "damping") {
      EXPECT_EQ(link.to.text(), "net.damping");
      found = true;
    }
    EXPECT_NE(link.to.element, "drag");
  }
  EXPECT_TRUE(found);
  for (const auto& output : d.outputs) {
    if (output.name == "damper_force") {
      EXPECT_EQ(output.expr, "damping");
    }
  }

  // Renaming the ramp renames the link source, not the input "r" it feeds.
  expectUndoRedo(session, edit::renameElement({}, "ramp", "profile"));
  EXPECT_EQ(session.document().signals[0].from.text(), "profile");
  EXPECT_EQ(session.document().signals[0].to.text(), "wave.r");
}

// The new id must be an identifier not used yet; the old one must exist.
TEST(RenameElement, RefusesBadOrTakenIds) {
  Session session(massSpringDamper());
  auto errorOf = [&](const std::string& id, const std::string& newId) {
    return test::inputErrorOf([&] { session.execute(edit::renameElement({}, id, newId)); });
  };
  EXPECT_TRUE(
      test::contains(errorOf("mass", "spring"), "element 'spring': the id is already used"));
  EXPECT_TRUE(test::contains(errorOf("mass", "2mass"), "\"2mass\" is not an identifier"));
  EXPECT_TRUE(test::contains(errorOf("ghost", "x"), "element 'ghost': no such element"));
  EXPECT_TRUE(test::contains(errorOf("mass", "mass"), "element 'mass'"));
  EXPECT_EQ(session.historySize(), 0u);
}

}  // namespace
}  // namespace ergon::edit_test
