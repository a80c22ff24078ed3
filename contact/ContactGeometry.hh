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

// Area of the part of a triangle face where its gap is negative. g are the nodal gaps and x the
// nodal positions (3 per node), in face order [v0 v1 v2] or [v0 v1 v2 n01 n12 n20], interpolated
// with the face's own shape functions. A linear face is clipped exactly at the gap's zero line; a
// quadratic one is cut into 4 x 4 sub-triangles on which gap and map are taken linear (error of
// the linearisation O((h/4)^2) of the boundary's curvature, far below the contact zone's
// resolution by the faces themselves).
inline double NegativeArea(int nfn, const double *g, const double *x)
{
  const int n = nfn == 3 ? 1 : 4;
  // Value of nodal data v (stride `st`, component `c`) at barycentric (L0, L1, L2).
  auto interp = [nfn](const double *v, int st, int c, double L0, double L1, double L2) {
    if (nfn == 3) return L0 * v[c] + L1 * v[st + c] + L2 * v[2 * st + c];
    const double N[6] = {L0 * (2 * L0 - 1), L1 * (2 * L1 - 1), L2 * (2 * L2 - 1), 4 * L0 * L1, 4 * L1 * L2, 4 * L2 * L0};
    double s = 0.0;
    for (int a = 0; a < 6; ++a) s += N[a] * v[a * st + c];
    return s;
  };
  struct P {
    double x[3], g;
  };
  auto at = [&](int i, int j) {
    const double L1 = double(i) / n, L2 = double(j) / n, L0 = 1.0 - L1 - L2;
    P p;
    for (int c = 0; c < 3; ++c) p.x[c] = interp(x, 3, c, L0, L1, L2);
    p.g = interp(g, 1, 0, L0, L1, L2);
    return p;
  };
  auto triArea = [](const double *a, const double *b, const double *c) {
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    return 0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  };
  // Negative part of a linear triangle: the polygon of its vertices with g < 0 and the zero
  // crossings on its edges, fanned from its first point.
  auto clipped = [&](const P &a, const P &b, const P &c) {
    const P *t[3] = {&a, &b, &c};
    double poly[4][3];
    int np = 0;
    for (int k = 0; k < 3; ++k) {
      const P &p = *t[k], &q = *t[(k + 1) % 3];
      if (p.g < 0.0) {
        for (int d = 0; d < 3; ++d) poly[np][d] = p.x[d];
        ++np;
      }
      if ((p.g < 0.0) != (q.g < 0.0)) {
        const double s = p.g / (p.g - q.g);
        for (int d = 0; d < 3; ++d) poly[np][d] = p.x[d] + s * (q.x[d] - p.x[d]);
        ++np;
      }
    }
    double area = 0.0;
    for (int k = 1; k + 1 < np; ++k) area += triArea(poly[0], poly[k], poly[k + 1]);
    return area;
  };
  double area = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      area += clipped(at(i, j), at(i + 1, j), at(i, j + 1));
      if (i + j + 1 < n) area += clipped(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return area;
}

}  // namespace compax
