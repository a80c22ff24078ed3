// Contact between particle surfaces: every boundary face is a slave whose Gauss points are
// projected onto the nearest opposing face of another particle (the master); since every face is
// a slave, each surface is both slave and master (two half-passes, each with half the weight),
// which treats both sides alike and transmits a uniform pressure across non-matching meshes.
//
// Detection: a broad phase over face bounding boxes (a grid, rebuilt at every evaluation from the
// current coordinates: O(faces)), then a closest-point projection on each candidate face, taking
// the nearest opposing one (contact across face ends falls back to the end node). Laws are those
// of the rigid contact (halo or linear, k from the softer particle's E); Coulomb friction per
// material pair with a tangential penalty; friction history per slave point, committed on
// accepted steps only. Normal damping (Settings::damping c > 0, contact/ContactLaw.hh AddDamping)
// uses the same mechanism: the penetration of each slave point and its master particle at the last
// accepted state, x_n = 0 if it was not in contact then or touched another particle.
#pragma once

#include <petscmat.h>

#include <cstdint>
#include <vector>

#include "contact/BroadPhase.hh"
#include "contact/ContactLaw.hh"
#include "contact/SurfaceMesh.hh"

namespace compax {

template <int dim>
class ParticleContact {
 public:
  struct Settings {
    ContactLawType law = ContactLawType::Halo;
    double penalty = 1.0;          // k / E of the softer particle
    double halo = 0.0;             // t (mm)
    double frictionPenalty = 0.0;  // ε_T / (k/t)
    bool selfContact = false;      // faces of one particle may touch (not adjacent ones)
    double damping = 0.0;          // normal damping c (MPa·s/mm; 0: no damping storage or terms)
  };
  struct Result {
    bool admissible = true;
    double maxPenetrationRatio = 0.0;
    double energy = 0.0, frictionDissipation = 0.0;
    int active = 0;
    int sticking = 0, slipping = 0;  // active points with friction, by state (cf. RigidContact)
    std::uint64_t signature = 0;     // hash of the active set, master faces and stick/slip states
    // Damping (cf. RigidContact::Result): work over the increment, potential beyond Σ∫φ, clamped
    // points.
    double dampingDissipation = 0.0, dampingPotential = 0.0;
    int dampingClamped = 0;
  };

  // particleE: Young's modulus per particle; particleMaterial: material index per particle;
  // mu: friction coefficient per material pair (nmat x nmat, symmetric).
  void setup(const SurfaceMesh *surface, const Settings &s, std::vector<double> particleE,
             std::vector<int> particleMaterial, std::vector<double> mu, int nmat);
  bool active() const { return surf_ != nullptr; }
  bool friction() const { return hasFriction_; }

  // x: current, xn: committed node coordinates (dim per node). Adds to R and K when given.
  PetscErrorCode evaluate(const double *x, const double *xn, double *R, Mat K, Result &res);
  // Accepts the state of the last evaluate (friction tractions, damping penetrations).
  void commit();
  // Load time since the committed state, Δt of the damping rate (x − x_n)/Δt; Δt <= 0: no damping.
  void setStepTime(double dt) { stepTime_ = dt; }

  // Face pairs (slave, master) that may come into contact within `margin` of their current
  // positions: the couplings the tangent's sparsity must hold.
  void candidatePairs(const double *x, double margin, std::vector<std::pair<int, int>> &pairs);
  // Largest step fraction keeping every point's halo admissible (cf. RigidContact::stepLimit).
  double stepLimit(const double *x, const double *du, double tau);
  // Largest contact pressure at each face's nodes (for output).
  void nodalPressure(std::vector<double> &p) const;
  // Total length of particle surface in contact with other particles (each contact counted once):
  // nodal gaps against the master found for each face, interpolated along the face.
  double contactWidth(const double *x) const;

 private:
  // Nearest admissible opposing master face for a point of face f with outward normal (nsx, nsy).
  template <int nfn>
  int findMaster(int f, const double *xq, double nsx, double nsy, const double *x, struct Projection &bp) const;
  template <int nfn>
  double stepLimitT(const double *x, const double *du, double tau);
  template <int nfn>
  PetscErrorCode evaluateT(const double *x, const double *xn, double *R, Mat K, Result &res);
  void buildBoxes(const double *x, double margin) const;
  double faceSize(int f) const { return surf_->h[f]; }
  ContactLaw pairLaw(int pa, int pb) const;
  bool allowed(int fs, int fm) const;

  const SurfaceMesh *surf_ = nullptr;
  Settings set_;
  std::vector<double> E_;
  std::vector<int> mat_;
  std::vector<double> mu_;
  int nmat_ = 0;
  bool hasFriction_ = false;
  // Search scratch (rebuilt from the coordinates of each query).
  mutable BroadPhase<dim> broad_;
  mutable std::vector<double> lo_, hi_;
  mutable std::vector<int> cand_;
  // Per slave point (face × Gauss point): committed and trial friction traction, master particle.
  std::vector<double> tOld_, tNew_;
  std::vector<int> mOld_, mNew_;  // also with damping alone
  // Damping: committed and trial penetration per slave point (empty with c = 0), and Δt.
  std::vector<double> penOld_, penNew_;
  double stepTime_ = 0.0;
  std::vector<double> gpPressure_;  // trial pressure per slave point (output)
};

}  // namespace compax
