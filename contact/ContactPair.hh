// One slave Gauss point against one master face: projection along the master's smoothed normal
// field, gap, normal law, Coulomb friction, and the exact consistent tangent by forward automatic
// differentiation.
//
// The slave point x_s = Σ N_a x_a (fixed shape values of its face), the master point
// x_m(ξ) = Σ N_b(ξ) x_b on an isoparametric line face, projected along the smoothed normal m(ξ)
// (MasterFace below), so contact is continuous across segment ends. The gap is
// g = (x_s − x_m(ξ))·m̂(ξ). Forces: f_s = −(p m̂ + t_T τ) N_s w, f_m = +(p m̂ + t_T τ) N_m(ξ) w. ξ and
// m̂ depend on the node positions (m̂ also on the neighbouring faces' nodes); one Newton step of the
// projection condition in dual numbers, started from the converged double-precision ξ, carries
// the exact implicit derivative, so the tangent is exact. It is unsymmetric: with a smoothed
// normal the force is not the gradient of a contact energy (m̂ is not the gap's gradient where the
// surface is curved), so particle contact is solved with LU. Normal damping (PairParams::damp > 0) adds
// a·(x − x_n) to the law's pressure in the same dual numbers, so its tangent a·∂x/∂u comes out of
// the same differentiation; friction's limit is μ times the damped total.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>

#include <cmath>

#include "contact/ContactLaw.hh"
#include "contact/PairForces.hh"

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

// A master face with a smoothed normal field. The faces of a discretised boundary meet at kinks,
// and the closest-point normal jumps across each: a slave point sliding past a master node (or
// sitting next to one) switches faces with a jump of p·w·(kink angle) in its force, and Newton
// cannot converge at a state on such a switch (measured on case2_hard_soft: a point flipping
// between two faces every iteration, the residual stuck at 1.2x the tolerance, the run stopped).
// Here each end node carries the normalised mean of the unit normals of the two faces meeting
// there, and the face's normal is corrected linearly along the face to reach those nodal normals:
//   m(ξ) = n_f(ξ) + ½(1 − ξ)(n̄_0 − n_f(−1)) + ½(1 + ξ)(n̄_1 − n_f(1))
// (for straight P1 faces simply ½(1 − ξ) n̄_0 + ½(1 + ξ) n̄_1). A slave point x projects along this
// field: ξ solves (x − x_m(ξ)) × m(ξ) = 0. Neighbouring faces share the line x_m(±1) + λ n̄ through
// their common node, so the projection, the gap g = (x − x_m)·m/|m| and the normal are continuous
// from face to face; no end-node special case is needed. On flat surfaces m is the face normal,
// which keeps the contact patch test exact.
template <class U, int nfn>
struct MasterFace {
  U x[nfn][2];   // face nodes
  U e[2][2];     // the face's own unit normals at ξ = −1 and ξ = +1
  U nb[2][2];    // smoothed unit normals at its end nodes

  // Position x_m(ξ) and smoothed normal direction m(ξ) (not of unit length).
  template <class S>
  void at(const S &xi, S p[2], S m[2]) const
  {
    S N[nfn], dN[nfn], d2N[nfn];
    LineShape<nfn>::eval(xi, N, dN, d2N);
    S t[2] = {S(0.0), S(0.0)};
    p[0] = p[1] = S(0.0);
    for (int b = 0; b < nfn; ++b)
      for (int d = 0; d < 2; ++d) p[d] += N[b] * x[b][d], t[d] += dN[b] * x[b][d];
    const S l0 = 0.5 * (1.0 - xi), l1 = 0.5 * (1.0 + xi);
    if (nfn == 2) {
      for (int d = 0; d < 2; ++d) m[d] = l0 * nb[0][d] + l1 * nb[1][d];
    } else {
      const S lt = sqrt(t[0] * t[0] + t[1] * t[1]);
      const S nf[2] = {t[1] / lt, -t[0] / lt};  // outward: right of the counter-clockwise tangent
      for (int d = 0; d < 2; ++d) m[d] = nf[d] + l0 * (nb[0][d] - e[0][d]) + l1 * (nb[1][d] - e[1][d]);
    }
  }
};

// Faces meeting at less than 30° share the averaged normal at their node, so the normal field is
// continuous there; faces meeting at more than 45° are corners and keep their own normals;
// between, the neighbour's weight falls from 1 to 0 as a C¹ ramp in the cosine. The kinks of a
// discretised circle are far below 30° (P2, 8 faces per quarter: < 1°), contact flattening adds a
// few degrees. Why a ramp and not one angle: with a single threshold (30° before) the normal at a
// node, and with it the gap and the force of every point projected near it, jumped when a
// deforming surface's kink crossed the threshold; within the ramp the two faces' normals at the
// node differ by an angle that grows from 0 instead.
inline constexpr double kCosSmoothAngle = 0.8660254037844386;  // cos 30°
inline constexpr double kCosFeatureAngle = 0.7071067811865476;  // cos 45°

inline double ValueOf(double v) { return v; }
template <class D>
double ValueOf(const Eigen::AutoDiffScalar<D> &v)
{
  return v.value();
}

// Unit outward normal of a face with nodes x at its end s = ±1.
template <class U, int nfn>
void FaceEndNormal(const U (*x)[2], double s, U n[2])
{
  double N[nfn], dN[nfn], d2N[nfn];
  LineShape<nfn>::eval(s, N, dN, d2N);
  U t[2] = {U(0.0), U(0.0)};
  for (int b = 0; b < nfn; ++b)
    for (int d = 0; d < 2; ++d) t[d] += dN[b] * x[b][d];
  const U lt = sqrt(t[0] * t[0] + t[1] * t[1]);
  n[0] = t[1] / lt, n[1] = -t[0] / lt;
}

// xf: the face's nodes; xp: the previous face's (it ends at xf[0]), xq: the next face's (it starts
// at xf[1]); either may be null at an open end, where the face's own normal is used.
template <class U, int nfn>
void BuildMasterFace(const U (*xf)[2], const U (*xp)[2], const U (*xq)[2], MasterFace<U, nfn> &mf)
{
  for (int b = 0; b < nfn; ++b)
    for (int d = 0; d < 2; ++d) mf.x[b][d] = xf[b][d];
  FaceEndNormal<U, nfn>(xf, -1.0, mf.e[0]);
  FaceEndNormal<U, nfn>(xf, 1.0, mf.e[1]);
  for (int end = 0; end < 2; ++end) {
    const U (*xo)[2] = end == 0 ? xp : xq;
    U o[2] = {mf.e[end][0], mf.e[end][1]};
    // A corner (faces meeting at more than the feature angle, e.g. a block's) is a feature of the
    // shape, not a discretisation kink: each face keeps its own normal there (weight 0).
    if (xo) {
      U on[2];
      FaceEndNormal<U, nfn>(xo, end == 0 ? 1.0 : -1.0, on);
      const U c = mf.e[end][0] * on[0] + mf.e[end][1] * on[1];
      if (ValueOf(c) >= kCosSmoothAngle) {
        o[0] = on[0], o[1] = on[1];
      } else if (ValueOf(c) > kCosFeatureAngle) {
        const U r = (c - kCosFeatureAngle) / (kCosSmoothAngle - kCosFeatureAngle), w = r * r * (3.0 - 2.0 * r);
        for (int d = 0; d < 2; ++d) o[d] = w * on[d] + (1.0 - w) * mf.e[end][d];
      }
    }
    const U sx = mf.e[end][0] + o[0], sy = mf.e[end][1] + o[1];
    const U ls = sqrt(sx * sx + sy * sy);
    mf.nb[end][0] = sx / ls, mf.nb[end][1] = sy / ls;
  }
}

struct Projection {
  double xi = 0.0;    // face parameter of the projection, in [−1, 1] when valid
  double dcdxi = 0.0; // ∂/∂ξ of the projection condition at xi (for the implicit derivative)
  double gap = 0.0;   // signed distance along the smoothed normal (> 0 outside the master body)
  double dist = 0.0;  // |x_s − x_m|
  bool valid = false; // the projection lies on this face
  double n[2] = {0.0, 0.0};  // unit smoothed normal at the projection
};

// Projection of x onto the master face along its smoothed normal field: Newton on
// c(ξ) = (x − x_m(ξ)) × m(ξ), with c' from a one-variable dual number. Iterates are kept in
// [−2, 2]: a root beyond ±1 belongs to a neighbouring face.
template <int nfn>
Projection ProjectOnFace(const double *x, const MasterFace<double, nfn> &mf)
{
  using S = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  Projection pr;
  double s = 0.0, c = 0.0, dc = 0.0;
  bool converged = false;
  S p[2], m[2];
  for (int it = 0; it < 30 && !converged; ++it) {
    const S xi(s, Eigen::Matrix<double, 1, 1>::Ones());
    mf.at(xi, p, m);
    const S cc = (x[0] - p[0]) * m[1] - (x[1] - p[1]) * m[0];
    c = cc.value(), dc = cc.derivatives()(0);
    if (dc == 0.0 || !std::isfinite(dc)) return pr;
    const double ds = -c / dc;
    s = std::clamp(s + ds, -2.0, 2.0);
    converged = std::abs(ds) < 1e-13;
  }
  if (!converged || std::abs(s) > 1.0 + 1e-12) return pr;
  const S xi(s, Eigen::Matrix<double, 1, 1>::Ones());
  mf.at(xi, p, m);
  const S cc = (x[0] - p[0]) * m[1] - (x[1] - p[1]) * m[0];
  pr.dcdxi = cc.derivatives()(0);
  const double lm = std::hypot(m[0].value(), m[1].value());
  const double dx = x[0] - p[0].value(), dy = x[1] - p[1].value();
  pr.xi = s;
  pr.valid = true;
  pr.n[0] = m[0].value() / lm, pr.n[1] = m[1].value() / lm;
  pr.gap = dx * pr.n[0] + dy * pr.n[1];
  pr.dist = std::hypot(dx, dy);
  return pr;
}

template <int nfn>
struct PairResult {
  // Stencil: slave nodes, master nodes, then the master's neighbour nodes that shape its smoothed
  // normal (nfn − 1 of the previous face, nfn − 1 of the next). Those carry no force: their rows
  // of f and K are zero, only their columns of K are not.
  static constexpr int nodes = 4 * nfn - 2;
  static constexpr int n = 2 * nodes;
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
  double epsReg = 0.0;  // tangential regularisation stiffness (MPa/mm; 0: no such term)
  double penOld = 0.0;  // committed penetration of the point (0 if it was not in contact)
  double penOffset = 0.0;  // overlap the point started its contact with (ParticleContact::startOverlap)
};

// xs, xm: current node coordinates of slave and master faces; xe: the master's neighbour nodes
// (previous face's nodes but its last, next face's but its first; null at an open end); xsn, xmn:
// committed slave and master coordinates (read only with friction); Ns: slave shape values at
// the point. pr: the double-precision projection (valid).
template <int nfn>
void EvaluatePair(const double *const *xs, const double *const *xm, const double *const *xe,
                  const double *const *xsn, const double *const *xmn, const double *Ns,
                  const Projection &pr, const PairParams &prm, bool wantK, PairResult<nfn> &out)
{
  constexpr int n = PairResult<nfn>::n, ne = nfn - 1;
  // Callers reuse one result over all pairs: every flag and figure starts afresh (a slip or an
  // inadmissible state must not carry over to the next pair).
  out.p = out.pen = out.tT = out.energy = out.dissipation = 0.0;
  out.admissible = true, out.slipping = false, out.clamped = false;
  out.dampingDissipation = out.dampingPotential = 0.0;
  using Der = Eigen::Matrix<double, n, 1>;
  using T = Eigen::AutoDiffScalar<Der>;
  T Xs[nfn][2], Xm[nfn][2], Xp[nfn][2], Xq[nfn][2], x[2];
  SeedPairNodes<2, nfn>(xs, xm, Ns, Xs, Xm, x);
  // Previous face [e_0, x_m0, e_1 (P2 mid node)], next face [x_m1, e_ne, e_ne+1 (P2 mid node)].
  const bool hasPrev = xe[0] != nullptr, hasNext = xe[ne] != nullptr;
  for (int d = 0; d < 2; ++d) {
    Xp[1][d] = Xm[0][d], Xq[0][d] = Xm[1][d];
    for (int k = 0; k < ne; ++k) {
      const int ip = k == 0 ? 0 : 2, iq = k + 1;
      Xp[ip][d] = T(hasPrev ? xe[k][d] : 0.0, Der::Unit(4 * nfn + 2 * k + d));
      Xq[iq][d] = T(hasNext ? xe[ne + k][d] : 0.0, Der::Unit(4 * nfn + 2 * (ne + k) + d));
    }
  }
  MasterFace<T, nfn> mf;
  BuildMasterFace<T, nfn>(Xm, hasPrev ? Xp : nullptr, hasNext ? Xq : nullptr, mf);
  // One Newton step of c(ξ) = (x − x_m(ξ)) × m(ξ) = 0 from the converged value: its value is
  // unchanged, its derivative the implicit one, −(∂c/∂x)/c' (c' needed only as a number).
  T s(pr.xi), p[2], m[2];
  mf.at(s, p, m);
  s = s - ((x[0] - p[0]) * m[1] - (x[1] - p[1]) * m[0]) / pr.dcdxi;
  mf.at(s, p, m);
  T N[nfn], dN[nfn], d2N[nfn];
  LineShape<nfn>::eval(s, N, dN, d2N);
  const T lm = sqrt(m[0] * m[0] + m[1] * m[1]);
  const T nrm[2] = {m[0] / lm, m[1] / lm};
  const T g = (x[0] - p[0]) * nrm[0] + (x[1] - p[1]) * nrm[1];
  double pv;
  T pT;
  if (!NormalTraction(T(-g), prm, pv, pT, out)) return;
  T F[2] = {pT * nrm[0], pT * nrm[1]};  // traction on the slave
  // Tangent τ with n its right normal; slip = τ·(Δx_s − Δx_m(ξ)), the slave point's motion
  // relative to the master material point under it since the last accepted step.
  const T tau[2] = {-nrm[1], nrm[0]};
  auto slipOf = [&]() {
    T slip(0.0);
    for (int d = 0; d < 2; ++d) {
      T rel = x[d] - p[d];
      for (int a = 0; a < nfn; ++a) rel -= Ns[a] * xsn[a][d] - N[a] * xmn[a][d];
      slip += tau[d] * rel;
    }
    return slip;
  };
  if (prm.epsReg > 0.0) {
    // Tangential regularisation (Settings::tangentRegularization): a spring on the slip of the step.
    const T tR = -prm.epsReg * slipOf();
    F[0] += tR * tau[0], F[1] += tR * tau[1];
  }
  if (prm.mu > 0.0) {
    const T slip = slipOf();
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
  SetPairForces<2, nfn>(Ns, N, prm.w, F, wantK, out);
  out.f.template tail<4 * ne>().setZero();
  if (wantK) out.K.template bottomRows<4 * ne>().setZero();
}

}  // namespace compax
