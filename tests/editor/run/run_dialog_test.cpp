// RunDialog: defaults from the model, invalid values keep it open with the error shown,
// valid ones close it with the values entered.

#include "run/run_dialog.h"

#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QtTest>

namespace ergon::editor {

namespace {

// The dialog's field named `name`.
QLineEdit* field(RunDialog& dialog, const char* name) {
  return dialog.findChild<QLineEdit*>(QString::fromLatin1(name));
}

}  // namespace

class RunDialogTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // The fields show the model's run settings.
  void defaultsFromTheModel() {
    model::Component document;
    document.run.tEnd = 2.5;
    document.run.step = 0.001;
    document.run.rtol = 1e-9;
    document.run.atol = 1e-12;
    RunDialog dialog(defaultRunParameters(document));
    QCOMPARE(field(dialog, "tEnd")->text().toDouble(), 2.5);
    QCOMPARE(field(dialog, "step")->text().toDouble(), 0.001);
    QCOMPARE(field(dialog, "rtol")->text().toDouble(), 1e-9);
    QCOMPARE(field(dialog, "atol")->text().toDouble(), 1e-12);
    QVERIFY(!dialog.findChild<QCheckBox*>("visual")->isChecked());
    QVERIFY(!dialog.findChild<QCheckBox*>("variables")->isChecked());
    const RunParameters p = dialog.parameters();
    QCOMPARE(p.tEnd, 2.5);
    QCOMPARE(p.atol, 1e-12);
  }

  // Values are shown in the shortest text that reads back exactly.
  void shortestRoundTripText() {
    RunParameters p;
    p.tEnd = 20.0;
    p.step = 0.1;
    p.rtol = 1e-6;
    p.atol = 1.0 / 3.0;
    RunDialog dialog(p);
    QCOMPARE(field(dialog, "tEnd")->text(), QString("20"));
    QCOMPARE(field(dialog, "step")->text(), QString("0.1"));
    QCOMPARE(field(dialog, "rtol")->text(), QString("1e-06"));
    QCOMPARE(field(dialog, "atol")->text().toDouble(), 1.0 / 3.0);
    QCOMPARE(field(dialog, "atol")->text().size(), 18);  // "0." and 16 digits
  }

  // Each invalid value: not accepted, the error names the field.
  void invalidValuesStayOpen_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("errorPart");
    QTest::newRow("zero step") << "step"
                               << "0"
                               << "step";
    QTest::newRow("negative step") << "step"
                                   << "-0.1"
                                   << "step";
    QTest::newRow("zero end time") << "tEnd"
                                   << "0"
                                   << "end time";
    QTest::newRow("not a number") << "tEnd"
                                  << "ten"
                                  << "end time";
    QTest::newRow("zero rtol") << "rtol"
                               << "0"
                               << "relative tolerance";
    QTest::newRow("negative atol") << "atol"
                                   << "-1e-8"
                                   << "absolute tolerance";
  }
  void invalidValuesStayOpen() {
    QFETCH(QString, name);
    QFETCH(QString, text);
    QFETCH(QString, errorPart);
    RunDialog dialog(RunParameters{});
    dialog.show();
    field(dialog, name.toLatin1().constData())->setText(text);
    dialog.accept();
    QVERIFY(dialog.isVisible());
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY2(dialog.errorText().contains(errorPart), qPrintable(dialog.errorText()));
    QVERIFY(dialog.findChild<QLabel*>("error")->isVisible());
  }

  // Valid values: accepted, with what was typed and the 3D view choice.
  void validValuesAccepted() {
    RunDialog dialog(RunParameters{});
    dialog.show();
    field(dialog, "tEnd")->setText("3");
    field(dialog, "step")->setText("0.5");
    field(dialog, "rtol")->setText("1e-7");
    field(dialog, "atol")->setText("1e-9");
    dialog.findChild<QCheckBox*>("visual")->setChecked(true);
    dialog.findChild<QCheckBox*>("variables")->setChecked(true);
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QVERIFY(dialog.errorText().isEmpty());
    const RunParameters p = dialog.parameters();
    QCOMPARE(p.tEnd, 3.0);
    QCOMPARE(p.step, 0.5);
    QCOMPARE(p.rtol, 1e-7);
    QCOMPARE(p.atol, 1e-9);
    QVERIFY(p.visual);
    QVERIFY(p.variables);
  }

  // The 3D view's speed and program, as `ergon run --speed F|max --visualizer PROGRAM`:
  // enabled with the 3D view; a factor from 0.1 to 10 or max; anything else refused.
  void speedAndVisualizer() {
    RunParameters defaults;
    defaults.speed = 1.0;
    RunDialog dialog(defaults);
    dialog.show();
    QCOMPARE(field(dialog, "speed")->text(), QString("1"));
    QVERIFY(!field(dialog, "speed")->isEnabled());
    dialog.findChild<QCheckBox*>("visual")->setChecked(true);
    QVERIFY(field(dialog, "speed")->isEnabled());
    QVERIFY(field(dialog, "visualizer")->isEnabled());
    field(dialog, "visualizer")->setText(" /opt/peer/my-visualizer ");
    for (const auto& [text, speed] : {std::pair<QString, double>{"max", 0.0},
                                      {"MAX", 0.0},
                                      {"0.1", 0.1},
                                      {"2.5", 2.5},
                                      {"10", 10.0}}) {
      field(dialog, "speed")->setText(text);
      QVERIFY2(dialog.errorText().isEmpty(), qPrintable(text));
      QCOMPARE(dialog.parameters().speed, speed);
    }
    QCOMPARE(dialog.parameters().visualizer, QString("/opt/peer/my-visualizer"));
    for (const char* bad : {"0", "20", "0.05", "slow", "-1"}) {
      field(dialog, "speed")->setText(bad);
      dialog.accept();
      QVERIFY2(dialog.errorText().contains("speed"), bad);
      QVERIFY(dialog.result() != int(QDialog::Accepted));
    }
    field(dialog, "speed")->setText("max");
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QCOMPARE(dialog.parameters().speed, 0.0);

    // Shown again: max as max.
    RunDialog again(dialog.parameters());
    QCOMPARE(field(again, "speed")->text(), QString("max"));
    QCOMPARE(field(again, "visualizer")->text(), QString("/opt/peer/my-visualizer"));
  }
};

}  // namespace ergon::editor

QTEST_MAIN(ergon::editor::RunDialogTest)
#include "run_dialog_test.moc"
