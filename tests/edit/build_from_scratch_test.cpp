// The mass-spring-damper built from an empty document with commands only: the result is the
// example file byte for byte, it saves and reloads, undoes back to nothing and redoes, and
// runs as the example does.

#include <gtest/gtest.h>

#include "../model/model_test_util.h"
#include "edit_test_util.h"
#include "model_run.h"

namespace ergon::edit_test {
namespace {

using edit::Session;
using model::ElementKind;

// The commands a user would give to draw the example.
void drawMassSpringDamper(Session& session) {
  session.execute(edit::setNameAndDescription(
      {}, "mass-spring-damper",
      "A mass on a spring and a damper, pushed by a force step F0 from t = t0."));
  session.execute(edit::setParameters({}, {{"m", 1.0, "kg", "mass"},
                                           {"k", 4.0, "N/m", "spring stiffness"},
                                           {"b", 0.4, "N*s/m", "damping coefficient"},
                                           {"F0", 2.0, "N", "force after the step"},
                                           {"t0", 0.0, "s", "time of the step"}}));
  model::Element force = element("force", ElementKind::Se, {0, 100}, {{"e", "if(t >= t0, F0, 0)"}});
  force.label = "Se: F";
  session.execute(edit::addElement({}, force));
  session.execute(edit::addElement({}, element("", ElementKind::OneJunction, {100, 100})));
  session.execute(edit::addElement({}, element("mass", ElementKind::I, {120, 0}, {{"I", "1"}})));
  session.execute(
      edit::addElement({}, element("spring", ElementKind::C, {240, 100}, {{"C", "1/k"}})));
  session.execute(edit::addElement({}, element("", ElementKind::R, {120, 200}, {{"R", "b"}})));
  // Afterthoughts: names, a value and a position.
  session.execute(edit::renameElement({}, "one1", "v"));
  session.execute(edit::renameElement({}, "R1", "damper"));
  session.execute(edit::setElementProperty({}, "mass", "I", "m"));
  for (int i = 0; i < 4; ++i)
    session.execute(edit::moveElements({}, {"v"}, {5, 0}, 1));
  // The bonds, one drawn the wrong way round first.
  session.execute(edit::addBond({}, bond("force", "v")));
  session.execute(edit::addBond({}, bond("mass", "v")));
  session.execute(edit::reverseBond({}, 1));
  session.execute(edit::addBond({}, bond("v", "spring")));
  session.execute(edit::addBond({}, bond("v", "damper")));
  session.execute(edit::setOutputs({}, {{"x", "spring.q", "m"},
                                        {"velocity", "mass.f", "m/s"},
                                        {"energy", "mass.p^2/(2*m) + spring.q^2*k/2", "J"}}));
  model::RunSettings run;
  run.tEnd = 20.0;
  run.step = 0.01;
  run.rtol = 1e-8;
  run.atol = 1e-10;
  run.present = true;
  session.execute(edit::setRunSettings({}, run));
}

TEST(BuildFromScratch, MassSpringDamperIsTheExampleFile) {
  model_test::TempDir dir;
  Session session;
  const std::string empty = textOf(session);
  drawMassSpringDamper(session);
  const std::string example = model_test::readText(modelPath("examples/mass-spring-damper.bgm"));
  EXPECT_EQ(textOf(session), example);
  EXPECT_EQ(session.historySize(), 18u) << "the four moves of one drag are one command";

  // Save, reload, compare.
  const std::string file = dir.file("msd.bgm");
  session.save(file);
  EXPECT_FALSE(session.modified());
  const std::string saved = model_test::readText(file);
  EXPECT_EQ(saved, example);
  EXPECT_EQ(model::serializeComponent(model::loadComponentFile(file)), saved);

  // Undo everything back to the empty document, redo it all.
  std::vector<std::string> texts{textOf(session)};
  while (session.canUndo()) {
    session.undo();
    texts.push_back(textOf(session));
  }
  EXPECT_EQ(textOf(session), empty);
  EXPECT_TRUE(session.modified());
  texts.pop_back();
  while (session.canRedo()) {
    session.redo();
    EXPECT_EQ(textOf(session), texts.back());
    texts.pop_back();
  }
  EXPECT_EQ(textOf(session), example);
  EXPECT_FALSE(session.modified());
}

// The drawn model runs to the same results as the example file.
TEST(BuildFromScratch, DrawnModelRunsAsTheExample) {
  Session session;
  drawMassSpringDamper(session);
  dae::BuiltModel drawn = dae::buildModel(session.document(), "drawn.bgm");
  auto file = test::runModelFile(modelPath("examples/mass-spring-damper.bgm"));
  test::expectCleanRun(file);
  sim::SimulationResult result = sim::simulate(drawn, sim::defaultRequest(drawn));
  ASSERT_EQ(result.table.rows.size(), file.result.table.rows.size());
  EXPECT_EQ(result.table.columns, file.result.table.columns);
  for (size_t i = 0; i < result.table.rows.size(); ++i)
    for (size_t j = 0; j < result.table.columns.size(); ++j)
      ASSERT_NEAR(result.table.rows[i][j], file.result.table.rows[i][j], 1e-12);
}

}  // namespace
}  // namespace ergon::edit_test
