#pragma once
// Helpers shared by the edit tests: documents as text, undo/redo round trips, small
// builders of elements and bonds, the example models.

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergon/edit/commands.h"
#include "ergon/edit/session.h"
#include "ergon/model/bgm_file.h"

namespace ergon::edit_test {

/// The canonical text of a session's document.
inline std::string textOf(const edit::Session& session) {
  return model::serializeComponent(session.document());
}

/// Executes `command` and checks that undo gives back the text before and redo the text
/// after, each announced to listeners; returns the text after.
inline std::string expectUndoRedo(edit::Session& session, std::unique_ptr<edit::Command> command) {
  const std::string before = textOf(session);
  const size_t size = session.historySize();
  session.execute(std::move(command));
  const std::string after = textOf(session);
  EXPECT_NE(before, after) << "the command changed nothing";
  EXPECT_EQ(session.historySize(), size + 1);
  session.undo();
  EXPECT_EQ(textOf(session), before) << "undo did not restore the document";
  session.redo();
  EXPECT_EQ(textOf(session), after) << "redo did not give the same document";
  return after;
}

/// An element of `kind` at `position` with `properties`.
inline model::Element element(const std::string& id, model::ElementKind kind,
                              model::Point position = {},
                              std::map<std::string, model::Value> properties = {}) {
  model::Element e;
  e.id = id;
  e.kind = kind;
  e.position = position;
  e.properties = std::move(properties);
  return e;
}

/// An endpoint from its text ("tf.p1", "v").
inline model::Endpoint endpoint(const std::string& text) {
  size_t dot = text.find('.');
  if (dot == std::string::npos) return {text, ""};
  return {text.substr(0, dot), text.substr(dot + 1)};
}

inline model::Bond bond(const std::string& from, const std::string& to) {
  return {endpoint(from), endpoint(to), {}};
}

inline model::SignalLink signal(const std::string& from, const std::string& to) {
  return {endpoint(from), endpoint(to), {}};
}

/// A selection of elements.
inline edit::Selection elements(std::vector<std::string> ids) {
  edit::Selection selection;
  selection.elements = std::move(ids);
  return selection;
}

/// Absolute path of a file under models/.
inline std::string modelPath(const std::string& relative) {
  return std::string(ERGON_MODELS_DIR) + "/" + relative;
}

/// The mass-spring-damper example (models/examples/mass-spring-damper.bgm).
inline model::Component massSpringDamper() {
  return model::loadComponentFile(modelPath("examples/mass-spring-damper.bgm"));
}

}  // namespace ergon::edit_test
