// The variables dock's element, role and unit columns: the mass-spring-damper example built
// in the window, its rows for the mass's momentum and velocity and the spring's displacement
// (and the other elements' variables and the parameters) checked against what the file says,
// read here on its own: each element's id and kind, each declared output whose expression is
// exactly one variable (its unit is that variable's), each parameter's unit and value.

#include <QHeaderView>
#include <QPushButton>
#include <QSignalSpy>
#include <QTreeWidget>
#include <QtTest>
#include <map>

#include "ergon/model/bgm_file.h"
#include "window/variables_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// What the file says of variable `name` ("mass.p"): its element "mass (I)" and the unit of a
// declared output that is exactly it ("" when none is).
struct Expected {
  QString element;
  QString unit;
};

Expected fromFile(const model::Component& file, const std::string& name) {
  Expected e;
  const std::string id = name.substr(0, name.find('.'));
  if (const model::Element* element = file.findElement(id))
    e.element = QString::fromStdString(id + " (" + model::kindName(element->kind) + ")");
  for (const model::Output& o : file.outputs)
    if (o.expr == name) e.unit = QString::fromStdString(o.unit);
  return e;
}

}  // namespace

class WindowVariablesColumnsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { editor::test::useTestSettings(); }

  void elementRoleAndUnitOfEveryVariable() {
    editor::test::QuietWindow w;
    const QString example = editor::test::massSpringDamperExample();
    QVERIFY(w.open(example));
    QSignalSpy built(&w.window, &MainWindow::buildFinished);
    QVERIFY(w.window.buildModel());
    QVERIFY(built.wait(60000));
    QCOMPARE(built.first().first().toBool(), true);
    VariablesPanel* panel = w.window.variables();
    const model::Component file = model::loadComponentFile(example.toStdString());

    // The header: the element shown right after the variable's name.
    QTreeWidget* tree = panel->tree();
    QCOMPARE(tree->headerItem()->text(VariablesPanel::ElementColumn), QString("Element"));
    QCOMPARE(tree->headerItem()->text(VariablesPanel::RoleColumn), QString("Role"));
    QCOMPARE(tree->header()->visualIndex(VariablesPanel::ElementColumn), 1);

    // The three rows of the task, each against the file: the mass's momentum (a state, no
    // output gives its unit) and velocity (output "velocity" = mass.f, m/s), the spring's
    // displacement (output "x" = spring.q, m).
    const std::map<std::string, QString> roles = {
        {"mass.p", "state"}, {"mass.f", "flow"}, {"spring.q", "state"}};
    for (const auto& [name, role] : roles) {
      QTreeWidgetItem* row = panel->findVariable(QString::fromStdString(name));
      QVERIFY2(row, name.c_str());
      const Expected expected = fromFile(file, name);
      QCOMPARE(row->text(VariablesPanel::ElementColumn), expected.element);
      QCOMPARE(row->text(VariablesPanel::RoleColumn), role);
      QCOMPARE(row->text(VariablesPanel::UnitColumn), expected.unit);
    }
    QCOMPARE(panel->findVariable("mass.p")->text(VariablesPanel::ElementColumn),
             QString("mass (I)"));
    QCOMPARE(panel->findVariable("mass.p")->text(VariablesPanel::UnitColumn), QString());
    QCOMPARE(panel->findVariable("mass.f")->text(VariablesPanel::UnitColumn), QString("m/s"));
    QCOMPARE(panel->findVariable("spring.q")->text(VariablesPanel::ElementColumn),
             QString("spring (C)"));
    QCOMPARE(panel->findVariable("spring.q")->text(VariablesPanel::UnitColumn), QString("m"));

    // Every variable of an element of the file names that element with its kind, and has a
    // unit only where an output of exactly it gives one.
    int checked = 0;
    for (const QString& name : panel->visibleVariables()) {
      QTreeWidgetItem* row = panel->findVariable(name);
      if (!name.contains('.') || row->text(VariablesPanel::RoleColumn) == "output") continue;
      const Expected expected = fromFile(file, name.toStdString());
      if (expected.element.isEmpty()) continue;  // a bond between junctions
      QCOMPARE(row->text(VariablesPanel::ElementColumn), expected.element);
      QCOMPARE(row->text(VariablesPanel::UnitColumn), expected.unit);
      ++checked;
    }
    QVERIFY2(checked >= 8, qPrintable(QString::number(checked)));

    // The parameters: role, the file's unit and value, the top component's (no element).
    for (const model::Parameter& p : file.parameters) {
      QTreeWidgetItem* row = panel->findVariable(QString::fromStdString(p.name));
      QVERIFY2(row, p.name.c_str());
      QCOMPARE(row->text(VariablesPanel::RoleColumn), QString("parameter"));
      QCOMPARE(row->text(VariablesPanel::UnitColumn), QString::fromStdString(p.unit));
      QCOMPARE(row->text(VariablesPanel::ValueColumn).toDouble(), p.value.get<double>());
      QCOMPARE(row->text(VariablesPanel::ElementColumn), QString());
    }

    // Searchable as before: by any part of the name, any case; a parameter too.
    panel->setFilter("SPRING.");
    const QStringList found = panel->visibleVariables();
    QVERIFY(found.contains("spring.q"));
    for (const QString& name : found)
      QVERIFY2(name.contains("spring.", Qt::CaseInsensitive), qPrintable(name));
    panel->setFilter("F0");
    QCOMPARE(panel->visibleVariables(), QStringList{"F0"});

    // A top parameter can be made an output; it cannot be plotted before that.
    panel->setFilter("");
    QVERIFY(panel->selectVariable("k"));
    QVERIFY(!panel->findChild<QPushButton*>("plotVariableButton")->isEnabled());
    QVERIFY(panel->findChild<QPushButton*>("makeOutputButton")->isEnabled());
    QVERIFY(panel->makeOutputOfSelected());
    bool declared = false;
    for (const model::Output& o : w.window.currentSession()->document().outputs)
      declared = declared || o.expr == "k";
    QVERIFY(declared);
  }
};

QTEST_MAIN(WindowVariablesColumnsTest)
#include "window_variables_columns_test.moc"
