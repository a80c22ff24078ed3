// One slave Gauss point against one master triangle face in 3D: closest-point projection, gap,
// normal law, Coulomb friction with a tangential traction vector, and the exact consistent tangent
// by forward automatic differentiation (the 3D counterpart of ContactPair.hh).
//
// The slave point x_s = Σ N_a x_a (fixed shape values of its face); the master point
// x_m(ξ) = Σ N_b(ξ) x_b on an isoparametric triangle (P1 or P2), ξ = (ξ1, ξ2) the closest point:
// c_i(ξ) = (x_s − x_m(ξ))·∂x_m/∂ξ_i = 0. The gap is g = (x_s − x_m)·n(ξ), n the face's own unit
// normal (∂x_m/∂ξ1 × ∂x_m/∂ξ2, outward for the right-handed faces of meshing/SphereMesher.hh).
//
// Why the face's own normal, where 2D smooths it across nodes: in 2D a slave point switching
// faces at a kink changed its force by p·w·(kink angle), and Newton stalled on it; a P2 face of a
// sphere meets its neighbours at kinks of O((h/R)²) (below 0.5° at h = R/10, measured by
// unit.solver_particle_contact_3d), so the jump is that much smaller, and a smoothed field would
// couple every master point to the whole ring of faces around each of its nodes (some 40 nodes for
// P2), making each pair's dual numbers four times longer. With the face's own normal the gap of
// the closest point is a distance, and each pair couples only its two faces' nodes.
//
// Forces: f_s = −(p n + t_T) N_s w, f_m = +(p n + t_T) N_m(ξ) w. ξ depends on the node positions:
// one Newton step of c(ξ) = 0 in dual numbers, started from the converged double-precision ξ,
// carries the exact implicit derivative (its value is unchanged), so the tangent is exact.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>

#include "contact/ContactLaw.hh"
#include "contact/PairForces.hh"

namespace compax {

// Shape functions of a triangle face [v0 v1 v2] (P1) or [v0 v1 v2 n01 n12 n20] (P2), as
// solver/fem/ReferenceElement.hh's Triangle<3>/<6>, in any scalar type.
template <int nfn>
struct TriangleShape {
  static_assert(nfn == 3 || nfn == 6, "P1 or P2 triangle faces");
  template <class T>
  static void eval(const T &s, const T &r, T *N, T (*dN)[2])
  {
    if constexpr (nfn == 3) {
      N[0] = 1.0 - s - r, N[1] = s, N[2] = r;
      dN[0][0] = T(-1.0), dN[0][1] = T(-1.0);
      dN[1][0] = T(1.0), dN[1][1] = T(0.0);
      dN[2][0] = T(0.0), dN[2][1] = T(1.0);
    } else {
      const T L0 = 1.0 - s - r;
      N[0] = L0 * (2.0 * L0 - 1.0), N[1] = s * (2.0 * s - 1.0), N[2] = r * (2.0 * r - 1.0);
      N[3] = 4.0 * L0 * s, N[4] = 4.0 * s * r, N[5] = 4.0 * r * L0;
      const T d0 = 4.0 * L0 - 1.0;
      dN[0][0] = -d0, dN[0][1] = -d0;
      dN[1][0] = 4.0 * s - 1.0, dN[1][1] = T(0.0);
      dN[2][0] = T(0.0), dN[2][1] = 4.0 * r - 1.0;
      dN[3][0] = 4.0 * (L0 - s), dN[3][1] = -4.0 * s;
      dN[4][0] = 4.0 * r, dN[4][1] = 4.0 * s;
      dN[5][0] = -4.0 * r, dN[5][1] = 4.0 * (L0 - r);
    }
  }
  // Position, the two tangents and the shape values at (s, r) of a face with nodes xf.
  template <class T, class X>
  static void map(const T &s, const T &r, const X (*xf)[3], T p[3], T t0[3], T t1[3], T *N)
  {
    T dN[nfn][2];
    eval(s, r, N, dN);
    for (int d = 0; d < 3; ++d) {
      p[d] = T(0.0), t0[d] = T(0.0), t1[d] = T(0.0);
      for (int b = 0; b < nfn; ++b) p[d] += N[b] * xf[b][d], t0[d] += dN[b][0] * xf[b][d], t1[d] += dN[b][1] * xf[b][d];
    }
  }
};

// A slave point's projection may fall this far outside a master face (in barycentric
// coordinates) and still count: at a concave edge (the soft sphere's surface wrapped round the
// hard one) a point just inside the body projects beyond both faces meeting there, into a wedge
// whose width is the penetration times the kink angle.
inline constexpr double kTriangleEdgeTolerance = 0.05;

struct TriangleProjection {
  double xi[2] = {0.0, 0.0};
  double J[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // ∂c/∂ξ at xi (for the implicit derivative)
  double gap = 0.0;                            // (x − x_m)·n (> 0 outside the master body)
  double dist = 0.0;                           // |x − x_m|
  double excess = 0.0;                         // how far outside the face xi lies (0: on it)
  bool valid = false;                          // converged, within kTriangleEdgeTolerance
  double n[3] = {0.0, 0.0, 0.0};               // unit face normal at the projection
};

// Closest point of x on the face with nodes xf: Newton on c(ξ) = 0 with its Jacobian from
// two-variable dual numbers (exact in one step on a flat P1 face), iterates kept in a box round
// the face (a root far outside belongs to another face).
template <int nfn>
TriangleProjection ProjectOnTriangle(const double *x, const double (*xf)[3])
{
  using S = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  TriangleProjection pr;
  double s[2] = {1.0 / 3.0, 1.0 / 3.0}, c[2], J[2][2];
  bool converged = false;
  auto evaluate = [&](const double *at) {
    const S a(at[0], Eigen::Vector2d::Unit(0)), b(at[1], Eigen::Vector2d::Unit(1));
    S p[3], t0[3], t1[3], N[nfn];
    TriangleShape<nfn>::map(a, b, xf, p, t0, t1, N);
    S ci[2] = {S(0.0), S(0.0)};
    for (int d = 0; d < 3; ++d) ci[0] += (x[d] - p[d]) * t0[d], ci[1] += (x[d] - p[d]) * t1[d];
    for (int i = 0; i < 2; ++i) c[i] = ci[i].value(), J[i][0] = ci[i].derivatives()(0), J[i][1] = ci[i].derivatives()(1);
  };
  for (int it = 0; it < 30 && !converged; ++it) {
    evaluate(s);
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (det == 0.0 || !std::isfinite(det)) return pr;
    const double d0 = -(J[1][1] * c[0] - J[0][1] * c[1]) / det, d1 = -(J[0][0] * c[1] - J[1][0] * c[0]) / det;
    s[0] = std::clamp(s[0] + d0, -1.0, 2.0), s[1] = std::clamp(s[1] + d1, -1.0, 2.0);
    converged = std::max(std::abs(d0), std::abs(d1)) < 1e-13;
  }
  if (!converged) return pr;
  evaluate(s);
  pr.excess = std::max({0.0, -s[0], -s[1], s[0] + s[1] - 1.0});
  if (pr.excess > kTriangleEdgeTolerance) return pr;
  double p[3], t0[3], t1[3], N[nfn];
  TriangleShape<nfn>::map(s[0], s[1], xf, p, t0, t1, N);
  const double m[3] = {t0[1] * t1[2] - t0[2] * t1[1], t0[2] * t1[0] - t0[0] * t1[2], t0[0] * t1[1] - t0[1] * t1[0]};
  const double lm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  if (!(lm > 0.0)) return pr;
  pr.valid = true;
  for (int i = 0; i < 2; ++i) pr.xi[i] = s[i], pr.J[i][0] = J[i][0], pr.J[i][1] = J[i][1];
  double dd = 0.0;
  for (int d = 0; d < 3; ++d) {
    pr.n[d] = m[d] / lm;
    pr.gap += (x[d] - p[d]) * pr.n[d];
    dd += (x[d] - p[d]) * (x[d] - p[d]);
  }
  pr.dist = std::sqrt(dd);
  return pr;
}

template <int nfn>
struct TrianglePairResult {
  static constexpr int nodes = 2 * nfn;  // slave face's nodes, then the master face's
  static constexpr int n = 3 * nodes;
  Eigen::Matrix<double, n, 1> f;  // residual contribution (+ on R)
  Eigen::Matrix<double, n, n> K;  // ∂f/∂x
  double p = 0.0, pen = 0.0, energy = 0.0, dissipation = 0.0;
  double tT[3] = {0.0, 0.0, 0.0};  // tangential traction on the slave (global components)
  bool admissible = true, slipping = false;
  double dampingDissipation = 0.0, dampingPotential = 0.0;  // as PairResult (ContactPair.hh)
  bool clamped = false;
};

// As PairParams (ContactPair.hh), with the committed tangential traction a vector.
struct TrianglePairParams {
  const ContactLaw *law = nullptr;
  double w = 0.0;       // quadrature weight × reference area element (× ½ for two half-passes)
  double mu = 0.0;      // friction coefficient (0: no friction terms at all)
  double epsT = 0.0;    // tangential penalty (MPa/mm)
  double tOld[3] = {0.0, 0.0, 0.0};  // committed tangential traction on the slave
  double damp = 0.0;    // damping stiffness a = c/Δt (0: no damping terms)
  double epsReg = 0.0;  // tangential regularisation stiffness (MPa/mm; 0: no such term)
  double penOld = 0.0;  // committed penetration of the point (0 if it was not in contact)
  double penOffset = 0.0;  // overlap the point started its contact with (0 in 3D today)
};

// xs, xm: current slave and master face nodes; xsn, xmn: committed ones (read with friction or
// regularisation); Ns: slave shape values at the point; pr: the double-precision projection.
template <int nfn>
void EvaluateTrianglePair(const double *const *xs, const double *const *xm, const double *const *xsn,
                          const double *const *xmn, const double *Ns, const TriangleProjection &pr,
                          const TrianglePairParams &prm, bool wantK, TrianglePairResult<nfn> &out)
{
  constexpr int n = TrianglePairResult<nfn>::n;
  out.p = out.pen = out.energy = out.dissipation = 0.0;
  out.tT[0] = out.tT[1] = out.tT[2] = 0.0;
  out.admissible = true, out.slipping = false, out.clamped = false;
  out.dampingDissipation = out.dampingPotential = 0.0;
  using Der = Eigen::Matrix<double, n, 1>;
  using T = Eigen::AutoDiffScalar<Der>;
  T Xs[nfn][3], Xm[nfn][3], x[3];
  SeedPairNodes<3, nfn>(xs, xm, Ns, Xs, Xm, x);
  // One Newton step of c(ξ) = 0 from the converged ξ: ξ − J⁻¹ c, with J the double Jacobian.
  T s(pr.xi[0]), r(pr.xi[1]), p[3], t0[3], t1[3], N[nfn];
  TriangleShape<nfn>::map(s, r, Xm, p, t0, t1, N);
  T c0(0.0), c1(0.0);
  for (int d = 0; d < 3; ++d) c0 += (x[d] - p[d]) * t0[d], c1 += (x[d] - p[d]) * t1[d];
  const double det = pr.J[0][0] * pr.J[1][1] - pr.J[0][1] * pr.J[1][0];
  s = s - (pr.J[1][1] * c0 - pr.J[0][1] * c1) / det;
  r = r - (pr.J[0][0] * c1 - pr.J[1][0] * c0) / det;
  TriangleShape<nfn>::map(s, r, Xm, p, t0, t1, N);
  T m[3] = {t0[1] * t1[2] - t0[2] * t1[1], t0[2] * t1[0] - t0[0] * t1[2], t0[0] * t1[1] - t0[1] * t1[0]};
  const T lm = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  T nrm[3], g(0.0);
  for (int d = 0; d < 3; ++d) nrm[d] = m[d] / lm, g += (x[d] - p[d]) * nrm[d];
  double pv;
  T pT;
  if (!NormalTraction(T(-g), prm, pv, pT, out)) return;
  T F[3];
  for (int d = 0; d < 3; ++d) F[d] = pT * nrm[d];  // traction on the slave
  // Slip since the last accepted step: the slave point's motion relative to the master material
  // point under it, in the tangent plane.
  auto slipOf = [&](T slip[3]) {
    T rel[3], rn(0.0);
    for (int d = 0; d < 3; ++d) {
      rel[d] = x[d] - p[d];
      for (int a = 0; a < nfn; ++a) rel[d] -= Ns[a] * xsn[a][d] - N[a] * xmn[a][d];
      rn += rel[d] * nrm[d];
    }
    for (int d = 0; d < 3; ++d) slip[d] = rel[d] - rn * nrm[d];
  };
  if (prm.epsReg > 0.0 || prm.mu > 0.0) {
    T slip[3];
    slipOf(slip);
    for (int d = 0; d < 3 && prm.epsReg > 0.0; ++d) F[d] -= prm.epsReg * slip[d];
    if (prm.mu > 0.0) {
      // The committed traction, carried into the current tangent plane, then the return map of
      // contact/Friction.hh on the vector.
      T tn(0.0), tr[3];
      for (int d = 0; d < 3; ++d) tn += prm.tOld[d] * nrm[d];
      double ntr2 = 0.0;
      for (int d = 0; d < 3; ++d) tr[d] = prm.tOld[d] - tn * nrm[d] - prm.epsT * slip[d], ntr2 += tr[d].value() * tr[d].value();
      const double ntr = std::sqrt(ntr2), limit = prm.mu * pv;
      if (ntr > limit) {
        const T ltr = sqrt(tr[0] * tr[0] + tr[1] * tr[1] + tr[2] * tr[2]);
        for (int d = 0; d < 3; ++d) tr[d] = prm.mu * pT * tr[d] / ltr;
        out.slipping = true;
        out.dissipation = prm.w * limit * (ntr - limit) / prm.epsT;
      }
      for (int d = 0; d < 3; ++d) out.tT[d] = tr[d].value(), F[d] += tr[d];
    }
  }
  // Residual R = f_int − f_contact: the slave receives +F, the master −F at the closest point.
  SetPairForces<3, nfn>(Ns, N, prm.w, F, wantK, out);
}

}  // namespace compax
