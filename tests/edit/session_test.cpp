// The session: execute, undo and redo, the saved state, listeners, merging of drags.

#include "ergon/edit/session.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "../model/model_test_util.h"
#include "edit_test_util.h"
#include "error_checks.h"

namespace ergon::edit_test {
namespace {

using edit::Change;
using edit::Session;
using model::ElementKind;

// An added element is undone and redone; the menu texts name the action.
TEST(Session, ExecuteUndoRedoRestoreTheDocument) {
  Session session;
  const std::string empty = textOf(session);
  EXPECT_FALSE(session.canUndo());
  EXPECT_FALSE(session.canRedo());
  session.execute(edit::addElement({}, element("mass", ElementKind::I, {1, 2}, {{"I", "m"}})));
  const std::string added = textOf(session);
  EXPECT_NE(added.find("\"id\": \"mass\""), std::string::npos);
  EXPECT_EQ(session.undoText(), "Add I 'mass'");
  session.undo();
  EXPECT_EQ(textOf(session), empty);
  EXPECT_EQ(session.redoText(), "Add I 'mass'");
  session.redo();
  EXPECT_EQ(textOf(session), added);
  EXPECT_EQ(session.historySize(), 1u);
  EXPECT_EQ(session.historyIndex(), 1u);
}

// A command that fails leaves the document, the history and the listeners untouched.
TEST(Session, FailedCommandChangesNothingAndIsNotRecorded) {
  Session session(massSpringDamper());
  const std::string before = textOf(session);
  int calls = 0;
  session.subscribe([&](const Change&) { ++calls; });
  std::string message =
      test::inputErrorOf([&] { session.execute(edit::addBond({}, bond("ghost", "v"))); });
  EXPECT_TRUE(test::contains(message, "element 'ghost'"));
  EXPECT_EQ(textOf(session), before);
  EXPECT_EQ(session.historySize(), 0u);
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(session.modified());
}

// A read-only session (an instance's inside shown in the editor) refuses every command with
// its reason, changing nothing; made editable again, it takes them.
TEST(Session, ReadOnlyRefusesCommandsWithItsReason) {
  Session session(massSpringDamper());
  const std::string before = textOf(session);
  session.setReadOnly("the inside of instance cell1, shown read-only");
  EXPECT_TRUE(session.readOnly());
  const std::string message =
      test::inputErrorOf([&] { session.execute(edit::rotateElements({}, {"spring"}, 90.0)); });
  EXPECT_EQ(message, "the inside of instance cell1, shown read-only");
  EXPECT_EQ(textOf(session), before);
  EXPECT_EQ(session.historySize(), 0u);
  session.setReadOnly("");
  EXPECT_FALSE(session.readOnly());
  session.execute(edit::rotateElements({}, {"spring"}, 90.0));
  EXPECT_EQ(session.historySize(), 1u);
}

// Executing after an undo drops the commands that could have been redone.
TEST(Session, ExecuteAfterUndoDropsTheRedoTail) {
  Session session;
  for (const char* id : {"a", "b", "c"})
    session.execute(edit::addElement({}, element(id, ElementKind::ZeroJunction)));
  session.undo();
  session.undo();
  EXPECT_EQ(session.historyIndex(), 1u);
  EXPECT_TRUE(session.canRedo());
  session.execute(edit::addElement({}, element("d", ElementKind::OneJunction)));
  EXPECT_EQ(session.historySize(), 2u);
  EXPECT_FALSE(session.canRedo());
  ASSERT_EQ(session.document().elements.size(), 2u);
  EXPECT_EQ(session.document().elements[1].id, "d");
}

// modified() follows the saved state through undo and redo, and stays true once the saved
// state has been dropped from the history.
TEST(Session, ModifiedFollowsTheSavedState) {
  model_test::TempDir dir;
  Session session;
  EXPECT_FALSE(session.modified());
  session.execute(edit::addElement({}, element("a", ElementKind::ZeroJunction)));
  EXPECT_TRUE(session.modified());
  session.undo();
  EXPECT_FALSE(session.modified());
  session.redo();
  session.execute(edit::addElement({}, element("b", ElementKind::ZeroJunction)));
  session.save(dir.file("m.bgm"));
  EXPECT_FALSE(session.modified());
  session.undo();
  EXPECT_TRUE(session.modified());
  session.redo();
  EXPECT_FALSE(session.modified());
  // Undo past the save, then a new action: the saved state is gone for good.
  session.undo();
  session.execute(edit::addElement({}, element("c", ElementKind::ZeroJunction)));
  EXPECT_TRUE(session.modified());
  session.undo();
  EXPECT_TRUE(session.modified());
  session.undo();
  EXPECT_TRUE(session.modified());
}

// save() writes the canonical text atomically, remembers the file and reports failures as
// input errors naming the file.
TEST(Session, SaveWritesTheFileAndRemembersIt) {
  model_test::TempDir dir;
  Session session(massSpringDamper());
  session.execute(edit::moveElements({}, {"mass"}, {10, 0}));
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { session.save(); }), "no file"));
  const std::string file = dir.file("saved.bgm");
  session.save(file);
  EXPECT_EQ(session.file(), file);
  EXPECT_EQ(model_test::readText(file), textOf(session));
  EXPECT_EQ(model::serializeComponent(model::loadComponentFile(file)), textOf(session));

  // Saving again without a name uses the remembered file.
  session.execute(edit::moveElements({}, {"mass"}, {10, 0}));
  EXPECT_TRUE(session.modified());
  session.save();
  EXPECT_FALSE(session.modified());
  EXPECT_EQ(model_test::readText(file), textOf(session));

  // A directory that does not exist.
  const std::string bad = dir.file("missing/dir/x.bgm");
  std::string message = test::inputErrorOf([&] { session.save(bad); });
  EXPECT_TRUE(test::contains(message, "missing/dir"));
  EXPECT_EQ(session.file(), file);
}

// Listeners hear every execute, undo, redo and replaceDocument until they unsubscribe.
TEST(Session, ListenersAreToldWhatChanged) {
  Session session;
  std::vector<Change> heard;
  int id = session.subscribe([&](const Change& c) { heard.push_back(c); });
  session.execute(edit::addElement({}, element("", ElementKind::C)));
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_EQ(heard[0].kind, Change::Kind::Elements);
  EXPECT_EQ(heard[0].ids, std::vector<std::string>{"C1"});
  session.undo();
  session.redo();
  EXPECT_EQ(heard.size(), 3u);
  EXPECT_EQ(heard[2].ids, std::vector<std::string>{"C1"});

  session.replaceDocument(massSpringDamper());
  ASSERT_EQ(heard.size(), 4u);
  EXPECT_EQ(heard[3].kind, Change::Kind::Document);
  EXPECT_TRUE(session.modified());
  EXPECT_EQ(session.historySize(), 0u);
  EXPECT_FALSE(session.canUndo());

  session.unsubscribe(id);
  session.execute(edit::moveElements({}, {"mass"}, {1, 1}));
  EXPECT_EQ(heard.size(), 4u);
}

// The moves of one drag are one command; undo restores the coordinates bit for bit.
TEST(Session, MovesOfOneDragMergeIntoOneCommand) {
  Session session(massSpringDamper());
  const std::string before = textOf(session);
  for (int i = 0; i < 10; ++i)
    session.execute(edit::moveElements({}, {"mass", "v"}, {0.1, 0.7}, 42));
  EXPECT_EQ(session.historySize(), 1u);
  EXPECT_EQ(session.undoText(), "Move 2 elements");
  const model::Point p = session.document().findElement("mass")->position;
  EXPECT_NEAR(p.x, 121.0, 1e-9);
  EXPECT_NEAR(p.y, 7.0, 1e-9);
  const std::string after = textOf(session);
  session.undo();
  EXPECT_EQ(textOf(session), before);
  session.redo();
  EXPECT_EQ(textOf(session), after);

  // Another drag, and moves without a drag, are separate commands.
  session.execute(edit::moveElements({}, {"mass", "v"}, {1, 0}, 43));
  session.execute(edit::moveElements({}, {"mass"}, {1, 0}));
  session.execute(edit::moveElements({}, {"mass"}, {1, 0}));
  EXPECT_EQ(session.historySize(), 4u);
  // A drag step after the drag's other elements changed does not merge either.
  session.execute(edit::moveElements({}, {"mass"}, {1, 0}, 43));
  EXPECT_EQ(session.historySize(), 5u);
}

// A drag never merges into the saved state: modified() must see the later steps.
TEST(Session, DragDoesNotMergeIntoTheSavedState) {
  model_test::TempDir dir;
  Session session(massSpringDamper());
  session.execute(edit::moveElements({}, {"mass"}, {1, 0}, 7));
  session.save(dir.file("a.bgm"));
  session.execute(edit::moveElements({}, {"mass"}, {1, 0}, 7));
  EXPECT_TRUE(session.modified());
  EXPECT_EQ(session.historySize(), 2u);
  session.undo();
  EXPECT_FALSE(session.modified());
}

// Moving shifts the bend points of bonds and links whose both ends move, no others.
TEST(Session, MovingShiftsBendPointsBetweenMovedElements) {
  model::Component c = massSpringDamper();
  c.bonds[1].points = {{120.0, 50.0}};   // v -> mass
  c.bonds[2].points = {{180.0, 100.0}};  // v -> spring
  Session session(c);
  expectUndoRedo(session, edit::moveElements({}, {"v", "mass"}, {5, -5}));
  EXPECT_EQ(session.document().bonds[1].points[0], (model::Point{125.0, 45.0}));
  EXPECT_EQ(session.document().bonds[2].points[0], (model::Point{180.0, 100.0}));

  // Signal links too.
  Session blocks(model::loadComponentFile(modelPath("examples/signal-blocks.bgm")));
  blocks.execute(edit::setSignalPoints({}, 0, {{60, 300}}));  // ramp -> wave.r
  blocks.execute(edit::setSignalPoints({}, 1, {{60, 200}}));  // wave -> force.u
  expectUndoRedo(blocks, edit::moveElements({}, {"ramp", "wave"}, {0, 10}));
  EXPECT_EQ(blocks.document().signals[0].points[0], (model::Point{60, 310}));
  EXPECT_EQ(blocks.document().signals[1].points[0], (model::Point{60, 200}));
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] {
                               session.execute(edit::moveElements({}, {"mass", "nobody"}, {1, 1}));
                             }),
                             "element 'nobody'"));
}

// Each command announces the kinds of change it makes, after execute, undo and redo alike.
TEST(Session, CommandsAnnounceWhatTheyChange) {
  Session session(massSpringDamper());
  std::vector<Change> heard;
  session.subscribe([&](const Change& c) { heard.push_back(c); });
  auto kindsOf = [&](std::unique_ptr<edit::Command> command) {
    heard.clear();
    session.execute(std::move(command));
    std::vector<Change::Kind> kinds;
    for (const auto& c : heard)
      kinds.push_back(c.kind);
    heard.clear();
    session.undo();
    session.redo();
    EXPECT_EQ(heard.size(), 2 * kinds.size());
    return kinds;
  };
  using K = Change::Kind;
  EXPECT_EQ(kindsOf(edit::addElement({}, element("", ElementKind::ZeroJunction))),
            std::vector<K>{K::Elements});
  EXPECT_EQ(kindsOf(edit::addBond({}, bond("zero1", "v"))), std::vector<K>{K::Bonds});
  EXPECT_EQ(kindsOf(edit::reverseBond({}, 0)), std::vector<K>{K::Bonds});
  EXPECT_EQ(kindsOf(edit::setParameters({}, {})), std::vector<K>{K::Component});
  EXPECT_EQ(kindsOf(edit::rotateElements({}, {"mass"}, 90)), std::vector<K>{K::Elements});
  EXPECT_EQ(kindsOf(edit::removeItems({}, elements({"damper"}))),
            (std::vector<K>{K::Elements, K::Bonds}));
  std::vector<K> made = kindsOf(edit::makeComponent({}, elements({"mass"}), "M", "m1"));
  EXPECT_NE(std::find(made.begin(), made.end(), K::Definitions), made.end());
}

// Commands edit nested definitions through their path; a copy of the document taken before
// keeps its definitions unchanged.
TEST(Session, CommandsEditNestedDefinitions) {
  model::Component top;
  auto cell = std::make_shared<model::Component>();
  cell->elements.push_back(element("j", ElementKind::ZeroJunction));
  top.definitions["Cell"] = cell;
  Session session(top);
  EXPECT_TRUE(test::contains(test::inputErrorOf([&] { session.component({"Nope"}); }),
                             "no definition \"Nope\""));
  EXPECT_TRUE(test::contains(
      test::inputErrorOf([&] {
        session.execute(edit::addElement({"Cell", "Sub"}, element("x", ElementKind::C)));
      }),
      "component '#Cell': no definition \"Sub\""));
  expectUndoRedo(session, edit::addElement({"Cell"}, element("", ElementKind::C)));
  EXPECT_EQ(session.component({"Cell"}).elements.size(), 2u);
  EXPECT_EQ(session.component({"Cell"}).elements[1].id, "C1");
  EXPECT_EQ(cell->elements.size(), 1u) << "the caller's copy changed";
  EXPECT_EQ(top.definitions["Cell"]->elements.size(), 1u);
}

}  // namespace
}  // namespace ergon::edit_test
