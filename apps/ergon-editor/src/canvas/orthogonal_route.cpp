#include "canvas/orthogonal_route.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

namespace ergon::editor {

namespace {

// Sizes of a route [scene units]: the straight piece out of a port before the first turn, the
// clearance kept round element boxes, how far round a piece's box obstacles are considered,
// and what a turn costs in length (fewer turns beat slightly shorter routes).
constexpr double kStub = 12.0;
constexpr double kClearance = 6.0;
constexpr double kReach = 80.0;
constexpr double kTurnCost = 30.0;
constexpr double kSame = 1e-6;

// The four directions of travel: +x, -x, +y, -y (scene y points down).
const std::array<QPointF, 4> kDirections = {QPointF(1, 0), QPointF(-1, 0), QPointF(0, 1),
                                            QPointF(0, -1)};
constexpr int kFree = -1;  ///< no direction required

int directionIndex(QPointF d) {
  if (std::abs(d.x()) < kSame && std::abs(d.y()) < kSame) return kFree;
  if (std::abs(d.x()) >= std::abs(d.y())) return d.x() > 0 ? 0 : 1;
  return d.y() > 0 ? 2 : 3;
}

int opposite(int d) {
  return d ^ 1;
}

bool strictlyInside(const QRectF& r, QPointF p) {
  return p.x() > r.left() + kSame && p.x() < r.right() - kSame && p.y() > r.top() + kSame &&
         p.y() < r.bottom() - kSame;
}

// Sorted coordinates without near-duplicates.
std::vector<double> uniqueSorted(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<double> out;
  for (double v : values)
    if (out.empty() || v - out.back() > kSame) out.push_back(v);
  return out;
}

size_t indexOf(const std::vector<double>& values, double v) {
  auto it = std::lower_bound(values.begin(), values.end(), v - kSame);
  return static_cast<size_t>(it - values.begin());
}

// A path of horizontal and vertical segments from `p` to `q` ignoring obstacles: a Z whose
// first segment goes along `start` (free: along the larger distance).
std::vector<QPointF> simplePiece(QPointF p, QPointF q, int start) {
  const QPointF d = q - p;
  const bool horizontalFirst =
      start == kFree ? std::abs(d.x()) >= std::abs(d.y()) : kDirections[start].y() == 0;
  if (horizontalFirst) {
    const double mx = (p.x() + q.x()) / 2;
    return {p, QPointF(mx, p.y()), QPointF(mx, q.y()), q};
  }
  const double my = (p.y() + q.y()) / 2;
  return {p, QPointF(p.x(), my), QPointF(q.x(), my), q};
}

// The cheapest path from `p` to `q` on the visibility grid of the boxes round them: starting
// along `start` and arriving along `arrive` (either may be kFree), never reversing. Returns
// the grid path (its corners and straight points), empty when there is none.
std::vector<QPointF> gridPiece(QPointF p, QPointF q, int start, int arrive,
                               const std::vector<QRectF>& obstacles) {
  // The boxes near the piece (grown by the clearance), except those holding either end.
  const QRectF near = QRectF(p, q).normalized().adjusted(-kReach, -kReach, kReach, kReach);
  std::vector<QRectF> boxes;
  std::vector<double> xs = {p.x(), q.x(), (p.x() + q.x()) / 2};
  std::vector<double> ys = {p.y(), q.y(), (p.y() + q.y()) / 2};
  for (const QRectF& o : obstacles) {
    const QRectF box = o.adjusted(-kClearance, -kClearance, kClearance, kClearance);
    if (!box.intersects(near) || strictlyInside(box, p) || strictlyInside(box, q)) continue;
    boxes.push_back(box);
    xs.push_back(box.left());
    xs.push_back(box.right());
    ys.push_back(box.top());
    ys.push_back(box.bottom());
  }
  xs = uniqueSorted(std::move(xs));
  ys = uniqueSorted(std::move(ys));
  const size_t nx = xs.size(), ny = ys.size();
  auto blocked = [&](QPointF point) {
    return std::any_of(boxes.begin(), boxes.end(),
                       [&](const QRectF& b) { return strictlyInside(b, point); });
  };

  // Dijkstra over (grid node, direction of arrival); a segment between neighbouring grid
  // lines crosses a box exactly when its middle lies inside one.
  const size_t states = nx * ny * 4;
  std::vector<double> cost(states, std::numeric_limits<double>::infinity());
  std::vector<size_t> previous(states, states);
  auto state = [&](size_t i, size_t j, int d) { return (j * nx + i) * 4 + static_cast<size_t>(d); };
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const size_t pi = indexOf(xs, p.x()), pj = indexOf(ys, p.y());
  const size_t qi = indexOf(xs, q.x()), qj = indexOf(ys, q.y());
  for (int d = 0; d < 4; ++d)
    if (start == kFree || d == start) {
      cost[state(pi, pj, d)] = 0;
      open.push({0.0, state(pi, pj, d)});
    }
  double best = std::numeric_limits<double>::infinity();
  size_t goal = states;
  while (!open.empty()) {
    auto [c, s] = open.top();
    open.pop();
    if (c > cost[s] || c >= best) continue;
    const int d = static_cast<int>(s % 4);
    const size_t i = (s / 4) % nx, j = (s / 4) / nx;
    if (i == qi && j == qj) {
      // Arriving against the wanted direction would turn back into the port.
      if (arrive != kFree && d == opposite(arrive)) continue;
      const double total = c + (arrive != kFree && d != arrive ? kTurnCost : 0.0);
      if (total < best) {
        best = total;
        goal = s;
      }
      continue;
    }
    for (int d2 = 0; d2 < 4; ++d2) {
      if (d2 == opposite(d)) continue;
      const long ni = static_cast<long>(i) + static_cast<long>(kDirections[d2].x());
      const long nj = static_cast<long>(j) + static_cast<long>(kDirections[d2].y());
      if (ni < 0 || nj < 0 || ni >= static_cast<long>(nx) || nj >= static_cast<long>(ny)) continue;
      const auto ui = static_cast<size_t>(ni), uj = static_cast<size_t>(nj);
      const QPointF here(xs[i], ys[j]), there(xs[ui], ys[uj]);
      if (blocked(there) || blocked((here + there) / 2)) continue;
      const double step = std::abs(there.x() - here.x()) + std::abs(there.y() - here.y());
      const double next = c + step + (d2 != d ? kTurnCost : 0.0);
      const size_t s2 = state(ui, uj, d2);
      if (next < cost[s2]) {
        cost[s2] = next;
        previous[s2] = s;
        open.push({next, s2});
      }
    }
  }
  if (goal == states) return {};

  // Back from the goal to the start.
  std::vector<QPointF> path;
  for (size_t s = goal; s != states; s = previous[s]) {
    const size_t i = (s / 4) % nx, j = (s / 4) / nx;
    path.emplace_back(xs[i], ys[j]);
  }
  std::reverse(path.begin(), path.end());
  path.front() = p;
  path.back() = q;
  return path;
}

// The direction of the last segment of `path` that has a length (kFree when none).
int lastDirection(const std::vector<QPointF>& path, int otherwise) {
  for (size_t i = path.size(); i-- > 1;) {
    const int d = directionIndex(path[i] - path[i - 1]);
    if (d != kFree) return d;
  }
  return otherwise;
}

}  // namespace

QPointF nearestAxis(QPointF v) {
  const int d = directionIndex(v);
  return d == kFree ? kDirections[0] : kDirections[static_cast<size_t>(d)];
}

bool isOrthogonal(const std::vector<QPointF>& line, double tolerance) {
  for (size_t i = 1; i < line.size(); ++i) {
    const QPointF d = line[i] - line[i - 1];
    if (std::abs(d.x()) > tolerance && std::abs(d.y()) > tolerance) return false;
  }
  return true;
}

std::vector<QPointF> orthogonalRoute(const RouteEnd& from, const RouteEnd& to,
                                     const std::vector<QPointF>& bends,
                                     const std::vector<QRectF>& obstacles) {
  // The stubs out of both ports; ports facing each other across a small gap share it.
  const QPointF nFrom = nearestAxis(from.normal), nTo = nearestAxis(to.normal);
  double stub = kStub;
  if (bends.empty() && nFrom == -nTo) {
    const QPointF gap = to.point - from.point;
    const double along = gap.x() * nFrom.x() + gap.y() * nFrom.y();
    if (along > 0) stub = std::min(stub, along / 2);
  }
  const QPointF startStub = from.point + nFrom * stub;
  const QPointF endStub = to.point + nTo * stub;

  // Piece by piece: to each bend point (any arrival), then to the end's stub (arriving
  // against its normal). `keep` marks the vertices that must stay (ends and bend points).
  std::vector<QPointF> route = {from.point, startStub};
  std::vector<bool> keep = {true, false};
  std::vector<QPointF> stops = bends;
  stops.push_back(endStub);
  int direction = directionIndex(nFrom);
  for (size_t k = 0; k < stops.size(); ++k) {
    const bool last = k + 1 == stops.size();
    const int arrive = last ? directionIndex(-nTo) : kFree;
    const QPointF p = route.back(), q = stops[k];
    std::vector<QPointF> piece = gridPiece(p, q, direction, arrive, obstacles);
    if (piece.empty()) piece = simplePiece(p, q, direction);
    for (size_t i = 1; i < piece.size(); ++i) {
      route.push_back(piece[i]);
      keep.push_back(i + 1 == piece.size() && !last);
    }
    direction = lastDirection(piece, direction);
  }
  route.push_back(to.point);
  keep.push_back(true);

  // Without repeated points, and without straight-through vertices other than bend points.
  std::vector<QPointF> out;
  std::vector<bool> outKeep;
  for (size_t i = 0; i < route.size(); ++i) {
    if (!out.empty() && std::abs(route[i].x() - out.back().x()) < kSame &&
        std::abs(route[i].y() - out.back().y()) < kSame) {
      outKeep.back() = outKeep.back() || keep[i];
      continue;
    }
    if (out.size() >= 2 && !outKeep.back()) {
      const QPointF a = out[out.size() - 2], b = out.back(), c = route[i];
      const bool straight = (std::abs(a.x() - b.x()) < kSame && std::abs(b.x() - c.x()) < kSame) ||
                            (std::abs(a.y() - b.y()) < kSame && std::abs(b.y() - c.y()) < kSame);
      if (straight) {
        out.back() = c;
        outKeep.back() = keep[i];
        continue;
      }
    }
    out.push_back(route[i]);
    outKeep.push_back(keep[i]);
  }
  return out;
}

}  // namespace ergon::editor
