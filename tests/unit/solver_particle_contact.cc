// Particle–particle contact (contact/ParticleContact.*, ContactPair.hh) through the whole Model.
//
// (i)   Tangent: two discs pressed into each other and against two platens; the assembled tangent
//       is compared with central finite differences of the residual (small/finite kinematics,
//       P1/P2, halo/linear law, with and without Coulomb friction between the particles, sticking
//       and slipping points both present).
// (ii)  Large sliding: a slider block dragged over a block across many of the block's surface
//       segments; the normal contact force stays continuous and no point penetrates deeper than
//       the halo (what is and is not guaranteed: the comment of the test).
// (iii) Self-contact: a U-shaped body whose prongs are pushed together until the slot closes;
//       with -contact_self the slot faces stop at the halo, without it they pass through.
#include "PetscTestMain.hh"
#include "contact/ContactPair.hh"
#include "meshing/RectangleMesher.hh"
#include "meshing/TemplateMesh.hh"
#include "solver_support.hh"

#include <array>
#include <cstdio>
#include <map>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

std::vector<double> Coordinates(const Model<2> &model, const Eigen::VectorXd &u)
{
  std::vector<double> x(model.disc().X());
  for (size_t i = 0; i < x.size(); ++i) x[i] += u(i);
  return x;
}

// ---------------------------------------------------------------------------------------------
// (i) Tangent against finite differences.
//
// Two discs of radius 1 (bottom: particle 0 centred at (0,−1); top: particle 1 at (0,1)) touch
// at the origin; platens at y = ±2. The checked state is prescribed, particle by particle:
//   u = G (X − c_k) + d_k + flattening + noise,
// G a 3 % compression with shear, d_k = ±(slide, −δ) moving the discs into each other (overlap
// 2(δ − 0.03) = 0.4 t at the origin, t the halo), the flattening ∓β x²/2 (β = 0.9) making
// the contact patch wider (more active Gauss points than two bare circles overlapping by < t;
// weighted by exp(−(Y/0.4)²) so it acts near the contact only),
// noise 1e-3 h per dof so no symmetry hides a wrong term. The platens advance at ~(δ + 0.03 + t/2)
// per unit load time, so at t ≈ 1 they penetrate the discs by about half the halo too.
//
// Friction (μ = 0.5 between the particles, -contact_friction): the history is built by two
// commits, u = 0 at t = 0 (nothing in contact: no history) and u1 at t = 1 (slide chosen so the
// step-1 slip at the patch centre nearly cancels the G-rotation's), after which the trial state
// u2 = u1 + a small extra slide (relative 2·slide2) + shear + noise leaves the patch centre
// sticking (high pressure) and its edges slipping. slide2 and the load time are scanned until the
// state is safe.
//
// Edges (FD is meaningless if a perturbation crosses one): a Gauss point entering or leaving
// contact, changing master face, or switching between stick and slip. All of these change the
// particle contact's signature (a hash of the active points, their master faces and, with
// friction, their stick/slip states), which is observable without re-implementing the search. A
// candidate state is accepted only if four random perturbations of 100 δ per dof (δ = ε·max|u|,
// the FD step) leave the signature unchanged and every platen gap is 100 δ from zero; then every
// FD evaluation (±δ) must still see the base signature, which the test asserts.

struct TCase {
  const char *kinematics;
  int order;
  const char *law;
  bool friction;
};

void PrintTo(const TCase &c, std::ostream *os)
{
  *os << c.kinematics << " P" << c.order << " " << c.law << (c.friction ? " friction" : "");
}

std::string TName(const ::testing::TestParamInfo<TCase> &info)
{
  return std::string(info.param.kinematics) + "_P" + std::to_string(info.param.order) + "_" +
         info.param.law + (info.param.friction ? "_friction" : "");
}

constexpr double kStrain = 0.03, kEps = 1e-7, kMuP = 0.5, kFlat = 0.9;

std::string TwoDiscOptions(const TCase &c, double h, bool friction)
{
  // Platen travel per unit load time: the discs' compression (ε R + δ with δ = ε R + t/5) plus
  // half the halo; histories run to t = 2 so the load time can be scanned around 1.
  const double t = 0.1 * h, travel = 2 * kStrain + 0.2 * t + 0.5 * t;
  std::ostringstream o;
  o.precision(17);
  o << "-particles_layout list -particles_centers 0,-1,0,1 -particles_radii 1"
    << " -particles_material steel -mat_steel_model elastic -mat_steel_E " << kE << " -mat_steel_nu " << kNu
    << " -mat_steel_density 7.8e-9 -mesh_h_surface " << h << " -mesh_h_interior " << h << " -mesh_order "
    << c.order << " -kinematics " << c.kinematics << " -contact_law " << c.law
    << " -solver_regularization 1e-8 -rigid_bodies top,bottom"
    << " -rigid_top_segment -8,2,8,2 -rigid_top_normal 0,-1 -rigid_top_times 0,1,2 -rigid_top_uy 0,"
    << -travel << "," << -2 * travel << " -rigid_bottom_segment -8,-2,8,-2 -rigid_bottom_normal 0,1"
    << " -rigid_bottom_times 0,1,2 -rigid_bottom_uy 0," << travel << "," << 2 * travel;
  if (friction) o << " -contact_friction " << kMuP;
  return o.str();
}

// u = G (X − c_k) + (±slide, ∓δ) ∓ flat·x²/2 e_y + noise (upper signs: the top disc, particle 1).
Eigen::VectorXd DiscState(const Model<2> &model, const Eigen::Matrix2d &G, double delta, double slide,
                          double flat, double noise, unsigned seed)
{
  const std::vector<double> &X = model.disc().X();
  const std::vector<int> &np = model.disc().nodeParticle();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd u(X.size());
  for (size_t k = 0; k < np.size(); ++k) {
    const double s = np[k] == 1 ? 1.0 : -1.0, cy = np[k] == 1 ? 1.0 : -1.0;
    const Eigen::Vector2d d = G * Eigen::Vector2d(X[2 * k], X[2 * k + 1] - cy);
    u(2 * k) = d(0) + s * slide + noise * U(rng);
    const double w = std::exp(-std::pow(X[2 * k + 1] / 0.4, 2));  // flattening near y = 0 only
    u(2 * k + 1) = d(1) - s * delta - s * 0.5 * flat * w * X[2 * k] * X[2 * k] + noise * U(rng);
  }
  return u;
}

double MinAbsPlatenGap(const Model<2> &model, const Eigen::VectorXd &u)
{
  const SurfaceMesh &S = model.disc().surface();
  const std::vector<double> x = Coordinates(model, u);
  double m = 1e30;
  for (int f = 0; f < S.numFaces(); ++f)
    for (int q = 0; q < S.nqp; ++q) {
      Eigen::Vector2d xq = Eigen::Vector2d::Zero();
      for (int a = 0; a < S.nfn; ++a) {
        const int n = S.faceNodes[(size_t)f * S.nfn + a];
        xq += S.N[(size_t)q * S.nfn + a] * Eigen::Vector2d(x[2 * n], x[2 * n + 1]);
      }
      for (const RigidBody<2> &b : model.bodies()) {
        double g;
        if (b.gap(xq, model.trialTime(), g)) m = std::min(m, std::abs(g));
      }
    }
  return m;
}

struct ContactState {
  int active = 0, sticking = 0, slipping = 0;
  std::uint64_t signature = 0;
  double penRatio = 0.0, dissipation = 0.0;
};

ContactState StateOf(const Model<2> &model)
{
  const auto &r = model.particleContactResult();
  return {r.active, r.sticking, r.slipping, r.signature, r.maxPenetrationRatio, r.frictionDissipation};
}

class ParticleTangentFD : public ::testing::TestWithParam<TCase> {
 protected:
  void build(double h)
  {
    const TCase &c = GetParam();
    sm_ = std::make_unique<SceneModel>(TwoDiscOptions(c, h, c.friction));
    ASSERT_EQ(sm_->ierr, 0);
    if (c.friction) {
      sm0_ = std::make_unique<SceneModel>(TwoDiscOptions(c, h, false));
      ASSERT_EQ(sm0_->ierr, 0);
    }
    Model<2> &model = sm_->model;
    ASSERT_TRUE(model.particleContact().active());
    ASSERT_EQ(model.particleContact().friction(), c.friction);
    const double t = 0.1 * h;  // halo thickness
    const int n = model.disc().numDofs();
    Eigen::Matrix2d G1, G2;
    G1 << 0.4 * kStrain, 0.2 * kStrain, -0.1 * kStrain, -kStrain;
    G2 << 1e-3, 0.0, 5e-4, 0.0;  // vanishes at the contact points (0, ±1): moves everything else
    // Step 1: overlap 0.4 t at the origin (δ = ε R + t/5), relative slip at the centre
    // 2·slide1 − 0.4 ε ≈ 0 (slide1 = 0.2 ε).
    const Eigen::VectorXd u1 = DiscState(model, G1, kStrain + 0.2 * t, 0.2 * kStrain, kFlat, 1e-3 * h, 12345);
    if (c.friction) {
      // History: commit u = 0 (t = 0, nothing in contact), then u1 (t = 1).
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      for (SceneModel *s : {sm_.get(), sm0_.get()}) {
        ASSERT_EQ(Commit(s->model, zero, 0.0), 0);
        ASSERT_EQ(Commit(s->model, u1, 1.0), 0);
      }
      committed_ = StateOf(model);
    }
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    bool found = false;
    Eigen::VectorXd r;
    // Extra relative slide 2·slide2 of the trial state, in units of t (friction only): the
    // centre's stick limit is μ·x ≈ 0.5·0.4 t, so a few per cent of t leaves the middle sticking.
    const std::vector<double> slides = c.friction ? std::vector<double>{0.04, 0.03, 0.05, 0.02, 0.06, 0.015, 0.08, 0.01}
                                                  : std::vector<double>{0.0};
    for (double slide2 : slides) {
      for (unsigned seed : {777u, 778u, 779u}) {
        u_ = u1 + DiscState(model, G2, 0.0, slide2 * t, 0.0, 1e-3 * h, seed);
        scale_ = u_.cwiseAbs().maxCoeff();
        const double delta = kEps * scale_;
        for (double time : {1.0, 0.98, 1.02, 0.96, 1.04, 0.94, 1.06}) {
          model.setTrialTime(time);
          platenGap_ = MinAbsPlatenGap(model, u_);
          if (platenGap_ < 100 * delta) continue;
          ASSERT_EQ(Residual(model, u_, r0_), 0);
          if (!model.admissible()) continue;
          state_ = StateOf(model);
          if (state_.active < 4 || (c.friction && (state_.sticking < 2 || state_.slipping < 2))) break;
          bool robust = true;
          for (int k = 0; k < 4 && robust; ++k) {
            Eigen::VectorXd w(n);
            for (int i = 0; i < n; ++i) w(i) = 100 * delta * U(rng);
            ASSERT_EQ(Residual(model, u_ + w, r), 0);
            robust = model.particleContactResult().signature == state_.signature;
          }
          if (!robust) continue;
          found = true;
          break;
        }
        if (found) break;
      }
      if (found) break;
    }
    ASSERT_TRUE(found) << "no safe state (last: active " << state_.active << ", sticking " << state_.sticking
                       << ", slipping " << state_.slipping << ")";
    ASSERT_EQ(Residual(model, u_, r0_), 0);
    ASSERT_EQ(model.particleContactResult().signature, state_.signature);
    // Contact is active on both platens too.
    ASSERT_GT(model.contactResult().bodyForce[0].norm(), 0.0);
    ASSERT_GT(model.contactResult().bodyForce[1].norm(), 0.0);
    if (c.friction) ASSERT_GT(state_.dissipation, 0.0);
    ASSERT_EQ(compax::test::Tangent(model, u_, &K_), 0);
    // The same state with the top disc moved 4 mm sideways: everything but the particle contact
    // (elastic terms and platen gaps are invariant under the translation).
    Eigen::VectorXd shifted = u_;
    for (int k = 0; k < n / 2; ++k)
      if (model.disc().nodeParticle()[k] == 1) shifted(2 * k) += 4.0;
    ASSERT_EQ(compax::test::Tangent(model, shifted, &Kfar_), 0);
    ASSERT_EQ(model.particleContactResult().active, 0);
    if (c.friction) {
      sm0_->model.setTrialTime(model.trialTime());
      ASSERT_EQ(compax::test::Tangent(sm0_->model, u_, &K0_), 0);
    }
    std::printf("  state at t = %.2f: %d active particle-contact points (%d sticking, %d slipping; committed "
                "%d + %d), max penetration ratio %.2f, platen gap margin %.2e (δ = %.2e)\n",
                model.trialTime(), state_.active, state_.sticking, state_.slipping, committed_.sticking,
                committed_.slipping, state_.penRatio, platenGap_, kEps * scale_);
  }
  void TearDown() override
  {
    for (Mat *A : {&K_, &Kfar_, &K0_})
      if (*A) MatDestroy(A);
  }

  Eigen::VectorXd centralDifference(const Eigen::VectorXd &v, double delta)
  {
    Eigen::VectorXd rp, rm;
    Model<2> &model = sm_->model;
    EXPECT_EQ(Residual(model, u_ + delta * v, rp), 0);
    EXPECT_EQ(model.particleContactResult().signature, state_.signature) << "the + perturbation switched a point";
    EXPECT_EQ(Residual(model, u_ - delta * v, rm), 0);
    EXPECT_EQ(model.particleContactResult().signature, state_.signature) << "the − perturbation switched a point";
    return (rp - rm) / (2 * delta);
  }

  std::unique_ptr<SceneModel> sm_, sm0_;  // the scene, and (friction) the same scene frictionless
  Eigen::VectorXd u_, r0_;
  Mat K_ = nullptr, Kfar_ = nullptr, K0_ = nullptr;
  double scale_ = 0.0, platenGap_ = 0.0;
  ContactState state_, committed_;
};

// Requirement: K v equals the central-difference derivative of R along random directions v, with
// particle–particle contact active (relative difference < 1e-6).
TEST_P(ParticleTangentFD, MatchesFiniteDifferencesAlongRandomDirections)
{
  build(0.1);
  if (HasFatalFailure()) return;
  const int n = (int)u_.size();
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double delta = kEps * scale_;
  double worst = 0.0, share = 0.0, fshare = 0.0;
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = U(rng);
    v /= v.cwiseAbs().maxCoeff();
    const Eigen::VectorXd Kv = Apply(K_, v), fd = centralDifference(v, delta);
    worst = std::max(worst, (Kv - fd).norm() / Kv.norm());
    share = std::max(share, (Kv - Apply(Kfar_, v)).norm() / Kv.norm());
    if (K0_) fshare = std::max(fshare, (Kv - Apply(K0_, v)).norm() / Kv.norm());
  }
  std::printf("%s P%d %s%s, %d dofs: particle-contact share of Kv %.2e, friction share %.2e, worst FD "
              "difference %.3e\n",
              GetParam().kinematics, GetParam().order, GetParam().law, GetParam().friction ? " friction" : "", n,
              share, fshare, worst);
  // δ = 1e-7 max|u|: truncation ~(δ/t)² < 1e-12 and round-off ~1e-16 ||R||/(δ ||K||) ~ 1e-9, so 1e-6
  // (the requirement) has three orders of margin, and a wrong or missing term larger than 1e-6 of
  // Kv fails it. The particle contact (and friction) terms must be > 1e-3 of Kv for that to mean
  // anything: they are compared with the tangent without them.
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(share, 1e-3);
  if (GetParam().friction) EXPECT_GT(fshare, 1e-3);
}

// Requirement: every column of K equals the central-difference derivative of R along that dof
// (relative difference per column < 1e-6, and < 1e-6 of the particle-contact part in the columns
// where that part is > 10 % of the column), on a coarse mesh.
TEST_P(ParticleTangentFD, MatchesFiniteDifferencesColumnByColumn)
{
  build(0.25);
  if (HasFatalFailure()) return;
  const int n = (int)u_.size();
  const double delta = kEps * scale_;
  Eigen::MatrixXd Kd, Kf;
  ASSERT_EQ(ToDense(K_, Kd), 0);
  ASSERT_EQ(ToDense(Kfar_, Kf), 0);
  // Contact columns: FD noise ~1e-8 of the column is ≤ 1e-7 of a part that is ≥ 10 % of it.
  const ColumnCheck c = CompareColumns(Kd, Kf, [&](const Eigen::VectorXd &e) { return centralDifference(e, delta); });
  const double worst = c.worst, worstContact = c.worstPart;
  const int worstCol = c.worstCol, contactCols = c.partCols;
  std::printf("%s P%d %s%s, %d dofs: worst column %d: %.3e; in the %d columns where particle contact is "
              "> 10%%, worst relative to the contact part: %.3e\n",
              GetParam().kinematics, GetParam().order, GetParam().law, GetParam().friction ? " friction" : "", n,
              worstCol, worst, contactCols, worstContact);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(contactCols, 0);
  EXPECT_LT(worstContact, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    ParticleContact, ParticleTangentFD,
    ::testing::Values(TCase{"small", 1, "halo", false}, TCase{"small", 1, "linear", false},
                      TCase{"small", 2, "halo", false}, TCase{"small", 2, "linear", false},
                      TCase{"finite", 1, "halo", false}, TCase{"finite", 1, "linear", false},
                      TCase{"finite", 2, "halo", false}, TCase{"finite", 2, "linear", false},
                      TCase{"small", 1, "halo", true}, TCase{"small", 1, "linear", true},
                      TCase{"small", 2, "halo", true}, TCase{"small", 2, "linear", true},
                      TCase{"finite", 1, "halo", true}, TCase{"finite", 1, "linear", true},
                      TCase{"finite", 2, "halo", true}, TCase{"finite", 2, "linear", true}),
    TName);

// ---------------------------------------------------------------------------------------------
// Geometry, independent of the contact search: penetration of a particle's surface points into
// another body (or, for self-contact, into the material across a slot), from the deformed
// boundary sampled finely (P2 faces: 16 chords each, so the chord error h²/(8·16²·R) ≪ t).

struct Segment {
  Eigen::Vector2d a, b;
};

Eigen::Vector2d FacePoint(const SurfaceMesh &S, const std::vector<double> &x, int f, double s)
{
  double N[3], dN[3], d2N[3];
  if (S.nfn == 2) LineShape<2>::eval(s, N, dN, d2N);
  else LineShape<3>::eval(s, N, dN, d2N);
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int a = 0; a < S.nfn; ++a) {
    const int n = S.faceNodes[(size_t)f * S.nfn + a];
    p += N[a] * Eigen::Vector2d(x[2 * n], x[2 * n + 1]);
  }
  return p;
}

template <class Pick>
std::vector<Segment> Boundary(const SurfaceMesh &S, const std::vector<double> &x, Pick &&pick)
{
  const int sub = S.nfn == 2 ? 1 : 16;
  std::vector<Segment> segs;
  for (int f = 0; f < S.numFaces(); ++f)
    if (pick(f))
      for (int k = 0; k < sub; ++k)
        segs.push_back({FacePoint(S, x, f, -1.0 + 2.0 * k / sub), FacePoint(S, x, f, -1.0 + 2.0 * (k + 1) / sub)});
  return segs;
}

// Surface points of the faces picked: nodes and contact Gauss points.
template <class Pick>
std::vector<Eigen::Vector2d> SurfacePoints(const SurfaceMesh &S, const std::vector<double> &x, Pick &&pick)
{
  std::vector<Eigen::Vector2d> pts;
  for (int f = 0; f < S.numFaces(); ++f) {
    if (!pick(f)) continue;
    for (int a = 0; a < S.nfn; ++a) {
      const int n = S.faceNodes[(size_t)f * S.nfn + a];
      pts.emplace_back(x[2 * n], x[2 * n + 1]);
    }
    for (int q = 0; q < S.nqp; ++q) {
      Eigen::Vector2d p = Eigen::Vector2d::Zero();
      for (int a = 0; a < S.nfn; ++a) {
        const int n = S.faceNodes[(size_t)f * S.nfn + a];
        p += S.N[(size_t)q * S.nfn + a] * Eigen::Vector2d(x[2 * n], x[2 * n + 1]);
      }
      pts.push_back(p);
    }
  }
  return pts;
}

double Distance(const Eigen::Vector2d &p, const std::vector<Segment> &segs)
{
  double d = 1e300;
  for (const Segment &s : segs) {
    const Eigen::Vector2d e = s.b - s.a;
    const double l = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (p - s.a - l * e).norm());
  }
  return d;
}

// Crossing number of a closed boundary (any order of its segments).
bool Inside(const Eigen::Vector2d &p, const std::vector<Segment> &segs)
{
  bool in = false;
  for (const Segment &s : segs)
    if ((s.a.y() > p.y()) != (s.b.y() > p.y())) {
      const double xc = s.a.x() + (p.y() - s.a.y()) / (s.b.y() - s.a.y()) * (s.b.x() - s.a.x());
      if (p.x() < xc) in = !in;
    }
  return in;
}

// Largest depth of particle a's surface points inside particle b (0: none inside).
double Penetration(const Model<2> &model, const std::vector<double> &x, int a, int b)
{
  const SurfaceMesh &S = model.disc().surface();
  const std::vector<Segment> body = Boundary(S, x, [&](int f) { return S.faceParticle[f] == b; });
  double pen = 0.0;
  for (const Eigen::Vector2d &p : SurfacePoints(S, x, [&](int f) { return S.faceParticle[f] == a; }))
    if (Inside(p, body)) pen = std::max(pen, Distance(p, body));
  return pen;
}

PetscErrorCode CommittedCoordinates(const Model<2> &model, std::vector<double> &x)
{
  PetscFunctionBeginUser;
  PetscCall(model.currentCoordinates(model.committed(), x));
  PetscFunctionReturn(0);
}

// ---------------------------------------------------------------------------------------------
// (ii) Large sliding across segment ends.
//
// A block 2.4 x 0.3 mm (particle 0, RectangleMesher structured, element size 0.05: its top
// surface y = 0 is 48 straight segments) rests on the fixed platen `bottom`; a slider block
// 0.4 x 0.2 mm (particle 1, RectangleMesher unstructured, h 0.025: a mesh that matches nowhere,
// halo t = 0.0025) sits on it at x = −0.6 under the platen `top`. Both platens have friction μ = 1
// (they hold what they touch); the particle contact is frictionless.
// t ∈ [0, 1]: `top` presses down by 0.002 mm (the slider's whole bottom face in contact);
// t ∈ [1, 3]: it moves +x by 1.2 mm and drags the slider across 24 of the block's segments,
// 0.006 mm (an eighth of a segment) per step, while the slider's 16 bottom faces and their Gauss
// points pass the block's segment ends. The platen height is fixed while sliding, so the normal
// force N (the top platen's push) must stay nearly constant: it may ripple (the block's far ends
// come nearer), but it must not jump when Gauss points pass segment ends.
//
// The blocks' "radii" are their half heights: the scene's overlap check knows only discs, and the
// radius otherwise only scales the (negligible, 1e-5) regularisation springs.
//
// What this guarantees, and what not. Guaranteed (checked below, P1 and P2): large sliding of a
// body whose sliding face is held flat, across the segment ends of non-matching meshes, with a
// continuous normal force and no penetration beyond the halo. Not guaranteed: the quasi-static
// sliding of a curved body held at a single point. The former version of this test dragged a disc
// (held at its top by the platen's stick) over the frictionless block, and Newton stalled after
// 0.0013 mm (P1) and 0.03 mm (P2) of sliding, the active set unchanged while |R| fell by
// 0.1-0.5% per iteration: the disc can roll about its top point, and that rolling lifts it off the
// block (an inverted pendulum, negative geometric stiffness, held only by the faceting and the
// regularisation). That is a property of the scene, a near-singular static problem, not a
// discontinuity of the contact; such a scene needs the hybrid solver's dynamic stages, and no test
// requires the implicit one to take it.
class LargeSliding : public ::testing::TestWithParam<int> {};

// Requirement: while a flat slider slides across 24 master segments the normal contact force is
// continuous (no step change above 1 % of N, ripple below 5 %) and no surface point penetrates
// the other body deeper than the halo t.
TEST_P(LargeSliding, NormalForceContinuousAndPenetrationBelowHalo)
{
  const int order = GetParam();
  const double h = 0.025, t = 0.1 * h, press = 0.002, slide = 1.2;
  std::ostringstream o;
  o.precision(17);
  o << "-particles_layout list -particles_centers 0,-0.15,-0.6,0.1 -particles_radii 0.15,0.1"
    << " -particles_material steel -mat_steel_model elastic -mat_steel_E " << kE << " -mat_steel_nu " << kNu
    << " -mat_steel_density 7.8e-9 -mesh_h_surface " << h << " -mesh_h_interior 0.05 -mesh_order " << order
    << " -kinematics finite -contact_law halo -solver_regularization 1e-5 -rigid_bodies top,bottom"
    << " -rigid_top_segment -3,0.2,3,0.2 -rigid_top_normal 0,-1 -rigid_top_friction 1"
    << " -rigid_top_times 0,1,3 -rigid_top_uy 0," << -press << "," << -press << " -rigid_top_ux 0,0," << slide
    << " -rigid_bottom_segment -3,-0.3,3,-0.3 -rigid_bottom_normal 0,1 -rigid_bottom_friction 1"
    << " -load_t_end 3";
  std::string err;
  const TemplateMesh &block = RectangleMesher::get({2.4, 0.3, 0.05, order, true}, err);
  ASSERT_GT(block.numCells(), 0) << err;
  const TemplateMesh &slider = RectangleMesher::get({0.4, 0.2, h, order, false}, err);
  ASSERT_GT(slider.numCells(), 0) << err;
  SceneModel sm(o.str(), [&](Scene &s) {
    s.particles[0].mesh = &block;
    s.particles[1].mesh = &slider;
    return PetscErrorCode(0);
  });
  ASSERT_EQ(sm.ierr, 0);
  Model<2> &model = sm.model;
  ASSERT_EQ(model.commit(model.committed()), 0);  // starts the platens' friction history
  ImplicitRun<2> solver;
  LoadSettings ld = sm.settings.load;
  ld.t_end = 3.0, ld.dt = 1e-3, ld.dt_min = 1e-8, ld.dt_max = 0.01;
  ld.regularization = sm.settings.load.regularization;
  ASSERT_EQ(solver.setup(&model, ld, kE * 0.5), 0);
  struct Step {
    double t, N, Nb, fx, pen, ratio;
    int active;
  };
  std::vector<Step> steps;
  std::vector<double> x;
  PetscErrorCapture capture;
  const PetscErrorCode ierr = solver.run([&](const SolverStats &) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCall(CommittedCoordinates(model, x));
    Step s;
    s.t = model.committedTime();
    s.N = -model.bodyForce()[0](1), s.Nb = model.bodyForce()[1](1), s.fx = model.bodyForce()[0](0);
    s.pen = std::max(Penetration(model, x, 1, 0), Penetration(model, x, 0, 1));
    s.ratio = model.particleContactResult().maxPenetrationRatio;
    s.active = model.particleContactResult().active;
    steps.push_back(s);
    PetscFunctionReturn(0);
  });
  ASSERT_EQ(ierr, 0) << capture.message();
  ASSERT_NEAR(steps.back().t, 3.0, 1e-12);
  double Nmin = 1e300, Nmax = 0.0, Nsum = 0.0, jump = 0.0, penMax = 0.0, ratioMax = 0.0, fxMax = 0.0;
  int n = 0, minActive = 1 << 30;
  const Step *prev = nullptr;
  for (const Step &s : steps) {
    penMax = std::max(penMax, s.pen), ratioMax = std::max(ratioMax, s.ratio);
    if (s.t > 1.0 + 1e-9) {
      Nmin = std::min(Nmin, s.N), Nmax = std::max(Nmax, s.N), Nsum += s.N, n++;
      fxMax = std::max(fxMax, std::abs(s.fx));
      minActive = std::min(minActive, s.active);
      if (prev && prev->t > 1.0 + 1e-9) jump = std::max(jump, std::abs(s.N - prev->N));
    }
    prev = &s;
  }
  const double Nmean = Nsum / n;
  std::printf("P%d: %zu steps (%d sliding): N mean %.2f N/mm, ripple (max−min)/mean %.3e, largest step change "
              "%.3e of N, |fx| max %.2e of N; active points >= %d; penetration max %.3e mm = %.3f t (search's "
              "ratio %.3f)\n",
              order, steps.size(), n, Nmean, (Nmax - Nmin) / Nmean, jump / Nmean, fxMax / Nmean, minActive,
              penMax, penMax / t, ratioMax);
  EXPECT_GE(n, 150);  // 200 sliding steps of dt_max (fewer only if steps were cut)
  EXPECT_GT(minActive, 0);
  // The halo law's bound at the Gauss points and nodes of both surfaces (measured independently
  // of the search; measured 0.025 t).
  EXPECT_LT(penMax, t);
  // Continuity: 46 (P1) and 72 (P2) Gauss points or more are active, so a point lost or doubled at
  // a segment end would change N by about N/46 = 2.2% (P1) or N/72 = 1.4% (P2) at once. Between
  // consecutive samples an eighth of a segment apart a continuous N may change by its ripple slope
  // times that distance; the ripple must stay below 5 % of N, and the largest step change below
  // 1 %. Measured: ripple 1.6% (the block's ends, 0.6 mm away at the start and the end of the
  // slide), largest step change 0.19% (P1) and 0.13% (P2), |fx| 6e-4 and 2e-3 of N.
  EXPECT_LT((Nmax - Nmin) / Nmean, 0.05);
  EXPECT_LT(jump / Nmean, 0.01);
  // The slider is pushed only through the top platen's stick: frictionless particle contact
  // resists sliding only through the surfaces' faceting (|fx| below 1 % of N).
  EXPECT_LT(fxMax / Nmean, 0.01);
}

INSTANTIATE_TEST_SUITE_P(ParticleContact, LargeSliding, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int> &i) { return "P" + std::to_string(i.param); });

// ---------------------------------------------------------------------------------------------
// (iii) Self-contact.
//
// A U-shaped body (the cheap alternative to crushing a ring until its inside folds: no mesher is
// needed beyond a structured grid, and the slot closes after a small bending of the prongs): the
// block [−0.25, 0.25] x [−0.5, 0.5] mm without the slot [−0.05, 0.05] x [−0.3, 0.5], so two
// prongs 0.2 wide and 0.8 long stand 0.1 apart on a base 0.2 thick. Frictionless walls `left` and
// `right`, tilted by 0.05 rad so that they touch the prongs' outer top corners first (their
// segments reach beyond the body, so contact never ends at a segment end), move inwards by 0.06
// each (t ∈ [0, 1]); `bottom` supports the base. Regularisation 1e-5 holds the body's vertical
// rigid mode (frictionless walls) during the first steps; its force is 1e-5 of the elastic one. The prongs bend as cantilevers and the slot closes at
// about 0.05: with -contact_self the slot faces (faces of the same particle, far apart along its
// boundary) must then carry the rest of the push and stay within the halo of each other; without
// it they pass through each other by about 2·0.06 − 0.1 = 0.02 mm = 4 t.

// Structured grid of squares of size h over [x0, x0 + nx h] x [y0, y0 + ny h], keeping the
// squares `keep(i, j)` accepts, each split into two counter-clockwise triangles (alternating
// diagonals); P2 edge nodes at the exact midpoints; boundary faces oriented body-on-the-left.
template <class Keep>
TemplateMesh GridMesh(double x0, double y0, double h, int nx, int ny, int order, Keep &&keep)
{
  TemplateMesh T;
  T.dim = 2, T.order = order, T.nodesPerCell = order == 1 ? 3 : 6, T.nodesPerFace = order == 1 ? 2 : 3;
  std::map<std::pair<int, int>, int> vid;
  std::vector<std::array<int, 3>> tris;
  auto vertex = [&](int i, int j) {
    auto it = vid.find({i, j});
    if (it != vid.end()) return it->second;
    const int id = (int)vid.size();
    vid[{i, j}] = id;
    T.X.push_back(x0 + i * h), T.X.push_back(y0 + j * h);
    return id;
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!keep(i, j)) continue;
      const int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      if ((i + j) % 2 == 0) tris.push_back({a, b, c}), tris.push_back({a, c, d});
      else tris.push_back({a, b, d}), tris.push_back({b, c, d});
    }
  T.numVertices = (int)vid.size();
  std::map<std::pair<int, int>, int> edgeCount, mid;
  for (const auto &t : tris)
    for (int e = 0; e < 3; ++e) {
      const int u = t[e], v = t[(e + 1) % 3];
      edgeCount[{std::min(u, v), std::max(u, v)}]++;
    }
  auto midNode = [&](int u, int v) {
    const std::pair<int, int> key{std::min(u, v), std::max(u, v)};
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    const int id = (int)T.X.size() / 2;
    mid[key] = id;
    T.X.push_back(0.5 * (T.X[2 * u] + T.X[2 * v])), T.X.push_back(0.5 * (T.X[2 * u + 1] + T.X[2 * v + 1]));
    return id;
  };
  for (const auto &t : tris) {
    for (int k = 0; k < 3; ++k) T.cells.push_back(t[k]);
    if (order == 2)
      for (int e = 0; e < 3; ++e) T.cells.push_back(midNode(t[e], t[(e + 1) % 3]));
  }
  for (const auto &t : tris)
    for (int e = 0; e < 3; ++e) {
      const int u = t[e], v = t[(e + 1) % 3];
      if (edgeCount[{std::min(u, v), std::max(u, v)}] != 1) continue;
      T.faces.push_back(u), T.faces.push_back(v);
      if (order == 2) T.faces.push_back(midNode(u, v));
    }
  return T;
}

struct SelfContactRun {
  bool completed = false;
  std::string error;
  double penetration = 0.0;  // largest depth of a slot-face point past the opposite slot face
  double ratio = 0.0;        // the contact search's largest penetration ratio
  int finalActive = 0;       // active particle-contact points at the end
  double slotGap = 0.0;      // smallest distance between the slot faces' top ends at the end
};

SelfContactRun RunU(int order, bool self)
{
  const double h = 0.05, push = 0.06, nx = 1 / std::hypot(1.0, 0.05), ny = 0.05 * nx;  // wall normals
  std::ostringstream o;
  o.precision(17);
  o << "-particles_layout list -particles_centers 0,0 -particles_radii 0.56 -particles_material steel"
    << " -mat_steel_model elastic -mat_steel_E " << kE << " -mat_steel_nu " << kNu
    << " -mat_steel_density 7.8e-9 -mesh_h_surface " << h << " -mesh_h_interior " << h << " -mesh_order " << order
    << " -kinematics finite -contact_law halo -solver_regularization 1e-5 -rigid_bodies left,right,bottom"
    << " -rigid_left_segment -0.3,-0.5,-0.245,0.6 -rigid_left_normal " << nx << "," << -ny << " -rigid_left_times 0,1"
    << " -rigid_left_ux 0," << push << " -rigid_right_segment 0.3,-0.5,0.245,0.6 -rigid_right_normal " << -nx
    << "," << -ny
    << " -rigid_right_times 0,1 -rigid_right_ux 0," << -push
    << " -rigid_bottom_segment -1,-0.5,1,-0.5 -rigid_bottom_normal 0,1 -load_t_end 1"
    << (self ? " -contact_self" : "");
  // 10 x 20 squares; the slot is columns 4, 5 from row 4 up.
  const TemplateMesh U = GridMesh(-0.25, -0.5, h, 10, 20, order, [](int i, int j) { return !(j >= 4 && (i == 4 || i == 5)); });
  SelfContactRun run;
  SceneModel sm(o.str(), [&](Scene &s) {
    s.particles[0].mesh = &U;
    return PetscErrorCode(0);
  });
  if (sm.ierr) {
    run.error = "set-up failed";
    return run;
  }
  Model<2> &model = sm.model;
  const SurfaceMesh &S = model.disc().surface();
  const std::vector<double> &X = model.disc().X();
  // Slot faces: all nodes on x = −0.05 (left prong's inner face) or x = +0.05, above the slot
  // bottom y = −0.3.
  auto onSlot = [&](int f, double xs) {
    for (int a = 0; a < S.nfn; ++a) {
      const int n = S.faceNodes[(size_t)f * S.nfn + a];
      if (std::abs(X[2 * n] - xs) > 1e-9 || X[2 * n + 1] < -0.3 + 1e-9) return false;
    }
    return true;
  };
  ImplicitRun<2> solver;
  LoadSettings ld = sm.settings.load;
  ld.t_end = 1.0, ld.dt = 1e-3, ld.dt_min = 1e-8, ld.dt_max = 0.02;
  ld.regularization = sm.settings.load.regularization;
  if (solver.setup(&model, ld, kE * 1.0)) {
    run.error = "solver set-up failed";
    return run;
  }
  std::vector<double> x;
  PetscErrorCapture capture;
  const PetscErrorCode ierr = solver.run([&](const SolverStats &) -> PetscErrorCode {
    PetscFunctionBeginUser;
    PetscCall(CommittedCoordinates(model, x));
    // Depth of each slot-face point past the opposite slot face, measured horizontally against
    // the opposite face's sampled chords that span its height (the slot faces stay nearly
    // vertical: prong rotations are a few degrees).
    for (int side = 0; side < 2; ++side) {
      const double xs = side == 0 ? -0.05 : 0.05, xo = -xs;
      const std::vector<Segment> opp = Boundary(S, x, [&](int f) { return onSlot(f, xo); });
      for (const Eigen::Vector2d &p : SurfacePoints(S, x, [&](int f) { return onSlot(f, xs); }))
        for (const Segment &sg : opp) {
          if ((sg.a.y() - p.y()) * (sg.b.y() - p.y()) > 0.0) continue;
          const double xc = sg.a.x() + (p.y() - sg.a.y()) / (sg.b.y() - sg.a.y()) * (sg.b.x() - sg.a.x());
          // Left-prong points penetrate when right of the right prong's face, and vice versa.
          run.penetration = std::max(run.penetration, side == 0 ? p.x() - xc : xc - p.x());
        }
    }
    if (model.particleContact().active()) run.ratio = std::max(run.ratio, model.particleContactResult().maxPenetrationRatio);
    PetscFunctionReturn(0);
  });
  run.completed = ierr == 0;
  if (ierr) run.error = capture.message();
  if (model.particleContact().active()) run.finalActive = model.particleContactResult().active;
  return run;
}

// Requirement: with -contact_self the folding slot faces of one particle stop within the halo of
// each other (no point deeper than t = 0.1 h past the opposite face) while self-contact carries
// the push; without it the same faces pass through each other (so the check can fail).
class SelfContact : public ::testing::TestWithParam<int> {};

TEST_P(SelfContact, SlotFacesDoNotInterpenetrate)
{
  const int order = GetParam();
  const double t = 0.1 * 0.05;  // halo
  const SelfContactRun with = RunU(order, true), without = RunU(order, false);
  std::printf("P%d: with -contact_self: %s, slot penetration %.3e mm = %.3f t (search's ratio %.3f), %d active "
              "self-contact points at the end; without: %s, slot penetration %.3e mm = %.2f t\n",
              order, with.completed ? "completed" : with.error.c_str(), with.penetration, with.penetration / t,
              with.ratio, with.finalActive, without.completed ? "completed" : without.error.c_str(),
              without.penetration, without.penetration / t);
  ASSERT_TRUE(with.completed) << with.error;
  ASSERT_TRUE(without.completed) << without.error;
  // The halo law's bound, at the contact Gauss points and the nodes (measured independently of
  // the search). Nodes may in principle exceed a Gauss point's depth by the face's rotation over
  // the node–Gauss point distance; the slot faces are straight and nearly parallel, so no
  // allowance is needed (measured below 0.5 t).
  EXPECT_LT(with.penetration, t);
  EXPECT_LT(with.ratio, 1.0);
  EXPECT_GT(with.finalActive, 0);
  EXPECT_GT(with.penetration, 0.0);  // the slot did close (points in contact penetrate a little)
  // Without self-contact the prongs overlap by about 4 t; 2 t leaves room for the bending shape.
  EXPECT_GT(without.penetration, 2 * t);
}

INSTANTIATE_TEST_SUITE_P(ParticleContact, SelfContact, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int> &i) { return "P" + std::to_string(i.param); });

}  // namespace
