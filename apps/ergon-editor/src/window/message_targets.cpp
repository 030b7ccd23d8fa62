#include "window/message_targets.h"

#include <QRegularExpression>

namespace ergon::editor {

QStringList messageTargets(const QString& message) {
  QStringList targets;
  auto add = [&targets](const QString& t) {
    if (!t.isEmpty() && !targets.contains(t)) targets << t;
  };

  // "component 'a.b': element 'x'" (loader and flattening errors) and "element 'x'".
  static const QRegularExpression componentElement("component '([^']+)'\\s*:\\s*element '([^']+)'");
  for (auto m = componentElement.globalMatch(message); m.hasNext();) {
    const auto match = m.next();
    add(QString(match.captured(1)).replace('/', '.') + "." + match.captured(2));
  }
  static const QRegularExpression element("element '([^']+)'");
  for (auto m = element.globalMatch(message); m.hasNext();)
    add(m.next().captured(1));

  // Hierarchical names outside file names: identifiers joined by dots.
  static const QRegularExpression dotted(
      "(?<![\\w./-])([A-Za-z_]\\w*(?:\\.[A-Za-z_]\\w*)+)(?:\\[\\d+\\])?(?![\\w/-])");
  static const QRegularExpression fileName("\\.(bgm|csv|visual|stl|png|svg|json)$",
                                           QRegularExpression::CaseInsensitiveOption);
  for (auto m = dotted.globalMatch(message); m.hasNext();) {
    const QString name = m.next().captured(1);
    if (!fileName.match(name).hasMatch()) add(name);
  }

  // Any other quoted identifier ('spring').
  static const QRegularExpression quoted("'([A-Za-z_]\\w*)'");
  for (auto m = quoted.globalMatch(message); m.hasNext();)
    add(m.next().captured(1));
  return targets;
}

}  // namespace ergon::editor
