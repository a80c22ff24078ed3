#include "solver/model/Model.hh"

#include <petsctime.h>

#include <algorithm>
#include <set>

#include "materials/MaterialRegistry.hh"

namespace compax {

namespace {
PetscLogEvent evAssembly = 0, evContact = 0;
PetscErrorCode RegisterEvents()
{
  static bool done = false;
  PetscClassId id;
  PetscFunctionBeginUser;
  if (done) PetscFunctionReturn(0);
  PetscCall(PetscClassIdRegister("compax", &id));
  PetscCall(PetscLogEventRegister("cxAssembly", id, &evAssembly));
  PetscCall(PetscLogEventRegister("cxContact", id, &evContact));
  done = true;
  PetscFunctionReturn(0);
}
}  // namespace

template <int dim>
Model<dim>::~Model()
{
  if (Un_) VecDestroy(&Un_);
}

template <int dim>
PetscErrorCode Model<dim>::setup(MPI_Comm comm, const Scene &scene, const ModelSettings &settings)
{
  PetscFunctionBeginUser;
  PetscCall(RegisterEvents());
  kin_ = settings.kinematics;
  PetscOptionsBegin(comm, "", "Assembly", "solver");
  PetscCall(PetscOptionsBool("-assembly_cached_positions",
                             "Add cell tangents straight into the matrix's value array at places found once per "
                             "nonzero pattern (sequential AIJ; false: MatSetValuesBlocked)",
                             nullptr, cachedPositions_, &cachedPositions_, nullptr));
  PetscOptionsEnd();
  // Every defined material is created (and so validated), used or not.
  materials_.clear();
  for (const std::string &name : scene.materials) {
    std::unique_ptr<Material<dim>> m;
    PetscCall(CreateMaterial<dim>(comm, name, m));
    materials_.push_back(std::move(m));
  }
  particleMaterial_.clear();
  for (const ParticleDesc &p : scene.particles) {
    const auto it = std::find(scene.materials.begin(), scene.materials.end(), p.material);
    particleMaterial_.push_back((int)(it - scene.materials.begin()));
  }
  bodies_.assign(scene.rigidBodies.size(), RigidBody<dim>());
  for (size_t b = 0; b < bodies_.size(); ++b)
    PetscCall(bodies_[b].setFromOptions(comm, scene.rigidBodies[b]));

  // Brittle particles are split at their interior edges into cohesive links.
  std::vector<char> brittle(scene.particles.size(), 0);
  bool anyBrittle = false;
  for (size_t k = 0; k < brittle.size(); ++k) {
    brittle[k] = materials_[particleMaterial_[k]]->tensileStrength() > 0.0;
    anyBrittle = anyBrittle || brittle[k];
  }
  PetscCall(disc_.create(comm, scene, settings.mesh, settings.contact.quadrature,
                         anyBrittle ? brittle : std::vector<char>()));
  if (anyBrittle) {
    std::vector<CohesiveLaw> laws(brittle.size());
    std::vector<double> E(brittle.size());
    for (size_t k = 0; k < brittle.size(); ++k) {
      const Material<dim> &m = *materials_[particleMaterial_[k]];
      laws[k].ft = m.tensileStrength();
      laws[k].Gf = m.fractureEnergy();
      E[k] = m.youngsModulus();
    }
    PetscCall(cohesive_.setup(comm, &disc_, laws, E, settings.fracture.stiffness));
  }
  const int nc = disc_.numCells(), nqp = disc_.quadraturePoints();
  cellMaterial_.resize(nc);
  points_.histOffset.resize(nc);
  points_.histSize.resize(nc);
  size_t off = 0;
  for (int c = 0; c < nc; ++c) {
    cellMaterial_[c] = materials_[particleMaterial_[disc_.cellParticle()[c]]].get();
    points_.histOffset[c] = (int)off;
    points_.histSize[c] = cellMaterial_[c]->historySize();
    off += (size_t)nqp * points_.histSize[c];
  }
  points_.histOld.assign(off, 0.0);
  for (int c = 0; c < nc; ++c)
    for (int q = 0; q < nqp && points_.histSize[c]; ++q)
      cellMaterial_[c]->initHistory(&points_.histOld[points_.histOffset[c] + (size_t)q * points_.histSize[c]]);
  points_.histNew = points_.histOld;
  points_.stress.assign((size_t)nc * nqp * 6, 0.0);
  points_.yielded.assign((size_t)nc * nqp, 0);

  // Contact laws: k proportional to the particle's Young's modulus, halo a fraction of the
  // surface element size (the paper's stable settings).
  std::vector<ContactLaw> laws(scene.particles.size());
  for (size_t k = 0; k < laws.size(); ++k) {
    laws[k].type = settings.contact.law;
    laws[k].k = settings.contact.penalty * materials_[particleMaterial_[k]]->youngsModulus();
    laws[k].t = settings.contact.halo * settings.mesh.contactSize();
  }
  rigid_.setup(&disc_.surface(), &bodies_, laws, settings.contact.friction_penalty, settings.contact.damping);
  // Particle–particle contact, when particles can meet: several particles, or self-contact (of
  // the fragments of a brittle particle, or asked for).
  const bool particleContact = scene.particles.size() > 1 || settings.contact.self || anyBrittle;
  if (particleContact) {
    typename ParticleContact<dim>::Settings ps;
    ps.law = settings.contact.law;
    ps.penalty = settings.contact.penalty;
    ps.halo = settings.contact.halo * settings.mesh.contactSize();
    ps.frictionPenalty = settings.contact.friction_penalty;
    ps.selfContact = settings.contact.self;
    if (anyBrittle) ps.selfParticle = brittle;
    ps.unbiased = settings.contact.unbiased;
    ps.tangentRegularization = settings.contact.tangent_regularization;
    ps.damping = settings.contact.damping;
    std::vector<double> pE(scene.particles.size());
    for (size_t k = 0; k < pE.size(); ++k) pE[k] = materials_[particleMaterial_[k]]->youngsModulus();
    particles_.setup(&disc_.surface(), ps, pE, particleMaterial_, settings.contact.particleFriction,
                     (int)materials_.size());
    // Pairs within one surface element of each other may touch within a step.
    pairMargin_ = settings.mesh.h_surface + ps.halo;
  }

  // Regularisation: a spring from each node to its last accepted position, of stiffness
  // α·E/L² per unit volume (L the particle diameter). It removes the rigid-body modes of
  // particles that float or touch at one point; at a converged step it exerts α·E/L²·Δu, so its
  // effect on equilibrium is of relative order α (checked by a test).
  // It and the stabilisation below act per node with the weight E/L²·V (V the node's volume). The
  // spring keeps its own order of operations: the symmetric mixture cell's isostatic path is a
  // bifurcation point, and a last-bit change of the springs there broke σx = σy by 12% (measured).
  std::vector<double> weight(disc_.numNodes());
  regSpring_.resize(weight.size());
  for (int n = 0; n < disc_.numNodes(); ++n) {
    const int k = disc_.nodeParticle()[n];
    const double L = 2.0 * scene.particles[k].radius, E = materials_[particleMaterial_[k]]->youngsModulus();
    weight[n] = E / (L * L) * disc_.nodeVolume()[n];
    regSpring_[n] = settings.regularization * E / (L * L) * disc_.nodeVolume()[n];
  }
  // Viscous stabilisation (as Abaqus' *STATIC, STABILIZE): a dashpot c = η·E/L²·V·T per node
  // (T the load duration), which a step of length Δt sees as a spring c/Δt to its last accepted
  // position. Why a dashpot and not a larger spring: at a lost static path (the case-1 columns of
  // frictionless discs buckle sideways near density 0.80: the failing Newton correction is a
  // lateral slide of the disc contacts, 3.4e-4 mm against 1e-7 mm of step motion) the load steps
  // shrink, and c/Δt then grows until it outweighs the negative stiffness of the unstable mode, so
  // Newton converges again and the mode creeps on at the rate the dashpots allow. On a stable path
  // the force is c times the velocity, a drag of about η·E/L²·V·T·v / F (measured 0.017% of the
  // force on the soft plastic disc at η = 1e-6: tests/integration/test_stabilization.py).
  stabWeight_ = weight;
  stabTime_ = settings.t_end;
  for (const auto &b : bodies_)
    if (settings.t_end <= 0.0) stabTime_ = std::max(stabTime_, b.endTime());
  setStabilization(settings.stabilization);
  stabilized_ = settings.stabilization > 0.0;
  PetscCall(createVector(&Un_));
  forceN_.assign(bodies_.size(), BodyVec::Zero());
  particleForceN_.assign(bodies_.size() * scene.particles.size(), BodyVec::Zero());
  time_ = timeN_ = 0.0;
  // The initial configuration must be admissible: nothing may start past a halo barrier.
  PetscCall(currentCoordinates(Un_, x_));
  typename RigidContact<dim>::Result r;
  PetscCall(rigid_.evaluate(x_.data(), 0.0, nullptr, nullptr, r));
  xn_ = x_;
  if (particles_.active()) {
    bool changed;
    PetscCall(updateContactPattern(Un_, changed));
    PetscCall(particles_.evaluate(x_.data(), xn_.data(), nullptr, nullptr, pcontact_));
    PetscCheck(pcontact_.admissible, comm, PETSC_ERR_USER_INPUT,
               "initial state: two particles overlap by more than the halo thickness");
    // Damping measures rates from the initial state (a particle placed inside a halo has not
    // moved into it); friction's history is left alone, as before.
    if (settings.contact.damping > 0.0) particles_.commit();
  }
  PetscCall(rigid_.commitDamping(x_.data(), 0.0));
  PetscCheck(r.admissible, comm, PETSC_ERR_USER_INPUT,
             "initial state: a particle penetrates a rigid body by more than the halo thickness "
             "(move the body or the particle)");
  contact_ = r;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::updateContactPattern(Vec U, bool &changed)
{
  std::vector<std::pair<int, int>> pairs;
  PetscFunctionBeginUser;
  changed = false;
  if (!particles_.active()) PetscFunctionReturn(0);
  PetscCall(currentCoordinates(U, x_));
  particles_.candidatePairs(x_.data(), pairMargin_, pairs);
  std::sort(pairs.begin(), pairs.end());
  changed = !std::includes(pairs_.begin(), pairs_.end(), pairs.begin(), pairs.end());
  if (changed) {
    // A new pattern holds the pairs within kPatternSlack margins, so that the next few steps' pairs
    // fit in it: each new pattern costs a new matrix and a symbolic factorization (with the
    // pattern cut to one margin they recurred in 970 of the 1064 solves of case1_mesh_fine).
    particles_.candidatePairs(x_.data(), kPatternSlack * pairMargin_, pairs);
    std::sort(pairs.begin(), pairs.end());
    pairs_ = std::move(pairs);
  }
  PetscFunctionReturn(0);
}

template <int dim>
void Model<dim>::setStabilization(double eta)
{
  stabCoef_.assign(stabWeight_.size(), 0.0);
  for (size_t n = 0; n < stabWeight_.size(); ++n) stabCoef_[n] = eta * stabTime_ * stabWeight_[n];
  if (eta <= 0.0) stabCoef_.clear();
}

template <int dim>
PetscErrorCode Model<dim>::createVector(Vec *U) const
{
  PetscFunctionBeginUser;
  PetscCall(DMCreateGlobalVector(disc_.dm(), U));
  PetscCall(VecSetBlockSize(*U, dim));
  PetscCall(VecZeroEntries(*U));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::createMatrix(Mat *K) const
{
  const int nn = disc_.numNodes(), nen = disc_.nodesPerCell();
  PetscFunctionBeginUser;
  // Block sparsity from the cells: contact with rigid bodies adds only diagonal-block terms.
  std::vector<std::vector<int>> adj(nn);
  const int *cn = disc_.cellNodes().data();
  for (int c = 0; c < disc_.numCells(); ++c)
    for (int a = 0; a < nen; ++a)
      for (int b = 0; b < nen; ++b) adj[cn[c * nen + a]].push_back(cn[c * nen + b]);
  // Cohesive links couple their two sides' nodes.
  const int nln = 2 * disc_.surface().nfn;
  for (int l = 0; l < disc_.numLinks(); ++l)
    for (int a = 0; a < nln; ++a)
      for (int b = 0; b < nln; ++b) adj[disc_.linkNodes()[(size_t)l * nln + a]].push_back(disc_.linkNodes()[(size_t)l * nln + b]);
  const SurfaceMesh &surf = disc_.surface();
  // A pair couples the slave face's nodes with the master face's and with its neighbours' (they
  // shape the master's smoothed normal).
  for (const auto &[fa, fb] : pairs_)
    for (int g : {fb, surf.facePrev[fb], surf.faceNext[fb]}) {
      if (g < 0) continue;
      for (int a = 0; a < surf.nfn; ++a)
        for (int b = 0; b < surf.nfn; ++b) {
          const int na = surf.faceNodes[(size_t)fa * surf.nfn + a], nb = surf.faceNodes[(size_t)g * surf.nfn + b];
          adj[na].push_back(nb);
          adj[nb].push_back(na);
        }
    }
  std::vector<PetscInt> nnz(nn), onnz(nn, 0);
  for (int n = 0; n < nn; ++n) {
    std::sort(adj[n].begin(), adj[n].end());
    nnz[n] = std::unique(adj[n].begin(), adj[n].end()) - adj[n].begin();
  }
  PetscCall(MatCreate(PetscObjectComm((PetscObject)disc_.dm()), K));
  PetscCall(MatSetSizes(*K, nn * dim, nn * dim, PETSC_DETERMINE, PETSC_DETERMINE));
  PetscCall(MatSetType(*K, MATAIJ));
  PetscCall(MatSetBlockSize(*K, dim));
  PetscCall(MatXAIJSetPreallocation(*K, dim, nnz.data(), onnz.data(), nullptr, nullptr));
  // Contact pairs beyond the detected ones (a particle moving farther than the margin within one
  // step) are accepted at the cost of a reallocation, and picked up by the next pattern update.
  PetscCall(MatSetOption(*K, MAT_NEW_NONZERO_ALLOCATION_ERR, particles_.active() ? PETSC_FALSE : PETSC_TRUE));
  if (symmetricTangent()) {
    PetscCall(MatSetOption(*K, MAT_SYMMETRIC, PETSC_TRUE));
    PetscCall(MatSetOption(*K, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
  }
  if (nearNullSpace_) PetscCall(attachRigidBodyModes(*K));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::attachRigidBodyModes(Mat K) const
{
  // Per particle: dim translations and dim(dim-1)/2 rotations about its centroid, nonzero on its
  // own nodes only (separate particles move as separate rigid bodies), orthonormalised by modified
  // Gram-Schmidt within the particle (modes of different particles are disjoint, so orthogonal).
  constexpr int nm = dim * (dim + 1) / 2;
  const int np = disc_.numParticles(), nn = disc_.numNodes();
  const std::vector<double> &X = disc_.X();
  const std::vector<int> &owner = disc_.nodeParticle();
  std::vector<Eigen::Matrix<double, dim, 1>> centre(np, Eigen::Matrix<double, dim, 1>::Zero());
  std::vector<int> count(np, 0);
  for (int n = 0; n < nn; ++n) {
    centre[owner[n]] += Eigen::Map<const Eigen::Matrix<double, dim, 1>>(&X[(size_t)n * dim]);
    count[owner[n]]++;
  }
  std::vector<Vec> modes((size_t)np * nm);
  PetscFunctionBeginUser;
  for (int k = 0; k < np; ++k) centre[k] /= std::max(count[k], 1);
  for (int k = 0; k < np; ++k) {
    Vec *v = &modes[(size_t)k * nm];
    for (int m = 0; m < nm; ++m) {
      PetscScalar *a;
      PetscCall(createVector(&v[m]));
      PetscCall(VecGetArray(v[m], &a));
      for (int n = 0; n < nn; ++n) {
        if (owner[n] != k) continue;
        const Eigen::Matrix<double, dim, 1> r = Eigen::Map<const Eigen::Matrix<double, dim, 1>>(&X[(size_t)n * dim]) - centre[k];
        double *an = &a[(size_t)n * dim];
        if (m < dim) an[m] = 1.0;
        else if constexpr (dim == 2) an[0] = -r(1), an[1] = r(0);
        else {
          // Rotation about axis m - dim: ω × r with ω the unit axis.
          const int ax = m - dim, i = (ax + 1) % 3, j = (ax + 2) % 3;
          an[i] = -r(j), an[j] = r(i);
        }
      }
      PetscCall(VecRestoreArray(v[m], &a));
      for (int l = 0; l < m; ++l) {
        PetscScalar dot;
        PetscCall(VecDot(v[m], v[l], &dot));
        PetscCall(VecAXPY(v[m], -dot, v[l]));
      }
      PetscCall(VecNormalize(v[m], nullptr));
    }
  }
  MatNullSpace ns;
  PetscCall(MatNullSpaceCreate(PetscObjectComm((PetscObject)K), PETSC_FALSE, (PetscInt)modes.size(), modes.data(), &ns));
  PetscCall(MatSetNearNullSpace(K, ns));
  PetscCall(MatNullSpaceDestroy(&ns));
  for (Vec &v : modes) PetscCall(VecDestroy(&v));
  PetscFunctionReturn(0);
}

template <int dim>
bool Model<dim>::symmetricTangent() const
{
  for (const auto &m : materials_)
    if (!m->symmetricTangent(kin_)) return false;
  for (const auto &b : bodies_)
    if (b.friction() > 0.0) return false;
  // The links' frame turns with them: their force is not an energy gradient.
  if (cohesive_.active()) return false;
  // Particle contact projects along smoothed normals in 2D: its force is not an energy gradient
  // (contact/ContactPair.hh), so its tangent is unsymmetric even without friction. In 3D the
  // closest-point normal force is one, but the tangential regularisation's spring acts in a plane
  // that turns with the master face (contact/TriangleContactPair.hh), so it is not either.
  return !particles_.active();
}

template <int dim>
PetscErrorCode Model<dim>::currentCoordinates(Vec U, std::vector<double> &x) const
{
  const PetscScalar *u;
  PetscFunctionBeginUser;
  const std::vector<double> &X = disc_.X();
  x.resize(X.size());
  PetscCall(VecGetArrayRead(U, &u));
  for (size_t i = 0; i < X.size(); ++i) x[i] = X[i] + u[i];
  PetscCall(VecRestoreArrayRead(U, &u));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::evaluate(Vec U, double *R, Mat K)
{
  const PetscScalar *u, *un;
  PetscLogDouble t0, t1, t2;
  PetscFunctionBeginUser;
  PetscCall(currentCoordinates(U, x_));
  if (K) PetscCall(MatZeroEntries(K));
  PetscCall(VecGetArrayRead(U, &u));
  PetscCall(PetscTime(&t0));
  PetscCall(PetscLogEventBegin(evAssembly, 0, 0, 0, 0));
  // Cell tangents go straight into the value array where their places are known for K's pattern.
  bool direct = false;
  PetscScalar *kv = nullptr;
  if (K && cachedPositions_) PetscCall(scatter_.valid(K, direct));
  if (direct) PetscCall(MatSeqAIJGetArray(K, &kv));
  const CellScatter *sc = direct ? &scatter_ : nullptr;
  // Linear cells (3-node triangles, 4-node tetrahedra) or quadratic ones (6 and 10 nodes).
  constexpr int nenLinear = dim + 1, nenQuadratic = (dim + 1) * (dim + 2) / 2;
  if (disc_.nodesPerCell() == nenLinear)
    PetscCall((AssembleCells<dim, nenLinear>(disc_, cellMaterial_, kin_, u, points_, R, K, sc, kv, cellTotals_)));
  else
    PetscCall((AssembleCells<dim, nenQuadratic>(disc_, cellMaterial_, kin_, u, points_, R, K, sc, kv, cellTotals_)));
  if (direct) PetscCall(MatSeqAIJRestoreArray(K, &kv));
  if (cohesive_.active()) PetscCall(cohesive_.evaluate(x_.data(), R, K, cres_));
  PetscCall(PetscLogEventEnd(evAssembly, 0, 0, 0, 0));
  PetscCall(PetscTime(&t1));
  PetscCall(PetscLogEventBegin(evContact, 0, 0, 0, 0));
  PetscCall(rigid_.evaluate(x_.data(), time_, R, K, contact_));
  if (particles_.active()) {
    particles_.setStepTime(time_ - timeN_);
    const double search0 = particles_.searchTime();
    PetscCall(particles_.evaluate(x_.data(), xn_.data(), R, K, pcontact_));
    contactSearchTime += particles_.searchTime() - search0;
  }
  PetscCall(PetscLogEventEnd(evContact, 0, 0, 0, 0));
  PetscCall(PetscTime(&t2));
  assemblyTime += t1 - t0;
  contactTime += t2 - t1;
  PetscCall(VecGetArrayRead(Un_, &un));
  regEnergy_ = stabEnergy_ = 0.0;
  double stabForce2 = 0.0;
  const double stepTime = time_ - timeN_;
  const bool stab = regularize_ && stabilized_ && !stabCoef_.empty() && stepTime > 0.0;
  for (int n = 0; n < disc_.numNodes() && regularize_; ++n) {
    const double ks = stab ? stabCoef_[n] / stepTime : 0.0, k = regSpring_[n] + ks;
    for (int i = 0; i < dim; ++i) {
      const PetscInt row = n * dim + i;
      const double d = u[row] - un[row];
      regEnergy_ += 0.5 * regSpring_[n] * d * d;
      stabEnergy_ += 0.5 * ks * d * d;
      stabForce2 += ks * d * ks * d;
      if (R) R[row] += k * d;
      if (K && k > 0.0) PetscCall(MatSetValue(K, row, row, k, ADD_VALUES));
    }
  }
  stabForce_ = std::sqrt(stabForce2);
  PetscCall(VecRestoreArrayRead(Un_, &un));
  PetscCall(VecRestoreArrayRead(U, &u));
  if (K) {
    PetscCall(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY));
    if (cachedPositions_)
      PetscCall(scatter_.update(K, disc_.cellNodes().data(), disc_.numCells(), disc_.nodesPerCell(), dim));
  }
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::residual(Vec U, Vec R)
{
  PetscScalar *r;
  PetscFunctionBeginUser;
  PetscCall(VecZeroEntries(R));
  PetscCall(VecGetArray(R, &r));
  PetscCall(evaluate(U, r, nullptr));
  PetscCall(VecRestoreArray(R, &r));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::objective(Vec U, double &f)
{
  PetscFunctionBeginUser;
  PetscCall(evaluate(U, nullptr, nullptr));
  // With damping, its incremental potential (0 without) keeps R the gradient of f.
  f = admissible() ? cellTotals_.incrementalEnergy + contact_.energy + pcontact_.energy + regEnergy_ + stabEnergy_ +
                       contact_.dampingPotential + pcontact_.dampingPotential + (cohesive_.active() ? cres_.potential : 0.0)
                   : PETSC_INFINITY;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::jacobian(Vec U, Mat K)
{
  PetscFunctionBeginUser;
  PetscCall(evaluate(U, nullptr, K));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::probeStiffness(Vec U, Mat K)
{
  PetscFunctionBeginUser;
  rigid_.setProbe(true);
  particles_.setProbe(true);
  cohesive_.setProbe(true);
  const PetscErrorCode ierr = evaluate(U, nullptr, K);
  rigid_.setProbe(false);
  particles_.setProbe(false);
  cohesive_.setProbe(false);
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::stepLimit(Vec U, Vec du, double tau, double &alpha)
{
  const PetscScalar *d;
  PetscFunctionBeginUser;
  PetscCall(currentCoordinates(U, x_));
  PetscCall(VecGetArrayRead(du, &d));
  alpha = rigid_.stepLimit(x_.data(), d, time_, tau);
  if (particles_.active()) alpha = std::min(alpha, particles_.stepLimit(x_.data(), d, tau));
  PetscCall(VecRestoreArrayRead(du, &d));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::commit(Vec U, bool reevaluate)
{
  PetscFunctionBeginUser;
  // Re-evaluate at the converged state so the trial history, stresses and contact results are
  // those of U (the last evaluation may have been a line-search trial).
  if (reevaluate) PetscCall(evaluate(U, nullptr, nullptr));
  PetscCheck(admissible(), PETSC_COMM_SELF, PETSC_ERR_PLIB, "committing an inadmissible state");
  dampingN_ += contact_.dampingDissipation + pcontact_.dampingDissipation;
  // The dashpot force (c/Δt)Δu is constant over the step: its work is (c/Δt)Δu², twice the energy.
  stabN_ += 2.0 * stabEnergy_;
  particleFrictionN_ += pcontact_.frictionDissipation;
  PetscCall(rigid_.commit(x_.data(), time_));
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const BodyVec du = bodies_[b].displacement(time_) - bodies_[b].displacement(timeN_);
    workN_ += 0.5 * (forceN_[b] + contact_.bodyForce[b]).dot(du);
    forceN_[b] = contact_.bodyForce[b];
  }
  particleForceN_ = contact_.particleForce;
  points_.histOld = points_.histNew;
  if (particles_.active()) particles_.commit();
  lastFailed_ = 0;
  if (cohesive_.active()) {
    // A crack face joins contact only if no point is past a halo barrier with it (measured on the
    // brittle impact: without the check, a face released beside a third fragment stopped the
    // explicit stage at once). The check sees the step's start as the committed state (xn_ is
    // renewed after it), as the step's own evaluations did.
    auto admit = [this](int) {
      typename ParticleContact<dim>::Result r;
      typename RigidContact<dim>::Result rr;
      if (particles_.evaluate(x_.data(), xn_.data(), nullptr, nullptr, r) ||
          rigid_.evaluate(x_.data(), time_, nullptr, nullptr, rr))
        return false;
      return r.admissible && rr.admissible;
    };
    cohesive_.commit(x_.data(), lastFailed_, admit);
  }
  if (particles_.active()) xn_ = x_;
  strainN_ = cellTotals_.strainEnergy + (cohesive_.active() ? cohesive_.stored() : 0.0);
  contactEnergyN_ = contact_.energy + pcontact_.energy;
  timeN_ = time_;
  PetscCall(VecCopy(U, Un_));
  PetscFunctionReturn(0);
}

template <int dim>
void Model<dim>::lumpedMass(std::vector<double> &m) const
{
  // nodeVolume is the HRZ lumping (row sum for P1, scaled diagonal for P2: positive, and exact
  // total volume per cell), so ρ·nodeVolume is the lumped mass of a cell of uniform density.
  m.resize(disc_.numNodes());
  for (int n = 0; n < disc_.numNodes(); ++n)
    m[n] = materials_[particleMaterial_[disc_.nodeParticle()[n]]]->density() * disc_.nodeVolume()[n];
}

template <int dim>
double Model<dim>::plasticDissipation() const
{
  const int nqp = disc_.quadraturePoints();
  const double *W = disc_.wdetJ().data();
  double D = 0.0;
  for (int c = 0; c < disc_.numCells(); ++c) {
    const int hs = points_.histSize[c];
    if (!hs) continue;
    for (int q = 0; q < nqp; ++q)
      D += cellMaterial_[c]->dissipatedEnergy(&points_.histOld[points_.histOffset[c] + (size_t)q * hs]) *
           W[(size_t)c * nqp + q];
  }
  return D;
}

template class Model<2>;
template class Model<3>;

}  // namespace compax
