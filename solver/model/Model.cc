#include "solver/model/Model.hh"

#include <petsctime.h>

#include <algorithm>

#include "solver/model/ModelBuilder.hh"

namespace compax {

namespace {
// The -log_view events of the evaluations, by the time-split account of their terms.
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
  PetscCall(ModelBuilder<dim>::Build(comm, scene, settings, *this));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::updateContactPattern(Vec U, bool &changed)
{
  PetscFunctionBeginUser;
  changed = false;
  if (!particles_.active()) PetscFunctionReturn(0);
  PetscCall(currentCoordinates(U, x_));
  sparsity_.updateContactPattern(x_.data(), changed);
  PetscFunctionReturn(0);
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

// The terms in order, each timed into its account of the time split.
template <int dim>
PetscErrorCode Model<dim>::evaluate(Vec U, double *R, Mat K)
{
  const PetscScalar *u, *un;
  PetscFunctionBeginUser;
  PetscCall(currentCoordinates(U, x_));
  if (K) PetscCall(MatZeroEntries(K));
  PetscCall(VecGetArrayRead(U, &u));
  PetscCall(VecGetArrayRead(Un_, &un));
  const TermInput in{x_.data(), u, un, xn_.data(), time_, timeN_};
  const double search0 = particles_.searchTime();
  for (ResidualTerm *term : terms_) {
    const ResidualTerm::Account account = term->account();
    PetscLogDouble t0, t1;
    const PetscLogEvent ev = account == ResidualTerm::Account::Assembly ? evAssembly : evContact;
    PetscCall(PetscTime(&t0));
    if (account != ResidualTerm::Account::None) PetscCall(PetscLogEventBegin(ev, 0, 0, 0, 0));
    PetscCall(term->evaluate(in, R, K));
    if (account != ResidualTerm::Account::None) PetscCall(PetscLogEventEnd(ev, 0, 0, 0, 0));
    PetscCall(PetscTime(&t1));
    if (account == ResidualTerm::Account::Assembly) timings_.assembly += t1 - t0;
    if (account == ResidualTerm::Account::Contact) timings_.contact += t1 - t0;
  }
  timings_.contactSearch += particles_.searchTime() - search0;
  PetscCall(VecRestoreArrayRead(Un_, &un));
  PetscCall(VecRestoreArrayRead(U, &u));
  if (K) {
    PetscCall(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY));
    for (ResidualTerm *term : terms_) PetscCall(term->assembled(K));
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
  f = admissible() ? cells_.totals().incrementalEnergy + contact_.energy + pcontact_.energy + springs_.energy() +
                       springs_.stabilizationEnergy() + contact_.dampingPotential + pcontact_.dampingPotential +
                       (cohesive_.active() ? cres_.potential : 0.0) + inertia_.energy()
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
  for (ResidualTerm *term : terms_) term->setProbe(true);
  const PetscErrorCode ierr = evaluate(U, nullptr, K);
  for (ResidualTerm *term : terms_) term->setProbe(false);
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

// A crack face joins contact only if no point is past a halo barrier with it (measured on the
// brittle impact: without the check, a face released beside a third fragment stopped the explicit
// stage at once). The check sees the step's start as the committed state (xn_ is renewed after
// it), as the step's own evaluations did.
template <int dim>
bool Model<dim>::releaseAdmissible()
{
  typename ParticleContact<dim>::Result r;
  typename RigidContact<dim>::Result rr;
  if (particles_.evaluate(x_.data(), xn_.data(), nullptr, nullptr, r) ||
      rigid_.evaluate(x_.data(), time_, nullptr, nullptr, rr))
    return false;
  return r.admissible && rr.admissible;
}

template <int dim>
PetscErrorCode Model<dim>::commit(Vec U, bool reevaluate)
{
  PetscFunctionBeginUser;
  // Re-evaluate at the converged state so the trial history, stresses and contact results are
  // those of U (the last evaluation may have been a line-search trial).
  // With symmetry planes the residual is needed too: its rows on the planes are their reactions.
  if (reevaluate && symmetry_.active()) {
    rwork_.assign(disc_.numDofs(), 0.0);
    PetscCall(evaluate(U, rwork_.data(), nullptr));
  } else if (reevaluate) PetscCall(evaluate(U, nullptr, nullptr));
  PetscCheck(admissible(), PETSC_COMM_SELF, PETSC_ERR_PLIB, "committing an inadmissible state");
  int plane;
  PetscInt dof;
  PetscCheck(!image_.active() || !symmetry_.crossed(x_.data(), plane, dof), PETSC_COMM_SELF, PETSC_ERR_SUP,
             "t = %g: particle %d crossed the symmetry plane %c = %g, which it is not cut by: a plane is no contact "
             "surface for the particles it does not cut (where the full model's particle meets its mirror image); "
             "put a frictionless rigid wall on it", time_, disc_.nodeParticle()[dof / dim], "xyz"[dof % dim],
             symmetry_.watchedOffset(plane));
  // The dashpot force (c/Δt)Δu is constant over the step: its work is (c/Δt)Δu², twice the energy.
  ledger_.addDissipation(contact_.dampingDissipation + pcontact_.dampingDissipation, pcontact_.frictionDissipation,
                         2.0 * springs_.stabilizationEnergy());
  PetscCall(rigid_.commit(x_.data(), time_));
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const BodyVec du = bodies_[b].displacement(time_) - bodies_[b].displacement(timeN_);
    ledger_.addWork(0.5 * (forceN_[b] + contact_.bodyForce[b]).dot(du));
    forceN_[b] = contact_.bodyForce[b];
  }
  particleForceN_ = contact_.particleForce;
  for (size_t p = 0; p < planeForceN_.size(); ++p) {
    planeForceN_[p] = BodyVec::Zero();
    planeForceN_[p](planeAxis_[p]) = symmetry_.reactions()[p];
  }
  cells_.commit();
  if (particles_.active()) particles_.commit();
  lastFailed_ = 0;
  if (cohesive_.active()) cohesive_.commit(x_.data(), lastFailed_);
  if (particles_.active()) xn_ = x_;
  ledger_.setStored(cells_.totals().strainEnergy + (cohesive_.active() ? cohesive_.stored() : 0.0),
                    contact_.energy + pcontact_.energy);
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
double Model<dim>::energyScale() const
{
  const std::vector<double> &X = disc_.X();
  double L = 0.0, E = 0.0;
  for (int i = 0; i < dim; ++i) {
    double lo = X[i], hi = X[i];
    for (size_t k = i; k < X.size(); k += dim) lo = std::min(lo, X[k]), hi = std::max(hi, X[k]);
    L = std::max(L, hi - lo);
  }
  for (int c = 0; c < disc_.numCells(); ++c) E = std::max(E, cells_.material(c).youngsModulus());
  return E * L * L;
}

template <int dim>
PetscErrorCode Model<dim>::save(StateArchive &a) const
{
  PetscFunctionBeginUser;
  PetscCall(a.putVec("model.un", Un_));
  a.put("model.times", std::vector<double>{time_, timeN_});
  a.put("model.force", forceN_);
  a.put("model.particle_force", particleForceN_);
  if (!planeForceN_.empty()) a.put("model.plane_force", planeForceN_);
  a.put("model.last_failed", lastFailed_);
  a.put("model.xn", xn_);
  a.put("model.ledger", ledger_);
  a.put("model.springs", std::vector<char>{springs_.stabilized(), springs_.regularization()});
  // What the last evaluation found of contact, which an explicit step reads before its own
  // evaluation (ExplicitSolver::step: whether to re-estimate the stable increment).
  a.put("model.contact_signatures", std::vector<std::uint64_t>{contact_.signature, pcontact_.signature});
  a.put("model.contact_ratios", std::vector<double>{contact_.maxPenetrationRatio, pcontact_.maxPenetrationRatio});
  cells_.save(a);
  rigid_.save(a);
  if (particles_.active()) particles_.save(a);
  if (cohesive_.active()) {
    cohesive_.save(a);
    // The surface fracture changed: the faces joined to contact and the bodies (pieces) they belong to.
    a.put("surface.active", disc_.surface().active);
    a.put("surface.face_body", disc_.surface().faceBody);
  }
  sparsity_.save(a);
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Model<dim>::load(const StateArchive &a)
{
  std::vector<double> times;
  std::vector<char> springs;
  PetscFunctionBeginUser;
  PetscCall(a.getVec("model.un", Un_));
  PetscCall(a.get("model.times", times, 2));
  time_ = times[0], timeN_ = times[1];
  PetscCall(a.get("model.force", forceN_, forceN_.size()));
  PetscCall(a.get("model.particle_force", particleForceN_, particleForceN_.size()));
  if (!planeForceN_.empty()) PetscCall(a.get("model.plane_force", planeForceN_, planeForceN_.size()));
  PetscCall(a.get("model.last_failed", lastFailed_));
  PetscCall(a.get("model.xn", xn_, xn_.size()));
  PetscCall(a.get("model.ledger", ledger_));
  PetscCall(a.get("model.springs", springs, 2));
  springs_.setStabilized(springs[0]);
  springs_.setRegularization(springs[1]);
  std::vector<std::uint64_t> signatures;
  std::vector<double> ratios;
  PetscCall(a.get("model.contact_signatures", signatures, 2));
  PetscCall(a.get("model.contact_ratios", ratios, 2));
  contact_.signature = signatures[0], pcontact_.signature = signatures[1];
  contact_.maxPenetrationRatio = ratios[0], pcontact_.maxPenetrationRatio = ratios[1];
  PetscCall(cells_.load(a));
  PetscCall(rigid_.load(a));
  if (particles_.active()) PetscCall(particles_.load(a));
  if (cohesive_.active()) {
    std::vector<char> active;
    std::vector<int> body;
    PetscCall(cohesive_.load(a));
    PetscCall(a.get("surface.active", active, disc_.surface().active.size()));
    for (size_t f = 0; f < active.size(); ++f) disc_.setFaceActive((int)f, active[f]);
    PetscCall(a.get("surface.face_body", body));
    disc_.setFaceBodies(std::move(body));
  }
  PetscCall(sparsity_.load(a));
  PetscFunctionReturn(0);
}

template class Model<2>;
template class Model<3>;

}  // namespace compax
