// The cohesive links of the brittle particles (materials/CohesiveLaw.hh for the law and why
// links): their forces and exact tangent, their history, the crack faces they leave and the
// fragments.
//
// Geometry of a link Gauss point: the two sides' points x_A(ξ), x_B(ξ) at the same parameter, the
// frame of the mid-line x̄ = ½(x_A + x_B) (unit tangent τ, normal n out of side A), the opening
// Δ = x_B − x_A split into δn = Δ·n and δs = Δ·τ. The traction t = tn n + ts τ pulls B back
// (f_B = −t N w) and A forward, per unit reference length (w from side A's reference face). The
// frame turns with the link, so a link carried through a large rotation stays a link; the exact
// tangent (frame derivatives included) comes from forward automatic differentiation.
//
// The frame is that of the mid-line, so it needs the two sides to face the same way. A link whose
// sides have turned 90 degrees or more against each other (a fragment tumbling about a link that
// still holds at one Gauss point: damage is driven by the normal opening only, and a hinge keeps
// that small) has failed, whatever its openings: the mid-line's tangent shrinks to zero as the
// turn nears 180 degrees, and with it the frame and the forces diverge (measured on case 2 at
// f_t = 0.2 MPa: a link whose sides had turned about 180 degrees put 2.6e7 N/mm on its nodes in
// one explicit step, and the run diverged). From the step it turns it holds nothing; its stored
// energy at the committed state is counted as dissipated (no force does work on it), and its faces
// join contact as an open failed link's do.
//
// When a link has failed (every Gauss point past δc) it only resists closing, with the elastic
// stiffness. Once every point of it is open (δn >= 0: the contact law's pressure starts from zero
// at touching, so the hand-over is continuous), its two faces join the contact surfaces and the
// link is gone for good: the crack faces are free surfaces, touched like any other. Why at once:
// faces that stay out of contact while open would let a third fragment slip between them, and
// find itself past the halo barrier when they join (measured on the brittle impact with release
// at an opening of one halo thickness: the explicit stage stopped there). Fragments are the connected pieces over the links that have not failed (union–find over
// cells), recomputed whenever a link fails.
#pragma once

#include <petscmat.h>

#include <vector>

#include "utils/StateArchive.hh"
#include "materials/CohesiveLaw.hh"
#include "solver/fem/Discretization.hh"
#include "solver/fracture/SurfaceListener.hh"

namespace compax {

template <int dim>
class CohesiveZone {
 public:
  struct Result {
    double stored = 0.0;       // recoverable energy of the links (N·mm/mm)
    double potential = 0.0;    // incremental potential (stored + dissipation since commit)
    double dissipation = 0.0;  // total dissipated by fracture at the trial state
  };
  // particleLaw: f_t and G_f per particle (K0 unused: set per link from stiffness·E/h);
  // stiffness: α of K0 = α E/h, h the link's reference length.
  // surface: told of every change of the surface mesh (the face bodies at once, crack faces as
  // links are released).
  PetscErrorCode setup(MPI_Comm comm, const Discretization<dim> *disc, const std::vector<CohesiveLaw> &particleLaw,
                       const std::vector<double> &particleE, double stiffness, SurfaceListener *surface);
  bool active() const { return !laws_.empty(); }
  PetscErrorCode evaluate(const double *x, double *R, Mat K, Result &res);
  // Stiffness probe (cf. ParticleContact::setProbe): while on, K gets every link's largest
  // stiffness, K0 in all directions, whatever its state. Why: a failed or softened link opening
  // has little or no stiffness at the probed state, but closing it meets K0 again within a few
  // steps; an explicit increment stable only for the open link then diverges (measured on the
  // brittle impact: the increment grew 5x after the disc shattered and the kinetic energy blew up).
  void setProbe(bool on) { probe_ = on; }
  // Accepts the last evaluation at coordinates x. Returns the number of links that failed in this
  // step. Failed links that are open hand their faces to contact if the surface listener, told of
  // them, finds the state still admissible.
  void commit(const double *x, int &newlyFailed);
  // The links' committed state, the failures and fragments (a checkpoint; StateArchive.hh). The
  // trial arrays equal the committed ones after a commit.
  void save(StateArchive &a) const;
  PetscErrorCode load(const StateArchive &a);

  // Committed quantities.
  double dissipation() const { return dissipationN_; }
  double stored() const { return storedN_; }
  int numFailed() const { return failedCount_; }
  const std::vector<int> &cellFragment() const { return fragment_; }
  int numFragments() const { return brittlePieces_; }  // pieces of brittle particles
  // Whether the last evaluated (trial) state damages any link further than the committed state:
  // a failed load step whose links soften is a crack running (StageController's lost-path choice).
  bool damageGrows() const;
  int brokenParticles() const { return brokenParticles_; }
  // Per cell: the largest damage of its links (0 intact .. 1 failed), committed.
  void cellDamage(std::vector<double> &d) const;
  // Pieces of brittle particles: particle and reference area (mm² per unit thickness), largest
  // first.
  void fragmentSizes(std::vector<std::pair<int, double>> &out) const;

 private:
  template <int nfn>
  PetscErrorCode evaluateT(const double *x, double *R, Mat K, Result &res);
  template <int nfn>
  void openings(int l, const double *x, double *dn) const;
  // Whether link l's two sides, at coordinates x, have turned 90 degrees or more against each
  // other at any Gauss point (their tangents' dot product <= 0).
  template <int nfn>
  bool turnedAt(int l, const double *x) const;
  // Link l's committed stored energy plus its committed dissipation (N·mm/mm): what a link that
  // turns has dissipated in all.
  double committedLoss(int l) const;
  // Per cell: the root cell of its piece, the pieces joined over the links not cut.
  std::vector<int> pieceRoots(const std::vector<char> &cut) const;
  void findFragments();
  void updateBodies();

  const Discretization<dim> *disc_ = nullptr;
  SurfaceListener *surface_ = nullptr;
  std::vector<CohesiveLaw> laws_;        // per link
  std::vector<double> kOld_, kNew_;      // per link Gauss point: largest normal opening
  std::vector<double> shearOld_, shearNew_;  // per link Gauss point: slip energy released by damage
  std::vector<char> failed_, released_;  // per link: failed; its faces joined contact
  std::vector<char> turned_;             // per link: its sides turned against each other (failed)
  std::vector<double> turnedDissipation_;            // per turned link: committedLoss when it turned
  std::vector<double> linkStoredOld_, linkStoredNew_;  // per link: stored energy, committed and trial
  std::vector<double> w_;                // per link Gauss point: reference weight
  std::vector<char> brittleCell_;
  std::vector<int> fragment_;
  std::vector<int> faceCell_;            // per surface face: a cell it bounds
  bool probe_ = false;
  double dissipationN_ = 0.0, storedN_ = 0.0, trialStored_ = 0.0;
  int failedCount_ = 0, brittlePieces_ = 0, brokenParticles_ = 0;
};

}  // namespace compax
