// A component's own data: parameters, outputs, plots, run settings, name and description, and
// the document's layout.

#include <gtest/gtest.h>

#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Session;

TEST(ComponentData, ParametersAreReplacedTogether) {
  Session session(massSpringDamper());
  auto parameters = session.document().parameters;
  parameters[1].value = "2*m";
  parameters.push_back({"c", model::Value::array({1.0, "k"}), "", "a vector"});
  std::string text = expectUndoRedo(session, edit::setParameters({}, parameters));
  EXPECT_NE(text.find("\"value\": [1.0, \"k\"]"), std::string::npos);
  EXPECT_EQ(session.undoText(), "Edit parameters");

  auto twice = parameters;
  twice.push_back(twice[0]);
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::setParameters({}, twice)); }),
                     "parameter \"m\" is declared twice"));
  auto bad = parameters;
  bad[0].name = "m 2";
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::setParameters({}, bad)); }),
                     "parameter name \"m 2\" is not an identifier"));
  bad = parameters;
  bad[0].value = nullptr;
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::setParameters({}, bad)); }),
                     "parameter \"m\" needs a value"));
}

TEST(ComponentData, OutputsPlotsRunAndTitle) {
  Session session(massSpringDamper());
  auto outputs = session.document().outputs;
  outputs.push_back({"force", "force.e", "N"});
  expectUndoRedo(session, edit::setOutputs({}, outputs));
  EXPECT_EQ(session.document().outputs.back().expr, "force.e");

  model::PlotSpec plot{"motion", "Motion", "t [s]", "x [m]", {{"x", "t", "position"}}};
  std::string text = expectUndoRedo(session, edit::setPlots({}, {plot}));
  EXPECT_NE(text.find("\"x_label\": \"t [s]\""), std::string::npos);

  model::RunSettings run = session.document().run;
  run.tEnd = 5.0;
  run.maxStep = 0.05;
  text = expectUndoRedo(session, edit::setRunSettings({}, run));
  EXPECT_NE(text.find("\"max_step\": 0.05"), std::string::npos);

  text = expectUndoRedo(session, edit::setNameAndDescription({}, "msd", "A new text."));
  EXPECT_NE(text.find("\"name\": \"msd\""), std::string::npos);
  EXPECT_NE(text.find("\"description\": \"A new text.\""), std::string::npos);

  // Refused: a nameless output, a plot without series, a negative step.
  outputs.push_back({"", "1", ""});
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::setOutputs({}, outputs)); }),
                     "output name \"\" is not an identifier"));
  plot.series.clear();
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::setPlots({}, {plot})); }),
                     "plot \"motion\" needs a series"));
  run.step = -1;
  EXPECT_TRUE(
      test::contains(test::inputErrorOf([&] { session.execute(edit::setRunSettings({}, run)); }),
                     "must be positive"));
  EXPECT_EQ(session.historySize(), 4u);
}

// The layout (View > Orthogonal lines) is one undo step on the top component: it marks the
// document modified, is written to its text and is gone again after undo.
TEST(ComponentData, LayoutIsAnUndoStepThatModifiesTheDocument) {
  Session session(massSpringDamper());
  EXPECT_FALSE(session.modified());
  model::Layout layout;
  layout.routing = model::Routing::Orthogonal;
  const std::string text = expectUndoRedo(session, edit::setLayout(layout));
  EXPECT_NE(text.find("\"layout\": {\n    \"routing\": \"orthogonal\"\n  }"), std::string::npos)
      << text;
  EXPECT_EQ(session.undoText(), "Orthogonal lines");
  EXPECT_TRUE(session.modified());
  EXPECT_EQ(session.document().layout.routing, model::Routing::Orthogonal);
  session.undo();
  EXPECT_FALSE(session.modified());
  EXPECT_EQ(session.document().layout.routing, model::Routing::Straight);
  EXPECT_EQ(textOf(session).find("\"layout\""), std::string::npos);

  // Its change names the top component, so that views of every tab follow it.
  std::vector<edit::Change> seen;
  const int id = session.subscribe([&](const edit::Change& change) { seen.push_back(change); });
  session.redo();
  session.unsubscribe(id);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].kind, edit::Change::Kind::Component);
  EXPECT_TRUE(seen[0].component.empty());
}

}  // namespace
}  // namespace ergon::edit_test
