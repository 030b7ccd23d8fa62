// exportFigures: one PNG per plot spec of a document, drawn offscreen over every run.

#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"
#include "plot/plot_widget.h"
#include "plot_test_data.h"

#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

namespace ergon::editor {

using test::circleRun;
using test::nonBackgroundPixels;
using test::timeSpec;

class FigureExportTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // Two specs, two runs: two PNGs named after the specs, each with curves drawn.
  void onePngPerPlotSpec() {
    model::Component document;
    document.name = "figures";
    model::PlotSpec phase;
    phase.name = "phase";
    phase.title = "Phase portrait";
    phase.series = {{"v", "x", ""}};
    document.plots = {timeSpec(), phase};

    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("figures"));  // made by exportFigures
    QStringList written;
    QString error;
    QVERIFY2(exportFigures(document, {circleRun("run 1"), circleRun("run 2", 31, 0.5)}, out,
                           &written, &error),
             qPrintable(error));
    QCOMPARE(written,
             QStringList({QDir(out).filePath("motion.png"), QDir(out).filePath("phase.png")}));
    for (const QString& file : written) {
      QImage image(file);
      QVERIFY2(!image.isNull(), qPrintable(file));
      QVERIFY(nonBackgroundPixels(image) > 1000);
    }
    QCOMPARE(QDir(out).entryList(QDir::Files).size(), 2);
  }

  // The plots a model file declares, over a real run of it.
  void figuresOfAModelFile() {
    const std::string file = std::string(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";
    model::Component document = model::loadComponentFile(file);
    model::PlotSpec x;
    x.name = "msd-x";
    x.series = {{"x", "t", ""}, {"velocity", "t", ""}};
    document.plots = {x};
    const dae::BuiltModel built = dae::buildModel(document, file);
    auto table =
        std::make_shared<sim::ResultTable>(sim::simulate(built, sim::defaultRequest(built)).table);

    QTemporaryDir dir;
    QStringList written;
    QString error;
    QVERIFY2(exportFigures(document, {{"run 1", table}}, dir.path(), &written, &error),
             qPrintable(error));
    QCOMPARE(written.size(), 1);
    QVERIFY(nonBackgroundPixels(QImage(written.front())) > 1000);
  }

  // A folder that cannot be made: false with a message naming it.
  void unwritableFolder() {
    model::Component document;
    document.plots = {timeSpec()};
    QStringList written;
    QString error;
    QVERIFY(!exportFigures(document, {circleRun("run 1")}, "/proc/no-such-dir", &written, &error));
    QVERIFY2(error.contains("/proc/no-such-dir"), qPrintable(error));
    QVERIFY(written.isEmpty());
  }
};

}  // namespace ergon::editor

QTEST_MAIN(ergon::editor::FigureExportTest)
#include "figure_export_test.moc"
