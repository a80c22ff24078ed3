#include "solver/fracture/CohesiveZone.hh"

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "utils/Format.hh"

namespace compax {

namespace {

// One Gauss point of a link: nodal coordinates xv (side A's nfn nodes, then B's facing nodes),
// shape values N and parameter derivatives dN; returns the normal and tangential openings.
template <class S, int nfn>
void LinkOpening(const S (*xv)[2], const double *N, const double *dN, S &dn, S &ds, S *nrm, S *tau)
{
  S xa[2] = {S(0.0), S(0.0)}, xb[2] = {S(0.0), S(0.0)}, tg[2] = {S(0.0), S(0.0)};
  for (int a = 0; a < nfn; ++a)
    for (int d = 0; d < 2; ++d) {
      xa[d] += N[a] * xv[a][d];
      xb[d] += N[a] * xv[nfn + a][d];
      tg[d] += 0.5 * dN[a] * (xv[a][d] + xv[nfn + a][d]);
    }
  using std::sqrt;
  const S len = sqrt(tg[0] * tg[0] + tg[1] * tg[1]);
  tau[0] = tg[0] / len, tau[1] = tg[1] / len;
  nrm[0] = tau[1], nrm[1] = -tau[0];  // out of side A (A lies on the left of its face)
  const S D0 = xb[0] - xa[0], D1 = xb[1] - xa[1];
  dn = D0 * nrm[0] + D1 * nrm[1];
  ds = D0 * tau[0] + D1 * tau[1];
}

// Whether the two sides of a link have turned 90 degrees or more against each other at any of its
// nqp Gauss points: their tangents x_A'(ξ) and x_B'(ξ) no longer point the same way.
template <int nfn>
bool SidesTurned(const double (*xv)[2], const SurfaceMesh &s)
{
  for (int q = 0; q < s.nqp; ++q) {
    const double *dN = &s.dN[(size_t)q * nfn];
    double ta[2] = {0.0, 0.0}, tb[2] = {0.0, 0.0};
    for (int a = 0; a < nfn; ++a)
      for (int d = 0; d < 2; ++d) ta[d] += dN[a] * xv[a][d], tb[d] += dN[a] * xv[nfn + a][d];
    if (ta[0] * tb[0] + ta[1] * tb[1] <= 0.0) return true;
  }
  return false;
}

}  // namespace

template <int dim>
PetscErrorCode CohesiveZone<dim>::setup(MPI_Comm comm, const Discretization<dim> *disc,
                                        const std::vector<CohesiveLaw> &particleLaw,
                                        const std::vector<double> &particleE, double stiffness,
                                        SurfaceListener *surface)
{
  PetscFunctionBeginUser;
  disc_ = disc;
  surface_ = surface;
  const SurfaceMesh &s = disc->surface();
  const int nl = disc->numLinks(), nqp = s.nqp;
  laws_.resize(nl);
  w_.resize((size_t)nl * nqp);
  std::vector<double> K0max(particleLaw.size(), 0.0);
  for (int l = 0; l < nl; ++l) {
    const int fA = disc->linkFaces()[2 * l], k = s.faceParticle[fA];
    CohesiveLaw law = particleLaw[k];
    law.K0 = stiffness * particleE[k] / s.h[fA];
    K0max[k] = std::max(K0max[k], law.K0);
    laws_[l] = law;
    for (int q = 0; q < nqp; ++q) w_[(size_t)l * nqp + q] = s.dS[(size_t)fA * nqp + q];
  }
  // The softening branch must exist at every link: δc > δ0, i.e. G_f > f_t²/(2 K0), worst at the
  // stiffest (shortest) link.
  for (size_t k = 0; k < K0max.size(); ++k) {
    const CohesiveLaw &law = particleLaw[k];
    if (K0max[k] == 0.0 || 2.0 * law.Gf / law.ft > law.ft / K0max[k]) continue;
    const std::string need = FormatReals({law.ft * law.ft / (2 * K0max[k])});
    PetscCheck(false, comm, PETSC_ERR_USER_INPUT,
               "particle %d: fracture energy %s N mm/mm^2 is below f_t^2/(2 K0) = %s, the elastic energy of its "
               "stiffest link at the tensile strength: raise it or lower -fracture_stiffness",
               (int)k, FormatReals({law.Gf}).c_str(), need.c_str());
  }
  kOld_.assign((size_t)nl * nqp, 0.0);
  kNew_ = kOld_;
  shearOld_ = kOld_;
  shearNew_ = kOld_;
  failed_.assign(nl, 0);
  released_.assign(nl, 0);
  turned_.assign(nl, 0);
  turnedDissipation_.assign(nl, 0.0);
  linkStoredOld_.assign(nl, 0.0);
  linkStoredNew_.assign(nl, 0.0);
  brittleCell_.assign(disc->numCells(), 0);
  for (int l = 0; l < nl; ++l) brittleCell_[disc->linkCells()[2 * l]] = brittleCell_[disc->linkCells()[2 * l + 1]] = 1;
  // A face's cell through its first node: in a split particle every node belongs to one cell; in
  // an unsplit one any of its cells gives the particle's single fragment.
  {
    const int nen = disc->nodesPerCell();
    std::vector<int> nodeCell(disc->numNodes(), -1);
    for (int c = 0; c < disc->numCells(); ++c)
      for (int a = 0; a < nen; ++a) nodeCell[disc->cellNodes()[(size_t)c * nen + a]] = c;
    faceCell_.resize(s.numFaces());
    for (int f = 0; f < s.numFaces(); ++f) faceCell_[f] = nodeCell[s.faceNodes[(size_t)f * s.nfn]];
  }
  findFragments();
  updateBodies();
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode CohesiveZone<dim>::evaluate(const double *x, double *R, Mat K, Result &res)
{
  PetscFunctionBeginUser;
  res = Result();
  if (disc_->surface().nfn == 2) PetscCall(evaluateT<2>(x, R, K, res));
  else PetscCall(evaluateT<3>(x, R, K, res));
  trialStored_ = res.stored;
  PetscFunctionReturn(0);
}

template <int dim>
template <int nfn>
PetscErrorCode CohesiveZone<dim>::evaluateT(const double *x, double *R, Mat K, Result &res)
{
  constexpr int nn = 2 * nfn, nd = 2 * nn;
  using Vd = Eigen::Matrix<double, nd, 1>;
  using Md = Eigen::Matrix<double, nd, nd, Eigen::RowMajor>;
  // First-order automatic differentiation gives the gradients of δn and δs with respect to the
  // nd coordinates (the forces); nested, also their Hessians (the tangent's frame terms).
  using A1 = Eigen::AutoDiffScalar<Vd>;
  using A2 = Eigen::AutoDiffScalar<Eigen::Matrix<A1, nd, 1>>;
  const SurfaceMesh &s = disc_->surface();
  const int nl = disc_->numLinks(), nqp = s.nqp;
  const int *LN = disc_->linkNodes().data();
  Md Ke, Hn, Hs;
  Vd fe, gn, gs;
  PetscInt idx[nn];
  PetscFunctionBeginUser;
  for (int l = 0; l < nl; ++l) {
    if (released_[l]) continue;
    const int *nodes = &LN[(size_t)l * nn];
    const CohesiveLaw &law = laws_[l];
    if (turned_[l] || turnedAt<nfn>(l, x)) {
      // A link whose sides turned against each other holds nothing (see turnedAt): no force, no
      // stiffness, no stored energy; what it stored at the committed state is dissipated.
      for (int q = 0; q < nqp; ++q) {
        const size_t gq = (size_t)l * nqp + q;
        kNew_[gq] = kOld_[gq], shearNew_[gq] = shearOld_[gq];
      }
      linkStoredNew_[l] = 0.0;
      res.dissipation += turned_[l] ? turnedDissipation_[l] : committedLoss(l);
      continue;
    }
    double linkStored = 0.0;
    fe.setZero();
    if (K) Ke.setZero();
    for (int q = 0; q < nqp; ++q) {
      const size_t gq = (size_t)l * nqp + q;
      const double *N = &s.N[(size_t)q * nfn], *dN = &s.dN[(size_t)q * nfn];
      const double w = w_[gq];
      double dnv, dsv;
      // The probe needs no Hessians (it replaces the links' tangent by K0 I).
      if (K && !probe_) {
        A2 xv[nn][2], dn, ds, n[2], tau[2];
        for (int a = 0; a < nn; ++a)
          for (int d = 0; d < 2; ++d) {
            const int i = 2 * a + d;
            xv[a][d].value() = A1(x[(size_t)nodes[a] * dim + d], nd, i);
            xv[a][d].derivatives().setZero();
            xv[a][d].derivatives()(i) = A1(1.0);
          }
        LinkOpening<A2, nfn>(xv, N, dN, dn, ds, n, tau);
        dnv = dn.value().value(), dsv = ds.value().value();
        for (int i = 0; i < nd; ++i) {
          gn(i) = dn.derivatives()(i).value(), gs(i) = ds.derivatives()(i).value();
          Hn.row(i) = dn.derivatives()(i).derivatives().transpose();
          Hs.row(i) = ds.derivatives()(i).derivatives().transpose();
        }
      } else {
        // Forces only (explicit steps, residuals): the gradients in closed form, 4x cheaper than
        // the automatic ones (measured on case 2, brittle). With the gap Δ = x_B − x_A and the
        // mid-line tangent t (τ = t/|t|, n = (τ_y, −τ_x)), dn = Δ·n and ds = Δ·τ, and a change dt
        // turns the frame by (n·dt)/|t|: d(dn) = n·dΔ − ds (n·dt)/|t|, d(ds) = τ·dΔ + dn (n·dt)/|t|.
        double xv[nn][2], n[2], tau[2];
        for (int a = 0; a < nn; ++a)
          for (int d = 0; d < 2; ++d) xv[a][d] = x[(size_t)nodes[a] * dim + d];
        LinkOpening<double, nfn>(xv, N, dN, dnv, dsv, n, tau);
        double tg[2] = {0.0, 0.0};
        for (int a = 0; a < nfn; ++a)
          for (int d = 0; d < 2; ++d) tg[d] += 0.5 * dN[a] * (xv[a][d] + xv[nfn + a][d]);
        const double len = std::sqrt(tg[0] * tg[0] + tg[1] * tg[1]);
        for (int a = 0; a < nn; ++a) {
          const double sgn = a < nfn ? -1.0 : 1.0, Na = sgn * N[a % nfn], rot = 0.5 * dN[a % nfn] / len;
          for (int d = 0; d < 2; ++d) {
            gn(2 * a + d) = Na * n[d] - dsv * rot * n[d];
            gs(2 * a + d) = Na * tau[d] + dnv * rot * n[d];
          }
        }
      }
      // Φ = Φn(δn) + ½ S_old δs² (materials/CohesiveLaw.hh): forces are its gradient, the tangent
      // its Hessian, frame rotation included (symmetric).
      const double kOld = kOld_[gq], S = law.secant(kOld);
      const CohesiveLaw::Normal nr = law.normal(dnv, kOld);
      kNew_[gq] = nr.kNew;
      fe += w * (nr.t * gn + S * dsv * gs);
      if (K) Ke += w * (nr.k * gn * gn.transpose() + S * gs * gs.transpose() + nr.t * Hn + S * dsv * Hs);
      // Damage growing under slip releases the slip's elastic energy ½ (S_old − S_new) δs²: it is
      // dissipated too (the closed form of the law counts the normal part only).
      shearNew_[gq] = shearOld_[gq] + 0.5 * (S - law.secant(nr.kNew)) * dsv * dsv;
      linkStored += law.stored(dnv, dsv, kOld, nr.kNew) * w;
      res.potential += (nr.phi + 0.5 * S * dsv * dsv) * w;
      res.dissipation += (law.dissipation(nr.kNew) + shearNew_[gq]) * w;
    }
    res.stored += linkStored;
    linkStoredNew_[l] = linkStored;
    if (K && probe_) {
      // K0 (n n^T + τ τ^T) = K0 I on the relative displacement of the two sides.
      Ke.setZero();
      for (int q = 0; q < nqp; ++q) {
        const double *N = &s.N[(size_t)q * nfn], kw = law.K0 * w_[(size_t)l * nqp + q];
        for (int a = 0; a < nn; ++a)
          for (int b = 0; b < nn; ++b) {
            const double sa = a < nfn ? -1.0 : 1.0, sb = b < nfn ? -1.0 : 1.0;
            const double v = sa * sb * N[a % nfn] * N[b % nfn] * kw;
            for (int d = 0; d < 2; ++d) Ke(2 * a + d, 2 * b + d) += v;
          }
      }
    }
    if (R)
      for (int a = 0; a < nn; ++a)
        for (int d = 0; d < 2; ++d) R[(size_t)nodes[a] * dim + d] += fe(2 * a + d);
    if (K) {
      for (int a = 0; a < nn; ++a) idx[a] = nodes[a];
      PetscCall(MatSetValuesBlocked(K, nn, idx, nn, idx, Ke.data(), ADD_VALUES));
    }
  }
  // Released links dissipated G_f in full (those that turned, what they had when they turned): the
  // total counts them too.
  for (int l = 0; l < nl; ++l)
    if (released_[l] && turned_[l]) res.dissipation += turnedDissipation_[l];
    else if (released_[l])
      for (int q = 0; q < nqp; ++q)
        res.dissipation += (laws_[l].Gf + shearOld_[(size_t)l * nqp + q]) * w_[(size_t)l * nqp + q];
  PetscFunctionReturn(0);
}

template <int dim>
template <int nfn>
bool CohesiveZone<dim>::turnedAt(int l, const double *x) const
{
  const int *nodes = &disc_->linkNodes()[(size_t)l * 2 * nfn];
  double xv[2 * nfn][2];
  for (int a = 0; a < 2 * nfn; ++a)
    for (int d = 0; d < 2; ++d) xv[a][d] = x[(size_t)nodes[a] * dim + d];
  return SidesTurned<nfn>(xv, disc_->surface());
}

template <int dim>
double CohesiveZone<dim>::committedLoss(int l) const
{
  const int nqp = disc_->surface().nqp;
  double e = linkStoredOld_[l];
  for (int q = 0; q < nqp; ++q) {
    const size_t gq = (size_t)l * nqp + q;
    e += (laws_[l].dissipation(kOld_[gq]) + shearOld_[gq]) * w_[gq];
  }
  return e;
}

template <int dim>
template <int nfn>
void CohesiveZone<dim>::openings(int l, const double *x, double *dnq) const
{
  const SurfaceMesh &s = disc_->surface();
  const int *nodes = &disc_->linkNodes()[(size_t)l * 2 * nfn];
  double xv[2 * nfn][2], ds, n[2], tau[2];
  for (int a = 0; a < 2 * nfn; ++a)
    for (int d = 0; d < 2; ++d) xv[a][d] = x[(size_t)nodes[a] * dim + d];
  for (int q = 0; q < s.nqp; ++q)
    LinkOpening<double, nfn>(xv, &s.N[(size_t)q * nfn], &s.dN[(size_t)q * nfn], dnq[q], ds, n, tau);
}

template <int dim>
void CohesiveZone<dim>::commit(const double *x, int &newlyFailed)
{
  const int nl = disc_->numLinks(), nqp = disc_->surface().nqp;
  newlyFailed = 0;
  // Links that turned in this step, with the committed state's energies (before the update).
  for (int l = 0; l < nl; ++l)
    if (!released_[l] && !turned_[l] && (disc_->surface().nfn == 2 ? turnedAt<2>(l, x) : turnedAt<3>(l, x))) {
      turnedDissipation_[l] = committedLoss(l);
      turned_[l] = 1;
      PetscInfo(nullptr, "cohesive: link %d turned (committed stored %g, dissipated %g N mm/mm)\n", l,
                linkStoredOld_[l], turnedDissipation_[l] - linkStoredOld_[l]);
      if (!failed_[l]) failed_[l] = 1, newlyFailed++;
    }
  kOld_ = kNew_;
  shearOld_ = shearNew_;
  linkStoredOld_ = linkStoredNew_;
  std::vector<double> dn(nqp);
  std::vector<int> ready;  // failed links, open at every point (or turned): their faces may join contact
  for (int l = 0; l < nl; ++l) {
    if (turned_[l] && !released_[l]) {
      ready.push_back(l);
      continue;
    }
    bool all = true;
    for (int q = 0; q < nqp; ++q) all = all && laws_[l].failed(kOld_[(size_t)l * nqp + q]);
    if (all && !failed_[l]) failed_[l] = 1, newlyFailed++;
    if (!failed_[l] || released_[l]) continue;
    if (disc_->surface().nfn == 2) openings<2>(l, x, dn.data());
    else openings<3>(l, x, dn.data());
    if (*std::min_element(dn.begin(), dn.end()) >= 0.0) ready.push_back(l);
  }
  // The faces join the contact surfaces unless another surface is already deep in them (then
  // the link stays, resisting closure, and is tried again at the next accepted state). All ready
  // links are tried together first, and one by one only if that fails: each try is a contact
  // evaluation of the whole model (measured on case 3, 25 brittle discs: tens of releases a step).
  auto release = [&](int l, bool on) {
    surface_->setFaceActive(disc_->linkFaces()[2 * l], on);
    surface_->setFaceActive(disc_->linkFaces()[2 * l + 1], on);
    released_[l] = on;
  };
  if (!ready.empty()) {
    for (int l : ready) release(l, true);
    PetscInfo(nullptr, "cohesive: releasing %d links\n", (int)ready.size());
    updateBodies();
    if (!surface_->releaseAdmissible()) {
      for (int l : ready) release(l, false);
      for (int l : ready) {
        release(l, true);
        updateBodies();
        if (!surface_->releaseAdmissible()) {
          release(l, false);
          PetscInfo(nullptr, "cohesive: link %d not released (a surface is deep in its faces)\n", l);
        }
      }
      updateBodies();
    }
  }
  dissipationN_ = 0.0;
  for (int l = 0; l < nl; ++l) {
    if (turned_[l]) {
      dissipationN_ += turnedDissipation_[l];
      continue;
    }
    for (int q = 0; q < nqp; ++q)
      dissipationN_ += ((released_[l] ? laws_[l].Gf : laws_[l].dissipation(kOld_[(size_t)l * nqp + q])) +
                        shearOld_[(size_t)l * nqp + q]) * w_[(size_t)l * nqp + q];
  }
  failedCount_ += newlyFailed;
  storedN_ = trialStored_;
  if (newlyFailed) findFragments();
}

template <int dim>
std::vector<int> CohesiveZone<dim>::pieceRoots(const std::vector<char> &cut) const
{
  // Union–find over the cells: cells of a particle without links (not brittle) are one piece;
  // brittle cells join over the links that are not cut.
  const int nc = disc_->numCells(), nl = disc_->numLinks();
  std::vector<int> parent(nc);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  auto join = [&](int a, int b) {
    a = root(a), b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  const std::vector<int> &cp = disc_->cellParticle();
  std::vector<int> firstCell(disc_->numParticles(), -1);
  for (int c = 0; c < nc; ++c) {
    if (firstCell[cp[c]] < 0) firstCell[cp[c]] = c;
    if (!brittleCell_[c]) join(c, firstCell[cp[c]]);
  }
  for (int l = 0; l < nl; ++l)
    if (!cut[l]) join(disc_->linkCells()[2 * l], disc_->linkCells()[2 * l + 1]);
  for (int c = 0; c < nc; ++c) parent[c] = root(c);
  return parent;
}

template <int dim>
void CohesiveZone<dim>::findFragments()
{
  // Fragments: pieces over the links that have not failed.
  const std::vector<int> roots = pieceRoots(failed_);
  const int nc = disc_->numCells();
  const std::vector<int> &cp = disc_->cellParticle();
  fragment_.assign(nc, -1);
  std::vector<int> id(nc, -1), pieces(disc_->numParticles(), 0);
  int next = 0;
  brittlePieces_ = 0;
  for (int c = 0; c < nc; ++c) {
    const int r = roots[c];
    if (id[r] < 0) {
      id[r] = next++;
      if (brittleCell_[c]) brittlePieces_++, pieces[cp[c]]++;
    }
    fragment_[c] = id[r];
  }
  brokenParticles_ = 0;
  for (int p : pieces) brokenParticles_ += p > 1;
}

template <int dim>
bool CohesiveZone<dim>::damageGrows() const
{
  const int nl = disc_->numLinks(), nqp = disc_->surface().nqp;
  for (int l = 0; l < nl; ++l) {
    if (released_[l]) continue;
    for (int q = 0; q < nqp; ++q) {
      const size_t gq = (size_t)l * nqp + q;
      if (laws_[l].damage(kNew_[gq]) > laws_[l].damage(kOld_[gq])) return true;
    }
  }
  return false;
}

template <int dim>
void CohesiveZone<dim>::updateBodies()
{
  // The bodies contact tells apart: pieces over the links not yet released (a failed link whose
  // faces are not in contact still holds its two sides in one body). So a piece becomes a body of
  // its own only together with its crack faces, and the release's admissibility check sees both:
  // with bodies from failed links, points that were legitimately behind a face of their own piece
  // were past a barrier the moment the piece split off, and no increment could be taken.
  const std::vector<int> roots = pieceRoots(released_);
  std::vector<int> body(faceCell_.size());
  for (size_t f = 0; f < body.size(); ++f) body[f] = roots[faceCell_[f]];
  surface_->setFaceBodies(std::move(body));
}

template <int dim>
void CohesiveZone<dim>::cellDamage(std::vector<double> &d) const
{
  const int nl = disc_->numLinks(), nqp = disc_->surface().nqp;
  d.assign(disc_->numCells(), 0.0);
  for (int l = 0; l < nl; ++l) {
    double m = released_[l] || turned_[l] ? 1.0 : 0.0;
    for (int q = 0; q < nqp && !released_[l]; ++q) m = std::max(m, laws_[l].damage(kOld_[(size_t)l * nqp + q]));
    for (int side = 0; side < 2; ++side) {
      const int c = disc_->linkCells()[2 * l + side];
      d[c] = std::max(d[c], m);
    }
  }
}

template <int dim>
void CohesiveZone<dim>::fragmentSizes(std::vector<std::pair<int, double>> &out) const
{
  const int nc = disc_->numCells(), nqp = disc_->quadraturePoints();
  std::vector<double> area;
  std::vector<int> particle;
  for (int c = 0; c < nc; ++c) {
    if (!brittleCell_[c]) continue;
    const int f = fragment_[c];
    if ((int)area.size() <= f) area.resize(f + 1, 0.0), particle.resize(f + 1, -1);
    for (int q = 0; q < nqp; ++q) area[f] += disc_->wdetJ()[(size_t)c * nqp + q];
    particle[f] = disc_->cellParticle()[c];
  }
  out.clear();
  for (size_t f = 0; f < area.size(); ++f)
    if (particle[f] >= 0) out.emplace_back(particle[f], area[f]);
  std::sort(out.begin(), out.end(), [](const auto &a, const auto &b) { return a.second > b.second; });
}

template <int dim>
void CohesiveZone<dim>::save(StateArchive &a) const
{
  a.put("cohesive.k", kOld_);
  a.put("cohesive.shear", shearOld_);
  a.put("cohesive.stored", linkStoredOld_);
  a.put("cohesive.failed", failed_);
  a.put("cohesive.released", released_);
  a.put("cohesive.turned", turned_);
  a.put("cohesive.turned_dissipation", turnedDissipation_);
  a.put("cohesive.fragment", fragment_);
  a.put("cohesive.scalars", std::vector<double>{dissipationN_, storedN_, trialStored_});
  a.put("cohesive.counts", std::vector<int>{failedCount_, brittlePieces_, brokenParticles_});
}

template <int dim>
PetscErrorCode CohesiveZone<dim>::load(const StateArchive &a)
{
  std::vector<double> s;
  std::vector<int> c;
  PetscFunctionBeginUser;
  PetscCall(a.get("cohesive.k", kOld_, kOld_.size()));
  PetscCall(a.get("cohesive.shear", shearOld_, shearOld_.size()));
  PetscCall(a.get("cohesive.stored", linkStoredOld_, linkStoredOld_.size()));
  kNew_ = kOld_, shearNew_ = shearOld_, linkStoredNew_ = linkStoredOld_;
  PetscCall(a.get("cohesive.failed", failed_, failed_.size()));
  PetscCall(a.get("cohesive.released", released_, released_.size()));
  PetscCall(a.get("cohesive.turned", turned_, turned_.size()));
  PetscCall(a.get("cohesive.turned_dissipation", turnedDissipation_));
  PetscCall(a.get("cohesive.fragment", fragment_, fragment_.size()));
  PetscCall(a.get("cohesive.scalars", s, 3));
  dissipationN_ = s[0], storedN_ = s[1], trialStored_ = s[2];
  PetscCall(a.get("cohesive.counts", c, 3));
  failedCount_ = c[0], brittlePieces_ = c[1], brokenParticles_ = c[2];
  PetscFunctionReturn(0);
}

template class CohesiveZone<2>;
template class CohesiveZone<3>;

}  // namespace compax
