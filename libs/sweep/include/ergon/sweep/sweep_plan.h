#pragma once
// The runs of a sweep: a grid of parameter values (--vary) or values drawn with a seeded
// generator (--sample), one row of values per run, fixed before any run starts.

#include <cstdint>
#include <string>
#include <vector>

namespace ergon::sweep {

/// The most runs a sweep takes (its values are made before it starts).
constexpr int kMaxRuns = 1000000;

/// --vary NAME=A:B:N: N values from A to B, both included, evenly spaced.
struct Variation {
  std::string name;
  double from = 0.0, to = 0.0;
  int count = 0;
};

enum class Distribution { Uniform, Normal };

/// --sample NAME=uniform(A,B) or NAME=normal(MU,SIGMA).
struct Sampling {
  std::string name;
  Distribution distribution = Distribution::Uniform;
  double a = 0.0;  ///< uniform: lower bound; normal: mean
  double b = 0.0;  ///< uniform: upper bound; normal: standard deviation
};

/// The values of every run: values[run][k] is the value of names[k] in that run.
struct SweepPlan {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
};

/// Parses "NAME=A:B:N"; throws InputError quoting the text and saying what is wrong.
Variation parseVariation(const std::string& text);
/// Parses "NAME=uniform(A,B)" or "NAME=normal(MU,SIGMA)"; throws InputError likewise.
Sampling parseSampling(const std::string& text);

/// The Cartesian product of the variations, the first varying slowest (as nested loops).
/// Throws InputError for a name given twice or more than kMaxRuns runs.
SweepPlan gridPlan(const std::vector<Variation>& variations);

/// `runs` runs, each drawing one value per sampling in the order given, from one
/// std::mt19937_64 seeded with `seed`, in run order: the values depend on the seed alone
/// (never on how many jobs or ranks run them). Uniform: A + (B - A) u with u in [0, 1) from 53
/// bits; normal: Box-Muller from two such draws. Throws InputError for runs < 1 or > kMaxRuns,
/// or a name given twice.
SweepPlan samplePlan(const std::vector<Sampling>& samplings, int runs, std::uint64_t seed);

}  // namespace ergon::sweep
