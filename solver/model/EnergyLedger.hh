// The energy accounts of the accepted states (N·mm/mm): what the rigid bodies have done on the
// particles, what is stored in them, and what contact damping, particle friction and the
// stabilising dashpots have dissipated. Updated once per committed step (Model::commit); the
// energy balance (solver/model/StateMeasures.hh) reads them with the dissipations that other
// components track themselves (plasticity in the point history, rigid-body friction in the rigid
// contact, fracture in the cohesive zone).
#pragma once

namespace compax {

class EnergyLedger {
 public:
  // What one step dissipated: normal-contact damping, particle friction, the dashpots' work.
  void addDissipation(double damping, double particleFriction, double stabilization)
  {
    damping_ += damping;
    particleFriction_ += particleFriction;
    stabilization_ += stabilization;
  }
  // The work of one body over one step (trapezoidal in its force), added body by body.
  void addWork(double work) { work_ += work; }
  // The recoverable energies of the state: strain (cohesive links included) and contact.
  void setStored(double strain, double contact)
  {
    strain_ = strain;
    contact_ = contact;
  }
  double externalWork() const { return work_; }
  double strainEnergy() const { return strain_; }
  double contactEnergy() const { return contact_; }
  double dampingDissipation() const { return damping_; }        // normal contact damping
  double particleFriction() const { return particleFriction_; }  // friction between particles
  double stabilizationDissipation() const { return stabilization_; }

 private:
  double work_ = 0.0, strain_ = 0.0, contact_ = 0.0, damping_ = 0.0, particleFriction_ = 0.0;
  double stabilization_ = 0.0;
};

}  // namespace compax
