#pragma once
// The ports a component instance shows: the PowerPort, SignalInput, SignalOutput and Bundle
// elements of the component its "ref" names, resolved through the document's definitions or the
// component library, cached by ref until the document's definitions change.

#include <map>
#include <string>
#include <vector>

#include "canvas/element_symbol.h"
#include "ergon/edit/session.h"
#include "ergon/model/component_library.h"

namespace ergon::editor {

class InstancePorts {
 public:
  /// Ports of the component `ref` names, seen from the component at `path`; empty when the
  /// ref cannot be resolved (the canvas then shows the ports its connections name).
  const std::vector<PortSlot>& portsOf(const edit::Session& session,
                                       const edit::ComponentPath& path, const std::string& ref);
  /// Forgets resolved refs (definitions or library files may have changed).
  void clear();
  /// Forgets one ref.
  void forget(const std::string& ref) { cache_.erase(ref); }

 private:
  std::map<std::string, std::vector<PortSlot>> cache_;
};

/// Adds the ports that bonds and signal links of `component` name on instance `id` and that
/// `ports` lacks (for refs that do not resolve, or ports not defined yet).
void addConnectedPorts(const model::Component& component, const std::string& id,
                       std::vector<PortSlot>& ports);

/// The library directories the editor resolves "library:" refs with for a document saved as
/// `file` (the usual search, or the source tree's models/library when that finds none): the
/// canvas, Model > Build and runs, so that an unsaved document builds what it shows.
std::vector<std::string> canvasLibraryDirs(const std::string& file);

}  // namespace ergon::editor
