// Compares two result CSVs column by column, by name: every column of A (t first) must be in B
// with the same number of rows, and each value within the tolerance. Prints the largest
// difference of each column; exit status 1 on a mismatch, 2 on bad input.
// Usage: csv_compare A.csv B.csv [--abs TOL] [--rel-peak TOL]
// --abs: |a - b| <= TOL; --rel-peak: |a - b| <= TOL * max |a| of that column (both given: a
// value passes when it meets either). The t column must agree within 1e-12 s.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "csv_table.h"

int main(int argc, char** argv) {
  // Command line.
  std::string fileA, fileB;
  double absTol = -1.0;      // unset
  double relPeakTol = -1.0;  // unset
  bool bad = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--abs" && i + 1 < argc)
      absTol = std::atof(argv[++i]);
    else if (a == "--rel-peak" && i + 1 < argc)
      relPeakTol = std::atof(argv[++i]);
    else if (fileA.empty())
      fileA = a;
    else if (fileB.empty())
      fileB = a;
    else
      bad = true;
  }
  if (bad || fileA.empty() || fileB.empty() || (absTol < 0.0 && relPeakTol < 0.0)) {
    std::fprintf(stderr, "usage: csv_compare A.csv B.csv [--abs TOL] [--rel-peak TOL]\n");
    return 2;
  }

  try {
    const ergon::bench::CsvTable a = ergon::bench::readCsv(fileA);
    const ergon::bench::CsvTable b = ergon::bench::readCsv(fileB);
    // Same samples, t first in both.
    if (a.rows.size() != b.rows.size() || a.rows.empty()) {
      std::fprintf(stderr, "csv_compare: %zu rows in %s, %zu in %s\n", a.rows.size(), fileA.c_str(),
                   b.rows.size(), fileB.c_str());
      return 1;
    }
    if (a.columns.front() != "t" || b.columns.front() != "t") {
      std::fprintf(stderr, "csv_compare: the first column of both files must be t\n");
      return 1;
    }
    bool ok = true;
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
      // The same column in B.
      const int cb = b.column(a.columns[c]);
      if (cb < 0) {
        std::fprintf(stderr, "csv_compare: column %s of %s is not in %s\n", a.columns[c].c_str(),
                     fileA.c_str(), fileB.c_str());
        ok = false;
        continue;
      }
      // Largest difference and the column's peak; NaN never passes.
      double peak = 0.0, worst = 0.0, worstT = 0.0;
      bool finite = true;
      for (std::size_t r = 0; r < a.rows.size(); ++r)
        peak = std::max(peak, std::abs(a.rows[r][c]));
      for (std::size_t r = 0; r < a.rows.size(); ++r) {
        const double d = std::abs(a.rows[r][c] - b.rows[r][static_cast<std::size_t>(cb)]);
        if (!std::isfinite(d)) finite = false;
        if (d > worst) {
          worst = d;
          worstT = a.rows[r][0];
        }
      }
      double limit = c == 0 ? 1e-12 : 0.0;
      if (c > 0) limit = std::max(absTol, relPeakTol >= 0.0 ? relPeakTol * peak : -1.0);
      const bool pass = finite && worst <= limit;
      std::printf("%-10s max |a - b| = %.3e at t = %g (peak %.3e, limit %.3e)%s\n",
                  a.columns[c].c_str(), worst, worstT, peak, limit, pass ? "" : "  MISMATCH");
      ok = ok && pass;
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csv_compare: %s\n", e.what());
    return 2;
  }
}
