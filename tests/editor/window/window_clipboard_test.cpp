// Copy, cut and paste through the window: the Edit menu's actions and their shortcuts, the
// canvas context menu's "Paste here" at the mouse, between two documents' tabs; the clipboard
// holds the fragment under its media type and as readable .bgm JSON; pasting is one undo
// step with fresh ids; text that is no fragment is refused with a message; Ctrl+V pastes at
// the mouse when it is over the canvas. And View > Orthogonal lines, a setting of each open
// document saved in its file.

#include <QClipboard>
#include <QCursor>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QTabWidget>
#include <QtTest>

#include <cmath>

#include "canvas/bond_item.h"
#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "window/messages_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const QString kMassSpringDamper = ERGON_MODELS_DIR "/examples/mass-spring-damper.bgm";

// The action of `menu` (and of its submenus) whose text, without '&', is `text`.
QAction* menuAction(QMenu* menu, const QString& text) {
  for (QAction* a : menu->actions()) {
    if (QString(a->text()).remove('&') == text) return a;
    if (a->menu())
      if (QAction* inner = menuAction(a->menu(), text)) return inner;
  }
  return nullptr;
}

// The action `text` of the menu bar's menu `menuName`.
QAction* barAction(MainWindow& window, const QString& menuName, const QString& text) {
  for (QAction* a : window.menuBar()->actions())
    if (a->menu() && QString(a->text()).remove('&') == menuName) return menuAction(a->menu(), text);
  return nullptr;
}

// The whole file as bytes.
QByteArray fileBytes(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// True when every segment of every bond `view` draws is horizontal or vertical.
bool bondsOrthogonal(DiagramView* view) {
  for (int b = 0; b < view->diagramScene().bondItemCount(); ++b) {
    const std::vector<QPointF>& route = view->diagramScene().bondItem(b)->route();
    if (route.size() < 2) return false;
    for (size_t i = 1; i < route.size(); ++i) {
      const QPointF d = route[i] - route[i - 1];
      if (std::abs(d.x()) > 1e-9 && std::abs(d.y()) > 1e-9) return false;
    }
  }
  return true;
}

edit::Selection elements(std::vector<std::string> ids) {
  edit::Selection s;
  s.elements = std::move(ids);
  return s;
}

}  // namespace

class WindowClipboardTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // Copy in one document's tab (Edit > Copy), paste into another's (Ctrl+V): the elements and
  // the bonds among them, one undo step there, nothing changed in the first.
  void copyInOneTabPasteInAnother() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kMassSpringDamper));
    DiagramView* source = window.currentView();
    source->setSelection(elements({"v", "mass", "spring"}));
    QAction* copy = barAction(window, "Edit", "Copy");
    QVERIFY(copy != nullptr);
    QCOMPARE(copy->shortcut(), QKeySequence(QKeySequence::Copy));
    copy->trigger();
    QCOMPARE(source->session().historySize(), size_t(0));

    // The clipboard: the media type and the same JSON as text, which reads as a .bgm document
    // holding the three elements and the two bonds among them.
    const QMimeData* data = QApplication::clipboard()->mimeData();
    QVERIFY(data != nullptr);
    QVERIFY(data->hasFormat(edit::kFragmentMimeType));
    QCOMPARE(QString::fromUtf8(data->data(edit::kFragmentMimeType)), data->text());
    QVERIFY(data->text().contains("\"format\": \"ergon-bgm\""));
    const model::Component fragment =
        model::parseComponent(data->text().toStdString(), "the clipboard");
    QCOMPARE(fragment.elements.size(), size_t(3));
    QCOMPARE(fragment.bonds.size(), size_t(2));

    // Another document: Ctrl+V in its tab pastes, one step, the pasted elements selected.
    window.newDocument();
    DiagramView* target = window.currentView();
    QVERIFY(target != source);
    target->setFocus();
    QTest::keyClick(target, Qt::Key_V, Qt::ControlModifier);
    edit::Session& pasted = target->session();
    QCOMPARE(pasted.historySize(), size_t(1));
    QCOMPARE(pasted.document().elements.size(), size_t(3));
    QCOMPARE(pasted.document().bonds.size(), size_t(2));
    QCOMPARE(target->diagramScene().bondItemCount(), 2);
    QCOMPARE(target->selection().elements.size(), size_t(3));
    QVERIFY(pasted.document().findElement("mass") != nullptr);
    pasted.undo();
    QVERIFY(pasted.document().elements.empty());
    QCOMPARE(source->session().historySize(), size_t(0));
  }

  // Ctrl+X cuts (one step), "Paste here" in the context menu puts the copy's centre at the
  // mouse on the grid, with fresh ids where they clash; another paste makes other ids.
  void cutAndPasteAtTheMouse() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kMassSpringDamper));
    DiagramView* view = window.currentView();
    edit::Session& session = view->session();
    view->setSelection(elements({"spring", "damper"}));
    view->setFocus();
    QTest::keyClick(view, Qt::Key_X, Qt::ControlModifier);
    QCOMPARE(session.historySize(), size_t(1));
    QVERIFY(session.document().findElement("spring") == nullptr);

    // The context menu at a free place: "Paste here" centres spring (240, 100) and damper
    // (120, 200), whose middle is (180, 150), at the mouse (a move of 220, 160: whole grid steps).
    const QPointF at(400, 310);
    std::unique_ptr<QMenu> menu(view->createContextMenu(view->mapFromScene(at), nullptr));
    QAction* here = menuAction(menu.get(), "Paste here");
    QVERIFY(here != nullptr);
    QVERIFY(here->isEnabled());
    here->trigger();
    QCOMPARE(session.historySize(), size_t(2));
    const model::Element* spring = session.document().findElement("spring");
    QVERIFY(spring != nullptr);
    QCOMPARE(spring->position.x, 240.0 + 220.0);
    QCOMPARE(spring->position.y, 100.0 + 160.0);
    QCOMPARE(session.document().findElement("damper")->position.x, 120.0 + 220.0);

    // Again: the ids clash now and are made unique.
    std::unique_ptr<QMenu> again(view->createContextMenu(view->mapFromScene(at), nullptr));
    menuAction(again.get(), "Paste here")->trigger();
    QCOMPARE(session.historySize(), size_t(3));
    QVERIFY(session.document().findElement("spring1") != nullptr);
    QVERIFY(session.document().findElement("damper1") != nullptr);
    session.undo();
    QVERIFY(session.document().findElement("spring1") == nullptr);
  }

  // Connections between bundles with both ends copied go along.
  void connectionsGoAlong() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(ERGON_MODELS_DIR "/robot-rrp/robot.bgm"));
    DiagramView* view = window.currentView();
    const model::Component& robot = view->session().document();
    QVERIFY(!robot.connections.empty());
    const model::Connection first = robot.connections.front();
    view->setSelection(elements({first.from.element, first.to.element}));
    view->copySelection();
    window.newDocument();
    DiagramView* target = window.currentView();
    target->paste();
    const model::Component& pasted = target->session().document();
    QCOMPARE(pasted.elements.size(), size_t(2));
    QVERIFY(!pasted.connections.empty());
    QCOMPARE(QString::fromStdString(pasted.connections.front().from.text()),
             QString::fromStdString(first.from.text()));
    QCOMPARE(target->diagramScene().connectionItemCount(),
             static_cast<int>(pasted.connections.size()));
  }

  // Text that is no fragment: a message, no command, no crash.
  void textThatIsNoFragmentIsRefused() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kMassSpringDamper));
    QApplication::clipboard()->setText("just some words");
    barAction(window, "Edit", "Paste")->trigger();
    QCOMPARE(window.currentView()->session().historySize(), size_t(0));
    QVERIFY(window.messages()->messages().join("\n").contains("Paste: "));
  }

  // View > Orthogonal lines belongs to the document shown: its tabs route orthogonally, the
  // other document's stay straight, and the check mark follows the current tab.
  void orthogonalLinesPerDocument() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kMassSpringDamper));
    DiagramView* first = window.currentView();
    window.newDocument();
    DiagramView* second = window.currentView();
    QAction* orthogonal = barAction(window, "View", "Orthogonal lines");
    QVERIFY(orthogonal != nullptr);
    QVERIFY(orthogonal->isCheckable() && !orthogonal->isChecked());
    auto* tabs = window.findChild<QTabWidget*>();
    QVERIFY(tabs != nullptr);
    tabs->setCurrentWidget(first);
    orthogonal->trigger();
    QVERIFY(first->orthogonalRouting());
    QVERIFY(!second->orthogonalRouting());
    const BondItem* bond = first->diagramScene().bondItem(0);
    for (size_t i = 1; i < bond->route().size(); ++i) {
      const QPointF d = bond->route()[i] - bond->route()[i - 1];
      QVERIFY(std::abs(d.x()) < 1e-9 || std::abs(d.y()) < 1e-9);
    }
    tabs->setCurrentWidget(second);
    QVERIFY(!orthogonal->isChecked());
    tabs->setCurrentWidget(first);
    QVERIFY(orthogonal->isChecked());
  }

  // The routing is the document's, saved in its file: toggling it is an undo step that marks
  // the document modified; saved, the file is the original with a "layout" object after
  // "run" (docs/file-format.md); reopened in a new window it draws orthogonally; toggled back
  // and saved, the file is the original byte for byte.
  void orthogonalLinesSavedAndReopened() {
    QTemporaryDir dir;
    const QString file = dir.filePath("msd.bgm");
    QVERIFY(QFile::copy(kMassSpringDamper, file));
    const QByteArray original = fileBytes(file);
    QVERIFY(original.endsWith("  }\n}\n"));
    QByteArray routed = original;
    routed.chop(3);  // "\n}\n": the layout goes after the run object
    routed += ",\n  \"layout\": {\n    \"routing\": \"orthogonal\"\n  }\n}\n";
    {
      test::QuietWindow w;
      MainWindow& window = w.window;
      QVERIFY(w.open(file));
      DiagramView* view = window.currentView();
      edit::Session& session = view->session();
      QAction* orthogonal = barAction(window, "View", "Orthogonal lines");
      QVERIFY(orthogonal != nullptr && !orthogonal->isChecked());
      orthogonal->trigger();
      QVERIFY(view->orthogonalRouting());
      QVERIFY(bondsOrthogonal(view));
      QVERIFY(session.modified());
      QCOMPARE(session.historySize(), size_t(1));
      QCOMPARE(QString::fromStdString(session.undoText()), QString("Orthogonal lines"));
      QVERIFY(window.windowTitle().contains('*'));

      // Edit > Undo names it, draws straight lines again and clears the check mark; redo again.
      QAction* undo = barAction(window, "Edit", "Undo Orthogonal lines");
      QVERIFY(undo != nullptr);
      undo->trigger();
      QVERIFY(!view->orthogonalRouting());
      QVERIFY(!orthogonal->isChecked());
      QVERIFY(!session.modified());
      QAction* redo = barAction(window, "Edit", "Redo Orthogonal lines");
      QVERIFY(redo != nullptr);
      redo->trigger();
      QVERIFY(view->orthogonalRouting());
      QVERIFY(orthogonal->isChecked());

      QVERIFY(window.save());
      QVERIFY(!session.modified());
      QCOMPARE(fileBytes(file), routed);
    }
    {
      test::QuietWindow w;
      MainWindow& window = w.window;
      QVERIFY(w.open(file));
      DiagramView* view = window.currentView();
      QVERIFY(view->orthogonalRouting());
      QVERIFY(bondsOrthogonal(view));
      QAction* orthogonal = barAction(window, "View", "Orthogonal lines");
      QVERIFY(orthogonal->isChecked());
      QVERIFY(!view->session().modified());
      orthogonal->trigger();
      QVERIFY(!view->orthogonalRouting());
      QVERIFY(window.save());
      QCOMPARE(fileBytes(file), original);
    }
  }

  // A file whose routing the format does not know is refused, naming the file and the value.
  void unknownRoutingIsRefused() {
    QTemporaryDir dir;
    const QString file = dir.filePath("bad.bgm");
    QByteArray text = fileBytes(kMassSpringDamper);
    text.chop(3);
    text += ",\n  \"layout\": {\"routing\": \"curved\"}\n}\n";
    {
      QFile out(file);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(text);
    }
    test::QuietWindow w;
    const int tabs = w.window.tabCount();
    QVERIFY(!w.window.openFile(file));
    QVERIFY(w.window.lastError().contains(file));
    QVERIFY(w.window.lastError().contains("\"curved\""));
    QCOMPARE(w.window.tabCount(), tabs);
  }

  // Ctrl+V with the mouse over the canvas puts the middle of the pasted elements at the mouse
  // (in whole grid steps, snapping being on); with the mouse elsewhere, two grid steps right
  // and down of where they were copied.
  void ctrlVPastesAtTheMouse() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kMassSpringDamper));
    DiagramView* view = window.currentView();
    edit::Session& session = view->session();
    view->setSelection(elements({"spring", "damper"}));
    view->copySelection();

    // The mouse at a point of the canvas: spring (240, 100) and damper (120, 200) have their
    // middle at (180, 150), which moves to the mouse's scene point, rounded to grid steps.
    const QPoint local = view->viewport()->rect().center() + QPoint(37, -23);
    QCursor::setPos(view->viewport()->mapToGlobal(local));
    QCoreApplication::processEvents();
    const QPointF scene = view->mapToScene(local);
    const double dx = std::round((scene.x() - 180.0) / kGridStep) * kGridStep;
    const double dy = std::round((scene.y() - 150.0) / kGridStep) * kGridStep;
    view->setFocus();
    QTest::keyClick(view, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(session.historySize(), size_t(1));
    const model::Element* spring = session.document().findElement("spring1");
    QVERIFY(spring != nullptr);
    QCOMPARE(spring->position.x, 240.0 + dx);
    QCOMPARE(spring->position.y, 100.0 + dy);
    QCOMPARE(session.document().findElement("damper1")->position.x, 120.0 + dx);
    QCOMPARE(session.document().findElement("damper1")->position.y, 200.0 + dy);
    QVERIFY(std::abs(dx) + std::abs(dy) > 2 * kGridStep);  // not where the offset puts it

    // The mouse over the menu bar (not the canvas): the offset used without a mouse.
    QWidget* bar = window.menuBar();
    QCursor::setPos(bar->mapToGlobal(QPoint(bar->width() - 5, bar->height() / 2)));
    QCoreApplication::processEvents();
    QVERIFY(!view->mouseScenePos());
    QTest::keyClick(view, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(session.historySize(), size_t(2));
    const model::Element* offset = session.document().findElement("spring2");
    QVERIFY(offset != nullptr);
    QCOMPARE(offset->position.x, 240.0 + 2 * kGridStep);
    QCOMPARE(offset->position.y, 100.0 + 2 * kGridStep);
  }
};

QTEST_MAIN(WindowClipboardTest)
#include "window_clipboard_test.moc"
