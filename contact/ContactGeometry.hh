// Small geometric helpers shared by the contact searches.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

namespace compax {

// Length of the part of a line face where its gap is negative. g and c are nodal values (in face
// order [v0 v1] or [v0 v1 n01]) of the gap and of a coordinate along the contact; both are
// interpolated with the face's own shape functions (exact for isoparametric faces against flat or
// locally flat counterparts), the negative parameter intervals are found from the roots, and their
// extent is measured in c.
inline double NegativeSpan(int nfn, const double *g, const double *c)
{
  // Coefficients v0 + v1 s + v2 s² on [-1, 1].
  auto coeffs = [nfn](const double *v, double k[3]) {
    if (nfn == 2) k[0] = 0.5 * (v[0] + v[1]), k[1] = 0.5 * (v[1] - v[0]), k[2] = 0.0;
    else k[0] = v[2], k[1] = 0.5 * (v[1] - v[0]), k[2] = 0.5 * (v[0] + v[1]) - v[2];
  };
  double cg[3], cc[3];
  coeffs(g, cg);
  coeffs(c, cc);
  double cuts[4] = {-1.0, 1.0, 1.0, 1.0};
  int ncut = 1;
  auto addRoot = [&](double r) {
    if (r > -1.0 && r < 1.0) cuts[ncut++] = r;
  };
  if (std::abs(cg[2]) > 1e-14 * (std::abs(cg[0]) + std::abs(cg[1]))) {
    const double disc = cg[1] * cg[1] - 4 * cg[2] * cg[0];
    if (disc > 0) {
      const double r = std::sqrt(disc);
      addRoot((-cg[1] - r) / (2 * cg[2]));
      addRoot((-cg[1] + r) / (2 * cg[2]));
    }
  } else if (cg[1] != 0.0) {
    addRoot(-cg[0] / cg[1]);
  }
  if (ncut == 3 && cuts[1] > cuts[2]) std::swap(cuts[1], cuts[2]);
  cuts[ncut++] = 1.0;
  auto eval = [](const double k[3], double s) { return k[0] + s * (k[1] + s * k[2]); };
  double span = 0.0;
  for (int i = 0; i + 1 < ncut; ++i)
    if (eval(cg, 0.5 * (cuts[i] + cuts[i + 1])) < 0.0) span += std::abs(eval(cc, cuts[i + 1]) - eval(cc, cuts[i]));
  return span;
}

}  // namespace compax
