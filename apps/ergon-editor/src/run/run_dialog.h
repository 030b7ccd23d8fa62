#pragma once
// The Run dialog: end time, output step, tolerances and the 3D view (its speed, the program
// started and the power view), with defaults from the model's run settings; wrong values are
// reported in the dialog, which then stays open.

#include <QDialog>
#include <QStringList>

#include "run/run_controller.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QToolButton;

namespace ergon::editor {

class RunDialog : public QDialog {
  Q_OBJECT
 public:
  /// Fields filled from `defaults` (see defaultRunParameters).
  explicit RunDialog(const RunParameters& defaults, QWidget* parent = nullptr);
  ~RunDialog() override;

  /// The values as entered; meaningful once exec() returned Accepted.
  RunParameters parameters() const;
  void setParameters(const RunParameters& params);
  /// The names the power view chooses its efforts and rates from (visualInputsOf: what the
  /// run sends to the 3D view); the fields' Add menus list them and a name outside them is
  /// refused. Empty: any name (the 3D view refuses one it is not sent).
  void setPowerChoices(const QStringList& names);
  const QStringList& powerChoices() const { return powerChoices_; }
  /// The error shown in the dialog (empty while the values are fine).
  QString errorText() const;

  /// Closes with Accepted only when every field holds a valid value.
  void accept() override;

 private:
  /// Reads the fields into `params`; returns what is wrong, or an empty string.
  QString readFields(RunParameters* params) const;

  QLineEdit* tEnd_ = nullptr;
  QLineEdit* step_ = nullptr;
  QLineEdit* rtol_ = nullptr;
  QLineEdit* atol_ = nullptr;
  QCheckBox* visual_ = nullptr;
  QLineEdit* speed_ = nullptr;         ///< "1", "0.5", "max"
  QLineEdit* visualizer_ = nullptr;    ///< "" for ergon-visual
  QLineEdit* powerEfforts_ = nullptr;  ///< "tau1,tau2,F3" ("" no power view)
  QLineEdit* powerRates_ = nullptr;    ///< "w1,w2,v3" ("" difference quotients)
  QLineEdit* powerRange_ = nullptr;    ///< [W] "" the colour bar grows
  QToolButton* addEffort_ = nullptr;
  QToolButton* addRate_ = nullptr;
  QStringList powerChoices_;
  QCheckBox* variables_ = nullptr;
  QCheckBox* keep_ = nullptr;  ///< save the settings with the model
  QLabel* error_ = nullptr;
  RunParameters accepted_;
};

}  // namespace ergon::editor
