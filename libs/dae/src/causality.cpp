#include "ergon/dae/causality.h"

#include <algorithm>
#include <deque>
#include <set>

namespace ergon::dae {

using model::ElementKind;

namespace {

class Scap {
 public:
  explicit Scap(const FlatGraph& g) : g_(g) {
    report_.bonds.resize(g.bonds.size());
  }

  CausalityReport run() {
    // 1. Sources, each followed by propagation.
    for (size_t i = 0; i < g_.elements.size(); ++i) {
      const auto& e = g_.elements[i];
      if (e.kind == ElementKind::Se) assign(e.bonds[0], other(e.bonds[0], static_cast<int>(i)), CausalOrigin::Source);
      if (e.kind == ElementKind::Sf) assign(e.bonds[0], static_cast<int>(i), CausalOrigin::Source);
    }
    propagate();

    // 2. Storage in preferred integral causality, then the ones that did not get it.
    for (size_t i = 0; i < g_.elements.size(); ++i) {
      int b = -1, wanted = -1;
      if (!integralCausality(static_cast<int>(i), b, wanted)) continue;
      if (report_.bonds[static_cast<size_t>(b)].origin == CausalOrigin::Unassigned) {
        assign(b, wanted, CausalOrigin::Storage);
        propagate();
      }
    }
    for (size_t i = 0; i < g_.elements.size(); ++i) {
      int b = -1, wanted = -1;
      if (!integralCausality(static_cast<int>(i), b, wanted)) continue;
      if (report_.bonds[static_cast<size_t>(b)].effortInto != wanted)
        report_.derivativeStorage.push_back(g_.elements[i].path);
    }

    // 3. Resistors and leftover bonds: arbitrary choices mark algebraic loops.
    for (size_t i = 0; i < g_.elements.size(); ++i) {
      const auto& e = g_.elements[i];
      if (e.kind != ElementKind::R) continue;
      int b = e.bonds[0];
      if (report_.bonds[static_cast<size_t>(b)].origin != CausalOrigin::Unassigned) continue;
      assign(b, other(b, static_cast<int>(i)), CausalOrigin::Arbitrary);
      report_.algebraicLoops.push_back(e.path);
      propagate();
    }
    for (size_t b = 0; b < g_.bonds.size(); ++b) {
      if (report_.bonds[b].origin != CausalOrigin::Unassigned) continue;
      assign(static_cast<int>(b), g_.bonds[b].to, CausalOrigin::Arbitrary);
      report_.algebraicLoops.push_back(g_.elements[static_cast<size_t>(g_.bonds[b].to)].path);
      propagate();
    }
    std::sort(report_.conflicts.begin(), report_.conflicts.end());
    report_.conflicts.erase(std::unique(report_.conflicts.begin(), report_.conflicts.end()), report_.conflicts.end());
    return report_;
  }

 private:
  // For a C or I: its bond and the end that should receive the effort in integral causality
  // (a C gives effort, an I receives it). False for other elements.
  bool integralCausality(int element, int& bond, int& effortInto) const {
    const auto& e = g_.elements[static_cast<size_t>(element)];
    if (e.kind != ElementKind::C && e.kind != ElementKind::I) return false;
    bond = e.bonds[0];
    effortInto = e.kind == ElementKind::C ? other(bond, element) : element;
    return true;
  }

  int other(int bond, int element) const {
    const FlatBond& b = g_.bonds[static_cast<size_t>(bond)];
    return b.from == element ? b.to : b.from;
  }

  // Sets a bond's causality, recording a conflict when it was already set the other way.
  void assign(int bond, int effortInto, CausalOrigin origin) {
    BondCausality& c = report_.bonds[static_cast<size_t>(bond)];
    if (c.origin != CausalOrigin::Unassigned) {
      if (c.effortInto != effortInto) {
        c.conflict = true;
        conflictAt(bond, origin);
      }
      return;
    }
    c.effortInto = effortInto;
    c.origin = origin;
    const FlatBond& b = g_.bonds[static_cast<size_t>(bond)];
    queue_.push_back(b.from);
    queue_.push_back(b.to);
  }

  void conflictAt(int bond, CausalOrigin origin) {
    const FlatBond& b = g_.bonds[static_cast<size_t>(bond)];
    // A storage element losing its preference is derivative causality, reported separately.
    for (int end : {b.from, b.to}) {
      ElementKind k = g_.elements[static_cast<size_t>(end)].kind;
      if (k == ElementKind::Se || k == ElementKind::Sf || origin == CausalOrigin::Source)
        report_.conflicts.push_back(g_.elements[static_cast<size_t>(end)].path);
    }
  }

  // Applies the constraint rules of every queued element until nothing changes.
  void propagate() {
    while (!queue_.empty()) {
      int n = queue_.front();
      queue_.pop_front();
      applyRules(n);
    }
  }

  void applyRules(int n) {
    const FlatElement& e = g_.elements[static_cast<size_t>(n)];
    auto into = [&](int b) { return report_.bonds[static_cast<size_t>(b)].effortInto; };
    auto set = [&](int b) { return report_.bonds[static_cast<size_t>(b)].origin != CausalOrigin::Unassigned; };
    switch (e.kind) {
      case ElementKind::ZeroJunction: case ElementKind::OneJunction: {
        // 0: one bond brings the effort in, the others take it out.
        // 1: one bond brings the flow in (effort out), the others bring effort in.
        bool zero = e.kind == ElementKind::ZeroJunction;
        auto isStrong = [&](int b) { return zero ? into(b) == n : into(b) != n; };
        int strong = -1, unset = 0, lastUnset = -1;
        for (int b : e.bonds) {
          if (!set(b)) { ++unset; lastUnset = b; continue; }
          if (isStrong(b)) {
            if (strong >= 0) {
              report_.bonds[static_cast<size_t>(b)].conflict = true;
              report_.conflicts.push_back(e.path);
            }
            strong = b;
          }
        }
        if (strong >= 0) {
          for (int b : e.bonds)
            if (!set(b)) assign(b, zero ? other(b, n) : n, CausalOrigin::Propagated);
        } else if (unset == 1) {
          assign(lastUnset, zero ? n : other(lastUnset, n), CausalOrigin::Propagated);
        } else if (unset == 0 && !e.bonds.empty()) {
          report_.conflicts.push_back(e.path);
        }
        break;
      }
      case ElementKind::TF: case ElementKind::MTF: case ElementKind::PowerPort: {
        // Effort passes through: in at one port, out at the other.
        if (e.bonds.size() != 2) break;
        int b1 = e.bonds[0], b2 = e.bonds[1];
        if (set(b1) && !set(b2)) assign(b2, into(b1) == n ? other(b2, n) : n, CausalOrigin::Propagated);
        if (set(b2) && !set(b1)) assign(b1, into(b2) == n ? other(b1, n) : n, CausalOrigin::Propagated);
        if (set(b1) && set(b2) && ((into(b1) == n) == (into(b2) == n))) report_.conflicts.push_back(e.path);
        break;
      }
      case ElementKind::GY: case ElementKind::MGY: {
        // Flow in at one port gives effort out at the other: both ports alike.
        int b1 = e.bonds[0], b2 = e.bonds[1];
        if (set(b1) && !set(b2)) assign(b2, into(b1) == n ? n : other(b2, n), CausalOrigin::Propagated);
        if (set(b2) && !set(b1)) assign(b1, into(b2) == n ? n : other(b1, n), CausalOrigin::Propagated);
        if (set(b1) && set(b2) && ((into(b1) == n) != (into(b2) == n))) report_.conflicts.push_back(e.path);
        break;
      }
      default:
        break;
    }
  }

  const FlatGraph& g_;
  CausalityReport report_;
  std::deque<int> queue_;
};

}  // namespace

std::string CausalityReport::summary() const {
  std::string out;
  auto list = [](const std::vector<std::string>& items) {
    std::string s;
    std::set<std::string> seen;
    for (const auto& i : items)
      if (seen.insert(i).second) s += (s.empty() ? "" : ", ") + i;
    return s;
  };
  if (derivativeStorage.empty()) out += "all storage elements in integral causality\n";
  else out += "storage in derivative causality: " + list(derivativeStorage) + "\n";
  if (algebraicLoops.empty()) out += "no algebraic loops\n";
  else out += "algebraic loops (arbitrary causality at): " + list(algebraicLoops) + "\n";
  if (!conflicts.empty()) out += "causal conflicts at: " + list(conflicts) + "\n";
  return out;
}

CausalityReport assignCausality(const FlatGraph& graph) { return Scap(graph).run(); }

}  // namespace ergon::dae
