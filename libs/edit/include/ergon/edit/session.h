#pragma once
// An editing session over one model document: the document, its undo history and the
// listeners that redraw when it changes. No Qt: the editor's scene is a view over it and
// the tests drive it headless (docs/architecture.md, "The editor").

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::edit {

/// Which component of the document a command edits: the names of nested definitions from
/// the top ({} is the top component, {"Cell"} is definitions["Cell"], {"Cell", "Sub"} is
/// definitions["Cell"]->definitions["Sub"]).
using ComponentPath = std::vector<std::string>;

/// What changed, sent to listeners after every execute, undo and redo.
struct Change {
  enum class Kind {
    Elements,     ///< elements added, removed or changed: `ids` names them
    Bonds,        ///< bonds or signal links changed; indices may have shifted
    Component,    ///< parameters, outputs, plots, run settings, name, description or layout
    Definitions,  ///< nested definitions added or removed
    Document,     ///< anything may have changed (load, recovery)
  };
  Kind kind = Kind::Document;
  ComponentPath component;
  std::vector<std::string> ids;  ///< element ids concerned (Kind::Elements)
};

/// One user action. Stores what it needs to undo itself (old and new values, or a
/// serialized memento for deletions). apply() and revert() throw InputError when the
/// document does not allow the action (a duplicate id, a port already connected); the
/// session then leaves the document unchanged.
class Command {
 public:
  virtual ~Command() = default;
  /// Text for the Undo/Redo menu entries ("Move 3 elements").
  virtual std::string text() const = 0;
  virtual void apply(model::Component& top) = 0;
  virtual void revert(model::Component& top) = 0;
  /// Changes to announce after apply or revert.
  virtual std::vector<Change> changes() const = 0;
  /// Folds `next` into this command when both belong to one user action (the mouse moves
  /// of one drag carry the same mergeKey); returns false when they do not merge.
  virtual bool mergeWith(const Command& next) {
    (void)next;
    return false;
  }
  /// Commands with equal non-zero keys merge (see mergeWith); 0: never.
  virtual long mergeKey() const { return 0; }
};

class Session {
 public:
  explicit Session(model::Component document = {}, std::string file = {});

  const model::Component& document() const { return document_; }
  /// The component at `path`; throws InputError when the path names no definition.
  const model::Component& component(const ComponentPath& path) const;
  /// The file the document was loaded from or last saved to ("" for a new document).
  const std::string& file() const { return file_; }

  /// Applies a command and records it (merging with the previous one when they merge).
  /// On InputError the document is unchanged and the error propagates.
  void execute(std::unique_ptr<Command> command);
  bool canUndo() const;
  bool canRedo() const;
  std::string undoText() const;
  std::string redoText() const;
  void undo();
  void redo();
  /// Number of commands in the history and the position in it (for tests and menus).
  size_t historySize() const { return history_.size(); }
  size_t historyIndex() const { return index_; }

  /// True when the document differs from the state last saved or loaded.
  bool modified() const { return index_ != cleanIndex_; }
  /// Saves atomically to `file` (or to file() when empty) and marks the state clean.
  /// Throws InputError (naming the file) when the file cannot be written.
  void save(const std::string& file = {});
  /// Replaces the document (no undo), e.g. after recovery; the history is cleared (its
  /// commands describe the old document) and modified() becomes true.
  void replaceDocument(model::Component document);

  /// A session shown for reading only (an instance's inside): every command is refused
  /// with InputError(`reason`); "" makes it editable again.
  void setReadOnly(std::string reason) { readOnly_ = std::move(reason); }
  bool readOnly() const { return !readOnly_.empty(); }

  /// Listeners are called after each change; the returned id unsubscribes.
  using Listener = std::function<void(const Change&)>;
  int subscribe(Listener listener);
  void unsubscribe(int id);

 private:
  void notify(const std::vector<Change>& changes);

  model::Component document_;
  std::string file_;
  std::vector<std::unique_ptr<Command>> history_;
  size_t index_ = 0;       ///< commands [0, index_) are applied
  size_t cleanIndex_ = 0;  ///< index_ at the last save; SIZE_MAX when lost
  std::vector<std::pair<int, Listener>> listeners_;
  int nextListener_ = 1;
  std::string readOnly_;  ///< why commands are refused ("" when they are not)
};

/// Mutable access to the component at `path` inside `top` (for command implementations);
/// throws InputError when the path names no definition. A definition on the way that is
/// shared with another document (a copy someone kept) is copied first, so that editing it
/// changes `top` only.
model::Component& componentAt(model::Component& top, const ComponentPath& path);

}  // namespace ergon::edit
