// The window's dialogs and helpers: the parameter dialog flags expression errors with
// their position as they are typed; values as text; the elements messages name; elements
// as drag data.

#include <QLineEdit>
#include <QtTest>

#include "window/element_mime.h"
#include "window/element_prototypes.h"
#include "window/expression_check.h"
#include "window/message_targets.h"
#include "window/new_plot_dialog.h"
#include "window/parameters_dialog.h"
#include "window/plot_columns.h"
#include "window/value_text.h"

using namespace ergon;
using namespace ergon::editor;

class WindowDialogsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  // Typing a broken expression: the message, its position, a caret under it; OK refused.
  void parameterDialogFlagsErrors() {
    ParametersDialog dialog({{"k", 4.0, "N/m", "stiffness"}, {"m", 1.0, "kg", "mass"}});
    QCOMPARE(dialog.rowCount(), 2);
    QVERIFY(dialog.acceptable());

    // A syntax error at the end of "2*k+" (0-based position 4).
    dialog.valueField(1)->setText("2*k+");
    auto issue = dialog.issue(1);
    QVERIFY(issue);
    QCOMPARE(issue->position, 4);
    QVERIFY(QString::fromStdString(issue->message).startsWith("at character 5: "));
    QVERIFY(!dialog.acceptable());
    const QStringList lines = dialog.errorText().split('\n');
    QCOMPARE(lines.size(), 3);
    QVERIFY(lines[0].startsWith("m: at character 5"));
    QCOMPARE(lines[1], QString("  2*k+"));
    QCOMPARE(lines[2].indexOf('^'), 2 + 4);

    // An unknown name, at its own position.
    dialog.valueField(1)->setText("2*kk + 1");
    issue = dialog.issue(1);
    QVERIFY(issue);
    QCOMPARE(issue->position, 2);
    QVERIFY(QString::fromStdString(issue->message).contains("unknown name 'kk'"));

    // A parenthesis never closed; then a right expression clears everything.
    dialog.valueField(0)->setText("sqrt(m");
    QVERIFY(dialog.issue(0));
    dialog.valueField(0)->setText("sqrt(m)");
    dialog.valueField(1)->setText("2*k");
    QVERIFY(!dialog.issue(0));
    QVERIFY(!dialog.issue(1));
    QVERIFY(dialog.acceptable());
    QVERIFY(dialog.errorText().isEmpty());

    // A self-reference and a duplicate name are refused too.
    dialog.valueField(0)->setText("k + 1");
    QVERIFY(dialog.issue(0));
    dialog.valueField(0)->setText("3");
    dialog.nameField(1)->setText("k");
    QVERIFY(!dialog.acceptable());
    dialog.nameField(1)->setText("m");
    QVERIFY(dialog.acceptable());

    // The edited list: numbers stay numbers, expressions strings; a new row.
    dialog.addRow({"c", "k*m", "", ""});
    const auto params = dialog.parameters();
    QCOMPARE(params.size(), size_t(3));
    QCOMPARE(params[0].value, model::Value(3));
    QCOMPARE(params[1].value, model::Value("2*k"));
    QCOMPARE(params[2].value, model::Value("k*m"));
    QCOMPARE(params[0].unit, std::string("N/m"));
  }

  // "New plot": the chosen columns against the chosen one.
  void newPlotDialog() {
    NewPlotDialog dialog({"t", "x", "velocity", "energy"}, "plot1");
    dialog.setXColumn("x");
    dialog.setYColumns({"velocity", "energy"});
    const model::PlotSpec spec = dialog.spec();
    QCOMPARE(spec.name, std::string("plot1"));
    QCOMPARE(spec.series.size(), size_t(2));
    QCOMPARE(spec.series[0].y, std::string("velocity"));
    QCOMPARE(spec.series[1].x, std::string("x"));
    QCOMPARE(spec.xLabel, std::string("x"));
  }

  // Arrays: entries checked at their place in the text.
  void arrayValues() {
    auto issue = checkParameterValue(R"([1.0, "2*q"])", {"k", "v"}, "v");
    QVERIFY(issue);
    QCOMPARE(issue->position, 9);  // the q inside the second entry
    QVERIFY(!checkParameterValue(R"([[1.0, "k"], [0, 2]])", {"k", "v"}, "v"));
    QVERIFY(checkParameterValue("[1.0, ", {}, "v"));
    // Text in brackets that is not JSON is a literal expression, its names checked.
    QVERIFY(!checkParameterValue("[0, -k, 2*pi]", {"k", "v"}, "v"));
    QVERIFY(!checkParameterValue("[[1, k], [0, 1]]", {"k", "v"}, "v"));
    auto unknown = checkParameterValue("[0, -kk, 0]", {"k", "v"}, "v");
    QVERIFY(unknown);
    QCOMPARE(unknown->position, 5);
    auto rows = checkValueSyntax("[[1, k], [0]]");
    QVERIFY(rows);
    QVERIFY(rows->message.find("row 2 has 1 entry, row 1 has 2") != std::string::npos);
    QCOMPARE(valueFromText("[0, -k, 0]"), model::Value("[0, -k, 0]"));
  }

  // Text in single quotes is a value (a body's shape); an unclosed or doubly quoted one is not.
  void textValues() {
    QVERIFY(!checkParameterValue("'box 0.1 0.2 0.3'", {}, "shape"));
    QVERIFY(!checkValueSyntax(" '../parts/arm.stl' "));
    QVERIFY(!checkValueSyntax("''"));
    auto unclosed = checkValueSyntax("'box 1");
    QVERIFY(unclosed);
    QVERIFY(unclosed->message.find("end with a single quote") != std::string::npos);
    auto twice = checkValueSyntax("'a'b'");
    QVERIFY(twice);
    QCOMPARE(twice->position, 2);
  }

  // The entries of a vector output are columns of every run; other names are variables.
  void vectorOutputColumns() {
    model::Component document;
    document.outputs.push_back({"xC", "rod.xC", "m"});
    model::PlotSpec plot;
    plot.series.push_back({"xC[3]", "xC[1]", ""});
    plot.series.push_back({"rod.mass.p[2]", "t", ""});
    QCOMPARE(variableColumns(document, {plot}), (std::vector<std::string>{"rod.mass.p[2]"}));
  }

  void valueText() {
    QCOMPARE(valueToText(model::Value("1/k")), QString("1/k"));
    QCOMPARE(valueToText(model::Value(0.25)), QString("0.25"));
    QCOMPARE(valueFromText("0.25"), model::Value(0.25));
    QCOMPARE(valueFromText(" 1/k "), model::Value("1/k"));
    QCOMPARE(valueFromText("[1, 2]"), model::Value::parse("[1, 2]"));
    QVERIFY(valueFromText("  ").is_null());
  }

  void messageTargetsNameElements() {
    const QStringList t = messageTargets(
        "models/x.bgm: component 'cell2': element 'spring': C \"1/kk\": at character 3");
    QCOMPARE(t.value(0), QString("cell2.spring"));
    QVERIFY(t.contains("spring"));
    QVERIFY(!t.contains("models/x.bgm"));
    QVERIFY(!t.contains("x.bgm"));
    QVERIFY(messageTargets("run failed at t = 1.5: cell1.mass.p grows without bound")
                .contains("cell1.mass.p"));
  }

  // Every library element travels as JSON and comes back as the same element.
  void elementsAsDragData() {
    std::vector<model::ElementKind> kinds = powerKinds();
    for (auto k : signalKinds())
      kinds.push_back(k);
    for (auto kind : kinds) {
      const model::Element prototype = elementPrototype(kind);
      QString error;
      auto back = elementFromJson(elementToJson(prototype), &error);
      QVERIFY2(back, qPrintable(error));
      QCOMPARE(back->kind, kind);
      QVERIFY(back->id.empty());
      QVERIFY(back->properties == prototype.properties);
    }
    QVERIFY(!elementFromJson("{\"id\": \"x\", \"kind\": \"Q\"}"));
  }
};

QTEST_MAIN(WindowDialogsTest)
#include "window_dialogs_test.moc"
