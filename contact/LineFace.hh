// Line faces (2D, P1 or P2) for the passes of ParticleContact: the geometry of ContactPair.hh
// behind the face interface the passes use. TriangleFace.hh is the 3D counterpart:
//   dim, nfn, nt               dimension, nodes per face, tangential traction components
//   kFragments                 whether findMaster applies the rules between fragments of a broken
//                              particle (brittle particles exist in 2D only)
//   Projection, Params, Result the pair's projection, parameters and result (ContactPair.hh)
//   slavePoint                 a slave Gauss point and its outward normal
//   project, facing, nearer    a master face candidate: projection, orientation, the better of two
//   gapChange                  the linearised gap change along a step (ParticleContact::stepLimit)
//   relativeMotion             a point's motion relative to its master over the step (startOverlap)
//   faceNormal, negativeMeasure the contact length of a face from its nodal gaps (contactWidth)
//   stencil, evaluate          one slave point against its master face: nodes and forces
// Every expression is the one of the former 2D pass, in its order (bitwise-identical results).
#pragma once

#include <petscsys.h>

#include <cmath>
#include <cstddef>

#include "contact/ContactGeometry.hh"
#include "contact/ContactPair.hh"
#include "contact/SurfaceMesh.hh"

namespace compax {

template <int nodesPerFace>
struct LineFace {
  static constexpr int dim = 2, nfn = nodesPerFace, nt = 1;
  static constexpr bool kFragments = true;
  using Projection = ::compax::Projection;
  using Params = PairParams;
  using Result = PairResult<nfn>;
  static_assert(nfn == 2 || nfn == 3, "P1 or P2 line faces");

  // Slave point xq and unnormalised outward normal ns (right of the counter-clockwise tangent) at
  // Gauss point q of the face with nodes xs.
  static void slavePoint(const SurfaceMesh &s, int q, const double *const *xs, double xq[2], double ns[2])
  {
    const double *N = &s.N[(size_t)q * nfn], *dN = &s.dN[(size_t)q * nfn];
    double tq[2] = {0.0, 0.0};
    xq[0] = xq[1] = 0.0;
    for (int a = 0; a < nfn; ++a)
      for (int d = 0; d < 2; ++d) xq[d] += N[a] * xs[a][d], tq[d] += dN[a] * xs[a][d];
    ns[0] = tq[1], ns[1] = -tq[0];
  }

  // Master face g with its smoothed normal field (ContactPair.hh) at coordinates x.
  static void masterFace(const SurfaceMesh &s, int g, const double *x, MasterFace<double, nfn> &mf)
  {
    double xf[nfn][2], xp[nfn][2], xq[nfn][2];
    const int fp = s.facePrev[g], fq = s.faceNext[g];
    for (int b = 0; b < nfn; ++b)
      for (int d = 0; d < 2; ++d) {
        xf[b][d] = x[(size_t)s.faceNodes[(size_t)g * nfn + b] * 2 + d];
        if (fp >= 0) xp[b][d] = x[(size_t)s.faceNodes[(size_t)fp * nfn + b] * 2 + d];
        if (fq >= 0) xq[b][d] = x[(size_t)s.faceNodes[(size_t)fq * nfn + b] * 2 + d];
      }
    const bool mp = fp < 0 && mirrorFace(s, g, 0, xf, xp), mq = fq < 0 && mirrorFace(s, g, 1, xf, xq);
    BuildMasterFace<double, nfn>(xf, fp >= 0 || mp ? xp : nullptr, fq >= 0 || mq ? xq : nullptr, mf);
  }

  // At an open end on a symmetry plane (SurfaceMesh::mirrorEnd), the neighbour there is the face's
  // own mirror image, oriented as a neighbour is (the body on its left): [R x1, R x0, R x2], which
  // ends at x0 = R x0 (end 0) or starts at x1 = R x1 (end 1). False at any other open end.
  static bool mirrorFace(const SurfaceMesh &s, int g, int end, const double (*xf)[2], double (*xo)[2])
  {
    const int axis = s.mirrorAxis(g, end);
    if (axis < 0) return false;
    static const int from[3] = {1, 0, 2};
    for (int b = 0; b < nfn; ++b)
      for (int d = 0; d < 2; ++d)
        xo[b][d] = d == axis ? 2.0 * s.mirrorOffset[axis] - xf[from[b]][d] : xf[from[b]][d];
    return true;
  }

  // Projection of the point xq on master face g at coordinates x.
  static Projection project(const SurfaceMesh &s, int g, const double *x, const double *xq)
  {
    MasterFace<double, nfn> mf;
    masterFace(s, g, x, mf);
    return ProjectOnFace<nfn>(xq, mf);
  }
  // Sign of the master normal n against the slave normal ns (>= 0: the faces do not oppose).
  static double facing(const double *n, const double *ns) { return n[0] * ns[0] + n[1] * ns[1]; }
  // The nearer projection (at a shared node both faces give the same point and normal).
  static bool nearer(const Projection &p, const Projection &best) { return p.dist < best.dist; }

  // n·(Δx_s − Δx_m(ξ)) at projection p on the master face with nodes fm; dq: Δx_s, du: all Δx.
  static double gapChange(const int *fm, const Projection &p, const double *dq, const double *du)
  {
    double Nm[nfn], dNm[nfn], d2Nm[nfn];
    LineShape<nfn>::eval(p.xi, Nm, dNm, d2Nm);
    double dm[2] = {0.0, 0.0};
    for (int b = 0; b < nfn; ++b)
      for (int d = 0; d < 2; ++d) dm[d] += Nm[b] * du[(size_t)fm[b] * 2 + d];
    return p.n[0] * (dq[0] - dm[0]) + p.n[1] * (dq[1] - dm[1]);
  }

  // |Δx_s − Δx_m(ξ)|: how far the point xq (committed xqn) moved relative to the point of master
  // face g at its projection p, between the coordinates xn and x.
  static double relativeMotion(const SurfaceMesh &s, int g, const Projection &p, const double *x, const double *xn,
                               const double *xq, const double *xqn)
  {
    double Nm[nfn], dNm[nfn], d2Nm[nfn];
    LineShape<nfn>::eval(p.xi, Nm, dNm, d2Nm);
    double r[2] = {xq[0] - xqn[0], xq[1] - xqn[1]};
    for (int b = 0; b < nfn; ++b) {
      const size_t n = (size_t)s.faceNodes[(size_t)g * nfn + b] * 2;
      for (int d = 0; d < 2; ++d) r[d] -= Nm[b] * (x[n + d] - xn[n + d]);
    }
    return std::hypot(r[0], r[1]);
  }

  // Unnormalised outward normal of the chord of the face with nodes fs.
  static void faceNormal(const double *x, const int *fs, double ns[2])
  {
    const double *x0 = &x[(size_t)fs[0] * 2], *x1 = &x[(size_t)fs[1] * 2];
    ns[0] = x1[1] - x0[1], ns[1] = -(x1[0] - x0[0]);
  }
  // Length of the part of the face with nodes fs where the nodal gaps g interpolate negative,
  // measured along its chord (ContactGeometry.hh NegativeSpan).
  static double negativeMeasure(const double *x, const int *fs, const double *g)
  {
    const double *x0 = &x[(size_t)fs[0] * 2], *x1 = &x[(size_t)fs[1] * 2];
    const double tx = x1[0] - x0[0], ty = x1[1] - x0[1], lt = std::hypot(tx, ty);
    double c[nfn];
    for (int a = 0; a < nfn; ++a) {
      const double *xa = &x[(size_t)fs[a] * 2];
      c[a] = ((xa[0] - x0[0]) * tx + (xa[1] - x0[1]) * ty) / lt;
    }
    return NegativeSpan(nfn, g, c);
  }

  // The pair's nodes (PairResult's stencil): slave face fs, master face g, then the nodes of g's
  // neighbours that shape its smoothed normal (-1 at an open end: ignored by PETSc).
  static void stencil(const SurfaceMesh &s, const int *fs, int g, PetscInt *idx)
  {
    const int *fm = &s.faceNodes[(size_t)g * nfn];
    for (int a = 0; a < nfn; ++a) idx[a] = fs[a], idx[nfn + a] = fm[a];
    const int fp = s.facePrev[g], fq = s.faceNext[g];
    for (int k = 0; k < nfn - 1; ++k) {
      idx[2 * nfn + k] = fp >= 0 ? s.faceNodes[(size_t)fp * nfn + (k == 0 ? 0 : 2)] : -1;
      idx[3 * nfn - 1 + k] = fq >= 0 ? s.faceNodes[(size_t)fq * nfn + k + 1] : -1;
    }
  }
  // One slave point (shape values N, nodes xs, committed xsn) against master face g (xm, xmn,
  // projection bp), the neighbour nodes taken from the stencil idx, or at an open end on a symmetry
  // plane from g's mirror image (mirrorFace).
  static void evaluate(const SurfaceMesh &s, int g, const double *x, const PetscInt *idx, const double *const *xs,
                       const double *const *xm, const double *const *xsn, const double *const *xmn, const double *N,
                       const Projection &bp, const Params &prm, bool wantK, Result &pr)
  {
    constexpr int ne = nfn - 1;
    const double *xe[2 * ne];
    for (int k = 0; k < 2 * ne; ++k) xe[k] = idx[2 * nfn + k] >= 0 ? &x[(size_t)idx[2 * nfn + k] * 2] : nullptr;
    double xf[nfn][2], image[2][nfn][2];
    int axis[2] = {-1, -1};
    for (int end = 0; end < 2; ++end) {
      if (xe[end * ne] || s.mirrorAxis(g, end) < 0) continue;
      for (int b = 0; b < nfn; ++b) xf[b][0] = xm[b][0], xf[b][1] = xm[b][1];
      mirrorFace(s, g, end, xf, image[end]);
      axis[end] = s.mirrorAxis(g, end);
      // The previous face's nodes but its second (its first and P2 middle), the next face's but its first.
      for (int k = 0; k < ne; ++k) xe[end * ne + k] = image[end][end == 0 ? (k == 0 ? 0 : 2) : k + 1];
    }
    EvaluatePair<nfn>(xs, xm, xe, xsn, xmn, N, bp, prm, wantK, pr);
    if (wantK) foldMirrorColumns(axis, pr);
  }

  // The mirror image's nodes are master nodes reflected: their columns of K (how the smoothed
  // normal moves with them) are added to those of the master nodes they are images of, with the
  // sign of the reflection on the plane's normal component (the chain rule of x' = R x).
  static void foldMirrorColumns(const int axis[2], Result &pr)
  {
    constexpr int ne = nfn - 1;
    // Image node k of each end is the reflection of master node ownerOf[end][k].
    static const int ownerOf[2][2] = {{1, 2}, {0, 2}};
    for (int end = 0; end < 2; ++end) {
      if (axis[end] < 0) continue;
      for (int k = 0; k < ne; ++k) {
        const int slot = 2 * nfn + end * ne + k, own = nfn + ownerOf[end][k];
        for (int d = 0; d < 2; ++d) {
          const double sign = d == axis[end] ? -1.0 : 1.0;
          pr.K.col(2 * own + d) += sign * pr.K.col(2 * slot + d);
          pr.K.col(2 * slot + d).setZero();
        }
      }
    }
  }
  // The committed tangential traction of the parameters, and the trial one of a result (nt each).
  static double *committedTraction(Params &prm) { return &prm.tOld; }
  static const double *traction(const Result &pr) { return &pr.tT; }
};

}  // namespace compax
