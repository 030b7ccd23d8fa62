#include "window/properties_panel.h"

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include "ergon/base/error.h"
#include "window/component_target.h"
#include "window/expression_check.h"
#include "window/value_text.h"

namespace ergon::editor {

namespace {

// Field keys that are not properties: they edit the element through editElement.
const QStringList kElementFields{"label", "dim", "inputs", "set"};
// Properties that are not expressions (names, files, lists): checked by the build.
const QStringList kTextProperties{"ref", "file", "script", "returns", "signs", "data"};
// The style of a field whose text is refused.
const char* const kInvalidStyle = "QLineEdit { background: #ffd6d6; border: 1px solid #c00000; }";

// The message of an expression issue, with the text and a caret under its position.
QString withCaret(const QString& text, const ExpressionIssue& issue) {
  QString message = QString::fromStdString(issue.message);
  if (issue.position < 0) return message;
  return message + "\n" + text + "\n" + QString(issue.position, ' ') + "^";
}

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
  selectedCount_ = static_cast<int>(selection.elements.size() + selection.bonds.size() + links);
  elementId_ = selection.elements.size() == 1 && selectedCount_ == 1 ? selection.elements.front()
                                                                     : std::string();
  rebuild();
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
  issue_->clear();
  issue_->setVisible(false);

  const model::Element* e = element();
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
  if (e->kind == model::ElementKind::Component) addField("set", tr("Overrides"));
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
                 withCaret(QString::fromStdString(valueText), *issue));
    }
    return {};
  }
  // A property: an expression (or a number or array of them); empty removes it.
  if (t.isEmpty() || kTextProperties.contains(key)) return {};
  if (auto issue = checkValueSyntax(t.toStdString())) return key + ": " + withCaret(t, *issue);
  return {};
}

bool PropertiesPanel::validate(const QString& key) {
  const model::Element* e = element();
  QLineEdit* edit = field(key);
  if (!e || !edit) return false;
  // The field's colour and tooltip; the first invalid field's message below the form.
  const QString problem = problemOf(*e, key, edit->text());
  edit->setProperty("problem", problem);
  edit->setStyleSheet(problem.isEmpty() ? QString() : QString(kInvalidStyle));
  edit->setToolTip(problem);
  QString first;
  for (const auto& [k, f] : fields_)
    if (first.isEmpty()) first = f->property("problem").toString();
  issue_->setText(first);
  issue_->setVisible(!first.isEmpty());
  return problem.isEmpty();
}

QString PropertiesPanel::fieldProblem(const QString& key) const {
  QLineEdit* edit = field(key);
  return edit ? edit->property("problem").toString() : QString();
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
