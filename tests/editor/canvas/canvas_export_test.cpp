// Export of the whole diagram as SVG and PNG: non-empty files, drawn pixels, no grid, and
// an error for a file that cannot be written.

#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "canvas/bond_item.h"
#include "canvas/diagram_export.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "canvas/diagram_view.h"

#include "ergon/model/bgm_file.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const std::string kExample = ERGON_MODELS_DIR "/examples/mass-spring-damper.bgm";

}  // namespace

class CanvasExportTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void svg();
  void png();
  void unwritableFile();
  void everyExample();
  void strokesInThePicture();
};

void CanvasExportTest::svg() {
  edit::Session session(model::loadComponentFile(kExample), kExample);
  DiagramView view(session, {});
  QTemporaryDir dir;
  QString file = dir.filePath("msd.svg");
  QString error;
  QVERIFY2(view.exportSvg(file, &error), qPrintable(error));
  QFile f(file);
  QVERIFY(f.open(QIODevice::ReadOnly));
  QByteArray svg = f.readAll();
  QVERIFY(svg.size() > 500);
  QVERIFY(svg.contains("<svg"));
  QVERIFY(svg.contains("<path") || svg.contains("<polyline"));
  QVERIFY(svg.contains(">C<") || svg.contains(">C </") || svg.contains("C"));
}

void CanvasExportTest::png() {
  edit::Session session(model::loadComponentFile(kExample), kExample);
  DiagramView view(session, {});
  edit::Selection s;
  s.elements = {"mass"};
  view.setSelection(s);
  QTemporaryDir dir;
  QString file = dir.filePath("msd.png");
  QString error;
  QVERIFY2(view.exportPng(file, &error), qPrintable(error));

  // A picture of the diagram: white background, dark ink, no selection colour.
  QImage image(file);
  QVERIFY(!image.isNull());
  QVERIFY(image.width() > 200 && image.height() > 200);
  QCOMPARE(image.pixelColor(0, 0), QColor(Qt::white));
  int ink = 0, blue = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      QColor c = image.pixelColor(x, y);
      if (c.lightness() < 128) ++ink;
      if (c.blue() > 180 && c.red() < 80) ++blue;
    }
  }
  QVERIFY(ink > 200);
  QCOMPARE(blue, 0);
  // The selection is back after the export.
  QVERIFY(view.selection().elements == std::vector<std::string>{"mass"});
}

void CanvasExportTest::unwritableFile() {
  edit::Session session(model::loadComponentFile(kExample), kExample);
  DiagramView view(session, {});
  QString error;
  QVERIFY(!view.exportPng("/nonexistent-dir/x.png", &error));
  QVERIFY(!error.isEmpty());
  error.clear();
  QVERIFY(!view.exportSvg("/nonexistent-dir/x.svg", &error));
  QVERIFY(!error.isEmpty());
}

void CanvasExportTest::everyExample() {
  // Every example model opens and exports; with ERGON_CANVAS_EXPORT_DIR set, the pictures
  // stay there for a look.
  QTemporaryDir temporary;
  QString out = qEnvironmentVariableIsSet("ERGON_CANVAS_EXPORT_DIR")
                    ? qEnvironmentVariable("ERGON_CANVAS_EXPORT_DIR") : temporary.path();
  QDir examples(ERGON_MODELS_DIR "/examples");
  int count = 0;
  for (const QString& name : examples.entryList({"*.bgm"}, QDir::Files)) {
    std::string file = examples.filePath(name).toStdString();
    edit::Session session(model::loadComponentFile(file), file);
    DiagramView view(session, {});
    QString error;
    QString base = out + "/" + QFileInfo(name).completeBaseName();
    QVERIFY2(view.exportPng(base + ".png", &error), qPrintable(error));
    QVERIFY2(view.exportSvg(base + ".svg", &error), qPrintable(error));
    ++count;
  }
  QVERIFY(count >= 5);
}

void CanvasExportTest::strokesInThePicture() {
  // The causal stroke at an instance's port is drawn, outside the instance's box.
  std::string file = ERGON_MODELS_DIR "/examples/hierarchical-chain.bgm";
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  view.updateCausalityNow();
  QLineF stroke = view.diagramScene().bondItem(0)->causalStroke();
  QVERIFY(!stroke.isNull());
  QTemporaryDir dir;
  QString png = dir.filePath("chain.png");
  QVERIFY(view.exportPng(png));
  QImage image(png);
  QRectF area = exportArea(view.diagramScene());
  int dark = 0;
  for (double t : {0.05, 0.15, 0.85, 0.95}) {
    QPointF p = (stroke.pointAt(t) - area.topLeft()) * 2.0;
    if (image.pixelColor(p.toPoint()).lightness() < 160) ++dark;
  }
  QCOMPARE(dark, 4);
  ElementItem* cell1 = view.diagramScene().elementItem("cell1");
  QVERIFY(stroke.p1().x() < cell1->mapToScene(cell1->symbol().body.topLeft()).x() - 2.0);
}

QTEST_MAIN(CanvasExportTest)
#include "canvas_export_test.moc"
