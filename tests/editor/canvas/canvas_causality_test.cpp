// Causal strokes on the canvas, checked against the core's analysis (dae::assignCausality)
// run directly: at the end receiving the effort, across the bond; findings coloured with
// their reason; no strokes and one message for an incomplete graph; moves do not recompute.

#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "canvas/bond_item.h"
#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"

#include "ergon/dae/causality.h"
#include "ergon/dae/flatten.h"
#include "ergon/model/bgm_file.h"

using namespace ergon;
using namespace ergon::editor;
using model::ElementKind;

namespace {

std::string example(const char* name) { return std::string(ERGON_MODELS_DIR "/examples/") + name; }

// The stroke each top-level document bond should carry, from the core's analysis.
std::vector<BondDecoration::Stroke> expectedStrokes(const edit::Session& session,
                                                    dae::CausalityReport* reportOut = nullptr) {
  model::ComponentLibrary library;
  dae::FlatModel flat = dae::flatten(session.document(), session.file(), library);
  dae::CausalityReport report = dae::assignCausality(flat.graph);
  std::vector<BondDecoration::Stroke> strokes(session.document().bonds.size());
  for (size_t k = 0; k < flat.graph.bonds.size(); ++k) {
    const dae::FlatBond& fb = flat.graph.bonds[k];
    if (!fb.owner.empty()) continue;
    int into = report.bonds[k].effortInto;
    strokes[static_cast<size_t>(fb.documentBond)] =
        into == fb.from ? BondDecoration::Stroke::AtFrom
        : into == fb.to ? BondDecoration::Stroke::AtTo : BondDecoration::Stroke::None;
  }
  if (reportOut) *reportOut = report;
  return strokes;
}

bool strokesMatch(DiagramView& view, const std::vector<BondDecoration::Stroke>& expected) {
  DiagramScene& scene = view.diagramScene();
  if (scene.bondItemCount() != static_cast<int>(expected.size())) return false;
  for (size_t i = 0; i < expected.size(); ++i)
    if (scene.bondItem(static_cast<int>(i))->decoration().stroke != expected[i]) return false;
  return true;
}

bool noStrokes(DiagramView& view) {
  for (int i = 0; i < view.diagramScene().bondItemCount(); ++i)
    if (!view.diagramScene().bondItem(i)->causalStroke().isNull()) return false;
  return true;
}

}  // namespace

class CanvasCausalityTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void massSpringDamperStrokes();
  void strokesFollowEdits();
  void algebraicLoopIsMarked();
  void derivativeStorageIsMarked();
  void incompleteGraphShowsNoStrokes();
  void movesDoNotRecompute();
  void hierarchicalModel();
};

void CanvasCausalityTest::massSpringDamperStrokes() {
  const std::string file = example("mass-spring-damper.bgm");
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  QVERIFY(view.causalityPending());
  view.updateCausalityNow();
  QVERIFY(!view.causalityPending());

  // Every bond's stroke at the end the analysis gives the effort to.
  auto expected = expectedStrokes(session);
  QVERIFY(strokesMatch(view, expected));
  // The physics: force gives effort to v; the mass takes it; the spring gives it.
  using S = BondDecoration::Stroke;
  QVERIFY(expected[0] == S::AtTo && expected[1] == S::AtTo && expected[2] == S::AtFrom);

  // Drawn at that end, across the bond, without findings.
  for (int i = 0; i < 4; ++i) {
    BondItem* b = view.diagramScene().bondItem(i);
    QLineF stroke = b->causalStroke();
    QVERIFY(!stroke.isNull());
    QPointF end = expected[static_cast<size_t>(i)] == S::AtTo ? b->line().back() : b->line().front();
    QPointF middle = (stroke.p1() + stroke.p2()) / 2;
    QVERIFY(std::hypot(middle.x() - end.x(), middle.y() - end.y()) < 1e-9);
    QLineF bond(b->line().front(), b->line().back());
    double dot = (stroke.dx() * bond.dx() + stroke.dy() * bond.dy()) / (stroke.length() * bond.length());
    QVERIFY(std::abs(dot) < 1e-9);
    QCOMPARE(stroke.length(), kCausalStrokeLength);
    QVERIFY(!b->decoration().finding);
  }
}

void CanvasCausalityTest::strokesFollowEdits() {
  const std::string file = example("mass-spring-damper.bgm");
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  view.updateCausalityNow();

  // Reversing a bond keeps its causality (the stroke stays at the same element).
  session.execute(edit::reverseBond({}, 1));
  QVERIFY(view.causalityPending());
  QTRY_VERIFY(!view.causalityPending());
  QVERIFY(strokesMatch(view, expectedStrokes(session)));
  QCOMPARE(view.diagramScene().bondItem(1)->decoration().stroke, BondDecoration::Stroke::AtFrom);

  // Undo and a removed bond: recomputed after the debounce delay.
  session.undo();
  QTRY_VERIFY(!view.causalityPending());
  QVERIFY(strokesMatch(view, expectedStrokes(session)));
}

void CanvasCausalityTest::algebraicLoopIsMarked() {
  const std::string file = example("algebraic-loop.bgm");
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  view.updateCausalityNow();
  dae::CausalityReport report;
  QVERIFY(strokesMatch(view, expectedStrokes(session, &report)));

  // The bond where the arbitrary choice was made: its own colour and the reason.
  int marked = 0;
  for (int i = 0; i < view.diagramScene().bondItemCount(); ++i) {
    const BondDecoration& d = view.diagramScene().bondItem(i)->decoration();
    if (!d.finding) continue;
    ++marked;
    QCOMPARE(d.color, kArbitraryColor);
    QVERIFY2(d.note.contains("algebraic loop") && d.note.contains("r1"), qPrintable(d.note));
    QVERIFY(view.diagramScene().toolTipAt(view.diagramScene().bondItem(i)->line().front() * 0.5 +
                                          view.diagramScene().bondItem(i)->line().back() * 0.5)
                .contains("algebraic loop"));
  }
  QVERIFY(marked >= 1);
}

void CanvasCausalityTest::derivativeStorageIsMarked() {
  const std::string file = example("rigid-inertias.bgm");
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  view.updateCausalityNow();
  QVERIFY(strokesMatch(view, expectedStrokes(session)));

  // The bond of inertia2 (in derivative causality): red, and why.
  const auto& bonds = session.document().bonds;
  int found = 0;
  for (size_t i = 0; i < bonds.size(); ++i) {
    const BondDecoration& d = view.diagramScene().bondItem(static_cast<int>(i))->decoration();
    bool atInertia2 = bonds[i].from.element == "inertia2" || bonds[i].to.element == "inertia2";
    QCOMPARE(d.finding, atInertia2);
    if (!atInertia2) continue;
    ++found;
    QCOMPARE(d.color, kDerivativeColor);
    QVERIFY2(d.note.contains("inertia2") && d.note.contains("derivative causality"), qPrintable(d.note));
  }
  QCOMPARE(found, 1);
}

void CanvasCausalityTest::incompleteGraphShowsNoStrokes() {
  const std::string file = example("mass-spring-damper.bgm");
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  QSignalSpy messages(&view, &DiagramView::message);
  view.updateCausalityNow();
  QVERIFY(!noStrokes(view));

  // A junction without bonds: flattening fails, no strokes, one message.
  model::Element j;
  j.id = "loose";
  j.kind = ElementKind::ZeroJunction;
  j.position = {400, 0};
  session.execute(edit::addElement({}, j));
  view.updateCausalityNow();
  QVERIFY(noStrokes(view));
  QCOMPARE(messages.count(), 1);

  // The same error again is not repeated.
  model::Element r;
  r.id = "r9";
  r.kind = ElementKind::R;
  r.properties["R"] = 1.0;
  r.position = {400, 100};
  session.execute(edit::addElement({}, r));
  session.undo();
  view.updateCausalityNow();
  QVERIFY(noStrokes(view));
  QCOMPARE(messages.count(), 1);

  // Removing it brings the strokes back.
  session.undo();
  view.updateCausalityNow();
  QVERIFY(strokesMatch(view, expectedStrokes(session)));
}

void CanvasCausalityTest::movesDoNotRecompute() {
  const std::string file = example("mass-spring-damper.bgm");
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  view.updateCausalityNow();

  // Moves (one drag) and bend points schedule nothing; the strokes move with the bonds.
  for (int i = 1; i <= 5; ++i) {
    session.execute(edit::moveElements({}, {"mass"}, {4.0, 0.0}, 77));
    QVERIFY(!view.causalityPending());
  }
  session.execute(edit::setBondPoints({}, 1, {{200.0, 20.0}}));
  QVERIFY(!view.causalityPending());
  QVERIFY(!view.diagramScene().bondItem(1)->causalStroke().isNull());
  QLineF stroke = view.diagramScene().bondItem(1)->causalStroke();
  QPointF end = view.diagramScene().bondItem(1)->line().back();
  QVERIFY(std::hypot((stroke.p1() + stroke.p2()).x() / 2 - end.x(), (stroke.p1() + stroke.p2()).y() / 2 - end.y()) < 1e-9);

  // A change of an element's properties does.
  session.execute(edit::setElementProperty({}, "damper", "R", 0.8));
  QVERIFY(view.causalityPending());
}

void CanvasCausalityTest::hierarchicalModel() {
  // Instances: flat bonds inside them are not drawn here; top-level ones are.
  const std::string file = example("hierarchical-chain.bgm");
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  view.updateCausalityNow();
  QVERIFY(strokesMatch(view, expectedStrokes(session)));
  // The force pushes on cell1's port: the stroke is at the instance end, on its port.
  BondItem* first = view.diagramScene().bondItem(0);
  QCOMPARE(first->decoration().stroke, BondDecoration::Stroke::AtTo);
  QLineF stroke = first->causalStroke();
  QPointF middle = (stroke.p1() + stroke.p2()) / 2;
  QVERIFY(!stroke.isNull());
  QVERIFY(std::hypot(middle.x() - first->line().back().x(), middle.y() - first->line().back().y()) < 1e-9);
}

QTEST_MAIN(CanvasCausalityTest)
#include "canvas_causality_test.moc"
