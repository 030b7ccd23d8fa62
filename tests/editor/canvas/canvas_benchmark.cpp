// Canvas benchmark (an executable, not a ctest entry): a generated chain of ~1000 elements
// (0- and 1-junctions alternating, each with a C, I or R, and an Se at the start). Times
// opening it in a DiagramView with the first render to a QImage, the causality analysis,
// a render of the whole scene, and the per-mouse-move update while dragging one element.
//
//   canvas_benchmark [elements]        (QT_QPA_PLATFORM defaults to offscreen)

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QtTest>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "canvas/bond_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "canvas_mouse.h"

using namespace ergon;
using namespace ergon::editor;
using model::ElementKind;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The chain: junction k at column k % 25 of its row, its storage or resistor below it.
model::Component chain(int elements) {
  model::Component c;
  c.name = "canvas-benchmark-chain";
  auto add = [&](const std::string& id, ElementKind kind, double x, double y) {
    model::Element e;
    e.id = id;
    e.kind = kind;
    e.position = {x, y};
    c.elements.push_back(e);
    return id;
  };
  model::Element se;
  add("se", ElementKind::Se, -100, 0);
  c.elements.back().properties["e"] = 1.0;
  std::string previous = "se";
  const int pairs = std::max(1, elements / 2);
  for (int k = 0; k < pairs; ++k) {
    double x = (k % 25) * 100.0, y = (k / 25) * 160.0;
    std::string j = add("j" + std::to_string(k), k % 2 ? ElementKind::ZeroJunction : ElementKind::OneJunction, x, y);
    ElementKind kind = k % 3 == 0 ? ElementKind::C : k % 3 == 1 ? ElementKind::I : ElementKind::R;
    std::string e = add(std::string(kind == ElementKind::C ? "c" : kind == ElementKind::I ? "m" : "r") +
                        std::to_string(k), kind, x, y + 60);
    c.elements.back().properties[kind == ElementKind::C ? "C" : kind == ElementKind::I ? "I" : "R"] = 1.0;
    c.bonds.push_back({{previous, ""}, {j, ""}, {}});
    c.bonds.push_back({{j, ""}, {e, ""}, {}});
    previous = j;
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  const int requested = argc > 1 ? std::atoi(argv[1]) : 1000;
  model::Component doc = chain(requested);
  std::printf("chain: %zu elements, %zu bonds\n", doc.elements.size(), doc.bonds.size());

  // Opening: the session, the view with all its items, the first render of the viewport.
  auto start = Clock::now();
  edit::Session session(doc);
  DiagramView view(session, {});
  view.resize(1600, 1000);
  view.zoomToFit();
  double constructed = msSince(start);
  QImage image(view.viewport()->size(), QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    view.render(&painter);
  }
  std::printf("open + first render (zoomed to fit, 1600x1000): %8.1f ms (view with its items: %.1f ms)\n",
              msSince(start), constructed);

  // The causality analysis the view runs after its debounce delay (flatten + SCAP).
  start = Clock::now();
  view.updateCausalityNow();
  std::printf("causality analysis (flatten + assignCausality): %8.1f ms\n", msSince(start));

  // The whole scene rendered once more at 1:1 (export-like) with strokes drawn.
  start = Clock::now();
  {
    QRectF area = view.diagramScene().itemsBoundingRect();
    QImage full(area.size().toSize(), QImage::Format_ARGB32_Premultiplied);
    full.fill(Qt::white);
    QPainter painter(&full);
    painter.setRenderHint(QPainter::Antialiasing);
    view.diagramScene().render(&painter, QRectF(), area);
  }
  std::printf("whole-scene render at 1:1:                    %8.1f ms\n", msSince(start));

  // Dragging one element in the middle: press, mouse moves with repaint, release.
  view.resetTransform();
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) std::printf("(window not exposed)\n");
  const int middle = static_cast<int>(doc.elements.size() / 2);
  const std::string id = doc.elements[static_cast<size_t>(middle)].id;
  ElementItem* item = view.diagramScene().elementItem(id);
  BondItem* someBond = view.diagramScene().bondItem(0);
  view.centerOn(item->scenePos());
  QApplication::processEvents();
  // Two drags: snapped to the grid (most moves change nothing), and free (every move moves).
  const int moves = 200;
  for (bool snap : {true, false}) {
    view.setSnapToGrid(snap);
    QPointF from = view.diagramScene().elementItem(id)->scenePos();
    std::vector<double> perMove;
    perMove.reserve(moves);
    size_t historyBefore = session.historySize();
    testing::press(view, from);
    for (int i = 1; i <= moves; ++i) {
      QPointF p = from + QPointF(1.5 * i, 1.0 * i);
      auto t = Clock::now();
      testing::moveTo(view, p);
      QApplication::processEvents();  // the repaint of what moved
      perMove.push_back(msSince(t));
    }
    testing::release(view, from + QPointF(1.5 * moves, 1.0 * moves));
    std::sort(perMove.begin(), perMove.end());
    double sum = 0;
    for (double v : perMove) sum += v;
    std::printf("drag of %s (%s), %d mouse moves with repaint: mean %.3f ms, median %.3f ms, "
                "max %.3f ms per move; %zu undo step\n",
                id.c_str(), snap ? "snapped" : "free", moves, sum / moves,
                perMove[perMove.size() / 2], perMove.back(), session.historySize() - historyBefore);
  }
  std::printf("after the drags: items kept: %s; causality pending: %s\n",
              view.diagramScene().elementItem(id) == item && view.diagramScene().bondItem(0) == someBond
                  ? "yes" : "no",
              view.causalityPending() ? "yes" : "no");
  return 0;
}
