#include "window/problem_marks.h"

#include <optional>
#include <utility>
#include <vector>

#include "canvas/instance_ports.h"
#include "window/component_target.h"
#include "window/message_targets.h"

namespace ergon::editor {
namespace {

// The elements a dotted path names from the top, each with the component path it sits in;
// nullopt when its first element is not there. The walk ends at the first element that is
// not an instance of a definition of the document with more of the path to follow.
std::optional<std::vector<std::pair<edit::ComponentPath, std::string>>> walk(
    const model::Component& top, const std::string& file, const QStringList& segments) {
  std::vector<std::pair<edit::ComponentPath, std::string>> steps;
  const model::Component* component = &top;
  edit::ComponentPath path;
  model::ComponentLibrary library(canvasLibraryDirs(file));
  for (int i = 0; i < segments.size() && component; ++i) {
    const std::string id = segments[i].toStdString();
    const model::Element* element = component->findElement(id);
    if (!element) break;
    steps.emplace_back(path, id);
    if (element->kind != model::ElementKind::Component || i + 1 == segments.size()) break;
    auto ref = element->properties.find("ref");
    if (ref == element->properties.end() || !ref->second.is_string()) break;
    auto target = resolveComponentTarget(top, path, ref->second.get<std::string>(), file, library);
    if (!target || !target->local) break;
    path = target->path;
    component = componentAtPath(top, path);
  }
  if (steps.empty()) return std::nullopt;
  return steps;
}

}  // namespace

std::map<std::string, QStringList> problemMarks(const model::Component& top,
                                                const std::string& file,
                                                const edit::ComponentPath& view,
                                                const QStringList& texts) {
  std::map<std::string, QStringList> marks;
  for (const QString& text : texts) {
    for (const QString& target : messageTargets(text)) {
      auto steps = walk(top, file, target.split('.'));
      if (!steps) continue;
      for (const auto& [path, id] : *steps)
        if (path == view && !marks[id].contains(text)) marks[id] << text;
      break;
    }
  }
  return marks;
}

}  // namespace ergon::editor
