// Inline validation in the properties dock: what is typed is checked as it is typed (red
// field, message with a caret under the position); invalid text is never committed, so it
// makes no undo step and the document keeps its value.

#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QtTest>

#include "window/messages_panel.h"
#include "window/properties_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

class WindowValidationTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // "1/(k" for the spring's C: refused inline at character 5, no step; "1/(2*k)": one step.
  void invalidExpressionRefusedInline() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY2(window.openFile(test::massSpringDamperExample()), qPrintable(window.lastError()));
    edit::Session& session = *window.currentSession();
    window.currentView()->selectElement("spring");
    PropertiesPanel* panel = window.properties();
    QCOMPARE(panel->elementId(), std::string("spring"));
    QLineEdit* c = panel->field("C");
    QVERIFY(c);
    const size_t history = session.historySize();

    // Typed key by key: the field turns red with the parser's message and a caret.
    c->setFocus();
    c->selectAll();
    QTest::keyClicks(c, "1/(k");
    const QString problem = panel->fieldProblem("C");
    QVERIFY2(problem.startsWith("C: at character 5:"), qPrintable(problem));
    QVERIFY(c->styleSheet().contains("background"));
    auto* issue = panel->findChild<QLabel*>("propertyIssue");
    QVERIFY(issue && !issue->isHidden());
    QVERIFY2(issue->text().endsWith("1/(k\n    ^"), qPrintable(issue->text()));

    // Enter commits nothing: the document keeps 1/k, no undo step.
    QTest::keyClick(c, Qt::Key_Return);
    QCOMPARE(session.historySize(), history);
    const model::Element* spring = session.document().findElement("spring");
    QCOMPARE(QString::fromStdString(spring->properties.at("C").get<std::string>()), QString("1/k"));
    QCOMPARE(c->text(), QString("1/(k"));

    // Corrected, it is valid again and Enter makes one step.
    QTest::keyClicks(c, "*2)");
    QVERIFY(panel->fieldProblem("C").isEmpty());
    QVERIFY(c->styleSheet().isEmpty());
    QVERIFY(issue->isHidden());
    QTest::keyClick(c, Qt::Key_Return);
    QCOMPARE(session.historySize(), history + 1);
    spring = session.document().findElement("spring");
    QCOMPARE(QString::fromStdString(spring->properties.at("C").get<std::string>()),
             QString("1/(k*2)"));
  }

  // A taken id, a negative size and malformed overrides: each refused inline, no step.
  void idsSizesAndInputs() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY2(window.openFile(test::massSpringDamperExample()), qPrintable(window.lastError()));
    edit::Session& session = *window.currentSession();
    window.currentView()->selectElement("spring");
    PropertiesPanel* panel = window.properties();
    const size_t history = session.historySize();

    struct Case {
      const char* key;
      const char* text;
      const char* problem;
    };
    for (const Case& k : {Case{"id", "mass", "id \"mass\" is already used in this component"},
                          Case{"id", "2x", "is not an identifier"},
                          Case{"dim", "-1", "vector size must be a positive integer"},
                          Case{"inputs", "a, b c", "input \"b c\" is not an identifier"}}) {
      QLineEdit* field = panel->field(k.key);
      QVERIFY2(field, k.key);
      field->setFocus();
      field->selectAll();
      QTest::keyClicks(field, k.text);
      QVERIFY2(panel->fieldProblem(k.key).contains(k.problem),
               qPrintable(panel->fieldProblem(k.key)));
      QTest::keyClick(field, Qt::Key_Return);
      QCOMPARE(session.historySize(), history);
      // Escape the field with the document's value again.
      field->setText(field == panel->field("id")    ? "spring"
                     : field == panel->field("dim") ? "1"
                                                    : "");
      QVERIFY(panel->fieldProblem(k.key).isEmpty());
    }
    QVERIFY(session.document().findElement("spring"));
    QCOMPARE(session.document().findElement("spring")->dim, 1);
  }

  // Each tab shows its document's messages; a build starts its document's list afresh, so a
  // problem fixed since the last build is no longer listed; a failed build brings the
  // messages dock in front of the plots.
  void messagesBelongToTheirTabAndRebuildClears() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString second = dir.filePath("second.bgm");
    QVERIFY(QFile::copy(test::massSpringDamperExample(), second));
    QVERIFY(window.openFile(test::massSpringDamperExample()));
    QVERIFY(window.openFile(second));
    auto* tabs = window.findChild<QTabWidget*>();
    auto shown = [&] { return window.messages()->messages().join("\n"); };
    QVERIFY(shown().contains("second.bgm"));
    QVERIFY(!shown().contains("mass-spring-damper.bgm"));
    tabs->setCurrentIndex(0);
    QVERIFY(shown().contains("mass-spring-damper.bgm"));
    QVERIFY(!shown().contains("second.bgm"));

    // A dangling port: the build says so; connected again, the next build does not.
    edit::Session& session = *window.currentSession();
    edit::Selection bond;
    bond.bonds = {1};  // v -> mass
    session.execute(edit::removeItems({}, bond));
    QSignalSpy built(&window, &MainWindow::buildFinished);
    QVERIFY(window.buildModel());
    auto* messagesDock = window.findChild<QDockWidget*>("messagesDock");
    window.findChild<QDockWidget*>("plotsDock")->raise();  // as after a run
    QTRY_VERIFY(messagesDock->visibleRegion().isEmpty());
    QVERIFY(built.wait(60000));
    QCOMPARE(built.last().first().toBool(), false);
    // The failure is in front: the messages dock is raised over the plots.
    QTRY_VERIFY(!messagesDock->visibleRegion().isEmpty());
    const QString failure = window.messages()->messages().last();
    QVERIFY2(failure.contains("element 'mass': port p is not connected"), qPrintable(failure));
    session.undo();
    QVERIFY(window.buildModel());
    QVERIFY(built.wait(60000));
    QCOMPARE(built.last().first().toBool(), true);
    QVERIFY2(!window.messages()->messages().contains(failure), qPrintable(shown()));
    // The other tab's list was not touched.
    tabs->setCurrentIndex(1);
    QVERIFY(shown().contains("second.bgm"));
    QVERIFY(!shown().contains(failure));
  }

  // A component instance's overrides: a table of its component's parameters with their
  // defaults and units; an override typed in a cell is checked (refused inline, no step),
  // a valid one is one step, an empty cell removes it.
  void overridesTable() {
    test::QuietWindow w;
    QVERIFY(w.open(QString(ERGON_MODELS_DIR) + "/examples/hierarchical-chain.bgm"));
    MainWindow& window = w.window;
    edit::Session& session = *window.currentSession();
    window.currentView()->selectElement("cell1");
    PropertiesPanel* panel = window.properties();
    QCOMPARE(panel->elementId(), std::string("cell1"));
    QVERIFY(!panel->field("set"));  // no raw JSON field
    QTableWidget* table = panel->overridesTable();
    QVERIFY(table);
    QCOMPARE(table->rowCount(), 3);
    QStringList names, units, values;
    for (int r = 0; r < 3; ++r) {
      names << table->item(r, 0)->text();
      units << table->item(r, 2)->text();
      values << table->item(r, 3)->text();
      QVERIFY(!(table->item(r, 1)->flags() & Qt::ItemIsEditable));
      QVERIFY(table->item(r, 3)->flags() & Qt::ItemIsEditable);
    }
    QCOMPARE(names, (QStringList{"m", "k", "b"}));
    QCOMPARE(units[0], QString("kg"));
    QCOMPARE(values, (QStringList{"1.0", "10.0", "4.0"}));
    QVERIFY(!table->item(1, 1)->text().isEmpty());  // the library's default
    const size_t history = session.historySize();

    // Refused: red cell, the message with a caret, no step.
    table->item(1, 3)->setText("2*(");
    QVERIFY2(panel->overrideProblem(1).startsWith("override k: "),
             qPrintable(panel->overrideProblem(1)));
    auto* issue = panel->findChild<QLabel*>("propertyIssue");
    QVERIFY(issue && !issue->isHidden());
    QCOMPARE(session.historySize(), history);
    QCOMPARE(session.document().findElement("cell1")->overrides.at("k"), model::Value(10.0));

    // Valid: one step each; an empty cell removes the override.
    table->item(1, 3)->setText("15");
    QVERIFY(panel->overrideProblem(1).isEmpty());
    QVERIFY(issue->isHidden());
    QCOMPARE(session.historySize(), history + 1);
    QCOMPARE(session.document().findElement("cell1")->overrides.at("k"), model::Value(15));
    table = panel->overridesTable();
    table->item(2, 3)->setText("");
    QCOMPARE(session.historySize(), history + 2);
    QCOMPARE(session.document().findElement("cell1")->overrides.count("b"), size_t(0));
    QCOMPARE(panel->overridesTable()->item(2, 3)->text(), QString());

    // Undone: the table shows the document's override again.
    session.undo();
    QCOMPARE(panel->overridesTable()->item(2, 3)->text(), QString("4.0"));
  }
};

QTEST_MAIN(WindowValidationTest)
#include "window_validation_test.moc"
