#include "solver/model/ModelBuilder.hh"

#include <algorithm>

#include "materials/Fracturing.hh"
#include "materials/MaterialRegistry.hh"
#include "solver/model/CohesiveTerm.hh"
#include "solver/model/Model.hh"
#include "solver/model/ParticleContactTerm.hh"
#include "solver/model/RigidContactTerm.hh"

namespace compax {

template <int dim>
PetscErrorCode ModelBuilder<dim>::Build(MPI_Comm comm, const Scene &scene, const ModelSettings &settings, Model<dim> &m)
{
  std::vector<char> brittle;
  PetscFunctionBeginUser;
  PetscCall(Materials(comm, scene, m));
  PetscCall(Particles(comm, scene, settings, m, brittle));
  Springs(scene, settings, m);
  PetscCall(Symmetry(comm, scene, brittle, m));
  Terms(m);
  PetscCall(InitialState(comm, scene, settings, m));
  PetscFunctionReturn(0);
}

// Every defined material is created (and so validated), used or not; and the rigid bodies.
template <int dim>
PetscErrorCode ModelBuilder<dim>::Materials(MPI_Comm comm, const Scene &scene, Model<dim> &m)
{
  PetscFunctionBeginUser;
  m.materials_.clear();
  for (const std::string &name : scene.materials) {
    std::unique_ptr<Material<dim>> mat;
    PetscCall(CreateMaterial<dim>(comm, name, mat));
    m.materials_.push_back(std::move(mat));
  }
  m.particleMaterial_.clear();
  for (const ParticleDesc &p : scene.particles) {
    const auto it = std::find(scene.materials.begin(), scene.materials.end(), p.material);
    m.particleMaterial_.push_back((int)(it - scene.materials.begin()));
  }
  m.bodies_.assign(scene.rigidBodies.size(), RigidBody<dim>());
  for (size_t b = 0; b < m.bodies_.size(); ++b) PetscCall(m.bodies_[b].setFromOptions(comm, scene.rigidBodies[b]));
  PetscFunctionReturn(0);
}

// The discretization of the particles (brittle ones split at their interior edges into cohesive
// links), their cells' point state, and contact.
template <int dim>
PetscErrorCode ModelBuilder<dim>::Particles(MPI_Comm comm, const Scene &scene, const ModelSettings &settings,
                                            Model<dim> &m, std::vector<char> &brittle)
{
  PetscBool cached = PETSC_TRUE;
  bool anyBrittle = false;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Assembly", "solver");
  PetscCall(PetscOptionsBool("-assembly_cached_positions",
                             "Add cell tangents straight into the matrix's value array at places found once per "
                             "nonzero pattern (sequential AIJ; false: MatSetValuesBlocked)",
                             nullptr, cached, &cached, nullptr));
  PetscOptionsEnd();
  brittle.assign(scene.particles.size(), 0);
  for (size_t k = 0; k < brittle.size(); ++k) {
    brittle[k] = fracturing(*m.materials_[m.particleMaterial_[k]]) != nullptr;
    anyBrittle = anyBrittle || brittle[k];
  }
  PetscCall(m.disc_.create(comm, scene, settings.mesh, settings.contact.quadrature,
                           anyBrittle ? brittle : std::vector<char>()));
  if (anyBrittle) {
    std::vector<CohesiveLaw> laws(brittle.size());
    std::vector<double> E(brittle.size());
    for (size_t k = 0; k < brittle.size(); ++k) {
      const Material<dim> &mat = *m.materials_[m.particleMaterial_[k]];
      if (const Fracturing *f = fracturing(mat)) {
        laws[k].ft = f->tensileStrength();
        laws[k].Gf = f->fractureEnergy();
      }
      E[k] = mat.youngsModulus();
    }
    PetscCall(m.cohesive_.setup(comm, &m.disc_, laws, E, settings.fracture.stiffness, &m));
  }
  std::vector<const Material<dim> *> cellMaterial(m.disc_.numCells());
  for (int c = 0; c < m.disc_.numCells(); ++c)
    cellMaterial[c] = m.materials_[m.particleMaterial_[m.disc_.cellParticle()[c]]].get();
  m.cells_.setup(&m.disc_, std::move(cellMaterial), settings.kinematics, cached);
  double pairMargin = 0.0;
  Contact(scene, settings, anyBrittle, brittle, m, pairMargin);
  m.symmetric_ = SymmetricTangent(m);
  m.sparsity_.setup(&m.disc_, m.particles_.active() ? &m.particles_ : nullptr, pairMargin, m.symmetric_);
  PetscFunctionReturn(0);
}

// Contact laws: k proportional to the particle's Young's modulus, halo a fraction of the surface
// element size (the paper's stable settings).
template <int dim>
void ModelBuilder<dim>::Contact(const Scene &scene, const ModelSettings &settings, bool anyBrittle,
                                const std::vector<char> &brittle, Model<dim> &m, double &pairMargin)
{
  const ContactSettings &contact = settings.contact;
  std::vector<ContactLaw> laws(scene.particles.size());
  for (size_t k = 0; k < laws.size(); ++k) {
    laws[k].type = contact.law;
    laws[k].k = contact.penalty * m.materials_[m.particleMaterial_[k]]->youngsModulus();
    laws[k].t = contact.halo * settings.mesh.contactSize();
  }
  m.rigid_.setup(&m.disc_.surface(), &m.bodies_, laws, contact.friction_penalty, contact.damping);
  // Particle–particle contact, when particles can meet: several particles, or self-contact (of
  // the fragments of a brittle particle, or asked for).
  if (!(scene.particles.size() > 1 || contact.self || anyBrittle)) return;
  typename ParticleContact<dim>::Settings ps;
  ps.law = contact.law;
  ps.penalty = contact.penalty;
  ps.halo = contact.halo * settings.mesh.contactSize();
  ps.frictionPenalty = contact.friction_penalty;
  ps.selfContact = contact.self;
  if (anyBrittle) ps.selfParticle = brittle;
  ps.unbiased = contact.unbiased;
  ps.tangentRegularization = contact.tangent_regularization;
  ps.damping = contact.damping;
  std::vector<double> pE(scene.particles.size());
  for (size_t k = 0; k < pE.size(); ++k) pE[k] = m.materials_[m.particleMaterial_[k]]->youngsModulus();
  m.particles_.setup(&m.disc_.surface(), ps, pE, m.particleMaterial_, contact.particleFriction,
                     (int)m.materials_.size());
  // Pairs within one surface element of each other may touch within a step.
  pairMargin = settings.mesh.h_surface + ps.halo;
}

// The node springs and dashpots act per node with the weight E/L²·V (V the node's volume, L the
// particle diameter); see solver/model/NodeSprings.hh for why each.
template <int dim>
void ModelBuilder<dim>::Springs(const Scene &scene, const ModelSettings &settings, Model<dim> &m)
{
  const Discretization<dim> &disc = m.disc_;
  std::vector<double> weight(disc.numNodes()), spring(disc.numNodes());
  for (int n = 0; n < disc.numNodes(); ++n) {
    const int k = disc.nodeParticle()[n];
    const double L = 2.0 * scene.particles[k].radius, E = m.materials_[m.particleMaterial_[k]]->youngsModulus();
    weight[n] = E / (L * L) * disc.nodeVolume()[n];
    spring[n] = settings.regularization * E / (L * L) * disc.nodeVolume()[n];
  }
  double T = settings.t_end;
  for (const auto &b : m.bodies_)
    if (settings.t_end <= 0.0) T = std::max(T, b.endTime());
  m.springs_.setup(std::move(weight), std::move(spring), T);
  m.springs_.setStabilization(settings.stabilization);
  m.springs_.setStabilized(settings.stabilization > 0.0);
}

// The residual's terms, in the order of evaluation: a scene pays only for the ones it has.
template <int dim>
void ModelBuilder<dim>::Terms(Model<dim> &m)
{
  m.terms_.clear();
  m.ownedTerms_.clear();
  auto own = [&m](std::unique_ptr<ResidualTerm> t) {
    m.terms_.push_back(t.get());
    m.ownedTerms_.push_back(std::move(t));
  };
  m.terms_.push_back(&m.cells_);
  if (m.cohesive_.active()) own(std::make_unique<CohesiveTerm<dim>>(m.cohesive_, m.cres_));
  own(std::make_unique<RigidContactTerm<dim>>(m.rigid_, m.contact_));
  if (m.particles_.active()) own(std::make_unique<ParticleContactTerm<dim>>(m.particles_, m.pcontact_));
  m.terms_.push_back(&m.springs_);
  std::vector<double> nodal, mass(m.disc_.numDofs());
  m.lumpedMass(nodal);
  for (size_t i = 0; i < mass.size(); ++i) mass[i] = nodal[i / dim];
  m.inertia_.setup(std::move(mass));
  m.terms_.push_back(&m.inertia_);
  // Last: it takes the planes' reactions from the whole residual, and clears the assembled K.
  if (m.symmetry_.active()) m.terms_.push_back(&m.symmetry_);
}

template <int dim>
PetscErrorCode ModelBuilder<dim>::Symmetry(MPI_Comm comm, const Scene &scene, const std::vector<char> &brittle,
                                           Model<dim> &m)
{
  PetscFunctionBeginUser;
  const std::vector<SymmetryPlane> &planes = scene.symmetry.planes();
  PetscCall(m.image_.setup(comm, scene.symmetry, m.bodies_));
  for (size_t k = 0; k < scene.particles.size(); ++k)
    PetscCheck(!(brittle[k] && scene.particles[k].cut), comm, PETSC_ERR_SUP,
               "particle %d: brittle particles cannot be cut by a symmetry plane (a crack on the plane would need a "
               "cohesive law on it)", (int)k);
  // A node is on a plane when its coordinate is the plane's exactly: the mesh puts the nodes of a
  // cut exactly at 0 in the particle's frame, and the centre exactly on the plane.
  std::vector<PetscInt> dofs;
  std::vector<int> plane;
  const std::vector<double> &X = m.disc_.X();
  std::vector<double> copies(planes.empty() ? 0 : m.disc_.numNodes(), (double)scene.symmetry.copies());
  for (int n = 0; n < m.disc_.numNodes(); ++n) {
    const int cut = scene.particles[m.disc_.nodeParticle()[n]].cut;
    for (size_t p = 0; p < planes.size(); ++p)
      if ((cut >> planes[p].axis & 1) && X[(size_t)n * dim + planes[p].axis] == planes[p].offset) {
        dofs.push_back((PetscInt)n * dim + planes[p].axis);
        plane.push_back((int)p);
        copies[n] *= 0.5;  // its own mirror image
      }
  }
  m.image_.setNodeCopies(std::move(copies));
  m.symmetry_.setup(std::move(dofs), std::move(plane), (int)planes.size());
  for (const SymmetryPlane &p : planes) {
    std::vector<PetscInt> watched;
    for (int n = 0; n < m.disc_.numNodes(); ++n)
      if (!(scene.particles[m.disc_.nodeParticle()[n]].cut >> p.axis & 1)) watched.push_back((PetscInt)n * dim + p.axis);
    m.symmetry_.watch(p.axis, p.offset, std::move(watched));
  }
  m.planeAxis_.clear();
  for (const SymmetryPlane &p : planes) m.planeAxis_.push_back(p.axis);
  m.planeForceN_.assign(m.symmetry_.active() ? planes.size() : 0, Model<dim>::BodyVec::Zero());
  PetscFunctionReturn(0);
}

// The initial configuration must be admissible: nothing may start past a halo barrier.
template <int dim>
PetscErrorCode ModelBuilder<dim>::InitialState(MPI_Comm comm, const Scene &scene, const ModelSettings &settings,
                                               Model<dim> &m)
{
  PetscFunctionBeginUser;
  PetscCall(m.createVector(&m.Un_));
  using BodyVec = typename Model<dim>::BodyVec;
  m.forceN_.assign(m.bodies_.size(), BodyVec::Zero());
  m.particleForceN_.assign(m.bodies_.size() * scene.particles.size(), BodyVec::Zero());
  m.time_ = m.timeN_ = 0.0;
  PetscCall(m.currentCoordinates(m.Un_, m.x_));
  typename RigidContact<dim>::Result r;
  PetscCall(m.rigid_.evaluate(m.x_.data(), 0.0, nullptr, nullptr, r));
  m.xn_ = m.x_;
  if (m.particles_.active()) {
    bool changed;
    PetscCall(m.updateContactPattern(m.Un_, changed));
    PetscCall(m.particles_.evaluate(m.x_.data(), m.xn_.data(), nullptr, nullptr, m.pcontact_));
    PetscCheck(m.pcontact_.admissible, comm, PETSC_ERR_USER_INPUT,
               "initial state: two particles overlap by more than the halo thickness");
    // Damping measures rates from the initial state (a particle placed inside a halo has not
    // moved into it); friction's history is left alone, as before.
    if (settings.contact.damping > 0.0) m.particles_.commit();
  }
  PetscCall(m.rigid_.commitDamping(m.x_.data(), 0.0));
  PetscCheck(r.admissible, comm, PETSC_ERR_USER_INPUT,
             "initial state: a particle penetrates a rigid body by more than the halo thickness "
             "(move the body or the particle)");
  m.contact_ = r;
  PetscFunctionReturn(0);
}

template <int dim>
bool ModelBuilder<dim>::SymmetricTangent(const Model<dim> &m)
{
  for (const auto &mat : m.materials_)
    if (!mat->symmetricTangent(m.cells_.kinematics())) return false;
  for (const auto &b : m.bodies_)
    if (b.friction() > 0.0) return false;
  // The links' frame turns with them: their force is not an energy gradient.
  if (m.cohesive_.active()) return false;
  // Particle contact projects along smoothed normals in 2D: its force is not an energy gradient
  // (contact/ContactPair.hh), so its tangent is unsymmetric even without friction. In 3D the
  // closest-point normal force is one, but the tangential regularisation's spring acts in a plane
  // that turns with the master face (contact/TriangleContactPair.hh), so it is not either.
  return !m.particles_.active();
}

template class ModelBuilder<2>;
template class ModelBuilder<3>;

}  // namespace compax
