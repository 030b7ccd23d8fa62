#include "ergon/sweep/sweep_plan.h"

#include <cmath>
#include <random>
#include <set>

#include "ergon/base/error.h"
#include "ergon/base/number_text.h"

namespace ergon::sweep {

namespace {

// "NAME=REST" split at the first '='; throws naming `option` and the text when either is empty.
std::pair<std::string, std::string> splitAssignment(const std::string& option,
                                                    const std::string& text,
                                                    const std::string& form) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(option + " \"" + text + "\": write " + form);
  return {text.substr(0, eq), text.substr(eq + 1)};
}

// Every name once, in order.
void checkNamesOnce(const std::vector<std::string>& names, const std::string& option) {
  std::set<std::string> seen;
  for (const auto& n : names)
    if (!seen.insert(n).second) throw InputError(option + " " + n + ": given twice");
}

// A uniform double in [0, 1) from the top 53 bits of one draw.
double unitDraw(std::mt19937_64& generator) {
  return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

}  // namespace

Variation parseVariation(const std::string& text) {
  const std::string form = "NAME=A:B:N (N values from A to B)";
  auto [name, range] = splitAssignment("--vary", text, form);
  const size_t c1 = range.find(':');
  const size_t c2 = c1 == std::string::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string::npos || range.find(':', c2 + 1) != std::string::npos)
    throw InputError("--vary \"" + text + "\": write " + form);
  Variation v;
  v.name = name;
  const std::string where = "--vary " + name;
  v.from = parseNumber(where + " (A)", range.substr(0, c1));
  v.to = parseNumber(where + " (B)", range.substr(c1 + 1, c2 - c1 - 1));
  const std::string n = range.substr(c2 + 1);
  const double count = parseNumber(where + " (N)", n);
  if (count < 1 || count != std::floor(count) || count > 1e9)
    throw InputError(where + ": N = " + n + " is not a count of runs (1 or more)");
  v.count = static_cast<int>(count);
  if (v.count == 1 && v.from != v.to)
    throw InputError(where + ": N = 1 gives one value; write A:A:1 or N >= 2");
  return v;
}

Sampling parseSampling(const std::string& text) {
  const std::string form = "NAME=uniform(A,B) or NAME=normal(MU,SIGMA)";
  auto [name, spec] = splitAssignment("--sample", text, form);
  const size_t open = spec.find('(');
  const size_t comma = spec.find(',');
  if (open == std::string::npos || comma == std::string::npos || comma < open || spec.back() != ')')
    throw InputError("--sample \"" + text + "\": write " + form);
  Sampling s;
  s.name = name;
  const std::string kind = spec.substr(0, open);
  const std::string where = "--sample " + name;
  if (kind == "uniform")
    s.distribution = Distribution::Uniform;
  else if (kind == "normal")
    s.distribution = Distribution::Normal;
  else
    throw InputError(where + ": unknown distribution \"" + kind + "\" (uniform or normal)");
  s.a = parseNumber(where, spec.substr(open + 1, comma - open - 1));
  s.b = parseNumber(where, spec.substr(comma + 1, spec.size() - comma - 2));
  if (s.distribution == Distribution::Uniform && !(s.a <= s.b))
    throw InputError(where + ": uniform(A,B) needs A <= B");
  if (s.distribution == Distribution::Normal && !(s.b >= 0))
    throw InputError(where + ": normal(MU,SIGMA) needs SIGMA >= 0");
  return s;
}

SweepPlan gridPlan(const std::vector<Variation>& variations) {
  SweepPlan plan;
  for (const auto& v : variations)
    plan.names.push_back(v.name);
  checkNamesOnce(plan.names, "--vary");
  double total = 1;
  for (const auto& v : variations)
    total *= v.count;
  if (total > kMaxRuns)
    throw InputError("--vary: the grid has more than " + std::to_string(kMaxRuns) + " runs");
  // The values of each variation, the ends exact.
  std::vector<std::vector<double>> axes;
  for (const auto& v : variations) {
    std::vector<double> axis(static_cast<size_t>(v.count));
    for (int i = 0; i < v.count; ++i)
      axis[static_cast<size_t>(i)] =
          i == v.count - 1 ? v.to : v.from + (v.to - v.from) * i / (v.count - 1);
    axes.push_back(std::move(axis));
  }
  if (variations.empty()) return plan;
  // Odometer over the axes, the last turning fastest.
  std::vector<size_t> at(axes.size(), 0);
  for (;;) {
    std::vector<double> row(axes.size());
    for (size_t k = 0; k < axes.size(); ++k)
      row[k] = axes[k][at[k]];
    plan.values.push_back(std::move(row));
    size_t k = axes.size();
    while (k > 0 && ++at[k - 1] == axes[k - 1].size())
      at[--k] = 0;
    if (k == 0) break;
  }
  return plan;
}

SweepPlan samplePlan(const std::vector<Sampling>& samplings, int runs, std::uint64_t seed) {
  if (runs < 1 || runs > kMaxRuns)
    throw InputError("--runs: give 1 to " + std::to_string(kMaxRuns) + " runs");
  SweepPlan plan;
  for (const auto& s : samplings)
    plan.names.push_back(s.name);
  checkNamesOnce(plan.names, "--sample");
  std::mt19937_64 generator(seed);
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  for (int r = 0; r < runs; ++r) {
    std::vector<double> row;
    for (const auto& s : samplings) {
      if (s.distribution == Distribution::Uniform) {
        row.push_back(s.a + (s.b - s.a) * unitDraw(generator));
      } else {
        const double u1 = 1.0 - unitDraw(generator);  // (0, 1]: the logarithm is finite
        const double u2 = unitDraw(generator);
        row.push_back(s.a + s.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2));
      }
    }
    plan.values.push_back(std::move(row));
  }
  return plan;
}

}  // namespace ergon::sweep
