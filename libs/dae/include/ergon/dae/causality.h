#pragma once
// Causality as a diagnostic: the Sequential Causality Assignment Procedure (SCAP) on the
// flat bond graph. The equations never need it (they are acausal); the editor draws causal
// strokes from it and `ergon check` prints it.

#include <string>
#include <vector>

#include "ergon/dae/flatten.h"

namespace ergon::dae {

/// Why a bond got its causality.
enum class CausalOrigin {
  Unassigned,
  Source,       ///< forced by an Se or Sf
  Storage,      ///< preferred (integral) causality of a C or I
  Propagated,   ///< through junctions, TF, GY and ports
  Arbitrary,    ///< chosen for an R or a bond left over: an algebraic loop
};

struct BondCausality {
  /// FlatElement index of the end that receives the effort (where the causal stroke is
  /// drawn); -1 when unassigned.
  int effortInto = -1;
  CausalOrigin origin = CausalOrigin::Unassigned;
  bool conflict = false;        ///< two rules disagreed on this bond
};

struct CausalityReport {
  std::vector<BondCausality> bonds;            ///< per FlatBond
  std::vector<std::string> derivativeStorage;  ///< C and I paths in derivative causality
  std::vector<std::string> algebraicLoops;     ///< elements where an arbitrary choice was made
  std::vector<std::string> conflicts;          ///< elements whose causal rules clash
  /// Readable summary, one line per finding.
  std::string summary() const;
};

/// Runs SCAP. Never throws for modelling problems: they are reported.
CausalityReport assignCausality(const FlatGraph& graph);

}  // namespace ergon::dae
