// Inline validation in the Outputs dock, typed as a user types: a double click opens an
// output's expression (or name) cell, each key is checked as it is typed (the editor red,
// the parser's message with a caret under its position below the table), and Enter
// commits only valid text. Refused text makes no undo step and leaves the document as it
// was, staying red in its cell; valid text is one undo step.

#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QtTest>

#include "window/outputs_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// Opens cell (`row`, `column`) of the outputs table for editing with a double click, as a
// user does, and returns its editor with the text selected (null when none opened).
QLineEdit* openCell(QTableWidget* table, int row, int column) {
  table->scrollToItem(table->item(row, column));
  const QRect cell = table->visualItemRect(table->item(row, column));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
  auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
  if (editor == nullptr || !table->isAncestorOf(editor)) return nullptr;
  editor->selectAll();
  return editor;
}

// The row of output `name` in the table, -1 when none.
int rowOf(QTableWidget* table, const QString& name) {
  for (int r = 0; r < table->rowCount(); ++r)
    if (table->item(r, 0) && table->item(r, 0)->text() == name) return r;
  return -1;
}

// True when the two lists hold the same outputs (name, expression, unit), in order.
bool sameOutputs(const std::vector<model::Output>& a, const std::vector<model::Output>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].expr != b[i].expr || a[i].unit != b[i].unit) return false;
  return true;
}

}  // namespace

class WindowOutputsValidationTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // "mass.f*(2" for the velocity: refused at character 10 while typing and at Enter (no step,
  // the document keeps mass.f); corrected to "mass.f*(2)": one step, which undo takes back.
  void invalidExpressionRefusedInline() {
    test::QuietWindow w;
    QVERIFY(w.open(test::massSpringDamperExample()));
    MainWindow& window = w.window;
    edit::Session& session = *window.currentSession();
    auto* dock = window.findChild<QDockWidget*>("outputsDock");
    QVERIFY(dock);
    dock->show();
    dock->raise();
    OutputsPanel* panel = window.outputs();
    QTableWidget* table = panel->table();
    auto* issue = panel->findChild<QLabel*>("outputIssue");
    QVERIFY(issue && issue->isHidden());
    const int row = rowOf(table, "velocity");
    QVERIFY(row >= 0);
    const model::Component before = session.document();
    const size_t history = session.historySize();

    // Typed key by key: red at once, the message with the text and a caret at character 10
    // (the end, where the parser wanted a closing parenthesis).
    QLineEdit* editor = openCell(table, row, 1);
    QVERIFY(editor);
    QCOMPARE(editor->text(), QString("mass.f"));
    QTest::keyClicks(editor, "mass.f*(2");
    const QString typed = panel->typingProblem();
    QVERIFY2(typed.startsWith("output velocity: at character 10:"), qPrintable(typed));
    QVERIFY(editor->styleSheet().contains("background"));
    QCOMPARE(editor->toolTip(), typed);
    QVERIFY(!issue->isHidden());
    QVERIFY2(issue->text().endsWith("mass.f*(2\n         ^"), qPrintable(issue->text()));

    // Enter commits nothing: no undo step, the document as it was; the cell keeps the text,
    // red, with the message.
    // (the delegate commits after the key, and the panel takes the cell after the table)
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE(panel->cellProblem(row, 1), typed);
    QCOMPARE(session.historySize(), history);
    QVERIFY(sameOutputs(session.document().outputs, before.outputs));
    QVERIFY(!session.modified());
    QCOMPARE(table->item(row, 1)->text(), QString("mass.f*(2"));
    QCOMPARE(table->item(row, 1)->background().color(), QColor(255, 214, 214));
    QVERIFY(!issue->isHidden());
    QVERIFY(issue->text().endsWith("         ^"));

    // An edit elsewhere in the document leaves the refused text where it is.
    session.execute(edit::moveElements({}, {"mass"}, model::Point{20.0, 0.0}));
    QCOMPARE(table->item(row, 1)->text(), QString("mass.f*(2"));
    QCOMPARE(panel->cellProblem(row, 1), typed);
    session.undo();
    QCOMPARE(session.historySize(), history + 1);  // (the move, undone, can be redone)

    // Corrected: valid while typing, and Enter makes one step.
    editor = openCell(table, row, 1);
    QVERIFY(editor);
    QCOMPARE(editor->text(), QString("mass.f*(2"));
    QVERIFY(!panel->typingProblem().isEmpty());
    editor->end(false);
    QTest::keyClick(editor, Qt::Key_ParenRight);
    QVERIFY2(panel->typingProblem().isEmpty(), qPrintable(panel->typingProblem()));
    QVERIFY(editor->styleSheet().isEmpty());
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE(session.undoText(), std::string("Edit output 'velocity'"));
    QCOMPARE(session.historySize(), history + 1);
    QCOMPARE(session.document().outputs[static_cast<size_t>(row)].expr, std::string("mass.f*(2)"));
    QVERIFY(panel->cellProblem(row, 1).isEmpty());
    QVERIFY(issue->isHidden());

    // Undo takes it back to mass.f.
    session.undo();
    QVERIFY(sameOutputs(session.document().outputs, before.outputs));
    QCOMPARE(table->item(row, 1)->text(), QString("mass.f"));
  }

  // The name cell: a name another output has, or not an identifier, is refused as typed and
  // at Enter; Escape leaves the cell as the document has it.
  void invalidNameRefusedInline() {
    test::QuietWindow w;
    QVERIFY(w.open(test::massSpringDamperExample()));
    MainWindow& window = w.window;
    edit::Session& session = *window.currentSession();
    window.findChild<QDockWidget*>("outputsDock")->raise();
    OutputsPanel* panel = window.outputs();
    QTableWidget* table = panel->table();
    const int row = rowOf(table, "velocity");
    QVERIFY(row >= 0);
    const size_t history = session.historySize();

    QLineEdit* editor = openCell(table, row, 0);
    QVERIFY(editor);
    QTest::keyClicks(editor, "energy");
    QVERIFY2(panel->typingProblem().contains("output name \"energy\" is already used"),
             qPrintable(panel->typingProblem()));
    QTest::keyClick(editor, Qt::Key_Escape);
    QTRY_VERIFY(panel->typingProblem().isEmpty());
    QCOMPARE(table->item(row, 0)->text(), QString("velocity"));
    QVERIFY(panel->findChild<QLabel*>("outputIssue")->isHidden());

    editor = openCell(table, row, 0);
    QVERIFY(editor);
    QTest::keyClicks(editor, "2v");
    QVERIFY(panel->typingProblem().contains("is not an identifier"));
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_VERIFY(panel->cellProblem(row, 0).contains("is not an identifier"));
    QCOMPARE(session.historySize(), history);
    QCOMPARE(session.document().outputs[static_cast<size_t>(row)].name, std::string("velocity"));
  }
};

QTEST_MAIN(WindowOutputsValidationTest)
#include "window_outputs_validation_test.moc"
