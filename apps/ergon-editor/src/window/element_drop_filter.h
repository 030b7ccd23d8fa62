#pragma once
// Accepts library drops on a diagram: an event filter on the view's viewport that places
// the dragged element (kElementMimeType) where it is dropped.

#include <QObject>

namespace ergon::editor {

class DiagramView;

class ElementDropFilter : public QObject {
  Q_OBJECT
 public:
  /// Installs itself on `view`'s viewport (and enables drops there); owned by the view.
  explicit ElementDropFilter(DiagramView* view);

 Q_SIGNALS:
  /// A drop that could not be placed (bad data or a refused command).
  void message(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  DiagramView* view_;
};

}  // namespace ergon::editor
