#include "window/parameters_dialog.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QGridLayout>
#include <QInputMethodEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QTextCharFormat>
#include <QVBoxLayout>
#include <regex>

#include "window/value_text.h"

namespace ergon::editor {

namespace {

// Underlines `length` characters from `start` in a line edit (an empty length clears it),
// through the input-method formats QLineEdit draws over its text.
void underline(QLineEdit* edit, int start, int length) {
  QList<QInputMethodEvent::Attribute> attributes;
  if (length > 0) {
    QTextCharFormat format;
    format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
    format.setUnderlineColor(Qt::red);
    format.setForeground(Qt::red);
    attributes << QInputMethodEvent::Attribute(QInputMethodEvent::TextFormat,
                                               start - edit->cursorPosition(), length, format);
  }
  QInputMethodEvent event(QString(), attributes);
  QCoreApplication::sendEvent(edit, &event);
}

bool isIdentifier(const std::string& s) {
  static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(s, identifier);
}

}  // namespace

ParametersDialog::ParametersDialog(const std::vector<model::Parameter>& parameters, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Parameters"));
  auto* layout = new QVBoxLayout(this);

  // The rows, in a scroll area: a header line, then one line of fields per parameter.
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* table = new QWidget(scroll);
  grid_ = new QGridLayout(table);
  grid_->setColumnStretch(1, 2);
  grid_->setColumnStretch(3, 3);
  const QStringList headers{tr("Name"), tr("Value"), tr("Unit"), tr("Description")};
  for (int c = 0; c < headers.size(); ++c)
    grid_->addWidget(new QLabel(headers[c], table), 0, c);
  scroll->setWidget(table);
  layout->addWidget(scroll, 1);

  // Add and remove buttons.
  auto* rowButtons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add parameter"), this);
  auto* remove = new QPushButton(tr("Remove parameter"), this);
  add->setObjectName(QStringLiteral("addParameter"));
  remove->setObjectName(QStringLiteral("removeParameter"));
  rowButtons->addWidget(add);
  rowButtons->addWidget(remove);
  rowButtons->addStretch(1);
  layout->addLayout(rowButtons);
  connect(add, &QPushButton::clicked, this, [this] {
    addRow();
    rows_.back().name->setFocus();
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    if (rows_.empty()) return;
    removeRow(focusRow_ >= 0 && focusRow_ < rowCount() ? focusRow_ : rowCount() - 1);
  });

  // The error line: the message, then the text with a caret under the position.
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("error"));
  error_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  error_->setStyleSheet("color: #b00000");
  error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(error_);

  // OK and Cancel; OK only while every row is fine.
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  ok_->setObjectName(QStringLiteral("ok"));
  buttons->button(QDialogButtonBox::Cancel)->setObjectName(QStringLiteral("cancel"));
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    if (acceptable()) accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);

  for (const auto& p : parameters)
    addRow(p);
  resize(720, 420);
  check();
}

void ParametersDialog::addRow(const model::Parameter& parameter) {
  // Four fields; every keystroke in the name or value re-checks the rows.
  Row row;
  row.name = new QLineEdit(QString::fromStdString(parameter.name));
  row.value = new QLineEdit(valueToText(parameter.value));
  row.unit = new QLineEdit(QString::fromStdString(parameter.unit));
  row.description = new QLineEdit(QString::fromStdString(parameter.description));
  row.value->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  for (QLineEdit* field : {row.name, row.value}) {
    connect(field, &QLineEdit::textChanged, this, [this, field] {
      for (size_t i = 0; i < rows_.size(); ++i)
        if (rows_[i].name == field || rows_[i].value == field) focusRow_ = static_cast<int>(i);
      check();
    });
  }
  rows_.push_back(row);
  relayout();
  check();
}

void ParametersDialog::removeRow(int row) {
  if (row < 0 || row >= rowCount()) return;
  const Row& r = rows_[static_cast<size_t>(row)];
  for (QLineEdit* field : {r.name, r.value, r.unit, r.description}) {
    grid_->removeWidget(field);
    field->deleteLater();
  }
  rows_.erase(rows_.begin() + row);
  focusRow_ = -1;
  relayout();
  check();
}

void ParametersDialog::relayout() {
  // Rows sit below the header line, in their list order; the fields are named by row
  // ("name_0", "value_0", "unit_0", "description_0", ...: tests find them so).
  for (const auto& row : rows_)
    for (QLineEdit* field : {row.name, row.value, row.unit, row.description})
      grid_->removeWidget(field);
  for (size_t i = 0; i < rows_.size(); ++i) {
    const int r = static_cast<int>(i) + 1;
    grid_->addWidget(rows_[i].name, r, 0);
    grid_->addWidget(rows_[i].value, r, 1);
    grid_->addWidget(rows_[i].unit, r, 2);
    grid_->addWidget(rows_[i].description, r, 3);
    const QString n = QString::number(i);
    rows_[i].name->setObjectName(QStringLiteral("name_") + n);
    rows_[i].value->setObjectName(QStringLiteral("value_") + n);
    rows_[i].unit->setObjectName(QStringLiteral("unit_") + n);
    rows_[i].description->setObjectName(QStringLiteral("description_") + n);
  }
  grid_->setRowStretch(static_cast<int>(rows_.size()) + 1, 1);
}

std::vector<model::Parameter> ParametersDialog::parameters() const {
  std::vector<model::Parameter> result;
  for (const auto& row : rows_) {
    const std::string name = row.name->text().trimmed().toStdString();
    if (name.empty()) continue;
    result.push_back({name, valueFromText(row.value->text()),
                      row.unit->text().trimmed().toStdString(),
                      row.description->text().trimmed().toStdString()});
  }
  return result;
}

std::optional<ExpressionIssue> ParametersDialog::issue(int row) const {
  return rows_.at(static_cast<size_t>(row)).issue;
}

bool ParametersDialog::acceptable() const {
  for (const auto& row : rows_)
    if (row.issue) return false;
  return true;
}

QString ParametersDialog::errorText() const {
  return error_->text();
}

void ParametersDialog::check() {
  // The names every value may use.
  std::set<std::string> names;
  std::map<std::string, int> counts;
  for (const auto& row : rows_) {
    const std::string name = row.name->text().trimmed().toStdString();
    if (name.empty()) continue;
    names.insert(name);
    ++counts[name];
  }

  // Each row: its name, then its value.
  for (auto& row : rows_) {
    const std::string name = row.name->text().trimmed().toStdString();
    row.issue.reset();
    row.nameIssue = false;
    if (name.empty() && row.value->text().trimmed().isEmpty()) {
      // An empty row is dropped on OK.
    } else if (!isIdentifier(name)) {
      row.issue = ExpressionIssue{"the name '" + name + "' is not an identifier", -1};
      row.nameIssue = true;
    } else if (counts[name] > 1) {
      row.issue = ExpressionIssue{"the name '" + name + "' is used twice", -1};
      row.nameIssue = true;
    } else {
      row.issue = checkParameterValue(row.value->text().toStdString(), names, name);
    }
  }
  showIssue();
}

void ParametersDialog::showIssue() {
  // Mark every row's fields; underline the value at the issue's position.
  for (auto& row : rows_) {
    const bool bad = row.issue.has_value();
    row.name->setStyleSheet(bad && row.nameIssue ? "background: #ffe0e0" : "");
    row.value->setStyleSheet(bad && !row.nameIssue ? "background: #ffe0e0" : "");
    row.value->setToolTip(bad ? QString::fromStdString(row.issue->message) : QString());
    const int length = row.value->text().size();
    if (bad && !row.nameIssue && row.issue->position >= 0 && length > 0)
      underline(row.value, std::min(row.issue->position, length - 1), 1);
    else
      underline(row.value, 0, 0);
  }

  // The message of the row last edited, or else of the first bad row.
  int shown = -1;
  if (focusRow_ >= 0 && focusRow_ < rowCount() && rows_[static_cast<size_t>(focusRow_)].issue)
    shown = focusRow_;
  for (int i = 0; shown < 0 && i < rowCount(); ++i)
    if (rows_[static_cast<size_t>(i)].issue) shown = i;
  ok_->setEnabled(shown < 0);
  if (shown < 0) {
    error_->clear();
    return;
  }
  const Row& row = rows_[static_cast<size_t>(shown)];
  QString text =
      tr("%1: %2").arg(row.name->text().trimmed(), QString::fromStdString(row.issue->message));
  if (!row.nameIssue && row.issue->position >= 0) {
    text += "\n  " + row.value->text() + "\n  " + QString(row.issue->position, ' ') + "^";
  }
  error_->setText(text);
}

}  // namespace ergon::editor
