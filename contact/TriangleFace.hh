// Triangle faces (3D, P1 or P2) for the passes of ParticleContact: the geometry of
// TriangleContactPair.hh behind the face interface of LineFace.hh (which lists it). What differs
// from line faces: the projection is a closest point on a triangle, the tangential traction a
// vector, the contact measure an area; 3D scenes hold no brittle particles (Discretization refuses
// them), so the rules between fragments do not apply. Every expression is the one of the former 3D
// pass, in its order (bitwise-identical results).
#pragma once

#include <petscsys.h>

#include <cstddef>

#include "contact/ContactGeometry.hh"
#include "contact/SurfaceMesh.hh"
#include "contact/TriangleContactPair.hh"

namespace compax {

template <int nodesPerFace>
struct TriangleFace {
  static constexpr int dim = 3, nfn = nodesPerFace, nt = 3;
  static constexpr bool kFragments = false;
  using Projection = TriangleProjection;
  using Params = TrianglePairParams;
  using Result = TrianglePairResult<nfn>;

  // Slave point xq and unnormalised outward normal ns at Gauss point q of the face with nodes xs.
  static void slavePoint(const SurfaceMesh &s, int q, const double *const *xs, double xq[3], double ns[3])
  {
    const double *N = &s.N[(size_t)q * nfn], *dN = &s.dN[(size_t)q * nfn * 2];
    double t0[3] = {0.0, 0.0, 0.0}, t1[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < 3; ++d) {
      xq[d] = 0.0;
      for (int a = 0; a < nfn; ++a) xq[d] += N[a] * xs[a][d], t0[d] += dN[2 * a] * xs[a][d], t1[d] += dN[2 * a + 1] * xs[a][d];
    }
    cross(t0, t1, ns);
  }

  // Closest point of xq on master face g at coordinates x.
  static Projection project(const SurfaceMesh &s, int g, const double *x, const double *xq)
  {
    double xf[nfn][3];
    for (int b = 0; b < nfn; ++b)
      for (int d = 0; d < 3; ++d) xf[b][d] = x[(size_t)s.faceNodes[(size_t)g * nfn + b] * 3 + d];
    return ProjectOnTriangle<nfn>(xq, xf);
  }
  static double facing(const double *n, const double *ns) { return n[0] * ns[0] + n[1] * ns[1] + n[2] * ns[2]; }
  // A projection on the face beats one in the tolerance band beyond an edge; among equals, the
  // nearer (at a shared edge both faces give the same point).
  static bool nearer(const Projection &p, const Projection &best)
  {
    return (p.excess < best.excess) || (p.excess == best.excess && p.dist < best.dist);
  }

  static double gapChange(const int *fm, const Projection &p, const double *dq, const double *du)
  {
    double Nm[nfn], dNm[nfn][2], dg = 0.0;
    TriangleShape<nfn>::eval(p.xi[0], p.xi[1], Nm, dNm);
    for (int d = 0; d < 3; ++d) {
      double dm = 0.0;
      for (int b = 0; b < nfn; ++b) dm += Nm[b] * du[(size_t)fm[b] * 3 + d];
      dg += p.n[d] * (dq[d] - dm);
    }
    return dg;
  }

  // Unnormalised outward normal of the plane of the face's corners.
  static void faceNormal(const double *x, const int *fs, double ns[3])
  {
    const double *x0 = &x[(size_t)fs[0] * 3], *x1 = &x[(size_t)fs[1] * 3], *x2 = &x[(size_t)fs[2] * 3];
    double u[3], v[3];
    for (int d = 0; d < 3; ++d) u[d] = x1[d] - x0[d], v[d] = x2[d] - x0[d];
    cross(u, v, ns);
  }
  // Area of the part of the face where the nodal gaps g interpolate negative, clipped as for the
  // rigid bodies (ContactGeometry.hh NegativeArea).
  static double negativeMeasure(const double *x, const int *fs, const double *g)
  {
    double xf[nfn * 3];
    for (int a = 0; a < nfn; ++a)
      for (int d = 0; d < 3; ++d) xf[3 * a + d] = x[(size_t)fs[a] * 3 + d];
    return NegativeArea(nfn, g, xf);
  }

  // The pair's nodes: slave face fs, then master face g.
  static void stencil(const SurfaceMesh &s, const int *fs, int g, PetscInt *idx)
  {
    const int *fm = &s.faceNodes[(size_t)g * nfn];
    for (int a = 0; a < nfn; ++a) idx[a] = fs[a], idx[nfn + a] = fm[a];
  }
  static void evaluate(const SurfaceMesh &, int, const double *, const PetscInt *, const double *const *xs, const double *const *xm,
                       const double *const *xsn, const double *const *xmn, const double *N, const Projection &bp,
                       const Params &prm, bool wantK, Result &pr)
  {
    EvaluateTrianglePair<nfn>(xs, xm, xsn, xmn, N, bp, prm, wantK, pr);
  }
  static double *committedTraction(Params &prm) { return prm.tOld; }
  static const double *traction(const Result &pr) { return pr.tT; }

 private:
  static void cross(const double *a, const double *b, double *c)
  {
    c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2], c[2] = a[0] * b[1] - a[1] * b[0];
  }
};

}  // namespace compax
