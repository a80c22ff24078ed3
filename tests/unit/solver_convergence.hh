// Convergence studies of the manufactured-solution tests (solver_mms.cc in 2D, solver_mms_3d.cc in
// 3D): one row per mesh level, the pairwise rates, and the least-squares rate over all levels.
#pragma once

#include <cmath>
#include <cstdio>
#include <vector>

namespace compax::test {

struct Level {
  double h = 0.0, hEff = 0.0, err = 0.0, relErr = 0.0;
  int dofs = 0;
};

// Least-squares slope of log(err) against log(h_eff).
inline double FitRate(const std::vector<Level> &L)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = L.size();
  for (const Level &l : L) {
    const double x = std::log(l.hEff), y = std::log(l.err);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Prints the levels under `title` with their pairwise rates; returns the least-squares rate.
inline double ReportConvergence(const char *title, const std::vector<Level> &levels)
{
  std::printf("%s\n", title);
  std::printf("  %8s %10s %8s %12s %12s %6s\n", "h", "h_eff", "dofs", "||e||", "||e||/||u*||", "rate");
  for (size_t k = 0; k < levels.size(); ++k) {
    const Level &l = levels[k];
    if (k == 0)
      std::printf("  %8.4f %10.5f %8d %12.4e %12.4e %6s\n", l.h, l.hEff, l.dofs, l.err, l.relErr, "-");
    else
      std::printf("  %8.4f %10.5f %8d %12.4e %12.4e %6.3f\n", l.h, l.hEff, l.dofs, l.err, l.relErr,
                  std::log(levels[k - 1].err / l.err) / std::log(levels[k - 1].hEff / l.hEff));
  }
  const Level &a = levels[levels.size() - 2], &b = levels.back();
  const double fit = FitRate(levels);
  std::printf("  rate from the two finest levels %.3f, least-squares fit over all levels %.3f\n",
              std::log(a.err / b.err) / std::log(a.hEff / b.hEff), fit);
  return fit;
}

}  // namespace compax::test
