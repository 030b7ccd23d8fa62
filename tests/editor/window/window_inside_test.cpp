// The read-only tab of an instance's inside follows that instance in the parent document: a
// change of its overrides (or an undo of it) shows in the inside's parameter values, removing
// the instance closes the tab with a message, closing the parent closes it; it never asks to
// be saved.

#include <QTabWidget>
#include <QtTest>

#include "canvas/diagram_scene.h"
#include "window/messages_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const QString kChain = ERGON_MODELS_DIR "/examples/hierarchical-chain.bgm";

// The value of parameter `name` of the document shown in `view` (null Value when none).
model::Value parameterValue(const DiagramView* view, const std::string& name) {
  const model::Parameter* p = view->session().document().findParameter(name);
  return p ? p->value : model::Value();
}

// True while some tab of `window` shows `view`.
bool hasTab(MainWindow& window, const DiagramView* view) {
  for (int i = 0; i < window.tabCount(); ++i)
    if (window.view(i) == view) return true;
  return false;
}

// The parent's instance "cell2" with override `name` set to `value` (one command).
void setOverride(edit::Session& session, const std::string& name, double value) {
  model::Element cell = *session.document().findElement("cell2");
  cell.overrides[name] = value;
  session.execute(edit::editElement({}, "cell2", cell));
}

}  // namespace

class WindowInsideTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // Overrides changed in the parent show inside; undo and redo too.
  void followsTheInstancesOverrides() {
    QTemporaryDir dir;
    QStringList asked;
    WindowOptions options = test::quietOptions(dir.filePath("recovery"));
    options.askSave = [&](const QString& name) {
      asked << name;
      return SaveChoice::Discard;
    };
    MainWindow window(options);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(kChain));
    DiagramView* top = window.currentView();
    edit::Session& chain = top->session();
    DiagramView* inside = window.showInstance(top, "cell2");
    QVERIFY(inside != nullptr);
    QVERIFY(inside->session().readOnly());
    QCOMPARE(parameterValue(inside, "k"), model::Value(20.0));

    // A new override value in the parent: the inside shows it (after the command returned).
    setOverride(chain, "k", 35.0);
    QTRY_COMPARE(parameterValue(inside, "k"), model::Value(35.0));
    QCOMPARE(parameterValue(inside, "m"), model::Value(2.0));
    QVERIFY(inside->session().readOnly());
    QVERIFY(inside->diagramScene().elementItem("spring") != nullptr);
    chain.undo();
    QTRY_COMPARE(parameterValue(inside, "k"), model::Value(20.0));
    chain.redo();
    QTRY_COMPARE(parameterValue(inside, "k"), model::Value(35.0));

    // An override removed: the definition's own value shows.
    model::Element cell = *chain.document().findElement("cell2");
    cell.overrides.erase("m");
    chain.execute(edit::editElement({}, "cell2", cell));
    const model::Component library =
        model::loadComponentFile(ERGON_MODELS_DIR "/library/mechanics1d/mass-spring-cell.bgm");
    QTRY_COMPARE(parameterValue(inside, "m"), library.findParameter("m")->value);

    // Closing the inside's tab asks nothing: it has nothing to save.
    QVERIFY(window.closeTab(window.findChild<QTabWidget*>()->indexOf(inside)));
    QVERIFY2(asked.isEmpty(), qPrintable(asked.join(", ")));
  }

  // The instance removed in the parent: the inside closes with a message. Closing the parent
  // closes its insides.
  void closesWithTheInstanceAndTheParent() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kChain));
    DiagramView* top = window.currentView();
    edit::Session& chain = top->session();
    DiagramView* inside = window.showInstance(top, "cell2");
    QVERIFY(inside != nullptr);
    QCOMPARE(window.tabCount(), 2);

    edit::Selection s;
    s.elements = {"cell2"};
    top->setSelection(s);
    top->deleteSelection();
    QTRY_VERIFY(!hasTab(window, inside));
    QCOMPARE(window.tabCount(), 1);
    QVERIFY2(window.messages()->messages().join("\n").contains("no element 'cell2'"),
             qPrintable(window.messages()->messages().join("\n")));

    // Shown again (after the undo), then the parent closed: both tabs go.
    chain.undo();
    inside = window.showInstance(top, "cell2");
    DiagramView* other = window.showInstance(top, "cell1");
    QVERIFY(inside != nullptr && other != nullptr);
    QCOMPARE(window.tabCount(), 3);
    QVERIFY(window.closeTab(window.findChild<QTabWidget*>()->indexOf(top)));
    QVERIFY(!hasTab(window, inside));
    QVERIFY(!hasTab(window, other));
    QCOMPARE(window.tabCount(), 1);  // a fresh untitled document
    QVERIFY(!window.currentSession()->readOnly());
  }
  // An inside is drawn as the document it is shown from: toggling Orthogonal lines in its tab
  // is one undo step of that document (the inside refuses edits), and both tabs follow it.
  void insideFollowsTheDocumentsRouting() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kChain));
    DiagramView* top = window.currentView();
    edit::Session& chain = top->session();
    DiagramView* inside = window.showInstance(top, "cell2");
    QVERIFY(inside != nullptr);
    QVERIFY(!inside->orthogonalRouting());
    QVERIFY(window.setOrthogonalRouting(true));  // in the inside's tab, the current one
    QCOMPARE(window.currentView(), inside);
    QVERIFY(inside->orthogonalRouting());
    QVERIFY(top->orthogonalRouting());
    QCOMPARE(chain.document().layout.routing, model::Routing::Orthogonal);
    QCOMPARE(chain.historySize(), size_t(1));
    QCOMPARE(inside->session().historySize(), size_t(0));
    chain.undo();
    QVERIFY(!inside->orthogonalRouting());
    QVERIFY(!top->orthogonalRouting());
  }
};

QTEST_MAIN(WindowInsideTest)
#include "window_inside_test.moc"
