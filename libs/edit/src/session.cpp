#include "ergon/edit/session.h"

#include <cstdint>

#include "document_checks.h"
#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"

namespace ergon::edit {

namespace {

// cleanIndex_ when the saved state is no longer in the history.
constexpr size_t kLost = SIZE_MAX;

// The definition `name` of `component`, or InputError naming the path walked so far.
const std::shared_ptr<model::Component>& definitionOf(const model::Component& component,
                                                      const ComponentPath& path, size_t depth) {
  auto it = component.definitions.find(path[depth]);
  if (it == component.definitions.end() || !it->second) {
    ComponentPath walked(path.begin(), path.begin() + static_cast<long>(depth));
    throw InputError((walked.empty() ? std::string() : "component '" + pathText(walked) + "': ") +
                     "no definition \"" + path[depth] + "\"");
  }
  return it->second;
}

}  // namespace

model::Component& componentAt(model::Component& top, const ComponentPath& path) {
  // Walk down the definitions; one shared with another document (a copy someone kept) is
  // copied first, so that editing it changes this document only.
  model::Component* current = &top;
  for (size_t depth = 0; depth < path.size(); ++depth) {
    definitionOf(*current, path, depth);
    auto& definition = current->definitions[path[depth]];
    if (definition.use_count() > 1) definition = std::make_shared<model::Component>(*definition);
    current = definition.get();
  }
  return *current;
}

Session::Session(model::Component document, std::string file)
    : document_(std::move(document)), file_(std::move(file)) {}

const model::Component& Session::component(const ComponentPath& path) const {
  const model::Component* current = &document_;
  for (size_t depth = 0; depth < path.size(); ++depth)
    current = definitionOf(*current, path, depth).get();
  return *current;
}

void Session::execute(std::unique_ptr<Command> command) {
  ERGON_ASSERT(command != nullptr);
  if (!readOnly_.empty()) throw InputError(readOnly_);
  // Apply first: on InputError nothing has changed and nothing is recorded.
  command->apply(document_);
  std::vector<Change> changes = command->changes();

  // A new action drops the redo tail (and the saved state when it was in it).
  if (index_ < history_.size()) {
    history_.erase(history_.begin() + static_cast<long>(index_), history_.end());
    if (cleanIndex_ != kLost && cleanIndex_ > index_) cleanIndex_ = kLost;
  }

  // Fold into the previous command when both belong to one action; never into the saved
  // state, which would then no longer be in the history.
  bool merged = index_ > 0 && index_ != cleanIndex_ && command->mergeKey() != 0 &&
                history_[index_ - 1]->mergeKey() == command->mergeKey() &&
                history_[index_ - 1]->mergeWith(*command);
  if (!merged) {
    history_.push_back(std::move(command));
    ++index_;
  }
  notify(changes);
}

bool Session::canUndo() const {
  return index_ > 0;
}

bool Session::canRedo() const {
  return index_ < history_.size();
}

std::string Session::undoText() const {
  return canUndo() ? history_[index_ - 1]->text() : "";
}

std::string Session::redoText() const {
  return canRedo() ? history_[index_]->text() : "";
}

void Session::undo() {
  if (!canUndo()) return;
  Command& command = *history_[index_ - 1];
  command.revert(document_);
  --index_;
  notify(command.changes());
}

void Session::redo() {
  if (!canRedo()) return;
  Command& command = *history_[index_];
  command.apply(document_);
  ++index_;
  notify(command.changes());
}

void Session::save(const std::string& file) {
  // The target: the given file, else the current one.
  const std::string target = file.empty() ? file_ : file;
  if (target.empty()) throw InputError("the document has no file to save to; name one");

  // Atomic write; a failure is the user's (a directory that cannot be written).
  try {
    model::saveComponentFile(document_, target);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(e.what());
  }
  file_ = target;
  cleanIndex_ = index_;
}

void Session::replaceDocument(model::Component document) {
  // The history describes the old document: it goes, and no state is the saved one.
  document_ = std::move(document);
  history_.clear();
  index_ = 0;
  cleanIndex_ = kLost;
  notify({Change{Change::Kind::Document, {}, {}}});
}

int Session::subscribe(Listener listener) {
  int id = nextListener_++;
  listeners_.emplace_back(id, std::move(listener));
  return id;
}

void Session::unsubscribe(int id) {
  for (auto it = listeners_.begin(); it != listeners_.end(); ++it) {
    if (it->first == id) {
      listeners_.erase(it);
      return;
    }
  }
}

void Session::notify(const std::vector<Change>& changes) {
  // A copy: a listener may subscribe or unsubscribe while being called.
  auto listeners = listeners_;
  for (const auto& change : changes)
    for (const auto& [id, listener] : listeners)
      listener(change);
}

}  // namespace ergon::edit
