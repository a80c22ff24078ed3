#include "contact/RigidContact.hh"

#include "contact/ContactGeometry.hh"

#include <algorithm>
#include <cmath>

namespace compax {

template <int dim>
void RigidContact<dim>::setup(const SurfaceMesh *surface, const std::vector<RigidBody<dim>> *bodies,
                              std::vector<ContactLaw> laws, double frictionPenalty, double damping)
{
  surf_ = surface;
  bodies_ = bodies;
  numParticles_ = 0;
  for (int k : surf_->faceParticle) numParticles_ = std::max(numParticles_, k + 1);
  laws_ = std::move(laws);
  frictionPenalty_ = frictionPenalty;
  frictionIndex_.assign(bodies_->size(), -1);
  numFrictional_ = 0;
  for (size_t b = 0; b < bodies_->size(); ++b)
    if ((*bodies_)[b].friction() > 0.0) frictionIndex_[b] = numFrictional_++;
  // The history is allocated by the first commit, and only if some body has friction.
  slots_.clear();
  historyStarted_ = false;
  dissipation_ = lastDissipation_ = 0.0;
  // Damping: committed penetrations start at zero (nothing in contact) until commitDamping.
  damping_ = damping;
  tN_ = 0.0;
  penN_.assign(damping_ > 0.0 ? (size_t)bodies_->size() * surf_->numFaces() * surf_->nqp : 0, 0.0);
}

template <int dim>
bool RigidContact<dim>::nearBody(const double *x, int f, int b, double t) const
{
  if (!surf_->isActive(f)) return false;
  const int nfn = surf_->nfn;
  const int *fn = &surf_->faceNodes[(size_t)f * nfn];
  const double margin = surf_->h[f] + laws_[surf_->faceParticle[f]].t;
  for (int a = 0; a < nfn; ++a) {
    Vec xa = Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
    double g;
    if ((*bodies_)[b].gap(xa, t, g) && g < margin) return true;
  }
  return false;
}

template <int dim>
FrictionPoint<dim - 1> RigidContact<dim>::frictionTrial(int m, int f, int q, int b, const Vec &xq,
                                                        double t, double p) const
{
  const RigidBody<dim> &body = (*bodies_)[b];
  const FrictionSlot &s = slot(m, f, q);
  // Slip since the last accepted state: the change of the point's coordinates over the face. A
  // point that was not in contact then has t = 0 and its whole relative tangential motion in the
  // step counts as slip; the return map bounds what that can do to μp.
  const TVec slip = body.tangentialCoords(xq, t) - s.xi;
  return CoulombReturn<dim - 1>(body.friction(), tangentialPenalty(f), p, s.t, slip);
}

template <int dim>
PetscErrorCode RigidContact<dim>::evaluate(const double *x, double t, double *R, Mat K,
                                           Result &res) const
{
  using DMat = Eigen::Matrix<double, dim, dim>;
  const int nfn = surf_->nfn, nqp = surf_->nqp, nb = (int)bodies_->size();
  PetscFunctionBeginUser;
  res = Result();
  res.bodyForce.assign(nb, Vec::Zero());
  const int np = numParticles();
  res.particleForce.assign((size_t)nb * np, Vec::Zero());
  res.bodyPenetration.assign(nb, 0.0);
  res.bodySticking.assign(nb, 0);
  res.bodySlipping.assign(nb, 0);
  // Face nodes: up to 3 in 2D ([v0 v1 n01]), up to 6 in 3D ([v0 v1 v2 n01 n12 n20]).
  constexpr int kMaxFaceNodes = dim == 2 ? 3 : 6;
  PetscInt idx[kMaxFaceNodes];
  double Ke[kMaxFaceNodes * dim * kMaxFaceNodes * dim];
  // Signature ids of slipping points are offset past every sticking or frictionless one, so a
  // stick/slip switch changes the active set like a contact entering or leaving.
  const std::uint64_t slipOffset = (std::uint64_t)surf_->numFaces() * nqp * nb;
  // Damping stiffness c/Δt of this evaluation; 0 (no damping code runs) with c = 0 or Δt <= 0.
  const double a = dampingRate(t);
  for (int f = 0; f < surf_->numFaces(); ++f) {
    const int *fn = &surf_->faceNodes[(size_t)f * nfn];
    const ContactLaw &law = laws_[surf_->faceParticle[f]];
    for (int b = 0; b < nb; ++b) {
      if (!nearBody(x, f, b, t)) continue;
      const RigidBody<dim> &body = (*bodies_)[b];
      const Vec &n = body.normal();
      const int m = historyStarted_ ? frictionIndex_[b] : -1;
      Eigen::Matrix<double, dim, dim - 1> T;  // in-plane axes as columns
      for (int k = 0; k < dim - 1; ++k) T.col(k) = body.axis(k);
      bool touched = false;
      std::fill(Ke, Ke + nfn * dim * nfn * dim, 0.0);
      for (int q = 0; q < nqp; ++q) {
        const double *N = &surf_->N[(size_t)q * nfn];
        Vec xq = Vec::Zero();
        for (int a = 0; a < nfn; ++a) xq += N[a] * Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
        double g;
        if (!lawGap(b, f, q, xq, t, g)) continue;
        if (g >= 0.0) {
          // Stiffness probe (explicit time-step estimates): a point open by less than the halo
          // may close within the next steps; it contributes the law's slope at first touch, k/t,
          // to K only (the slope of the law continued to openings is smaller, and an estimate
          // with it let the next impact of a bouncing disc run at 1.1x its stable step).
          if (probe_ && K && g < law.t) {
            double p = 0.0, dp = 0.0;
            law.pressure(0.0, p, dp);
            const double dS = surf_->dS[(size_t)f * nqp + q];
            touched = true;
            for (int a = 0; a < nfn; ++a)
              for (int c = 0; c < nfn; ++c)
                for (int i = 0; i < dim; ++i)
                  for (int j = 0; j < dim; ++j)
                    Ke[(a * dim + i) * nfn * dim + c * dim + j] += dS * N[a] * N[c] * dp * n(i) * n(j);
          }
          continue;
        }
        const double pen = -g, dS = surf_->dS[(size_t)f * nqp + q];
        double p, dp;
        if (!law.pressure(pen, p, dp)) {
          res.admissible = false;
          continue;
        }
        touched = true;
        res.active++;
        std::uint64_t id = (std::uint64_t)((f * nqp + q) * nb + b + 1);
        res.energy += law.energy(pen) * dS;
        res.maxPenetrationRatio = std::max(res.maxPenetrationRatio, law.penetrationRatio(pen, surf_->h[f]));
        res.bodyPenetration[b] = std::max(res.bodyPenetration[b], pen);
        if (a > 0.0) {
          // p, dp become the damped total (friction's limit included); a point where the clamp
          // acts changes the tangent like a contact switching, so it marks the active set too.
          const double pl = p, xn = committedPenetration(b, f, q), dx = pen - xn;
          if (AddDamping(a, dx, p, dp)) res.dampingClamped++, id += 2 * slipOffset;
          res.dampingDissipation += (p - pl) * dx * dS;
          res.dampingPotential += (law.dampedEnergy(pen, xn, a) - law.energy(pen)) * dS;
        }
        // Traction on the particle and its derivative C = −∂traction/∂x_q (∂p/∂x_q = −dp n).
        Vec traction = p * n;
        DMat C = dp * n * n.transpose();
        if (m >= 0) {
          const FrictionPoint<dim - 1> fp = frictionTrial(m, f, q, b, xq, t, p);
          traction += T * fp.t;
          // ∂(T t)/∂x_q = T (∂t/∂Δs Tᵀ + ∂t/∂p ∂p/∂x_q): the Δs = Tᵀ(x_q − ...) and p terms.
          if (K) C -= T * fp.dt_ds * T.transpose() - dp * (T * fp.dt_dp) * n.transpose();
          if (fp.slipping) res.slipping++, res.bodySlipping[b]++, id += slipOffset;
          else res.sticking++, res.bodySticking[b]++;
          res.frictionDissipation += fp.dissipation * dS;
          res.frictionEnergy += fp.energy * dS;
        }
        if (law.significant(pen)) res.signature = res.signature * 1000003u + id;
        res.bodyForce[b] += traction * dS;
        res.particleForce[(size_t)b * np + surf_->faceParticle[f]] += traction * dS;
        if (R)
          for (int a = 0; a < nfn; ++a)
            for (int i = 0; i < dim; ++i) R[(size_t)fn[a] * dim + i] -= N[a] * traction(i) * dS;
        if (K)
          for (int a = 0; a < nfn; ++a)
            for (int c = 0; c < nfn; ++c)
              for (int i = 0; i < dim; ++i)
                for (int j = 0; j < dim; ++j)
                  Ke[(a * dim + i) * nfn * dim + c * dim + j] += dS * N[a] * N[c] * C(i, j);
      }
      if (K && touched) {
        for (int a = 0; a < nfn; ++a) idx[a] = fn[a];
        PetscCall(MatSetValuesBlocked(K, nfn, idx, nfn, idx, Ke, ADD_VALUES));
      }
    }
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode RigidContact<dim>::commit(const double *x, double t)
{
  const int nfn = surf_->nfn, nqp = surf_->nqp, nb = (int)bodies_->size(), nf = surf_->numFaces();
  PetscFunctionBeginUser;
  commitOffsets(x, t);
  if (numFrictional_ == 0) {
    PetscCall(commitDamping(x, t));
    PetscFunctionReturn(0);
  }
  // The friction trial uses the damped normal traction of the converged state, as evaluate did,
  // so it needs the damping history before commitDamping replaces it (at the end).
  const double a = dampingRate(t);
  // New history computed from the old one (the trial states of x), then swapped in.
  std::vector<FrictionSlot> next((size_t)numFrictional_ * nf * nqp);
  double D = 0.0;
  for (int b = 0; b < nb; ++b) {
    const int m = frictionIndex_[b];
    if (m < 0) continue;
    const RigidBody<dim> &body = (*bodies_)[b];
    for (int f = 0; f < nf; ++f) {
      const int *fn = &surf_->faceNodes[(size_t)f * nfn];
      const ContactLaw &law = laws_[surf_->faceParticle[f]];
      // Same broad phase as evaluate: a point of a face it skips carries no traction.
      const bool near = historyStarted_ && nearBody(x, f, b, t);
      for (int q = 0; q < nqp; ++q) {
        const double *N = &surf_->N[(size_t)q * nfn];
        Vec xq = Vec::Zero();
        for (int a = 0; a < nfn; ++a) xq += N[a] * Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
        FrictionSlot &s = next[((size_t)m * nf + f) * nqp + q];
        s.xi = body.tangentialCoords(xq, t);
        double g, p, dp;
        if (!near || !lawGap(b, f, q, xq, t, g) || g >= 0.0) continue;
        PetscCheck(law.pressure(-g, p, dp), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
                   "committing a contact state past the halo barrier (face %d, Gauss point %d, body "
                   "'%s': penetration %g >= halo %g)",
                   f, q, body.name().c_str(), -g, law.t);
        if (a > 0.0) AddDamping(a, -g - committedPenetration(b, f, q), p, dp);
        const FrictionPoint<dim - 1> fp = frictionTrial(m, f, q, b, xq, t, p);
        s.t = fp.t;
        D += fp.dissipation * surf_->dS[(size_t)f * nqp + q];
      }
    }
  }
  slots_.swap(next);
  historyStarted_ = true;
  lastDissipation_ = D;
  dissipation_ += D;
  PetscCall(commitDamping(x, t));
  PetscFunctionReturn(0);
}

template <int dim>
void RigidContact<dim>::faceJoined(const double *x, double t, int f, bool on)
{
  const int nqp = surf_->nqp, nb = (int)bodies_->size(), nf = surf_->numFaces();
  if (offset_.empty() && !on) return;
  if (offset_.empty()) offset_.assign((size_t)nb * nf * nqp, 0.0);
  for (int b = 0; b < nb; ++b)
    for (int q = 0; q < nqp; ++q) {
      double &o = offset_[((size_t)b * nf + f) * nqp + q];
      double g;
      o = on && (*bodies_)[b].gap(gaussPoint(x, f, q), t, g) && g < 0.0 ? -g : 0.0;
    }
}

template <int dim>
void RigidContact<dim>::commitOffsets(const double *x, double t)
{
  const int nqp = surf_->nqp, nb = (int)bodies_->size(), nf = surf_->numFaces();
  if (offset_.empty()) return;
  for (int b = 0; b < nb; ++b)
    for (int f = 0; f < nf; ++f)
      for (int q = 0; q < nqp; ++q) {
        double &o = offset_[((size_t)b * nf + f) * nqp + q];
        double g;
        if (o > 0.0) o = (*bodies_)[b].gap(gaussPoint(x, f, q), t, g) ? std::min(o, std::max(-g, 0.0)) : 0.0;
      }
}

template <int dim>
PetscErrorCode RigidContact<dim>::commitDamping(const double *x, double t)
{
  const int nfn = surf_->nfn, nqp = surf_->nqp, nb = (int)bodies_->size(), nf = surf_->numFaces();
  PetscFunctionBeginUser;
  if (damping_ <= 0.0) PetscFunctionReturn(0);
  // Same detection as evaluate (broad phase, then the gap): a point it skips was not in contact
  // and has x_n = 0, so entering contact counts the whole penetration as the increment.
  std::fill(penN_.begin(), penN_.end(), 0.0);
  for (int b = 0; b < nb; ++b) {
    for (int f = 0; f < nf; ++f) {
      if (!nearBody(x, f, b, t)) continue;
      const int *fn = &surf_->faceNodes[(size_t)f * nfn];
      for (int q = 0; q < nqp; ++q) {
        const double *N = &surf_->N[(size_t)q * nfn];
        Vec xq = Vec::Zero();
        for (int a = 0; a < nfn; ++a) xq += N[a] * Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
        double g;
        if (lawGap(b, f, q, xq, t, g) && g < 0.0) penN_[((size_t)b * nf + f) * nqp + q] = -g;
      }
    }
  }
  tN_ = t;
  PetscFunctionReturn(0);
}

template <int dim>
void RigidContact<dim>::frictionStates(const double *x, double t, std::vector<FrictionSample> &out) const
{
  const int nfn = surf_->nfn, nqp = surf_->nqp, nb = (int)bodies_->size();
  out.clear();
  if (!historyStarted_) return;
  const double a = dampingRate(t);
  for (int f = 0; f < surf_->numFaces(); ++f) {
    const int *fn = &surf_->faceNodes[(size_t)f * nfn];
    const ContactLaw &law = laws_[surf_->faceParticle[f]];
    for (int b = 0; b < nb; ++b) {
      const int m = frictionIndex_[b];
      if (m < 0 || !nearBody(x, f, b, t)) continue;
      const RigidBody<dim> &body = (*bodies_)[b];
      for (int q = 0; q < nqp; ++q) {
        const double *N = &surf_->N[(size_t)q * nfn];
        Vec xq = Vec::Zero();
        for (int a = 0; a < nfn; ++a) xq += N[a] * Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
        double g;
        FrictionSample s;
        if (!lawGap(b, f, q, xq, t, g) || g >= 0.0 || !law.pressure(-g, s.pressure, s.dpdx)) continue;
        if (a > 0.0) AddDamping(a, -g - committedPenetration(b, f, q), s.pressure, s.dpdx);
        const FrictionPoint<dim - 1> fp = frictionTrial(m, f, q, b, xq, t, s.pressure);
        s.face = f, s.qp = q, s.body = b;
        s.limit = body.friction() * s.pressure;
        s.trialNorm = fp.trialNorm;
        s.traction = fp.t;
        s.slipping = fp.slipping;
        out.push_back(s);
      }
    }
  }
}

template <int dim>
double RigidContact<dim>::stepLimit(const double *x, const double *du, double t, double tau) const
{
  const int nfn = surf_->nfn, nqp = surf_->nqp, nb = (int)bodies_->size();
  double alpha = 1.0;
  for (int f = 0; f < surf_->numFaces(); ++f) {
    const ContactLaw &law = laws_[surf_->faceParticle[f]];
    if (law.type != ContactLawType::Halo || !surf_->isActive(f)) continue;
    const int *fn = &surf_->faceNodes[(size_t)f * nfn];
    for (int b = 0; b < nb; ++b) {
      const RigidBody<dim> &body = (*bodies_)[b];
      for (int q = 0; q < nqp; ++q) {
        const double *N = &surf_->N[(size_t)q * nfn];
        Vec xq = Vec::Zero(), dq = Vec::Zero();
        for (int a = 0; a < nfn; ++a) {
          xq += N[a] * Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
          dq += N[a] * Eigen::Map<const Vec>(&du[(size_t)fn[a] * dim]);
        }
        double g;
        const double dg = dq.dot(body.normal());
        if (dg >= 0.0 || !lawGap(b, f, q, xq + dq, t, g)) continue;  // opening, or not reaching the face
        double g0;
        if (!lawGap(b, f, q, xq, t, g0)) g0 = g - dg;
        const double pen0 = std::max(-g0, 0.0);
        const double allowed = pen0 + tau * (law.t - pen0);  // largest penetration we accept
        if (g >= -allowed) continue;
        alpha = std::min(alpha, (g0 + allowed) / (-dg));
      }
    }
  }
  return std::max(alpha, 0.0);
}

template <int dim>
void RigidContact<dim>::widths(const double *x, double t, std::vector<double> &width,
                              std::vector<double> *perParticle) const
{
  const int nfn = surf_->nfn, nb = (int)bodies_->size(), np = numParticles();
  width.assign(nb, 0.0);
  if (perParticle) perParticle->assign((size_t)nb * np, 0.0);
  for (int f = 0; f < surf_->numFaces(); ++f) {
    const int *fn = &surf_->faceNodes[(size_t)f * nfn];
    for (int b = 0; b < nb; ++b) {
      if (!nearBody(x, f, b, t)) continue;
      const RigidBody<dim> &body = (*bodies_)[b];
      // The gap is interpolated along the face with the face's own shape functions (exact for an
      // isoparametric face against a flat body): in 2D the penetrating part of a line face is
      // found from the gap's roots, in 3D that of a triangle face by clipping (ContactGeometry.hh).
      double g[6], tau[6], xf[6 * 3];
      bool onFace = true;
      for (int a = 0; a < nfn; ++a) {
        Vec xa = Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
        onFace = body.gap(xa, t, g[a]) && onFace;
        tau[a] = body.tangential(xa, t);
        for (int d = 0; d < dim; ++d) xf[a * 3 + d] = xa(d);
      }
      if (!onFace) continue;
      const double w = dim == 2 ? NegativeSpan(nfn, g, tau) : NegativeArea(nfn, g, xf);
      width[b] += w;
      if (perParticle) (*perParticle)[(size_t)b * np + surf_->faceParticle[f]] += w;
    }
  }
}

template <int dim>
void RigidContact<dim>::nodalPressure(const double *x, double t, std::vector<double> &p,
                                      std::vector<double> *peak) const
{
  const int nfn = surf_->nfn, nb = (int)bodies_->size();
  if (peak) peak->assign(nb, 0.0);
  for (int f = 0; f < surf_->numFaces(); ++f) {
    if (!surf_->isActive(f)) continue;
    const int *fn = &surf_->faceNodes[(size_t)f * nfn];
    const ContactLaw &law = laws_[surf_->faceParticle[f]];
    for (int a = 0; a < nfn; ++a)
      for (int b = 0; b < nb; ++b) {
        Vec xa = Eigen::Map<const Vec>(&x[(size_t)fn[a] * dim]);
        double g, pa, dp;
        if ((*bodies_)[b].gap(xa, t, g) && g < 0.0 && law.pressure(-g, pa, dp)) {
          p[fn[a]] = std::max(p[fn[a]], pa);
          if (peak) (*peak)[b] = std::max((*peak)[b], pa);
        }
      }
  }
}

template <int dim>
void RigidContact<dim>::save(StateArchive &a) const
{
  a.put("rigid.slots", slots_);
  a.put("rigid.history_started", historyStarted_);
  a.put("rigid.dissipation", std::vector<double>{dissipation_, lastDissipation_, tN_});
  a.put("rigid.penetration", penN_);
  a.put("rigid.offset", offset_);
}

template <int dim>
PetscErrorCode RigidContact<dim>::load(const StateArchive &a)
{
  std::vector<double> d;
  PetscFunctionBeginUser;
  PetscCall(a.get("rigid.slots", slots_, slots_.size()));
  PetscCall(a.get("rigid.history_started", historyStarted_));
  PetscCall(a.get("rigid.dissipation", d, 3));
  dissipation_ = d[0], lastDissipation_ = d[1], tN_ = d[2];
  PetscCall(a.get("rigid.penetration", penN_, penN_.size()));
  // Empty until a face joins (fracture), then one per body, face and point.
  PetscCall(a.get("rigid.offset", offset_));
  PetscFunctionReturn(0);
}

template class RigidContact<2>;
template class RigidContact<3>;

}  // namespace compax
