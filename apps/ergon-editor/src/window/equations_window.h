#pragma once
// A window showing a built model's equations (dae::equationListing).

#include <QWidget>

class QPlainTextEdit;

namespace ergon::editor {

class EquationsWindow : public QWidget {
  Q_OBJECT
 public:
  EquationsWindow(const QString& title, const QString& listing, QWidget* parent = nullptr);
  QString listing() const;

 private:
  QPlainTextEdit* text_ = nullptr;
};

}  // namespace ergon::editor
