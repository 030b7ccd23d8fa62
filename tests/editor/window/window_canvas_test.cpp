// The canvas as the window drives it: problems of a build marked on the elements they name
// (in the instance's tab too), with the message in the tooltip and a click on the message
// selecting the element; Find element (Ctrl+F); align and distribute from the Edit menu.

#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTabWidget>
#include <QtTest>
#include <memory>

#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "window/messages_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// The mass-spring-damper without its last bond (the damper's port dangles), as a file.
QString danglingDamper(const QTemporaryDir& dir) {
  model::Component c = model::loadComponentFile(test::massSpringDamperExample().toStdString());
  c.bonds.pop_back();
  const QString file = dir.filePath("dangling.bgm");
  model::saveComponentFile(c, file.toStdString());
  return file;
}

// Builds the current document; true when it built.
bool build(MainWindow& window) {
  QSignalSpy built(&window, &MainWindow::buildFinished);
  window.buildModel();
  return built.wait(30000) && built.front().front().toBool();
}

// The action of `menu` (and of its submenus) whose text, without '&', is `text`.
QAction* menuAction(QMenu* menu, const QString& text) {
  for (QAction* a : menu->actions()) {
    if (QString(a->text()).remove('&') == text) return a;
    if (a->menu())
      if (QAction* inner = menuAction(a->menu(), text)) return inner;
  }
  return nullptr;
}

// True when the viewport shows element `id`'s position.
bool shows(DiagramView& view, const char* id) {
  const QPointF at = view.diagramScene().elementItem(id)->scenePos();
  return view.viewport()->rect().contains(view.mapFromScene(at));
}

QAction* editAction(MainWindow& window, const QString& text) {
  for (QAction* a : window.menuBar()->actions())
    if (a->menu() && QString(a->text()).remove('&') == "Edit") return menuAction(a->menu(), text);
  return nullptr;
}

}  // namespace

class WindowCanvasTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // A failed build names the damper: it is outlined, its tooltip says why, clicking the
  // message selects it; once the bond is back and the model rebuilt, the mark is gone.
  void buildProblemsMarkedOnTheCanvas() {
    test::QuietWindow w;
    QVERIFY(w.open(danglingDamper(w.dir)));
    MainWindow& window = w.window;
    DiagramScene& scene = window.currentView()->diagramScene();
    QVERIFY(!build(window));
    ElementItem* damper = scene.elementItem("damper");
    QVERIFY(damper);
    QCOMPARE(damper->problems().size(), 1);
    QVERIFY2(damper->problems().front().contains("dangling port"),
             qPrintable(damper->problems().front()));
    for (const char* other : {"force", "v", "mass", "spring"})
      QVERIFY2(scene.elementItem(other)->problems().isEmpty(), other);
    QVERIFY(scene.toolTipAt(damper->scenePos()).contains("dangling port"));

    // The message, clicked, selects the element it names.
    MessagesPanel* messages = window.messages();
    QListWidgetItem* error = nullptr;
    for (int i = 0; i < messages->count(); ++i)
      if (messages->item(i)->text().contains("dangling")) error = messages->item(i);
    QVERIFY(error);
    window.currentView()->setSelection({});
    Q_EMIT messages->itemClicked(error);
    QCOMPARE(window.currentView()->selection().elements, std::vector<std::string>{"damper"});

    // Fixed and rebuilt: no mark.
    model::Bond bond;
    bond.from.element = "v";
    bond.to.element = "damper";
    window.currentSession()->execute(edit::addBond({}, bond));
    QVERIFY(build(window));
    QVERIFY(scene.elementItem("damper")->problems().isEmpty());
  }

  // A problem inside an instance of a definition: the instance is marked in the top tab, the
  // element in the definition's tab (opened after the build: it takes the marks too).
  void problemsInsideAnInstance() {
    test::QuietWindow w;
    const QString file = w.dir.filePath("nested.bgm");
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(
        "{\"format\": \"ergon-bgm\", \"version\": 1, \"name\": \"nested\", \"elements\": ["
        " {\"id\": \"f\", \"kind\": \"Se\", \"e\": 1.0, \"position\": [-100, 0]},"
        " {\"id\": \"cell\", \"kind\": \"component\", \"ref\": \"#Cell\", \"position\": [0, 0]}],"
        " \"bonds\": [{\"from\": \"f\", \"to\": \"cell.p\"}],"
        " \"definitions\": {\"Cell\": {\"name\": \"Cell\", \"elements\": ["
        " {\"id\": \"p\", \"kind\": \"port\", \"position\": [-100, 0]},"
        " {\"id\": \"spring\", \"kind\": \"C\", \"C\": \"1/kk\", \"position\": [0, 0]}],"
        " \"bonds\": [{\"from\": \"p\", \"to\": \"spring\"}]}}}");
    out.close();
    QVERIFY(w.open(file));
    MainWindow& window = w.window;
    DiagramView* top = window.currentView();
    QVERIFY(!build(window));
    const QStringList problems = window.messages()->problems(window.messages()->shownDocument());
    QVERIFY2(!problems.isEmpty(), qPrintable(window.messages()->messages().join("\n")));
    QVERIFY2(!top->diagramScene().elementItem("cell")->problems().isEmpty(),
             qPrintable(problems.join("\n")));
    QVERIFY(top->diagramScene().elementItem("f")->problems().isEmpty());
    QVERIFY(window.openComponent(top, "cell", "#Cell"));
    DiagramView* inside = window.currentView();
    QCOMPARE(inside->component(), edit::ComponentPath{"Cell"});
    QVERIFY(!inside->diagramScene().elementItem("spring")->problems().isEmpty());
    QVERIFY(inside->diagramScene().elementItem("p")->problems().isEmpty());
  }

  // Double-click on an instance goes down into THIS instance: a read-only tab of its
  // component with its overrides as parameter values (cell2: k = 20), not the shared
  // library file; edits there are refused with a message. "Edit definition" in the context
  // menu opens the library file itself.
  void goingDownIntoAnInstance() {
    test::QuietWindow w;
    QVERIFY(w.open(QString(ERGON_MODELS_DIR) + "/examples/hierarchical-chain.bgm"));
    MainWindow& window = w.window;
    DiagramView* top = window.currentView();
    const std::string chain = model::serializeComponent(top->session().document());
    const QPointF at = top->diagramScene().elementItem("cell2")->scenePos();
    const QPoint pixel = top->mapFromScene(at);
    QTest::mouseClick(top->viewport(), Qt::LeftButton, {}, pixel);
    QMouseEvent dbl(QEvent::MouseButtonDblClick, QPointF(pixel),
                    QPointF(top->viewport()->mapToGlobal(pixel)), Qt::LeftButton, Qt::LeftButton,
                    Qt::NoModifier);
    QCoreApplication::sendEvent(top->viewport(), &dbl);
    QTest::mouseRelease(top->viewport(), Qt::LeftButton, {}, pixel);
    QCOMPARE(window.tabCount(), 2);
    DiagramView* inside = window.currentView();
    QVERIFY(inside != top);
    QVERIFY(inside->session().readOnly());
    const QString library = QString::fromStdString(inside->session().file());
    QVERIFY2(library.endsWith("mass-spring-cell.bgm"), qPrintable(library));
    const model::Component& cell = inside->session().document();
    QVERIFY(cell.findElement("spring"));
    QCOMPARE(cell.findParameter("k")->value, model::Value(20.0));
    QCOMPARE(cell.findParameter("m")->value, model::Value(2.0));
    auto* tabs = window.findChild<QTabWidget*>();
    QVERIFY2(tabs->tabText(tabs->currentIndex()).contains("cell2"),
             qPrintable(tabs->tabText(tabs->currentIndex())));

    // Edits are refused with a message; nothing changes, here or in the chain.
    const size_t elements = cell.elements.size();
    edit::Selection s;
    s.elements = {"spring"};
    inside->setSelection(s);
    inside->deleteSelection();
    QCOMPARE(inside->session().document().elements.size(), elements);
    QVERIFY(window.messages()->messages().join('\n').contains("read-only"));
    QCOMPARE(model::serializeComponent(top->session().document()), chain);
    // Not saved either: the file is the shared definition's.
    const QByteArray definition = test::fileText(library);
    QVERIFY(!window.save());
    QVERIFY(window.lastError().contains("read-only"));
    QCOMPARE(test::fileText(library), definition);

    // The instance's context menu: Show inside and Edit definition (the library file).
    tabs->setCurrentWidget(top);
    std::unique_ptr<QMenu> menu(top->createContextMenu(top->mapFromScene(at), &window));
    QAction* editDefinition = menuAction(menu.get(), "Edit definition");
    QVERIFY(menuAction(menu.get(), "Show inside (this instance)"));
    QVERIFY(editDefinition);
    editDefinition->trigger();
    QCOMPARE(window.tabCount(), 3);
    QVERIFY(
        QString::fromStdString(window.currentSession()->file()).endsWith("mass-spring-cell.bgm"));
    QVERIFY(!window.currentSession()->readOnly());
  }

  // Ctrl+F from a dock puts the focus in the find field; Enter selects and centres the
  // element by id, label or a part of one; no match says so and selects nothing.
  void findElement() {
    test::QuietWindow w;
    QVERIFY(w.open(test::massSpringDamperExample()));
    MainWindow& window = w.window;
    DiagramView* view = window.currentView();
    view->scale(4, 4);  // not all of the diagram in view
    view->centerOn(view->diagramScene().elementItem("force"));
    QVERIFY(!shows(*view, "damper"));
    window.messages()->setFocus();
    QTest::keyClick(window.messages(), Qt::Key_F, Qt::ControlModifier);
    QLineEdit* find = window.findField();
    QVERIFY(find);
    QTRY_VERIFY(find->hasFocus());
    QTest::keyClicks(find, "DAMP");
    QTest::keyClick(find, Qt::Key_Return);
    QCOMPARE(view->selection().elements, std::vector<std::string>{"damper"});
    QVERIFY(shows(*view, "damper"));
    // By label ("Se: F"), then a miss.
    QVERIFY(window.findElement("se: f"));
    QCOMPARE(view->selection().elements, std::vector<std::string>{"force"});
    view->setSelection({});
    QVERIFY(!window.findElement("nothing-like-it"));
    QVERIFY(view->selection().empty());
    QVERIFY(window.messages()->messages().last().contains("no element matches"));
  }

  // Edit > Align: the three storages lined up at the left, then spread; each one undo step.
  void alignAndDistributeFromTheMenu() {
    test::QuietWindow w;
    QVERIFY(w.open(test::massSpringDamperExample()));
    MainWindow& window = w.window;
    DiagramView* view = window.currentView();
    edit::Session& session = *window.currentSession();
    edit::Selection s;
    s.elements = {"mass", "spring", "damper"};
    view->setSelection(s);
    const size_t steps = session.historySize();
    QAction* left = editAction(window, "Align left");
    QVERIFY(left);
    left->trigger();
    QCOMPARE(session.historySize(), steps + 1);
    const model::Component& c = session.document();
    const double x = c.findElement("mass")->position.x;
    QCOMPARE(c.findElement("spring")->position.x, x);
    QCOMPARE(c.findElement("damper")->position.x, x);
    QCOMPARE(view->diagramScene().elementItem("spring")->scenePos().x(), x);

    QAction* spread = editAction(window, "Distribute vertically");
    QVERIFY(spread);
    spread->trigger();
    QCOMPARE(session.historySize(), steps + 2);
    const double y0 = session.document().findElement("mass")->position.y;
    const double y1 = session.document().findElement("spring")->position.y;
    const double y2 = session.document().findElement("damper")->position.y;
    QCOMPARE(y1 - y0, y2 - y1);
    session.undo();
    session.undo();
    QCOMPARE(session.historySize(), steps + 2);
    QCOMPARE(session.historyIndex(), steps);
  }
};

QTEST_MAIN(WindowCanvasTest)
#include "window_canvas_test.moc"
