// What the canvas shows on elements beyond their symbols: the problems of the last build or
// run (outline and tooltip, kept through an undo), and texts that stay upright whatever the
// element's rotation (checked on the transforms the texts are drawn with, not on pixels).

#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <QtTest>
#include <vector>

#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "ergon/model/bgm_file.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const std::string kMassSpringDamper = ERGON_MODELS_DIR "/examples/mass-spring-damper.bgm";

// A paint device that draws nothing and keeps the transform each text was drawn with.
class TextTransforms : public QPaintDevice {
 public:
  std::vector<QTransform> texts;
  QPaintEngine* paintEngine() const override { return &engine_; }

 protected:
  int metric(PaintDeviceMetric metric) const override {
    switch (metric) {
      case PdmWidth:
      case PdmHeight:
        return 400;
      case PdmDpiX:
      case PdmDpiY:
      case PdmPhysicalDpiX:
      case PdmPhysicalDpiY:
        return 96;
      case PdmDepth:
        return 32;
      default:
        return 1;
    }
  }

 private:
  class Engine : public QPaintEngine {
   public:
    explicit Engine(TextTransforms& device) : QPaintEngine(AllFeatures), device_(device) {}
    bool begin(QPaintDevice*) override { return true; }
    bool end() override { return true; }
    void updateState(const QPaintEngineState& changed) override {
      if (changed.state() & DirtyTransform) transform_ = changed.transform();
    }
    void drawPixmap(const QRectF&, const QPixmap&, const QRectF&) override {}
    void drawTextItem(const QPointF&, const QTextItem&) override {
      device_.texts.push_back(transform_);
    }
    Type type() const override { return User; }

   private:
    TextTransforms& device_;
    QTransform transform_;
  };
  mutable Engine engine_{*this};
};

// The transforms, from item to scene, the item's texts are drawn with.
std::vector<QTransform> textTransforms(ElementItem& item) {
  TextTransforms device;
  {
    QPainter painter(&device);
    QStyleOptionGraphicsItem option;
    item.paint(&painter, &option, nullptr);
  }
  std::vector<QTransform> transforms;
  for (const QTransform& t : device.texts)
    transforms.push_back(t * item.sceneTransform());
  return transforms;
}

bool upright(const QTransform& t) {
  return std::abs(t.m12()) < 1e-9 && std::abs(t.m21()) < 1e-9 && t.m11() > 0 && t.m22() > 0;
}

}  // namespace

class CanvasMarksTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  // The spring turned by 90, 180 and 270 degrees, and the junction by 45: each text of
  // theirs is drawn upright in the scene, and stays inside the item's bounds.
  void rotatedElementsKeepTheirTextUpright() {
    edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
    DiagramView view(session, {});
    DiagramScene& scene = view.diagramScene();
    for (const char* id : {"spring", "v", "force"}) {
      ElementItem* item = scene.elementItem(id);
      QVERIFY(item);
      const QRectF before = item->textRect();
      edit::Selection s;
      s.elements = {id};
      view.setSelection(s);
      for (int turn = 1; turn <= 3; ++turn) {
        view.rotateSelection(90.0);
        item = scene.elementItem(id);
        QVERIFY(std::abs(item->rotation()) > 1.0);
        const std::vector<QTransform> texts = textTransforms(*item);
        QVERIFY(!texts.empty());
        for (const QTransform& t : texts)
          QVERIFY2(upright(t), qPrintable(QString("%1 at %2 deg").arg(id).arg(item->rotation())));
        // The upright frame holds the same texts (the body turned, the caption under it).
        QCOMPARE(item->textRect().size().width() > 0, true);
        QVERIFY(item->boundingRect().contains(
            item->upright().inverted().mapRect(item->textRect().adjusted(1, 1, -1, -1))));
      }
      // Turned back: the texts where they were.
      view.rotateSelection(90.0);
      QCOMPARE(scene.elementItem(id)->textRect(), before);
    }
    view.setSelection({});
    edit::Selection junction;
    junction.elements = {"v"};
    view.setSelection(junction);
    view.rotateSelection(45.0);
    for (const QTransform& t : textTransforms(*scene.elementItem("v")))
      QVERIFY(upright(t));
  }

  // Problems by element id: outlined, listed in the tooltip, kept for an element an undo
  // brings back, cleared by an empty map.
  void problemsAreMarkedWithTheirMessage() {
    edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
    DiagramView view(session, {});
    DiagramScene& scene = view.diagramScene();
    const QString message = "element 'spring': C: unknown name 'kk'";
    view.setProblems({{"spring", {message}}});
    ElementItem* spring = scene.elementItem("spring");
    QCOMPARE(spring->problems(), QStringList{message});
    QVERIFY(scene.elementItem("mass")->problems().isEmpty());
    QVERIFY2(scene.toolTipAt(spring->scenePos()).contains(message),
             qPrintable(scene.toolTipAt(spring->scenePos())));
    QVERIFY(!scene.toolTipAt(scene.elementItem("mass")->scenePos()).contains(message));

    // Removed and brought back by an undo: still marked.
    edit::Selection s;
    s.elements = {"spring"};
    view.setSelection(s);
    view.deleteSelection();
    QVERIFY(!scene.elementItem("spring"));
    session.undo();
    QVERIFY(scene.elementItem("spring"));
    QCOMPARE(scene.elementItem("spring")->problems(), QStringList{message});

    view.setProblems({});
    QVERIFY(scene.elementItem("spring")->problems().isEmpty());
    QVERIFY(!scene.toolTipAt(scene.elementItem("spring")->scenePos()).contains(message));
  }
};

QTEST_MAIN(CanvasMarksTest)
#include "canvas_marks_test.moc"
