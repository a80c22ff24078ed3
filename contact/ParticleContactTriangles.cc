// ParticleContact in 3D: triangle faces (contact/TriangleContactPair.hh). The same two half-passes,
// broad phase, laws, friction history, chatter guard, stiffness probe and damping as the 2D line
// faces of ParticleContact.cc; what differs is the projection (a closest point on a triangle), the
// tangential traction (a vector) and the contact measure (an area). 3D scenes hold no brittle
// particles (Discretization refuses them), so the fragment rules of the 2D search have no
// counterpart here.
#include "contact/ParticleContact.hh"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "contact/ContactGeometry.hh"
#include "contact/TriangleContactPair.hh"

namespace compax {

namespace {

// Slave point and unnormalised outward normal at Gauss point q of a triangle face.
template <int nfn>
void SlavePoint(const SurfaceMesh &s, int q, const double *const *xs, double xq[3], double ns[3])
{
  const double *N = &s.N[(size_t)q * nfn], *dN = &s.dN[(size_t)q * nfn * 2];
  double t0[3] = {0.0, 0.0, 0.0}, t1[3] = {0.0, 0.0, 0.0};
  for (int d = 0; d < 3; ++d) {
    xq[d] = 0.0;
    for (int a = 0; a < nfn; ++a) xq[d] += N[a] * xs[a][d], t0[d] += dN[2 * a] * xs[a][d], t1[d] += dN[2 * a + 1] * xs[a][d];
  }
  ns[0] = t0[1] * t1[2] - t0[2] * t1[1], ns[1] = t0[2] * t1[0] - t0[0] * t1[2], ns[2] = t0[0] * t1[1] - t0[1] * t1[0];
}

}  // namespace

template <int dim>
template <int nfn>
int ParticleContact<dim>::findMasterTri(int f, const double *xq, const double *ns, const double *x,
                                        TriangleProjection &bp) const
{
  broad_.query(xq, xq, cand_);
  int best = -1;
  for (int g : cand_) {
    if (!allowed(f, g)) continue;
    double xf[nfn][3];
    for (int b = 0; b < nfn; ++b)
      for (int d = 0; d < 3; ++d) xf[b][d] = x[(size_t)surf_->faceNodes[(size_t)g * nfn + b] * 3 + d];
    const TriangleProjection p = ProjectOnTriangle<nfn>(xq, xf);
    if (!p.valid || p.n[0] * ns[0] + p.n[1] * ns[1] + p.n[2] * ns[2] >= 0.0) continue;  // faces must oppose
    // Deeper than the halo behind a face of its own body (self-contact): the far side of it.
    if (p.gap <= -set_.halo && surf_->body(f) == surf_->body(g)) continue;
    // A projection on the face beats one in the tolerance band beyond an edge; among equals, the
    // nearer (at a shared edge both faces give the same point).
    const bool better = best < 0 || (p.excess < bp.excess) || (p.excess == bp.excess && p.dist < bp.dist);
    if (better) best = g, bp = p;
  }
  return best;
}

template <int dim>
template <int nfn>
PetscErrorCode ParticleContact<dim>::evaluateTri(const double *x, const double *xn, double *R, Mat K,
                                                 Result &res)
{
  const int nf = surf_->numFaces(), nqp = surf_->nqp;
  PetscFunctionBeginUser;
  using Clock = std::chrono::steady_clock;
  Clock::time_point c0 = Clock::now();
  buildBoxes(x, set_.halo);
  Clock::duration search = Clock::now() - c0;
  std::fill(gpPressure_.begin(), gpPressure_.end(), 0.0);
  if (hasFriction_) {
    std::copy(tOld_.begin(), tOld_.end(), tNew_.begin());
    std::fill(mNew_.begin(), mNew_.end(), -1);
  }
  const bool damped = set_.damping > 0.0;
  const double dampRate = damped && stepTime_ > 0.0 ? set_.damping / stepTime_ : 0.0;
  if (damped) {
    std::fill(penNew_.begin(), penNew_.end(), 0.0);
    if (!hasFriction_) std::fill(mNew_.begin(), mNew_.end(), -1);
  }
  TrianglePairResult<nfn> pr;
  constexpr int nodes = TrianglePairResult<nfn>::nodes;
  PetscInt idx[nodes];
  const double *xs[nfn], *xm[nfn], *xsn[nfn], *xmn[nfn];
  Eigen::Matrix<double, 3 * nodes, 3 * nodes, Eigen::RowMajor> Kr;
  const int rows = set_.unbiased ? nfn : 2 * nfn;  // nodes that receive force: slave (and master)
  for (int f = 0; f < nf; ++f) {
    if (!surf_->isActive(f)) continue;
    const int *fs = &surf_->faceNodes[(size_t)f * nfn];
    const int ps = surf_->faceParticle[f];
    for (int a = 0; a < nfn; ++a) xs[a] = &x[(size_t)fs[a] * 3], xsn[a] = xn ? &xn[(size_t)fs[a] * 3] : xs[a];
    for (int q = 0; q < nqp; ++q) {
      double xq[3], ns[3];
      SlavePoint<nfn>(*surf_, q, xs, xq, ns);
      const size_t gq = (size_t)f * nqp + q;
      TriangleProjection bp;
      c0 = Clock::now();
      const int best = findMasterTri<nfn>(f, xq, ns, x, bp);
      search += Clock::now() - c0;
      const bool in = best >= 0 && bp.gap < 0.0;
      bodyNew_[gq] = in ? surf_->body(best) : -1;
      if (R && !lastIn_.empty()) {
        if (lastIn_[gq] >= 0 && (lastIn_[gq] != 0) != in && ++flips_[gq] >= kChatterFlips) held_[gq] = 1;
        lastIn_[gq] = in;
      }
      // Chatter guard and stiffness probe: as in 2D (ParticleContact.hh).
      const bool near = !in && best >= 0 && bp.gap < set_.halo;
      const bool guarded = near && !held_.empty() && held_[gq];
      const bool probed = near && !guarded && probe_ && K;
      const bool held = guarded || probed;
      if (!in && !held) continue;
      if (guarded) res.frozen++;
      const int pm = surf_->faceParticle[best];
      const int *fm = &surf_->faceNodes[(size_t)best * nfn];
      for (int b = 0; b < nfn; ++b) xm[b] = &x[(size_t)fm[b] * 3], xmn[b] = xn ? &xn[(size_t)fm[b] * 3] : xm[b];
      const ContactLaw law = pairLaw(ps, pm);
      TrianglePairParams prm;
      prm.law = &law;
      prm.w = (set_.unbiased ? 1.0 : 0.5) * surf_->dS[gq];
      if (hasFriction_) {
        prm.mu = mu_[(size_t)mat_[ps] * nmat_ + mat_[pm]];
        prm.epsT = set_.frictionPenalty * law.k / law.t;
        for (int d = 0; d < 3; ++d) prm.tOld[d] = mOld_[gq] == pm ? tOld_[3 * gq + d] : 0.0;
      }
      if (dampRate > 0.0) {
        prm.damp = dampRate;
        prm.penOld = mOld_[gq] == pm ? penOld_[gq] : 0.0;
      }
      if (set_.tangentRegularization > 0.0) prm.epsReg = set_.tangentRegularization * law.k / law.t;
      if (held) prm.mu = 0.0, prm.damp = 0.0, prm.epsReg = 0.0;  // an open held point: no tangential force
      EvaluateTrianglePair<nfn>(xs, xm, xsn, xmn, &surf_->N[(size_t)q * nfn], bp, prm, K != nullptr, pr);
      if (!pr.admissible) {
        res.admissible = false;
        PetscInfo(nullptr, "contact: face %d (particle %d) past the barrier of face %d (particle %d): penetration %g, halo %g\n",
                  f, ps, best, pm, pr.pen, law.t);
        continue;
      }
      for (int a = 0; a < nfn; ++a) idx[a] = fs[a], idx[nfn + a] = fm[a];
      if (!probed) {
        recordPoint(gq, f, best, pm, law, prm.mu > 0.0, dampRate > 0.0, pr, res);
        for (int d = 0; d < 3 && hasFriction_; ++d) tNew_[3 * gq + d] = pr.tT[d];
        if (R)
          for (int a = 0; a < rows; ++a)
            for (int d = 0; d < 3; ++d) R[(size_t)idx[a] * 3 + d] += pr.f(3 * a + d);
      }
      if (K) {
        Kr = pr.K;
        PetscCall(MatSetValuesBlocked(K, rows, idx, nodes, idx, Kr.data(), ADD_VALUES));
      }
    }
  }
  searchTime_ += std::chrono::duration<double>(search).count();
  PetscFunctionReturn(0);
}

template <int dim>
template <int nfn>
double ParticleContact<dim>::stepLimitTri(const double *x, const double *du, double tau)
{
  const int nf = surf_->numFaces(), nqp = surf_->nqp;
  buildBoxes(x, set_.halo);
  double alpha = 1.0;
  const double *xs[nfn], *ds[nfn];
  for (int f = 0; f < nf; ++f) {
    if (!surf_->isActive(f)) continue;
    const int *fs = &surf_->faceNodes[(size_t)f * nfn];
    for (int a = 0; a < nfn; ++a) xs[a] = &x[(size_t)fs[a] * 3], ds[a] = &du[(size_t)fs[a] * 3];
    for (int q = 0; q < nqp; ++q) {
      double xq[3], ns[3], dq[3] = {0.0, 0.0, 0.0};
      SlavePoint<nfn>(*surf_, q, xs, xq, ns);
      const double *N = &surf_->N[(size_t)q * nfn];
      for (int a = 0; a < nfn; ++a)
        for (int d = 0; d < 3; ++d) dq[d] += N[a] * ds[a][d];
      TriangleProjection p;
      const int g = findMasterTri<nfn>(f, xq, ns, x, p);
      if (g < 0) continue;
      // Linearised gap change along the step: n·(Δx_s − Δx_m(ξ)).
      const int *fm = &surf_->faceNodes[(size_t)g * nfn];
      double Nm[nfn], dNm[nfn][2], dg = 0.0;
      TriangleShape<nfn>::eval(p.xi[0], p.xi[1], Nm, dNm);
      for (int d = 0; d < 3; ++d) {
        double dm = 0.0;
        for (int b = 0; b < nfn; ++b) dm += Nm[b] * du[(size_t)fm[b] * 3 + d];
        dg += p.n[d] * (dq[d] - dm);
      }
      if (dg >= 0.0 || p.gap + dg >= 0.0) continue;
      const double pen0 = std::max(-p.gap, 0.0), allowedPen = pen0 + tau * (set_.halo - pen0);
      if (-(p.gap + dg) <= allowedPen) continue;
      alpha = std::min(alpha, (p.gap + allowedPen) / (-dg));
    }
  }
  return std::max(alpha, 0.0);
}

template <int dim>
template <int nfn>
double ParticleContact<dim>::contactAreaTri(const double *x) const
{
  const int nf = surf_->numFaces();
  buildBoxes(x, set_.halo);
  double area = 0.0;
  for (int f = 0; f < nf; ++f) {
    if (!surf_->isActive(f)) continue;
    const int *fs = &surf_->faceNodes[(size_t)f * nfn];
    const double *x0 = &x[(size_t)fs[0] * 3], *x1 = &x[(size_t)fs[1] * 3], *x2 = &x[(size_t)fs[2] * 3];
    double ns[3], u[3], v[3];
    for (int d = 0; d < 3; ++d) u[d] = x1[d] - x0[d], v[d] = x2[d] - x0[d];
    ns[0] = u[1] * v[2] - u[2] * v[1], ns[1] = u[2] * v[0] - u[0] * v[2], ns[2] = u[0] * v[1] - u[1] * v[0];
    // Nodal gaps against the master found for each node, interpolated over the face and clipped
    // where negative (ContactGeometry.hh), as for the rigid bodies.
    double g[nfn], xf[nfn * 3];
    bool any = false;
    for (int a = 0; a < nfn; ++a) {
      const double *xa = &x[(size_t)fs[a] * 3];
      TriangleProjection bp;
      const int m = findMasterTri<nfn>(f, xa, ns, x, bp);
      g[a] = m >= 0 ? bp.gap : 1.0;
      any = any || (m >= 0 && bp.gap < 0.0);
      for (int d = 0; d < 3; ++d) xf[3 * a + d] = xa[d];
    }
    if (any) area += NegativeArea(nfn, g, xf);
  }
  return 0.5 * area;  // both surfaces of a contact are slaves
}

template int ParticleContact<3>::findMasterTri<3>(int, const double *, const double *, const double *,
                                                  TriangleProjection &) const;
template int ParticleContact<3>::findMasterTri<6>(int, const double *, const double *, const double *,
                                                  TriangleProjection &) const;
template PetscErrorCode ParticleContact<3>::evaluateTri<3>(const double *, const double *, double *, Mat, Result &);
template PetscErrorCode ParticleContact<3>::evaluateTri<6>(const double *, const double *, double *, Mat, Result &);
template double ParticleContact<3>::stepLimitTri<3>(const double *, const double *, double);
template double ParticleContact<3>::stepLimitTri<6>(const double *, const double *, double);
template double ParticleContact<3>::contactAreaTri<3>(const double *) const;
template double ParticleContact<3>::contactAreaTri<6>(const double *) const;

}  // namespace compax
