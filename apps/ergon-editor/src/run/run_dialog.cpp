#include "run/run_dialog.h"

#include <array>
#include <charconv>
#include <cmath>
#include <initializer_list>

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include "run/run_parameters.h"

namespace ergon::editor {

namespace {

// A number field named `name` (tests find the fields by name).
QLineEdit* numberField(const QString& name, QWidget* parent) {
  auto* field = new QLineEdit(parent);
  field->setObjectName(name);
  return field;
}

// A value as the field shows it: shortest text that reads back exactly.
QString numberText(double v) {
  // std::to_chars without a format gives the shortest text that reads back exactly.
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
  return QString::fromLatin1(text.data(), static_cast<int>(end - text.data()));
}

// Parses `field` into `value`; false when it holds no number.
bool readNumber(const QLineEdit* field, double* value) {
  bool ok = false;
  *value = field->text().trimmed().toDouble(&ok);
  return ok;
}

// The names of a comma-separated list, trimmed, empty ones left out.
QStringList namesOf(const QLineEdit* field) {
  QStringList names;
  for (const QString& name : field->text().split(','))
    if (!name.trimmed().isEmpty()) names << name.trimmed();
  return names;
}

// A field for the power view's names with an "Add" button whose menu appends a name.
QToolButton* addButton(const QString& name, QLineEdit* field, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setObjectName(name);
  button->setText(QObject::tr("Add"));
  button->setPopupMode(QToolButton::InstantPopup);
  button->setMenu(new QMenu(button));
  QObject::connect(button->menu(), &QMenu::triggered, field, [field](QAction* action) {
    QStringList names = namesOf(field);
    names << action->text();
    field->setText(names.join(','));
  });
  return button;
}

// A row of the form: the field and its Add button.
QWidget* withButton(QLineEdit* field, QToolButton* button, QWidget* parent) {
  auto* row = new QWidget(parent);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(field, 1);
  layout->addWidget(button);
  return row;
}

}  // namespace

RunDialog::RunDialog(const RunParameters& defaults, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Run"));

  // The fields.
  tEnd_ = numberField(QStringLiteral("tEnd"), this);
  step_ = numberField(QStringLiteral("step"), this);
  rtol_ = numberField(QStringLiteral("rtol"), this);
  atol_ = numberField(QStringLiteral("atol"), this);
  visual_ = new QCheckBox(tr("Show in the 3D view (ergon-visual)"), this);
  visual_->setObjectName(QStringLiteral("visual"));
  speed_ = numberField(QStringLiteral("speed"), this);
  speed_->setToolTip(
      tr("Model seconds per wall second while the 3D view shows the run "
         "(0.1 to 10), or max: as fast as possible"));
  visualizer_ = new QLineEdit(this);
  visualizer_->setObjectName(QStringLiteral("visualizer"));
  visualizer_->setPlaceholderText(tr("ergon-visual"));
  visualizer_->setToolTip(
      tr("Another program speaking docs/protocol.md, started with "
         "ergon-visual's arguments"));
  // The power view: efforts and rates chosen among what the run sends, and a fixed range.
  powerEfforts_ = new QLineEdit(this);
  powerEfforts_->setObjectName(QStringLiteral("powerEfforts"));
  powerEfforts_->setPlaceholderText(tr("off (efforts, one per joint: tau1,tau2,F3)"));
  powerEfforts_->setToolTip(
      tr("Power view: each joint's link coloured by the power its drive delivers; the "
         "drives' efforts among the values the run sends to the 3D view, in joint order "
         "(ergon run --visual-power)"));
  powerRates_ = new QLineEdit(this);
  powerRates_->setObjectName(QStringLiteral("powerRates"));
  powerRates_->setPlaceholderText(tr("difference quotients of the joints"));
  powerRates_->setToolTip(
      tr("The joints' rates among the values sent, one per effort (ergon run "
         "--visual-power-rates); empty: the 3D view differentiates the joint values"));
  powerRange_ = numberField(QStringLiteral("powerRange"), this);
  powerRange_->setPlaceholderText(tr("largest power so far"));
  powerRange_->setToolTip(
      tr("The colour bar's range P [W], from -P to +P (ergon run --visual-power-range); "
         "empty: the largest power seen so far"));
  addEffort_ = addButton(QStringLiteral("addPowerEffort"), powerEfforts_, this);
  addRate_ = addButton(QStringLiteral("addPowerRate"), powerRates_, this);
  variables_ = new QCheckBox(tr("Record every variable (to plot any of them)"), this);
  variables_->setObjectName(QStringLiteral("variables"));
  keep_ = new QCheckBox(tr("Save these settings with the model"), this);
  keep_->setObjectName(QStringLiteral("keep"));
  keep_->setToolTip(
      tr("End time, output step and tolerances become the model's run settings "
         "(saved in its file; one undo step)"));
  auto* form = new QFormLayout;
  form->addRow(tr("End time [s]:"), tEnd_);
  form->addRow(tr("Output step [s]:"), step_);
  form->addRow(tr("Relative tolerance:"), rtol_);
  form->addRow(tr("Absolute tolerance:"), atol_);
  form->addRow(visual_);
  form->addRow(tr("3D view speed (F or max):"), speed_);
  form->addRow(tr("3D view program:"), visualizer_);
  form->addRow(tr("Power view efforts:"), withButton(powerEfforts_, addEffort_, this));
  form->addRow(tr("Power view rates:"), withButton(powerRates_, addRate_, this));
  form->addRow(tr("Power view range [W]:"), powerRange_);
  form->addRow(variables_);
  form->addRow(keep_);
  // The 3D view's settings matter only with it.
  auto follow = [this](bool on) {
    for (QWidget* w : std::initializer_list<QWidget*>{
             speed_, visualizer_, powerEfforts_, powerRates_, powerRange_, addEffort_, addRate_})
      w->setEnabled(on);
  };
  connect(visual_, &QCheckBox::toggled, this, follow);

  // The error line, hidden while there is nothing to say.
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("error"));
  error_->setStyleSheet(QStringLiteral("color: #b00020"));
  error_->setWordWrap(true);
  error_->hide();

  // OK / Cancel.
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Run"));
  buttons->button(QDialogButtonBox::Ok)->setObjectName(QStringLiteral("run"));
  buttons->button(QDialogButtonBox::Cancel)->setObjectName(QStringLiteral("cancel"));
  connect(buttons, &QDialogButtonBox::accepted, this, &RunDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &RunDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(error_);
  layout->addWidget(buttons);
  setParameters(defaults);
}

RunDialog::~RunDialog() = default;

RunParameters RunDialog::parameters() const {
  RunParameters params = accepted_;
  readFields(&params);
  return params;
}

void RunDialog::setParameters(const RunParameters& params) {
  accepted_ = params;
  tEnd_->setText(numberText(params.tEnd));
  step_->setText(numberText(params.step));
  rtol_->setText(numberText(params.rtol));
  atol_->setText(numberText(params.atol));
  visual_->setChecked(params.visual);
  for (QWidget* w : std::initializer_list<QWidget*>{speed_, visualizer_, powerEfforts_, powerRates_,
                                                    powerRange_, addEffort_, addRate_})
    w->setEnabled(params.visual);
  powerEfforts_->setText(QString::fromStdString(params.power.efforts));
  powerRates_->setText(QString::fromStdString(params.power.rates));
  powerRange_->setText(QString::fromStdString(params.power.range));
  speed_->setText(params.speed > 0.0 ? numberText(params.speed) : QStringLiteral("max"));
  visualizer_->setText(params.visualizer);
  variables_->setChecked(params.variables);
  keep_->setChecked(params.keep);
  error_->clear();
  error_->hide();
}

void RunDialog::setPowerChoices(const QStringList& names) {
  powerChoices_ = names;
  for (QToolButton* button : {addEffort_, addRate_}) {
    button->menu()->clear();
    for (const QString& name : names)
      button->menu()->addAction(name);
    button->setToolTip(names.isEmpty() ? tr("The model's ipc block sends no values")
                                       : tr("Add one of the values the run sends"));
  }
}

QString RunDialog::errorText() const {
  return error_->text();
}

QString RunDialog::readFields(RunParameters* params) const {
  // Each field must hold a number ...
  const std::pair<const QLineEdit*, double*> fields[] = {{tEnd_, &params->tEnd},
                                                         {step_, &params->step},
                                                         {rtol_, &params->rtol},
                                                         {atol_, &params->atol}};
  const QString names[] = {tr("end time"), tr("output step"), tr("relative tolerance"),
                           tr("absolute tolerance")};
  for (size_t i = 0; i < 4; ++i)
    if (!readNumber(fields[i].first, fields[i].second))
      return tr("The %1 is not a number: \"%2\".").arg(names[i], fields[i].first->text());
  params->visual = visual_->isChecked();
  params->variables = variables_->isChecked();
  params->keep = keep_->isChecked();
  const QString speed = speed_->text().trimmed();
  if (speed.compare(QStringLiteral("max"), Qt::CaseInsensitive) == 0)
    params->speed = 0.0;
  else if (!readNumber(speed_, &params->speed) || params->speed <= 0.0)
    return tr("The speed must be a factor from 0.1 to 10, or max: \"%1\".").arg(speed_->text());
  params->visualizer = visualizer_->text().trimmed();
  // The power view (with the 3D view only): names the run sends, a rate per effort, a
  // positive range; rates and range only with efforts (as ergon run asks).
  params->power = {};
  if (!params->visual) return checkRunParameters(*params);
  const QStringList efforts = namesOf(powerEfforts_);
  const QStringList rates = namesOf(powerRates_);
  for (const QString& name : efforts + rates)
    if (!powerChoices_.isEmpty() && !powerChoices_.contains(name))
      return tr("The power view's \"%1\" is not among the values the run sends to the 3D view "
                "(%2).")
          .arg(name, powerChoices_.join(", "));
  if (efforts.isEmpty() && (!rates.isEmpty() || !powerRange_->text().trimmed().isEmpty()))
    return tr("The power view's rates and range go with its efforts.");
  if (!rates.isEmpty() && rates.size() != efforts.size())
    return tr("The power view needs one rate per effort: %1 efforts, %2 rates.")
        .arg(efforts.size())
        .arg(rates.size());
  double range = 0.0;
  if (!powerRange_->text().trimmed().isEmpty() &&
      (!readNumber(powerRange_, &range) || !(range > 0.0) || !std::isfinite(range)))
    return tr("The power view's range must be a positive number of watts: \"%1\".")
        .arg(powerRange_->text());
  params->power.efforts = efforts.join(',').toStdString();
  params->power.rates = rates.join(',').toStdString();
  params->power.range = powerRange_->text().trimmed().toStdString();
  // ... within its range.
  return checkRunParameters(*params);
}

void RunDialog::accept() {
  // Invalid values: say why and stay open.
  RunParameters params = accepted_;
  const QString problem = readFields(&params);
  if (!problem.isEmpty()) {
    error_->setText(problem);
    error_->show();
    return;
  }
  accepted_ = params;
  error_->clear();
  error_->hide();
  QDialog::accept();
}

}  // namespace ergon::editor
