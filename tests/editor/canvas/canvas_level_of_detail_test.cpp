// Level-of-detail labels: at a zoom where a text (caption, port name, a block's or an
// instance's title and detail, a bond-graph symbol) would be drawn smaller than
// kMinLabelPixels on screen it is left out, and drawn again when zoomed in (a bond-graph
// symbol's text gives way to a grey bar). Checked on the texts each item's paint drew and on
// the pixels where a caption goes.

#include <QFontInfo>
#include <QImage>
#include <QtTest>
#include <optional>

#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "canvas/symbol_fonts.h"
#include "canvas_mouse.h"
#include "ergon/model/bgm_file.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const std::string kMassSpringDamper = ERGON_MODELS_DIR "/examples/mass-spring-damper.bgm";
const std::string kRobot = ERGON_MODELS_DIR "/robot-rrp/robot.bgm";

// Shows the diagram at `scale` screen pixels per scene unit, centred on `centre` (scene; by
// default the middle of its items), and paints the viewport once (each item records what it
// drew); returns the picture.
QImage paintAt(DiagramView& view, double scale, std::optional<QPointF> centre = std::nullopt) {
  view.resetTransform();
  view.scale(scale, scale);
  view.centerOn(centre ? *centre : view.diagramScene().itemsBoundingRect().center());
  return view.viewport()->grab().toImage();
}

// Whether `item` is wholly in the view (painted by a grab of the viewport).
bool inView(const DiagramView& view, const ElementItem& item) {
  const QRectF shown = view.mapToScene(view.viewport()->rect()).boundingRect();
  return shown.contains(item.sceneBoundingRect());
}

// Every text an element's symbol draws: its title, a box's detail, port names (where they are
// drawn) and caption.
QStringList allTexts(const ElementItem& item) {
  const ElementSymbol& s = item.symbol();
  const bool box =
      s.shape == ElementSymbol::Shape::Block || s.shape == ElementSymbol::Shape::Instance;
  QStringList texts;
  if (!s.title.isEmpty()) texts << s.title;
  if (box && !s.detail.isEmpty()) texts << s.detail;
  if (s.portMarkers)
    for (const auto& p : s.ports)
      if (!p.name.empty()) texts << QString::fromStdString(p.name);
  if (!s.caption.isEmpty()) texts << s.caption;
  return texts;
}

// Pixels of `image` inside `rect` (viewport coordinates) darker than light grey.
int inkIn(const QImage& image, const QRect& rect) {
  int count = 0;
  const QRect r = rect.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      if (qGray(image.pixel(x, y)) < 170) ++count;
  return count;
}

std::vector<ElementItem*> elementItems(DiagramView& view) {
  std::vector<ElementItem*> items;
  for (QGraphicsItem* g : view.diagramScene().items())
    if (g->type() == ElementItem::Type) items.push_back(static_cast<ElementItem*>(g));
  return items;
}

}  // namespace

class CanvasLevelOfDetailTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  // A caption at 8 pt and a title at 13 pt are a few pixels high at a quarter scale: no text
  // is drawn; at scale 1 and 3 every one is. Where a block's caption goes is blank at a
  // quarter scale and inked at scale 1.
  void labelsLeftOutWhenSmall() {
    model::Component doc = model::loadComponentFile(kMassSpringDamper);
    model::Element gain = testing::element("amp", model::ElementKind::Gain, 0, 300);
    gain.properties["k"] = 2.0;
    gain.label = "amplifier";
    doc.elements.push_back(gain);
    edit::Session session(doc, kMassSpringDamper);
    DiagramView view(session, {});
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    ElementItem* amp = view.diagramScene().elementItem("amp");
    QVERIFY(amp != nullptr);
    QCOMPARE(amp->symbol().caption, QString("amplifier"));
    // Where the caption goes: under the block's body (not rotated; nothing is linked to it),
    // a pixel below it on screen.
    auto captionPlace = [&] {
      const QRectF text = amp->textRect();
      const QRectF body = amp->symbol().body;
      const QRectF caption(text.left(), body.bottom(), text.width(), text.bottom() - body.bottom());
      return view.mapFromScene(amp->mapRectToScene(caption)).boundingRect().adjusted(0, 1, 0, 0);
    };

    const QImage small = paintAt(view, 0.25);
    for (ElementItem* item : elementItems(view))
      QVERIFY(inView(view, *item));
    for (ElementItem* item : elementItems(view))
      QVERIFY2(item->drawnTexts().isEmpty(), qPrintable(item->drawnTexts().join(", ")));
    QCOMPARE(inkIn(small, captionPlace()), 0);

    for (double scale : {1.0, 3.0}) {
      const QImage big = paintAt(view, scale, amp->scenePos());
      QVERIFY(inView(view, *amp));
      for (ElementItem* item : elementItems(view)) {
        if (!inView(view, *item)) continue;
        QStringList drawn = item->drawnTexts(), all = allTexts(*item);
        drawn.sort();
        all.sort();
        QCOMPARE(drawn, all);
      }
      QVERIFY2(inkIn(big, captionPlace()) > 0, qPrintable(QString::number(scale)));
    }
  }

  // The threshold: a caption whose pixel size on screen is a little under kMinLabelPixels is
  // left out, a little over it is drawn.
  void thresholdAtSixPixels() {
    edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
    DiagramView view(session, {});
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    // The junction's id at its corner, in the caption font.
    ElementItem* v = view.diagramScene().elementItem("v");
    QVERIFY(v != nullptr);
    QCOMPARE(v->symbol().caption, QString("v"));
    const double captionPixels = QFontInfo(captionFont()).pixelSize();  // at scale 1
    QVERIFY(captionPixels > kMinLabelPixels);
    paintAt(view, 0.95 * kMinLabelPixels / captionPixels);
    QVERIFY(!v->drawnTexts().contains("v"));
    paintAt(view, 1.05 * kMinLabelPixels / captionPixels);
    QVERIFY(v->drawnTexts().contains("v"));
  }

  // The robot fitted into a small view: its instances' port names and captions are too small
  // and left out; zoomed in they come back.
  void robotAtFitSize() {
    edit::Session session(model::loadComponentFile(kRobot), kRobot);
    DiagramView view(session, {});
    view.resize(500, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.zoomToFit();
    const double fit = view.transform().m11();
    const double captionPixels = QFontInfo(captionFont()).pixelSize();
    QVERIFY2(fit * captionPixels < kMinLabelPixels, qPrintable(QString::number(fit)));
    view.viewport()->grab();
    ElementItem* link = view.diagramScene().elementItem("link2");
    QVERIFY(link != nullptr);
    QVERIFY(!link->symbol().ports.empty());
    for (const auto& p : link->symbol().ports)
      QVERIFY(!link->drawnTexts().contains(QString::fromStdString(p.name)));
    QVERIFY(!link->drawnTexts().contains(link->symbol().caption));

    // Zoomed in with the view's own steps until a caption is readable: all of it drawn.
    while (view.transform().m11() * captionPixels < kMinLabelPixels)
      view.zoomIn();
    view.viewport()->grab();
    for (const auto& p : link->symbol().ports)
      QVERIFY(link->drawnTexts().contains(QString::fromStdString(p.name)));
    if (!link->symbol().caption.isEmpty())
      QVERIFY(link->drawnTexts().contains(link->symbol().caption));
  }
};

QTEST_MAIN(CanvasLevelOfDetailTest)
#include "canvas_level_of_detail_test.moc"
