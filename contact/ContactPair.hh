// One slave Gauss point against one master face: closest-point projection, gap, normal law,
// Coulomb friction, and the exact consistent tangent by forward automatic differentiation.
//
// The slave point x_s = Σ N_a x_a (fixed shape values of its face), the master point
// x_m(ξ) = Σ N_b(ξ) x_b on an isoparametric line face. The gap is g = (x_s − x_m(ξ))·n_m(ξ), n_m the
// master's outward normal at the closest point, or the signed distance to the face's end node when
// the projection falls beyond it (contact across segment ends). Forces follow from the contact
// energy: f_s = −(p n + t_T τ) N_s w, f_m = +(p n + t_T τ) N_m(ξ) w. ξ depends on the node
// positions through the closest-point condition; one Newton step of that condition in dual numbers,
// started from the converged double-precision ξ, carries the exact implicit derivative, so the
// tangent is exact (and unsymmetric with friction). Normal damping (PairParams::damp > 0) adds
// a·(x − x_n) to the law's pressure in the same dual numbers, so its tangent a·∂x/∂u comes out of
// the same differentiation; friction's limit is μ times the damped total.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>

#include <cmath>

#include "contact/ContactLaw.hh"

namespace compax {

template <int nfn>
struct LineShape {
  template <class T>
  static void eval(const T &s, T *N, T *dN, T *d2N)
  {
    if (nfn == 2) {
      N[0] = 0.5 * (1.0 - s), N[1] = 0.5 * (1.0 + s);
      dN[0] = T(-0.5), dN[1] = T(0.5);
      d2N[0] = T(0.0), d2N[1] = T(0.0);
    } else {
      N[0] = 0.5 * s * (s - 1.0), N[1] = 0.5 * s * (s + 1.0), N[2] = 1.0 - s * s;
      dN[0] = s - 0.5, dN[1] = s + 0.5, dN[2] = -2.0 * s;
      d2N[0] = T(1.0), d2N[1] = T(1.0), d2N[2] = T(-2.0);
    }
  }
};

struct Projection {
  double xi = 0.0;   // face parameter of the closest point, clamped to [-1, 1]
  double gap = 0.0;  // signed distance (> 0 outside the master body)
  double dist = 0.0; // |x_s − x_m|
  bool endpoint = false;
  bool valid = true;         // false: an end-node projection that cannot be trusted
  double n[2] = {0.0, 0.0};  // unit normal used for the gap
};

// Closest point of x on the master face (2D). Newton from the face middle, clamped; the result is
// the end node if the unconstrained minimiser lies beyond it.
template <int nfn>
Projection ProjectOnFace(const double *x, const double *const *xm)
{
  Projection pr;
  double N[nfn], dN[nfn], d2N[nfn];
  auto at = [&](double s, double *p, double *t, double *c) {
    LineShape<nfn>::eval(s, N, dN, d2N);
    for (int d = 0; d < 2; ++d) {
      p[d] = t[d] = c[d] = 0.0;
      for (int b = 0; b < nfn; ++b) p[d] += N[b] * xm[b][d], t[d] += dN[b] * xm[b][d], c[d] += d2N[b] * xm[b][d];
    }
  };
  double s = 0.0, p[2], t[2], c[2];
  for (int it = 0; it < 30; ++it) {
    at(s, p, t, c);
    const double dx = x[0] - p[0], dy = x[1] - p[1];
    const double r = dx * t[0] + dy * t[1];
    double dr = -(t[0] * t[0] + t[1] * t[1]) + dx * c[0] + dy * c[1];
    if (dr >= 0.0) dr = -(t[0] * t[0] + t[1] * t[1]);  // keep the step a descent on the distance
    const double ds = -r / dr;
    s = std::clamp(s + ds, -1.0, 1.0);
    if (std::abs(ds) < 1e-15) break;
  }
  at(s, p, t, c);
  pr.xi = s;
  const double dx = x[0] - p[0], dy = x[1] - p[1];
  pr.dist = std::sqrt(dx * dx + dy * dy);
  const double lt = std::sqrt(t[0] * t[0] + t[1] * t[1]);
  const double nx = t[1] / lt, ny = -t[0] / lt;  // outward: right of the (counter-clockwise) tangent
  const double along = std::abs(dx * t[0] + dy * t[1]) / (lt * std::max(pr.dist, 1e-300));
  pr.endpoint = (s <= -1.0 || s >= 1.0) && pr.dist > 0.0 && along > 1e-9;
  if (pr.endpoint) {
    // Beyond the face's end the closest point is the end node. Whether the point is inside the
    // master body there is only decided when it lies well within the face's normal cone: a point
    // along the surface beyond a convex end is merely below the face's tangent line by the
    // curvature, not inside (the neighbouring face sees it properly).
    const double dn = dx * nx + dy * ny;
    const double sg = dn >= 0.0 ? 1.0 : -1.0;
    pr.n[0] = sg * dx / pr.dist, pr.n[1] = sg * dy / pr.dist;
    pr.gap = sg * pr.dist;
    pr.valid = dn >= 0.0 || -dn >= 0.5 * pr.dist;
  } else {
    pr.n[0] = nx, pr.n[1] = ny;
    pr.gap = dx * nx + dy * ny;
  }
  return pr;
}

template <int nfn>
struct PairResult {
  static constexpr int n = 4 * nfn;  // slave then master node coordinates
  Eigen::Matrix<double, n, 1> f;     // residual contribution (+ on R)
  Eigen::Matrix<double, n, n> K;     // ∂f/∂x
  double p = 0.0, pen = 0.0, tT = 0.0, energy = 0.0, dissipation = 0.0;
  bool admissible = true, slipping = false;
  // Damping (only with PairParams::damp > 0): work of the damping traction over the increment,
  // w·p_d·(x − x_n); the incremental potential beyond w·φ; whether the clamp p >= 0 acted.
  double dampingDissipation = 0.0, dampingPotential = 0.0;
  bool clamped = false;
};

struct PairParams {
  const ContactLaw *law = nullptr;
  double w = 0.0;     // quadrature weight × reference length element (× ½ for two half-passes)
  double mu = 0.0;    // friction coefficient (0: no friction terms at all)
  double epsT = 0.0;  // tangential penalty (MPa/mm)
  double tOld = 0.0;  // committed tangential traction on the slave (along τ)
  double damp = 0.0;    // damping stiffness a = c/Δt (0: no damping terms at all)
  double penOld = 0.0;  // committed penetration of the point (0 if it was not in contact)
};

// xs, xm: current node coordinates of slave and master faces; xsn, xmn: committed ones (read only
// with friction); Ns: slave shape values at the point. pr: the double-precision projection.
template <int nfn>
void EvaluatePair(const double *const *xs, const double *const *xm, const double *const *xsn,
                  const double *const *xmn, const double *Ns, const Projection &pr,
                  const PairParams &prm, bool wantK, PairResult<nfn> &out)
{
  constexpr int n = 4 * nfn;
  using Der = Eigen::Matrix<double, n, 1>;
  using T = Eigen::AutoDiffScalar<Der>;
  T Xs[nfn][2], Xm[nfn][2];
  for (int a = 0; a < nfn; ++a)
    for (int d = 0; d < 2; ++d) {
      Xs[a][d] = T(xs[a][d], Der::Unit(2 * a + d));
      Xm[a][d] = T(xm[a][d], Der::Unit(2 * nfn + 2 * a + d));
    }
  T x[2] = {T(0.0), T(0.0)};
  for (int a = 0; a < nfn; ++a)
    for (int d = 0; d < 2; ++d) x[d] += Ns[a] * Xs[a][d];
  T N[nfn], dN[nfn], d2N[nfn];
  T s(pr.xi);
  if (!pr.endpoint) {
    // One Newton step of r(ξ) = (x_s − x_m(ξ))·x_m'(ξ) = 0 from the converged value: its value is
    // unchanged, its derivative is the implicit one.
    LineShape<nfn>::eval(s, N, dN, d2N);
    T p[2] = {T(0.0), T(0.0)}, t[2] = {T(0.0), T(0.0)}, c[2] = {T(0.0), T(0.0)};
    for (int b = 0; b < nfn; ++b)
      for (int d = 0; d < 2; ++d) p[d] += N[b] * Xm[b][d], t[d] += dN[b] * Xm[b][d], c[d] += d2N[b] * Xm[b][d];
    const T r = (x[0] - p[0]) * t[0] + (x[1] - p[1]) * t[1];
    const T dr = -(t[0] * t[0] + t[1] * t[1]) + (x[0] - p[0]) * c[0] + (x[1] - p[1]) * c[1];
    s = s - r / dr;
  }
  LineShape<nfn>::eval(s, N, dN, d2N);
  T p[2] = {T(0.0), T(0.0)}, t[2] = {T(0.0), T(0.0)};
  for (int b = 0; b < nfn; ++b)
    for (int d = 0; d < 2; ++d) p[d] += N[b] * Xm[b][d], t[d] += dN[b] * Xm[b][d];
  T nrm[2], g;
  const T dx = x[0] - p[0], dy = x[1] - p[1];
  if (pr.endpoint) {
    const T dist = sqrt(dx * dx + dy * dy);
    const double sg = pr.gap >= 0.0 ? 1.0 : -1.0;
    nrm[0] = sg * dx / dist, nrm[1] = sg * dy / dist;
    g = sg * dist;
  } else {
    const T lt = sqrt(t[0] * t[0] + t[1] * t[1]);
    nrm[0] = t[1] / lt, nrm[1] = -t[0] / lt;
    g = dx * nrm[0] + dy * nrm[1];
  }
  const T pen = -g;
  const ContactLaw &law = *prm.law;
  out.pen = pen.value();
  double pv, dpv;
  if (!law.pressure(out.pen, pv, dpv)) {
    out.admissible = false;
    return;
  }
  T pT;
  if (law.type == ContactLawType::Halo) pT = law.k * pen / (law.t - pen);
  else pT = (law.k / law.t) * pen;
  out.p = pv;
  out.energy = prm.w * law.energy(out.pen);
  if (prm.damp > 0.0) {
    // out.p stays the law's pressure (output); pv and pT become the damped total.
    const double dx = out.pen - prm.penOld, pl = pv;
    double dpd = dpv;
    out.clamped = AddDamping(prm.damp, dx, pv, dpd);
    pT = out.clamped ? T(0.0) : T(pT + prm.damp * (pen - prm.penOld));
    out.dampingDissipation = prm.w * (pv - pl) * dx;
    out.dampingPotential = prm.w * (law.dampedEnergy(out.pen, prm.penOld, prm.damp) - law.energy(out.pen));
  }
  T F[2] = {pT * nrm[0], pT * nrm[1]};  // traction on the slave
  if (prm.mu > 0.0) {
    // Tangent τ with n its right normal; slip = τ·(Δx_s − Δx_m(ξ)), the slave point's motion
    // relative to the master material point under it since the last accepted step.
    const T tau[2] = {-nrm[1], nrm[0]};
    T slip(0.0);
    for (int d = 0; d < 2; ++d) {
      T rel = x[d] - p[d];
      for (int a = 0; a < nfn; ++a) rel -= Ns[a] * xsn[a][d] - N[a] * xmn[a][d];
      slip += tau[d] * rel;
    }
    const T tr = prm.tOld - prm.epsT * slip;
    const double limit = prm.mu * pv;
    T tT = tr;
    if (std::abs(tr.value()) > limit) {
      const double sg = tr.value() > 0.0 ? 1.0 : -1.0;
      tT = sg * prm.mu * pT;
      out.slipping = true;
      out.dissipation = prm.w * limit * (std::abs(tr.value()) - limit) / prm.epsT;
    }
    out.tT = tT.value();
    F[0] += tT * tau[0], F[1] += tT * tau[1];
  }
  // Residual R = f_int − f_contact: the slave receives +F, the master −F at the closest point.
  for (int a = 0; a < nfn; ++a)
    for (int d = 0; d < 2; ++d) {
      const T fs = -(Ns[a] * prm.w) * F[d];
      const T fm = (N[a] * prm.w) * F[d];
      out.f(2 * a + d) = fs.value();
      out.f(2 * nfn + 2 * a + d) = fm.value();
      if (wantK) {
        out.K.row(2 * a + d) = fs.derivatives().transpose();
        out.K.row(2 * nfn + 2 * a + d) = fm.derivatives().transpose();
      }
    }
}

}  // namespace compax
