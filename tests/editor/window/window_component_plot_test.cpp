// Two window commands over the parts' APIs: making a component from the canvas selection
// (one undo step), and exporting the plot shown as PNG, SVG or CSV.

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "canvas/diagram_view.h"
#include "ergon/model/bgm_file.h"
#include "window/main_window.h"
#include "window/messages_panel.h"
#include "window/plot_area.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const QString kExample = QString(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";

}  // namespace

class WindowComponentPlotTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // The spring and the damper become definition "Cell" with an instance "cell1"; undo gives
  // the file's text back; an empty selection is refused with a message.
  void makeComponentFromTheSelection() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    QVERIFY2(window.openFile(kExample), qPrintable(window.lastError()));
    DiagramView* view = window.currentView();
    QVERIFY(view);
    const std::string before = model::serializeComponent(view->session().document());

    view->setSelection({});
    QVERIFY(!window.makeComponentFromSelection("Cell"));
    QVERIFY(window.messages()->messages().last().contains("select the elements"));

    edit::Selection selection;
    selection.elements = {"spring", "damper"};
    view->setSelection(selection);
    QVERIFY(window.makeComponentFromSelection("Cell"));
    const model::Component& doc = view->session().document();
    QVERIFY(doc.definitions.count("Cell") == 1);
    const model::Element* instance = doc.findElement("cell1");
    QVERIFY(instance);
    QCOMPARE(instance->kind, model::ElementKind::Component);
    QCOMPARE(QString::fromStdString(instance->properties.at("ref").get<std::string>()), QString("#Cell"));
    QVERIFY(!doc.findElement("spring"));
    QVERIFY(doc.definitions.at("Cell")->findElement("spring"));

    view->session().undo();
    QCOMPARE(model::serializeComponent(view->session().document()), before);
  }

  // After a run, the plot shown goes out in the three formats; other suffixes are refused.
  void exportThePlotShown() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    QVERIFY2(window.openFile(kExample), qPrintable(window.lastError()));
    PlotArea* plots = window.plotArea();
    QVERIFY(plots);
    QString error;
    if (!plots->currentPlot()) {
      QVERIFY(!plots->exportCurrent(dir.filePath("none.png"), &error));
      QCOMPARE(error, QString("there is no plot to export"));
    }
    RunParameters params;
    params.tEnd = 5.0;
    params.step = 0.05;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    QVERIFY(plots->currentPlot());

    for (const QString name : {"plot.png", "plot.svg", "plot.csv"}) {
      const QString file = dir.filePath(name);
      QVERIFY2(plots->exportCurrent(file, &error), qPrintable(error));
      QVERIFY(QFile(file).size() > 100);
    }
    QFile csv(dir.filePath("plot.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 101);  // header, then t = 0, 0.05, ..., 5
    QFile svg(dir.filePath("plot.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    QVERIFY(svg.readAll().contains("<svg"));

    QVERIFY(!plots->exportCurrent(dir.filePath("plot.jpg"), &error));
    QVERIFY(error.endsWith("export as .png, .svg or .csv"));
  }
};

QTEST_MAIN(WindowComponentPlotTest)
#include "window_component_plot_test.moc"
