#include "window/equations_window.h"

#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace ergon::editor {

EquationsWindow::EquationsWindow(const QString& title, const QString& listing, QWidget* parent)
    : QWidget(parent, Qt::Window) {
  // A read-only monospaced text, no wrapping (equations are long lines).
  setWindowTitle(tr("Equations — %1").arg(title));
  setAttribute(Qt::WA_DeleteOnClose);
  auto* layout = new QVBoxLayout(this);
  text_ = new QPlainTextEdit(this);
  text_->setReadOnly(true);
  text_->setLineWrapMode(QPlainTextEdit::NoWrap);
  text_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  text_->setPlainText(listing);
  layout->addWidget(text_);
  resize(900, 700);
}

QString EquationsWindow::listing() const {
  return text_->toPlainText();
}

}  // namespace ergon::editor
