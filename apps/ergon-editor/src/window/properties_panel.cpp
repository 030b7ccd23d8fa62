#include "window/properties_panel.h"

#include <QApplication>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

#include "canvas/connection_members.h"
#include "canvas/instance_ports.h"
#include "ergon/base/error.h"
#include "window/component_target.h"
#include "window/expression_check.h"
#include "window/field_issue.h"
#include "window/value_text.h"

namespace ergon::editor {

namespace {

// Field keys that are not properties: they edit the element through editElement.
const QStringList kElementFields{"label", "dim", "inputs", "set"};
// Properties that are not expressions (names, files, lists): checked by the build.
const QStringList kTextProperties{"ref", "file", "script", "returns", "signs", "data"};
QString joined(const std::vector<std::string>& names) {
  QStringList list;
  for (const auto& n : names)
    list << QString::fromStdString(n);
  return list.join(", ");
}

}  // namespace

PropertiesPanel::PropertiesPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  summary_ = new QLabel(tr("Nothing selected"), this);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  auto* formHolder = new QWidget(this);
  form_ = new QFormLayout(formHolder);
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  layout->addWidget(formHolder);
  issue_ = new QLabel(this);
  issue_->setObjectName("propertyIssue");
  issue_->setWordWrap(true);
  issue_->setStyleSheet("color: #b00000;");
  issue_->setFont(QFont("monospace"));
  issue_->setVisible(false);
  layout->addWidget(issue_);
  layout->addStretch(1);
}

void PropertiesPanel::showSelection(edit::Session* session, const edit::ComponentPath& path,
                                    const edit::Selection& selection) {
  // One element selected: its fields; otherwise a count.
  session_ = session;
  path_ = path;
  const size_t links = selection.signals.size();  // Qt's macro of that name set aside
  selectedCount_ = static_cast<int>(selection.elements.size() + selection.bonds.size() + links +
                                    selection.connections.size());
  elementId_ = selection.elements.size() == 1 && selectedCount_ == 1 ? selection.elements.front()
                                                                     : std::string();
  connection_ =
      selection.connections.size() == 1 && selectedCount_ == 1 ? selection.connections.front() : -1;
  rebuild();
}

bool PropertiesPanel::showConnection() {
  // One connection selected: its ends, and the members it joins (read only).
  const model::Component* c = session_ ? componentAtPath(session_->document(), path_) : nullptr;
  if (c == nullptr || connection_ < 0 || static_cast<size_t>(connection_) >= c->connections.size())
    return false;
  const model::Connection& k = c->connections[static_cast<size_t>(connection_)];
  summary_->setText(
      tr("Connection %1 \u2014 %2")
          .arg(QString::fromStdString(k.from.text()), QString::fromStdString(k.to.text())));
  auto* members = new QLabel(connectionMembersText(
      *c, session_->document(), k,
      edit::libraryResolver(session_->file(), canvasLibraryDirs(session_->file()))));
  members->setObjectName("connectionMembers");
  members->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form_->addRow(members);
  return true;
}

const model::Element* PropertiesPanel::element() const {
  if (!session_ || elementId_.empty()) return nullptr;
  const model::Component* c = componentAtPath(session_->document(), path_);
  return c ? c->findElement(elementId_) : nullptr;
}

QLineEdit* PropertiesPanel::field(const QString& key) const {
  auto it = fields_.find(key);
  return it == fields_.end() ? nullptr : it->second;
}

QString PropertiesPanel::currentText(const model::Element& e, const QString& key) const {
  // The document's value of a field, as text.
  if (key == "id") return QString::fromStdString(e.id);
  if (key == "label") return QString::fromStdString(e.label);
  if (key == "dim") return QString::number(e.dim);
  if (key == "inputs") return joined(e.inputs);
  if (key == "set") {
    if (e.overrides.empty()) return {};
    model::Value object = model::Value::object();
    for (const auto& [name, value] : e.overrides)
      object[name] = value;
    return QString::fromStdString(object.dump());
  }
  auto it = e.properties.find(key.toStdString());
  return it == e.properties.end() ? QString() : valueToText(it->second);
}

void PropertiesPanel::rebuild() {
  // Drop the old fields (later: one of them may be sending the signal that got us here).
  while (form_->rowCount() > 0) {
    auto row = form_->takeRow(0);
    for (auto* item : {row.labelItem, row.fieldItem}) {
      if (!item) continue;
      if (item->widget()) item->widget()->deleteLater();
      delete item;
    }
  }
  fields_.clear();
  overrides_ = nullptr;
  parameters_.clear();
  issue_->clear();
  issue_->setVisible(false);

  const model::Element* e = element();
  if (!e && showConnection()) return;
  if (!e) {
    summary_->setText(selectedCount_ == 0 ? tr("Nothing selected")
                                          : tr("%n items selected", nullptr, selectedCount_));
    return;
  }
  kind_ = e->kind;
  summary_->setText(
      tr("Element %1 (%2)")
          .arg(QString::fromStdString(e->id), QString::fromStdString(model::kindName(e->kind))));

  // Id, kind, the kind's properties, then the fields every element has.
  auto addField = [this, e](const QString& key, const QString& label) {
    auto* edit = new QLineEdit(currentText(*e, key));
    edit->setObjectName("property_" + key);
    fields_[key] = edit;
    form_->addRow(label, edit);
    connect(edit, &QLineEdit::editingFinished, this, [this, key] { commit(key); });
    connect(edit, &QLineEdit::textChanged, this, [this, key] { validate(key); });
  };
  addField("id", tr("Id"));
  form_->addRow(tr("Kind"), new QLabel(QString::fromStdString(model::kindName(e->kind))));
  for (const auto& key : model::propertyKeys(e->kind))
    addField(QString::fromStdString(key), QString::fromStdString(key));
  addField("label", tr("Label"));
  if (model::isPowerElement(e->kind)) addField("dim", tr("Vector size"));
  if (model::isSignalBlock(e->kind) || model::isPowerElement(e->kind))
    addField("inputs", tr("Inputs"));
  if (e->kind != model::ElementKind::Component) return;

  // Overrides: a table of the component's parameters when it resolves, else the JSON text.
  auto component = instanceComponent(session_->document(), path_, *e, session_->file());
  if (!component) {
    addField("set", tr("Overrides"));
    return;
  }
  parameters_ = component->parameters;
  overrides_ = new QTableWidget(0, 4);
  overrides_->setObjectName("overridesTable");
  overrides_->setHorizontalHeaderLabels(
      {tr("Parameter"), tr("Default"), tr("Unit"), tr("Override")});
  overrides_->horizontalHeader()->setStretchLastSection(true);
  overrides_->verticalHeader()->setVisible(false);
  overrides_->setMinimumHeight(120);
  form_->addRow(new QLabel(tr("Parameter overrides")));
  form_->addRow(overrides_);
  fillOverrides(*e);
  connect(overrides_, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (column == 3) overrideEdited(row);
  });
}

void PropertiesPanel::fillOverrides(const model::Element& e) {
  // A row per parameter (its default, unit and override), then the overrides of other names.
  const QSignalBlocker quiet(overrides_);
  std::vector<std::string> names;
  for (const model::Parameter& p : parameters_)
    names.push_back(p.name);
  for (const auto& [name, value] : e.overrides)
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  overrides_->setRowCount(static_cast<int>(names.size()));
  for (size_t r = 0; r < names.size(); ++r) {
    const auto row = static_cast<int>(r);
    const model::Parameter* p = r < parameters_.size() ? &parameters_[r] : nullptr;
    auto fixed = [](const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      return item;
    };
    overrides_->setItem(row, 0, fixed(QString::fromStdString(names[r])));
    overrides_->setItem(row, 1, fixed(p ? valueToText(p->value) : tr("(not a parameter)")));
    overrides_->setItem(row, 2, fixed(p ? QString::fromStdString(p->unit) : QString()));
    if (p && !p->description.empty())
      overrides_->item(row, 0)->setToolTip(QString::fromStdString(p->description));
    auto found = e.overrides.find(names[r]);
    auto* value =
        new QTableWidgetItem(found == e.overrides.end() ? QString() : valueToText(found->second));
    overrides_->setItem(row, 3, value);
    value->setData(Qt::UserRole, p ? QString()
                                   : tr("override %1: the component has no parameter of that name")
                                         .arg(QString::fromStdString(names[r])));
    if (!p) value->setBackground(kInvalidFieldColour);
  }
  overrides_->resizeColumnsToContents();
}

QString PropertiesPanel::overrideProblem(int row) const {
  if (!overrides_ || row < 0 || row >= overrides_->rowCount() || !overrides_->item(row, 3))
    return {};
  return overrides_->item(row, 3)->data(Qt::UserRole).toString();
}

void PropertiesPanel::overrideEdited(int row) {
  const model::Element* e = element();
  if (!e || !overrides_) return;
  QTableWidgetItem* cell = overrides_->item(row, 3);
  const QString name = overrides_->item(row, 0)->text();
  const QString text = cell->text().trimmed();
  const bool known = static_cast<size_t>(row) < parameters_.size();

  // Checked as a value: an invalid one stays red in its cell, with the message below.
  QString problem;
  if (!known && !text.isEmpty())
    problem = tr("override %1: the component has no parameter of that name").arg(name);
  if (auto issue = text.isEmpty() ? std::nullopt : checkValueSyntax(text.toStdString()))
    problem = tr("override %1: %2").arg(name, issueWithCaret(text, *issue));
  {
    const QSignalBlocker quiet(overrides_);
    cell->setData(Qt::UserRole, problem);
    cell->setBackground(problem.isEmpty() ? QBrush() : QBrush(kInvalidFieldColour));
    cell->setToolTip(problem);
  }
  showIssue();
  if (!problem.isEmpty()) return;

  // One command: the element with that override set (or removed when empty).
  model::Element changed = *e;
  if (text.isEmpty())
    changed.overrides.erase(name.toStdString());
  else
    changed.overrides[name.toStdString()] = valueFromText(text);
  if (changed.overrides == e->overrides) return;
  try {
    session_->execute(edit::editElement(path_, elementId_, changed));
  } catch (const std::exception& error) {
    Q_EMIT message(QString::fromStdString(error.what()));
    if (const model::Element* now = element()) fillOverrides(*now);
  }
}

void PropertiesPanel::showIssue() {
  // The first invalid field's or override's message below the form.
  QString first;
  for (const auto& [k, f] : fields_)
    if (first.isEmpty()) first = fieldMark(f);
  for (int r = 0; overrides_ && r < overrides_->rowCount() && first.isEmpty(); ++r)
    first = overrideProblem(r);
  issue_->setText(first);
  issue_->setVisible(!first.isEmpty());
}

void PropertiesPanel::refresh() {
  // The element gone or changed kind: rebuild; otherwise update the fields not in use.
  const model::Element* e = element();
  if (!e || e->kind != kind_) {
    rebuild();
    return;
  }
  for (auto& [key, edit] : fields_)
    if (!edit->hasFocus()) edit->setText(currentText(*e, key));
  // The overrides table, unless a cell is being edited or holds refused text.
  QWidget* focus = QApplication::focusWidget();
  const bool editing =
      overrides_ && focus && focus != overrides_ && overrides_->isAncestorOf(focus);
  if (overrides_ && !editing) {
    bool refused = false;
    for (int r = 0; r < overrides_->rowCount(); ++r)
      refused =
          refused || (static_cast<size_t>(r) < parameters_.size() && !overrideProblem(r).isEmpty());
    if (!refused) fillOverrides(*e);
  }
}

QString PropertiesPanel::problemOf(const model::Element& e, const QString& key,
                                   const QString& text) const {
  const QString t = text.trimmed();
  // The id: an identifier no other element of the component has.
  if (key == "id") {
    if (!model::isIdentifier(t.toStdString()))
      return tr("id \"%1\" is not an identifier (a letter or _, then letters, digits, _)").arg(t);
    const model::Component* c = session_ ? componentAtPath(session_->document(), path_) : nullptr;
    if (t.toStdString() != e.id && c && c->findElement(t.toStdString()))
      return tr("id \"%1\" is already used in this component").arg(t);
    return {};
  }
  if (key == "label") return {};
  if (key == "dim") {
    bool ok = false;
    const int dim = t.toInt(&ok);
    return ok && dim >= 1 ? QString() : tr("vector size must be a positive integer");
  }
  if (key == "inputs") {
    for (const QString& name : t.split(',', Qt::SkipEmptyParts))
      if (!model::isIdentifier(name.trimmed().toStdString()))
        return tr("input \"%1\" is not an identifier").arg(name.trimmed());
    return {};
  }
  // Overrides: a JSON object of values, each a number, an expression or an array.
  if (key == "set") {
    if (t.isEmpty()) return {};
    const auto object = model::Value::parse(t.toStdString(), nullptr, false);
    if (!object.is_object()) return tr("overrides: expected {\"name\": value, ...}");
    for (const auto& [name, value] : object.items()) {
      if (!model::isIdentifier(name))
        return tr("overrides: \"%1\" is not a parameter name").arg(QString::fromStdString(name));
      const std::string valueText = value.is_string() ? value.get<std::string>() : value.dump();
      if (auto issue = checkValueSyntax(valueText))
        return tr("override %1: %2")
            .arg(QString::fromStdString(name),
                 issueWithCaret(QString::fromStdString(valueText), *issue));
    }
    return {};
  }
  // A property: an expression (or a number or array of them); empty removes it.
  if (t.isEmpty() || kTextProperties.contains(key)) return {};
  if (auto issue = checkValueSyntax(t.toStdString())) return key + ": " + issueWithCaret(t, *issue);
  return {};
}

bool PropertiesPanel::validate(const QString& key) {
  const model::Element* e = element();
  QLineEdit* edit = field(key);
  if (!e || !edit) return false;
  // The field's colour and tooltip; the first invalid field's message below the form.
  const QString problem = problemOf(*e, key, edit->text());
  markField(edit, problem);
  showIssue();
  return problem.isEmpty();
}

QString PropertiesPanel::fieldProblem(const QString& key) const {
  return fieldMark(field(key));
}

void PropertiesPanel::commit(const QString& key) {
  const model::Element* e = element();
  QLineEdit* edit = field(key);
  if (!e || !edit) return;
  const QString text = edit->text().trimmed();
  if (text == currentText(*e, key)) return;
  // Invalid text stays in its red field and makes no command.
  if (!validate(key)) return;

  // One command for the field: rename, a property, or the element's other data.
  try {
    if (key == "id") {
      // The panel follows the new id while the command announces the change.
      const std::string oldId = elementId_;
      elementId_ = text.toStdString();
      try {
        session_->execute(edit::renameElement(path_, oldId, elementId_));
      } catch (...) {
        elementId_ = oldId;
        throw;
      }
      Q_EMIT elementRenamed(text);
    } else if (kElementFields.contains(key)) {
      model::Element changed = *e;
      if (key == "label") {
        changed.label = text.toStdString();
      } else if (key == "dim") {
        bool ok = false;
        const int dim = text.toInt(&ok);
        if (!ok || dim < 1) throw InputError("vector size must be a positive integer");
        changed.dim = dim;
      } else if (key == "inputs") {
        changed.inputs.clear();
        for (const QString& name : text.split(',', Qt::SkipEmptyParts))
          changed.inputs.push_back(name.trimmed().toStdString());
      } else if (key == "set") {
        changed.overrides.clear();
        if (!text.isEmpty()) {
          const auto object = model::Value::parse(text.toStdString(), nullptr, false);
          if (!object.is_object()) throw InputError("overrides: expected {\"name\": value, ...}");
          for (const auto& [name, value] : object.items())
            changed.overrides[name] = value;
        }
      }
      session_->execute(edit::editElement(path_, elementId_, changed));
    } else {
      session_->execute(
          edit::setElementProperty(path_, elementId_, key.toStdString(), valueFromText(text)));
    }
  } catch (const std::exception& error) {
    // Refused: say why and show the document's value again.
    Q_EMIT message(QString::fromStdString(error.what()));
    if (const model::Element* now = element()) edit->setText(currentText(*now, key));
  }
}

}  // namespace ergon::editor
