#include "contact/ParticleContact.hh"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "contact/LineFace.hh"
#include "contact/TriangleFace.hh"

namespace compax {

namespace {

// Calls visit with the face type of a surface of dimension dim with nfn nodes per face: one
// dispatch per pass, so that each pass compiles with fixed face and stencil sizes.
template <int dim, class Visit>
auto WithFaces(int nfn, Visit visit)
{
  if constexpr (dim == 2) return nfn == 2 ? visit(LineFace<2>()) : visit(LineFace<3>());
  else return nfn == 3 ? visit(TriangleFace<3>()) : visit(TriangleFace<6>());
}

}  // namespace

template <int dim>
void ParticleContact<dim>::setup(const SurfaceMesh *surface, const Settings &s,
                                 std::vector<double> particleE, std::vector<int> particleMaterial,
                                 std::vector<double> mu, int nmat)
{
  surf_ = surface;
  set_ = s;
  E_ = std::move(particleE);
  mat_ = std::move(particleMaterial);
  mu_ = std::move(mu);
  nmat_ = nmat;
  hasFriction_ = false;
  for (double m : mu_) hasFriction_ = hasFriction_ || m > 0.0;
  const size_t npts = (size_t)surf_->numFaces() * surf_->nqp;
  gpPressure_.assign(npts, 0.0);
  const size_t nt = dim == 2 ? 1 : 3;  // tangential traction components per point
  if (hasFriction_) tOld_.assign(npts * nt, 0.0), tNew_.assign(npts * nt, 0.0);
  if (hasFriction_ || set_.damping > 0.0) mOld_.assign(npts, -1), mNew_.assign(npts, -1);
  if (set_.damping > 0.0) penOld_.assign(npts, 0.0), penNew_.assign(npts, 0.0);
  ignOld_.assign(npts * kIgnoredSlots, -1);
  ignNew_.assign(npts * kIgnoredSlots, -1);
  activeOld_ = surf_->active;
  bodyOld_.assign(npts, kBeforeCommit);
  bodyNew_.assign(npts, -1);
  offOld_.assign(npts, 0.0);
  offNew_.assign(npts, 0.0);
  offBodyOld_.assign(npts, -1);
  offBodyNew_.assign(npts, -1);
  commitFaceBodies();
}

template <int dim>
void ParticleContact<dim>::commitFaceBodies()
{
  faceBodyOld_.resize((size_t)surf_->numFaces());
  for (int f = 0; f < surf_->numFaces(); ++f) faceBodyOld_[(size_t)f] = surf_->body(f);
}

template <int dim>
ContactLaw ParticleContact<dim>::pairLaw(int pa, int pb) const
{
  ContactLaw law;
  law.type = set_.law;
  law.k = set_.penalty * std::min(E_[pa], E_[pb]);
  law.t = set_.halo;
  return law;
}

template <int dim>
bool ParticleContact<dim>::allowed(int fs, int fm) const
{
  if (!surf_->isActive(fs) || !surf_->isActive(fm)) return false;
  const int ps = surf_->faceParticle[fs], pm = surf_->faceParticle[fm];
  if (ps != pm) return true;
  if (fs == fm || !(set_.selfContact || (!set_.selfParticle.empty() && set_.selfParticle[ps]))) return false;
  // Self-contact: never between faces that share a node (neighbours along the surface), or a copy
  // of one (faces of a split brittle particle meeting at a crack tip).
  const int nfn = surf_->nfn;
  for (int a = 0; a < nfn; ++a)
    for (int b = 0; b < nfn; ++b)
      if (surf_->key(surf_->faceNodes[(size_t)fs * nfn + a]) == surf_->key(surf_->faceNodes[(size_t)fm * nfn + b]))
        return false;
  return true;
}

template <int dim>
void ParticleContact<dim>::buildBoxes(const double *x, double margin) const
{
  const int nf = surf_->numFaces(), nfn = surf_->nfn;
  lo_.assign((size_t)nf * dim, 1e300);
  hi_.assign((size_t)nf * dim, -1e300);
  for (int f = 0; f < nf; ++f) {
    const int *fn = &surf_->faceNodes[(size_t)f * nfn];
    // P2 faces (3 nodes in 2D, 6 in 3D) bulge beyond their nodes by a small fraction of their size.
    const double m = margin + (nfn > dim ? 0.1 * surf_->h[f] : 0.0);
    for (int a = 0; a < nfn; ++a)
      for (int d = 0; d < dim; ++d) {
        const double v = x[(size_t)fn[a] * dim + d];
        lo_[(size_t)f * dim + d] = std::min(lo_[(size_t)f * dim + d], v - m);
        hi_[(size_t)f * dim + d] = std::max(hi_[(size_t)f * dim + d], v + m);
      }
  }
  broad_.build(lo_, hi_);
}

template <int dim>
void ParticleContact<dim>::beginSolve()
{
  const size_t n = (size_t)surf_->numFaces() * surf_->nqp;
  lastIn_.assign(n, -1);
  flips_.assign(n, 0);
  held_.assign(n, 0);
}

template <int dim>
PetscErrorCode ParticleContact<dim>::evaluate(const double *x, const double *xn, double *R, Mat K,
                                              Result &res)
{
  PetscFunctionBeginUser;
  res = Result();
  PetscCall(WithFaces<dim>(surf_->nfn, [&](auto face) { return evaluateFaces<decltype(face)>(x, xn, R, K, res); }));
  PetscFunctionReturn(0);
}

template <int dim>
double ParticleContact<dim>::beginEvaluation()
{
  std::fill(gpPressure_.begin(), gpPressure_.end(), 0.0);
  if (hasFriction_) {
    std::copy(tOld_.begin(), tOld_.end(), tNew_.begin());
    std::fill(mNew_.begin(), mNew_.end(), -1);
  }
  // Damping: the trial penetrations are recorded whenever c > 0 (commit needs them even at Δt = 0),
  // the term itself acts only with a rate.
  const bool damped = set_.damping > 0.0;
  if (damped) {
    std::fill(penNew_.begin(), penNew_.end(), 0.0);
    if (!hasFriction_) std::fill(mNew_.begin(), mNew_.end(), -1);
  }
  return damped && stepTime_ > 0.0 ? set_.damping / stepTime_ : 0.0;
}

template <int dim>
template <class Face>
PetscErrorCode ParticleContact<dim>::evaluateFaces(const double *x, const double *xn, double *R, Mat K,
                                                   Result &res)
{
  static_assert(Face::dim == dim, "faces of the contact's dimension");
  constexpr int nfn = Face::nfn, nt = Face::nt, nodes = Face::Result::nodes;
  const int nf = surf_->numFaces(), nqp = surf_->nqp;
  PetscFunctionBeginUser;
  // Detection (a broad-phase query and projections per slave point) runs for all points of a face
  // before their laws, so that its share is timed face by face: timed point by point, the clock
  // reads alone took 3% of an explicit run.
  using Clock = std::chrono::steady_clock;
  Clock::time_point c0 = Clock::now();
  buildBoxes(x, set_.halo);
  Clock::duration search = Clock::now() - c0;
  const double dampRate = beginEvaluation();
  typename Face::Result pr;
  PetscInt idx[nodes];
  const double *xs[nfn], *xm[nfn], *xsn[nfn], *xmn[nfn];
  std::vector<typename Face::Projection> proj(nqp);
  std::vector<int> masterOf(nqp);
  std::vector<double> xqs((size_t)nqp * dim), nss((size_t)nqp * dim), xqns((size_t)nqp * dim);
  // Rows of the slave and master nodes only (a line pair's neighbour nodes have zero rows).
  Eigen::Matrix<double, 2 * nfn * dim, Face::Result::n, Eigen::RowMajor> Kr;
  const int rows = set_.unbiased ? nfn : 2 * nfn;  // nodes that receive force: slave (and master)
  const auto memoryOf = [&](int q, size_t gq) {
    PointMemory memory;
    if constexpr (Face::kFragments) memory = {xn ? &xqns[(size_t)q * dim] : nullptr, xn, (long)gq, &ignNew_[gq * kIgnoredSlots]};
    return memory;
  };
  for (int f = 0; f < nf; ++f) {
    if (!surf_->isActive(f)) continue;
    const int *fs = &surf_->faceNodes[(size_t)f * nfn];
    const int ps = surf_->faceParticle[f];
    for (int a = 0; a < nfn; ++a) xs[a] = &x[(size_t)fs[a] * dim], xsn[a] = xn ? &xn[(size_t)fs[a] * dim] : xs[a];
    c0 = Clock::now();
    for (int q = 0; q < nqp; ++q) {
      const double *N = &surf_->N[(size_t)q * nfn];
      double *xq = &xqs[(size_t)q * dim], *xqn = &xqns[(size_t)q * dim];
      Face::slavePoint(*surf_, q, xs, xq, &nss[(size_t)q * dim]);
      for (int d = 0; d < dim; ++d) xqn[d] = 0.0;
      if constexpr (Face::kFragments)
        for (int a = 0; a < nfn && xn; ++a)
          for (int d = 0; d < dim; ++d) xqn[d] += N[a] * xsn[a][d];
      masterOf[q] = findMaster<Face>(f, xq, &nss[(size_t)q * dim], x, proj[q], memoryOf(q, (size_t)f * nqp + q));
    }
    search += Clock::now() - c0;
    for (int q = 0; q < nqp; ++q) {
      const double *N = &surf_->N[(size_t)q * nfn];
      const double *xq = &xqs[(size_t)q * dim];
      const size_t gq = (size_t)f * nqp + q;
      const PointMemory memory = memoryOf(q, gq);
      typename Face::Projection &bp = proj[q];
      const int best = masterOf[q];
      double offset = 0.0;
      if constexpr (Face::kFragments)
        if (best >= 0) offset = startOverlap<Face>(gq, f, best, bp, x, xq, memory);
      offNew_[gq] = offset;
      offBodyNew_[gq] = offset > 0.0 ? surf_->body(best) : -1;
      bp.gap += offset;  // the gap the law sees
      const bool in = best >= 0 && bp.gap < 0.0;
      bodyNew_[gq] = in ? surf_->body(best) : -1;
      if (R && !lastIn_.empty()) {
        if (lastIn_[gq] >= 0 && (lastIn_[gq] != 0) != in && ++flips_[gq] >= kChatterFlips) held_[gq] = 1;
        lastIn_[gq] = in;
      }
      // Held by the chatter guard, or probed (a contact about to form, for the stiffness probe:
      // it adds to K only, so the probe's residual and results are those of the plain state).
      const bool near = !in && best >= 0 && bp.gap < set_.halo;
      const bool guarded = near && !held_.empty() && held_[gq];
      const bool probed = near && !guarded && probe_ && K;
      const bool held = guarded || probed;
      if (!in && !held) continue;
      if (guarded) res.frozen++;
      const int pm = surf_->faceParticle[best];
      const int *fm = &surf_->faceNodes[(size_t)best * nfn];
      for (int b = 0; b < nfn; ++b) xm[b] = &x[(size_t)fm[b] * dim], xmn[b] = xn ? &xn[(size_t)fm[b] * dim] : xm[b];
      const ContactLaw law = pairLaw(ps, pm);
      typename Face::Params prm = pairParams<Face>(gq, ps, pm, law, dampRate, held);
      prm.penOffset = offset;
      Face::stencil(*surf_, fs, best, idx);
      Face::evaluate(*surf_, best, x, idx, xs, xm, xsn, xmn, N, bp, prm, K != nullptr, pr);
      if (!pr.admissible) {
        res.admissible = false;
        if constexpr (Face::kFragments)
          PetscInfo(nullptr, "contact: face %d (particle %d, body %d) past the barrier of face %d (particle %d, body %d): penetration %g, halo %g\n",
                    f, ps, surf_->body(f), best, pm, surf_->body(best), pr.pen, law.t);
        else
          PetscInfo(nullptr, "contact: face %d (particle %d) past the barrier of face %d (particle %d): penetration %g, halo %g\n",
                    f, ps, best, pm, pr.pen, law.t);
        continue;
      }
      if (!probed) {
        recordPoint(gq, f, best, pm, law, prm.mu > 0.0, dampRate > 0.0, pr, res);
        for (int d = 0; d < nt && hasFriction_; ++d) tNew_[nt * gq + d] = Face::traction(pr)[d];
        if (R)
          for (int a = 0; a < rows; ++a)
            for (int d = 0; d < dim; ++d) R[(size_t)idx[a] * dim + d] += pr.f(dim * a + d);
      }
      if (K) {
        Kr = pr.K.template topRows<2 * nfn * dim>();
        PetscCall(MatSetValuesBlocked(K, rows, idx, nodes, idx, Kr.data(), ADD_VALUES));
      }
    }
  }
  searchTime_ += std::chrono::duration<double>(search).count();
  PetscFunctionReturn(0);
}

template <int dim>
template <class Face>
typename Face::Params ParticleContact<dim>::pairParams(size_t gq, int ps, int pm, const ContactLaw &law,
                                                       double dampRate, bool held) const
{
  constexpr int nt = Face::nt;
  typename Face::Params prm;
  prm.law = &law;
  prm.w = (set_.unbiased ? 1.0 : 0.5) * surf_->dS[gq];
  if (hasFriction_) {
    prm.mu = mu_[(size_t)mat_[ps] * nmat_ + mat_[pm]];
    prm.epsT = set_.frictionPenalty * law.k / law.t;
    double *tOld = Face::committedTraction(prm);
    for (int d = 0; d < nt; ++d) tOld[d] = mOld_[gq] == pm ? tOld_[nt * gq + d] : 0.0;  // history is relative to one master body
  }
  if (dampRate > 0.0) {
    prm.damp = dampRate;
    prm.penOld = mOld_[gq] == pm ? penOld_[gq] : 0.0;  // the rate of this contact only
  }
  if (set_.tangentRegularization > 0.0) prm.epsReg = set_.tangentRegularization * law.k / law.t;
  if (held) prm.mu = 0.0, prm.damp = 0.0, prm.epsReg = 0.0;  // an open held point: no tangential force
  return prm;
}

template <int dim>
template <class Pair>
void ParticleContact<dim>::recordPoint(size_t gq, int f, int best, int pm, const ContactLaw &law, bool frictional,
                                       bool rated, const Pair &pr, Result &res)
{
  gpPressure_[gq] = pr.p;
  res.active++;
  if (law.significant(pr.pen)) res.signature = res.signature * 1000003u + (std::uint64_t)(gq * 7919u + best + 1);
  res.energy += pr.energy;
  res.frictionDissipation += pr.dissipation;
  if (frictional) {
    // Stick/slip belongs to the active set, as for the rigid bodies: Newton's "active set
    // unchanged" acceptance test must see a point switching between them.
    if (pr.slipping) res.slipping++, res.signature = res.signature * 1000003u + 2;
    else res.sticking++;
  }
  res.maxPenetrationRatio = std::max(res.maxPenetrationRatio, law.penetrationRatio(pr.pen, surf_->h[f]));
  if (hasFriction_) mNew_[gq] = pm;
  if (set_.damping > 0.0) {
    penNew_[gq] = pr.pen, mNew_[gq] = pm;
    if (rated) {
      res.dampingDissipation += pr.dampingDissipation;
      res.dampingPotential += pr.dampingPotential;
      if (pr.clamped) res.dampingClamped++, res.signature = res.signature * 1000003u + 1;
    }
  }
}

template <int dim>
template <class Face>
int ParticleContact<dim>::findMaster(int f, const double *xq, const double *ns, const double *x,
                                     typename Face::Projection &bp, const PointMemory &memory) const
{
  broad_.query(xq, xq, cand_);
  int best = -1;
  if (memory.ignored) std::fill(memory.ignored, memory.ignored + kIgnoredSlots, -1);
  int nIgnored = 0;
  for (int g : cand_) {
    if (!allowed(f, g)) continue;
    const typename Face::Projection p = Face::project(*surf_, g, x, xq);
    if (!p.valid || Face::facing(p.n, ns) >= 0.0) continue;  // faces must oppose
    if constexpr (Face::kFragments) {
      if (fragmentRulesSkip<Face>(f, g, p, memory, nIgnored)) continue;
    } else if (p.gap <= -set_.halo && surf_->body(f) == surf_->body(g)) {
      continue;  // deeper than the halo behind a face of its own body (self-contact): the far side of it
    }
    if (best < 0 || Face::nearer(p, bp)) best = g, bp = p;
  }
  return best;
}

template <int dim>
template <class Face>
bool ParticleContact<dim>::fragmentRulesSkip(int f, int g, const typename Face::Projection &p,
                                             const PointMemory &memory, int &nIgnored) const
{
  const int bg = surf_->body(g), bgOld = faceBodyOld_[(size_t)g];
  const bool fragments = surf_->faceParticle[f] == surf_->faceParticle[g];
  const int *before = memory.gi >= 0 ? &ignOld_[(size_t)memory.gi * kIgnoredSlots] : nullptr;
  // Skips g, recording its body as ignored.
  auto ignore = [&]() {
    if (memory.ignored && nIgnored < kIgnoredSlots) memory.ignored[nIgnored++] = bg;
    return true;
  };
  // A point ignored inside a body at the committed state (by the rules below: between fragments
  // of one particle, or behind a released face) stays ignored while it is inside it: rising from
  // just past the halo barrier to just above it, it would otherwise become a contact at the
  // barrier, with an unbounded force, from a motion of nothing (measured on case 2 at
  // f_t = 20 MPa: a point at 1.0014 halos, ignored, came up to 0.99994 halos in one explicit step
  // and the kinetic energy rose by six orders). Between particles the barrier keeps points out:
  // only the released-face rule below ignores points there.
  // (Measured on the Brazilian disc in dynamic steps: when it split in two, the points ignored
  // inside the piece that was renumbered became contacts deep in the halo, and the contact energy
  // rose from 9e-5 to 0.015 N mm/mm in one step.)
  if (before && p.gap < 0.0 && std::find(before, before + kIgnoredSlots, bgOld) != before + kIgnoredSlots)
    return ignore();
  // A crack face released since the committed state (its link failed and opened) was inside its
  // particle until then: a point already deeper than half a halo behind it, or behind another
  // face from it, did not arrive through the halo, and a contact there would start with most of
  // the barrier's force from no motion at all. (The release check in Model::commit only keeps
  // points from being past the barrier.) Such a point is ignored, and stays so while inside (the
  // memory above), for any pair.
  if (!activeOld_.empty() && (!activeOld_[g] || !activeOld_[f]) && p.gap <= -kFragmentEntry * set_.halo)
    return ignore();
  // A point deeper than the halo behind a face of its own fragment is on the far side of it (a
  // piece a few elements thick), not in contact with it: the barrier keeps real contacts above
  // that depth (measured on the brittle impact: an outer face projected through its own
  // two-triangle fragment onto a crack face, gap -8 halos, and stopped the run). Separate
  // fragments of one particle are separate bodies: between them the barrier holds as between
  // particles.
  if (p.gap <= -set_.halo && surf_->body(f) == bg) return fragments ? ignore() : true;
  // A point can pass a barrier only by moving through the halo. One that is past it now but
  // was not within a halo of the face at the committed state (its projection was off the face,
  // or already as deep) has not pressed through it: the face has turned or slid onto it (faces of
  // two fragments meeting in a notch), and it is not a contact. Measured on case 2 at
  // f_t = 20 MPa: without this, a point of one fragment projected 1.3 halos deep onto the next
  // fragment's face as soon as it moved at all, and no increment could be taken.
  // Between fragments of one particle the rule applies from half the halo on: their faces meet
  // in notches, where a face end sliding onto a point put it 0.6 halos deep from nowhere (a
  // force jump of 8e5 MPa on case 2's brittle particles); a real contact there arrives through
  // the halo's first half, and one that was on the face within the halo at the committed state
  // stays. Between particles the halo itself is the threshold, so that a ductile scene's
  // contacts are never ignored before their barrier.
  const double entry = fragments ? kFragmentEntry * set_.halo : set_.halo;
  // Between fragments a new contact (the point was not in contact with this body at the
  // committed state) must start within the first tenth of the halo: an explicit step moves a
  // point by far less, so a deeper one did not arrive through the halo, and it would start with
  // the halo's potential at that depth, energy from nothing. A point just outside a fragment's
  // corner, in front of one face (its nearest master, not in contact) and below the plane of the
  // next, became a contact 0.97 halos deep on the next face as soon as the first stopped facing
  // it: measured on case 2 at f_t = 200 MPa, the kinetic energy jumped from 0.2 to 131 N mm/mm
  // within 100 explicit steps (the energy guard's stop at t = 0.55). With the bound at half a
  // halo, new contacts at 0.14, 0.27 and 0.44 halos put 0.2, 0.8 and 3.8 N mm/mm of contact
  // energy into single steps between t = 0.534 and 0.556 s, and energy_error reached 9.9%.
  // Self-contact of one body (a slot closing) is left out: its faces close in steps of any
  // size, also implicit ones (unit.solver_particle_contact, SelfContact).
  if (fragments && surf_->body(f) != bg && memory.gi >= 0 && bodyOld_[(size_t)memory.gi] != bgOld &&
      p.gap <= -kNewContactDepth * set_.halo)
    return ignore();
  if (p.gap <= -entry && memory.xqn) {
    const typename Face::Projection pn = Face::project(*surf_, g, memory.xn, memory.xqn);
    if (!pn.valid || pn.gap <= -set_.halo) return fragments ? ignore() : true;
  }
  return false;
}

template <int dim>
template <class Face>
double ParticleContact<dim>::startOverlap(size_t gq, int f, int g, const typename Face::Projection &p,
                                          const double *x, const double *xq, const PointMemory &memory) const
{
  if (p.gap >= 0.0 || memory.gi < 0) return 0.0;
  // A point keeps the overlap it started with while it stays inside the same body (as the memories
  // above), in contact or not, and the overlap shrinks with it as it rises.
  if (offBodyOld_[gq] >= 0 && offBodyOld_[gq] == faceBodyOld_[(size_t)g]) return std::min(offOld_[gq], -p.gap);
  // A new contact of a crack face released since the committed state (its link just failed), or
  // on one, may start inside the master: the released face was inside its particle, and next to
  // a kink of the crack it overlaps the other side's neighbouring face. Its law acts on the overlap
  // beyond the one it had at the committed state (or, not over the face then, beyond the one it
  // starts with), so its contact energy starts at zero, as LS-DYNA's IGNORE option tracks initial
  // penetrations. fragmentRulesSkip ignores the deeper such points (past half a halo). Measured
  // on the Brazilian disc in dynamic steps at the physical mass: released faces entered contact
  // 0.09 halos deep, 1.1e-5 N mm/mm each, and the energy error reached 18% within 430 rows.
  // Other new contacts between fragments keep their start unless they did not press in (below):
  // see docs/design.md ("Crack faces entering contact") for what the same offset for all of them
  // did there.
  const bool released = !activeOld_.empty() && (!activeOld_[f] || !activeOld_[g]);
  // A new contact (the point was not in contact with this body at the committed state) that is
  // deeper than it moved relative to the face did not press in through the halo: it was inside
  // already, or the face's end came over it. It was where no projection finds the surface that
  // holds it: in the mouth of a crack whose link is open but not yet failed (its flanks are not
  // contact faces), below a lip's face and nearer to the face across the mouth. Measured on case 2
  // at Table 1's f_t = 0.2 MPa, whose links open by up to 2 G_f / f_t = 0.02 mm (4 halos) before
  // they fail: hard particles' points in such mouths became contacts 0.44 and 0.79 halos deep
  // after 1e-7 and 4e-6 mm of motion, with 1.5 and 8.4 N mm/mm of contact energy in one explicit
  // step, and the energy guard stopped the run at density 0.82. Such a point feels, as a
  // released face's point does, only the overlap beyond the one it had at the committed state.
  // The tenth of a halo keeps out contacts whose projection merely turned with the face (the
  // halo's potential there is 4% of its value at 0.44 halos).
  // (Not before the first commit: a scene's initial overlaps are contacts from its start.)
  const int before = bodyOld_[gq];
  const bool unpressed = !released && memory.xqn && before != kBeforeCommit && before != faceBodyOld_[(size_t)g] &&
                         -p.gap > Face::relativeMotion(*surf_, g, p, x, memory.xn, xq, memory.xqn) +
                                      kNewContactDepth * set_.halo;
  if (!released && !unpressed) return 0.0;
  if (!memory.xqn) return -p.gap;
  const typename Face::Projection pn = Face::project(*surf_, g, memory.xn, memory.xqn);
  return pn.valid ? std::min(std::max(-pn.gap, 0.0), -p.gap) : -p.gap;
}

template <int dim>
double ParticleContact<dim>::contactWidth(const double *x) const
{
  return WithFaces<dim>(surf_->nfn, [&](auto face) { return contactMeasure<decltype(face)>(x); });
}

template <int dim>
template <class Face>
double ParticleContact<dim>::contactMeasure(const double *x) const
{
  constexpr int nfn = Face::nfn;
  const int nf = surf_->numFaces();
  buildBoxes(x, set_.halo);
  double measure = 0.0;
  for (int f = 0; f < nf; ++f) {
    if (!surf_->isActive(f)) continue;
    const int *fs = &surf_->faceNodes[(size_t)f * nfn];
    double ns[dim], g[nfn];
    Face::faceNormal(x, fs, ns);
    // Nodal gaps against the master found for each node, interpolated over the face and clipped
    // where negative (ContactGeometry.hh), as for the rigid bodies.
    bool any = false;
    for (int a = 0; a < nfn; ++a) {
      typename Face::Projection bp;
      const int m = findMaster<Face>(f, &x[(size_t)fs[a] * dim], ns, x, bp, PointMemory());
      g[a] = m >= 0 ? bp.gap : 1.0;
      any = any || (m >= 0 && bp.gap < 0.0);
    }
    if (any) measure += Face::negativeMeasure(x, fs, g);
  }
  return 0.5 * measure;  // both surfaces of a contact are slaves
}

template <int dim>
void ParticleContact<dim>::commit()
{
  if (set_.damping > 0.0) penOld_ = penNew_;
  ignOld_ = ignNew_;
  activeOld_ = surf_->active;
  bodyOld_ = bodyNew_;
  offOld_ = offNew_;
  offBodyOld_ = offBodyNew_;
  commitFaceBodies();
  if (!hasFriction_ && set_.damping <= 0.0) return;
  if (hasFriction_) tOld_ = tNew_;
  mOld_ = mNew_;
}

template <int dim>
void ParticleContact<dim>::candidatePairs(const double *x, double margin,
                                          std::vector<std::pair<int, int>> &pairs)
{
  pairs.clear();
  buildBoxes(x, margin);
  const int nf = surf_->numFaces();
  for (int f = 0; f < nf; ++f) {
    if (!surf_->isActive(f)) continue;
    broad_.query(&lo_[(size_t)f * dim], &hi_[(size_t)f * dim], cand_);
    for (int g : cand_)
      if (allowed(f, g)) pairs.emplace_back(f, g);
  }
}

template <int dim>
double ParticleContact<dim>::stepLimit(const double *x, const double *du, double tau)
{
  if (set_.law != ContactLawType::Halo) return 1.0;
  return WithFaces<dim>(surf_->nfn, [&](auto face) { return stepLimitFaces<decltype(face)>(x, du, tau); });
}

template <int dim>
template <class Face>
double ParticleContact<dim>::stepLimitFaces(const double *x, const double *du, double tau)
{
  constexpr int nfn = Face::nfn;
  const int nf = surf_->numFaces(), nqp = surf_->nqp;
  buildBoxes(x, set_.halo);
  double alpha = 1.0;
  const double *xs[nfn], *ds[nfn];
  for (int f = 0; f < nf; ++f) {
    if (!surf_->isActive(f)) continue;
    const int *fs = &surf_->faceNodes[(size_t)f * nfn];
    for (int a = 0; a < nfn; ++a) xs[a] = &x[(size_t)fs[a] * dim], ds[a] = &du[(size_t)fs[a] * dim];
    for (int q = 0; q < nqp; ++q) {
      double xq[dim], ns[dim], dq[dim] = {};
      Face::slavePoint(*surf_, q, xs, xq, ns);
      const double *N = &surf_->N[(size_t)q * nfn];
      for (int a = 0; a < nfn; ++a)
        for (int d = 0; d < dim; ++d) dq[d] += N[a] * ds[a][d];
      PointMemory memory;  // the bodies ignored at the committed state stay ignored
      if constexpr (Face::kFragments) memory.gi = (long)f * nqp + q;
      typename Face::Projection p;
      const int g = findMaster<Face>(f, xq, ns, x, p, memory);
      if (g < 0) continue;
      const size_t gq = (size_t)f * nqp + q;
      if (offBodyNew_[gq] == surf_->body(g)) p.gap += offNew_[gq];  // the barrier of the point's law
      // Linearised gap change along the step: n·(Δx_s − Δx_m(ξ)).
      const double dg = Face::gapChange(&surf_->faceNodes[(size_t)g * nfn], p, dq, du);
      if (dg >= 0.0 || p.gap + dg >= 0.0) continue;
      const double pen0 = std::max(-p.gap, 0.0), allowedPen = pen0 + tau * (set_.halo - pen0);
      if (-(p.gap + dg) <= allowedPen) continue;
      alpha = std::min(alpha, (p.gap + allowedPen) / (-dg));
    }
  }
  return std::max(alpha, 0.0);
}

template <int dim>
void ParticleContact<dim>::nodalPressure(std::vector<double> &p) const
{
  const int nf = surf_->numFaces(), nqp = surf_->nqp, nfn = surf_->nfn;
  for (int f = 0; f < nf; ++f) {
    double m = 0.0;
    for (int q = 0; q < nqp; ++q) m = std::max(m, gpPressure_[(size_t)f * nqp + q]);
    for (int a = 0; a < nfn; ++a) {
      const int n = surf_->faceNodes[(size_t)f * nfn + a];
      p[n] = std::max(p[n], m);
    }
  }
}

// Every per-point memory, committed and trial: a face skipped by an evaluation (released) keeps its
// trial entries, which the next commit copies.
#define COMPAX_PARTICLE_CONTACT_STATE(X) \
  X(tOld_) X(tNew_) X(mOld_) X(mNew_) X(penOld_) X(penNew_) X(ignOld_) X(ignNew_) X(activeOld_) X(bodyOld_) \
  X(bodyNew_) X(faceBodyOld_) X(offOld_) X(offNew_) X(offBodyOld_) X(offBodyNew_)

template <int dim>
void ParticleContact<dim>::save(StateArchive &a) const
{
#define COMPAX_PUT(m) a.put("particles." #m, m);
  COMPAX_PARTICLE_CONTACT_STATE(COMPAX_PUT)
#undef COMPAX_PUT
}

template <int dim>
PetscErrorCode ParticleContact<dim>::load(const StateArchive &a)
{
  PetscFunctionBeginUser;
  // Sizes are the set-up's, except activeOld_ (empty until a face is released).
#define COMPAX_GET(m) PetscCall(a.get("particles." #m, m));
  COMPAX_PARTICLE_CONTACT_STATE(COMPAX_GET)
#undef COMPAX_GET
  PetscFunctionReturn(0);
}

#undef COMPAX_PARTICLE_CONTACT_STATE

template class ParticleContact<2>;
template class ParticleContact<3>;

}  // namespace compax
