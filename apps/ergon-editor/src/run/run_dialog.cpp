#include "run/run_dialog.h"

#include <array>
#include <charconv>

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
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
  form->addRow(variables_);
  form->addRow(keep_);
  // The 3D view's settings matter only with it.
  auto follow = [this](bool on) {
    speed_->setEnabled(on);
    visualizer_->setEnabled(on);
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
  speed_->setEnabled(params.visual);
  visualizer_->setEnabled(params.visual);
  speed_->setText(params.speed > 0.0 ? numberText(params.speed) : QStringLiteral("max"));
  visualizer_->setText(params.visualizer);
  variables_->setChecked(params.variables);
  keep_->setChecked(params.keep);
  error_->clear();
  error_->hide();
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
