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
//
// One pass serves both dimensions: line faces (2D, LineFace.hh over ContactPair.hh) and triangle
// faces (3D, TriangleFace.hh over TriangleContactPair.hh) supply the face geometry.
#pragma once

#include <petscmat.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "utils/StateArchive.hh"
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
    std::vector<char> selfParticle;  // per particle: self-contact for it alone (fragments; empty: none)
    // Two half-passes, each surface slave once. Balanced (false): each pass puts the slave point's
    // force on the slave and its reaction on the master at the projection, with half weight, so
    // action equals reaction exactly (global equilibrium to round-off); but the master's share is
    // integrated with the slave's Gauss points, which straddle the master's faces, so a uniform
    // pressure across non-matching meshes comes out non-uniform (measured 2% in σyy with P2).
    // Unbiased (true; Sauer & De Lorenzis 2013): each pass loads only its slave surface, with full
    // weight, so each surface integrates its own traction exactly: the patch test is passed to
    // round-off on non-matching meshes, and action = reaction holds to discretisation error.
    bool unbiased = false;
    // Tangential regularisation, relative to the normal stiffness k/t: a spring on each contact
    // point's tangential slip over the load step, ε = β k/t. Why: a frictionless round particle
    // has no rotational stiffness, and the small torques of a discretised boundary then make the
    // tangent singular in its rotation (measured on the case-1 mixture: the failing Newton
    // correction is the rotation of four hard discs, 1.7e-4 mm at their rim, against 1e-7 mm of
    // translation). Like the node springs of Model it acts on increments, so its force at a
    // converged step is β k/t times the step's slip, a relative β·(slip/penetration) of the
    // normal force.
    double tangentRegularization = 0.0;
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
    int frozen = 0;  // points held in contact by the chatter guard (beginSolve) though open
  };

  // particleE: Young's modulus per particle; particleMaterial: material index per particle;
  // mu: friction coefficient per material pair (nmat x nmat, symmetric).
  void setup(const SurfaceMesh *surface, const Settings &s, std::vector<double> particleE,
             std::vector<int> particleMaterial, std::vector<double> mu, int nmat);
  bool active() const { return surf_ != nullptr; }
  bool friction() const { return hasFriction_; }
  // Whether evaluate needs the committed coordinates (slip measures: friction, tangential springs).
  bool usesCommitted() const { return hasFriction_ || set_.tangentRegularization > 0.0; }

  // x: current, xn: committed node coordinates (dim per node). Adds to R and K when given.
  PetscErrorCode evaluate(const double *x, const double *xn, double *R, Mat K, Result &res);
  // Accepts the state of the last evaluate (friction tractions, damping penetrations).
  void commit();
  // The committed and trial per-point memories (a checkpoint; StateArchive.hh).
  void save(StateArchive &a) const;
  PetscErrorCode load(const StateArchive &a);
  // Starts the Newton solve of a load step: clears the chatter guard. A point whose contact state
  // flips kChatterFlips times between the residual evaluations of one solve is then held in
  // contact for the rest of it, its penalty law extended smoothly to small openings (g < halo).
  // Why: a point whose equilibrium lies at the contact boundary sees stiffness k/t when in and 0
  // when out, so Newton sends it out from in and in from out, forever (measured on
  // case2_hard_soft: two points alternating between gaps −1.7e-7 and +1e-12 mm for 30 iterations,
  // the residual stuck at 1.5e-3). Held, the point's law is smooth, Newton converges, and the
  // point ends at the boundary with a force of the order of the residual tolerance.
  void beginSolve();
  // Stiffness probe (cf. RigidContact::setProbe): while on, an evaluate with K treats every point
  // open by less than the halo as held, so K has the stiffness of the contacts about to form.
  void setProbe(bool on) { probe_ = on; }
  static constexpr int kChatterFlips = 3;
  // Load time since the committed state, Δt of the damping rate (x − x_n)/Δt; Δt <= 0: no damping.
  void setStepTime(double dt) { stepTime_ = dt; }

  // Face pairs (slave, master) that may come into contact within `margin` of their current
  // positions: the couplings the tangent's sparsity must hold.
  void candidatePairs(const double *x, double margin, std::vector<std::pair<int, int>> &pairs);
  // Largest step fraction keeping every point's halo admissible (cf. RigidContact::stepLimit).
  double stepLimit(const double *x, const double *du, double tau);
  // Largest contact pressure at each face's nodes (for output).
  void nodalPressure(std::vector<double> &p) const;
  // Total length (2D) or area (3D) of particle surface in contact with other particles (each
  // contact counted once): nodal gaps against the master found for each face, interpolated over
  // the face.
  double contactWidth(const double *x) const;
  // Wall time (s) spent in detection by evaluate(): the broad phase and the closest-point
  // projections of every slave point (a part of the contact time).
  double searchTime() const { return searchTime_; }

 private:
  void commitFaceBodies();  // faceBodyOld_ from the surface's current bodies
  // What findMaster's rules between fragments (LineFace::kFragments) read and write for one slave
  // point: the point and all nodes at the committed state (null: the barrier rule is off); its
  // index (face × Gauss point; -1: none), whose committed ignored bodies (ignOld_) stay ignored
  // while the point is inside them; the kIgnoredSlots bodies this evaluation ignores (null: not
  // recorded; -1: none).
  struct PointMemory {
    const double *xqn = nullptr, *xn = nullptr;
    long gi = -1;
    int *ignored = nullptr;
  };
  // The passes over every active face, for a face type of LineFace.hh or TriangleFace.hh: the
  // slave points' contact (evaluate), the step limit, the contact measure (contactWidth).
  template <class Face>
  PetscErrorCode evaluateFaces(const double *x, const double *xn, double *R, Mat K, Result &res);
  // The overlap a slave point xq's contact with face g (projection p, coordinates x) does not feel.
  template <class Face>
  double startOverlap(size_t gq, int f, int g, const typename Face::Projection &p, const double *x, const double *xq,
                      const PointMemory &memory) const;
  template <class Face>
  double stepLimitFaces(const double *x, const double *du, double tau);
  template <class Face>
  double contactMeasure(const double *x) const;
  // Nearest admissible opposing master face for the point xq of face f with outward normal ns, at
  // coordinates x (-1: none; bp its projection).
  template <class Face>
  int findMaster(int f, const double *xq, const double *ns, const double *x, typename Face::Projection &bp,
                 const PointMemory &memory) const;
  // Whether the rules between fragments and released faces rule out master face g (projection p)
  // for face f; nIgnored counts the bodies recorded in memory.ignored.
  template <class Face>
  bool fragmentRulesSkip(int f, int g, const typename Face::Projection &p, const PointMemory &memory,
                         int &nIgnored) const;
  // The trial histories reset from the committed ones before an evaluation; returns the damping
  // rate c/Δt (0: none).
  double beginEvaluation();
  // The pair parameters of slave point gq (particle ps) against master particle pm.
  template <class Face>
  typename Face::Params pairParams(size_t gq, int ps, int pm, const ContactLaw &law, double dampRate,
                                   bool held) const;
  // An active (not probed) slave point's results, from either dimension's pair evaluation, into
  // res and the trial histories: output pressure, active-set signature, energies, stick/slip
  // (frictional: μ > 0 for the pair), penetration ratio, master particle, damping (rated: a damping
  // rate this evaluation). The friction traction itself is stored by the caller.
  template <class Pair>
  void recordPoint(size_t gq, int f, int best, int pm, const ContactLaw &law, bool frictional, bool rated,
                   const Pair &pr, Result &res);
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
  // Chatter guard, per slave Gauss point: state at the last residual evaluation (-1: none yet),
  // flips in this solve, held in contact.
  std::vector<signed char> lastIn_;
  std::vector<unsigned char> flips_, held_;
  // Per slave point (face × Gauss point): committed and trial friction traction (a component
  // along the tangent in 2D, three in 3D), master particle.
  std::vector<double> tOld_, tNew_;
  std::vector<int> mOld_, mNew_;  // also with damping alone
  // Damping: committed and trial penetration per slave point (empty with c = 0), and Δt.
  std::vector<double> penOld_, penNew_;
  // Per slave point: the bodies it was ignored inside (between fragments of one particle, or behind
  // a face released since the committed state), committed and trial; -1: none.
  static constexpr int kIgnoredSlots = 4;
  static constexpr double kFragmentEntry = 0.5;  // entry depth / halo of the rule between fragments
  // Per halo: the deepest new contact between fragments, and how much deeper than its motion a new
  // contact may start and still feel its whole overlap (startOverlap).
  static constexpr double kNewContactDepth = 0.1;
  std::vector<int> ignOld_, ignNew_;  // kIgnoredSlots per slave point
  std::vector<char> activeOld_;       // faces active at the committed state (empty: all)
  std::vector<int> bodyOld_, bodyNew_;  // per slave point: the body it is in contact with (-1: none)
  static constexpr int kBeforeCommit = -2;  // bodyOld_ before the first commit
  // Per face: its body at the committed state. The memories above hold committed body numbers,
  // and a release at the commit renumbers the piece that splits off (CohesiveZone::updateBodies),
  // so they are compared with a master face's committed body, not its current one.
  std::vector<int> faceBodyOld_;
  // Per slave point: the overlap it does not feel (startOverlap) and the body it is inside of
  // (-1: none), committed and trial.
  std::vector<double> offOld_, offNew_;
  std::vector<int> offBodyOld_, offBodyNew_;
  double stepTime_ = 0.0;
  bool probe_ = false;
  std::vector<double> gpPressure_;  // trial pressure per slave point (output)
  double searchTime_ = 0.0;
};

}  // namespace compax
