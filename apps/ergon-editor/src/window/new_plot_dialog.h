#pragma once
// "New plot": choose the columns to plot against t or against another column.

#include <QDialog>

#include "ergon/model/document.h"

class QComboBox;
class QLineEdit;
class QListWidget;

namespace ergon::editor {

class NewPlotDialog : public QDialog {
  Q_OBJECT
 public:
  /// `columns`: the run's columns ("t" first); `name`: the new plot's identifier.
  NewPlotDialog(const QStringList& columns, const QString& name, QWidget* parent = nullptr);

  /// The plot as chosen: one series per checked column against the x column.
  model::PlotSpec spec() const;
  void setXColumn(const QString& column);
  void setYColumns(const QStringList& columns);

 private:
  QString name_;
  QLineEdit* title_ = nullptr;
  QComboBox* x_ = nullptr;
  QListWidget* y_ = nullptr;
};

}  // namespace ergon::editor
