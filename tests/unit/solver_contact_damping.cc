// Normal contact damping (-contact_damping c): traction max(0, p(x) + c·v_n) while in contact, with
// v_n = (x − x_n)/Δt in the quasi-static solver (contact/ContactLaw.hh AddDamping).
//
// (a) Tangent: the assembled tangent with damping active is the derivative of the residual
//     (central finite differences), for rigid-platen contact (disc between platens) and for
//     particle–particle contact (two discs); with rigid contact the objective's derivative is the
//     residual (damping's incremental potential).
// (b) Force: the damping force equals an independent computation c·∫v_n dS: closed forms for a
//     rigid flat and for two blocks pressed flat on flat (uniform penetration), including the
//     clamp; and at every accepted step of a solved run (disc squeezed by moving platens), against
//     c·Σ (x − x_n)/Δt·dS recomputed from the Gauss points of the committed states.
// (c) c = 0, or damping without a rate (Δt = 0) or without motion (x = x_n): residual identical,
//     bit for bit, to the undamped model.
// (d) ContactLaw::dampedEnergy is the primitive of the damped traction (clamp included), and a
//     bad -contact_damping is refused with one line naming the option.
#include "PetscTestMain.hh"
#include "meshing/RectangleMesher.hh"
#include "solver_support.hh"

#include <cstdio>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

PetscErrorCode Objective(Model<2> &model, const Eigen::VectorXd &u, double &f)
{
  Vec U;
  PetscFunctionBeginUser;
  PetscCall(model.createVector(&U));
  PetscCall(FromEigen(u, U));
  PetscCall(model.objective(U, f));
  PetscCall(VecDestroy(&U));
  PetscFunctionReturn(0);
}

std::uint64_t Signature(const Model<2> &m) { return m.activeSignature(); }

// Gauss point q of face f at displacement u.
Eigen::Vector2d GaussPoint(const Model<2> &model, const Eigen::VectorXd &u, int f, int q)
{
  const SurfaceMesh &S = model.disc().surface();
  const std::vector<double> &X = model.disc().X();
  Eigen::Vector2d xq = Eigen::Vector2d::Zero();
  for (int a = 0; a < S.nfn; ++a) {
    const int n = S.faceNodes[(size_t)f * S.nfn + a];
    xq += S.N[(size_t)q * S.nfn + a] * Eigen::Vector2d(X[2 * n] + u(2 * n), X[2 * n + 1] + u(2 * n + 1));
  }
  return xq;
}

constexpr double kEps = 1e-7;  // FD step relative to max|u| (as in solver_tangent.cc)

// ---------------------------------------------------------------------------------------------
// (d) The damped traction and its potential, pointwise.

// Requirement: dΨ/dx = max(0, p + a(x − x_n)) for both laws, across the clamp (x < s*), at first
// touch (x_n = 0) and with x_n > 0; central differences, relative 1e-7 (the step 1e-6 x_halo
// gives truncation ~1e-12, round-off ~1e-16 Ψ/(δ p) ~ 1e-9).
TEST(ContactDampingLaw, DampedEnergyIsThePrimitiveOfTheDampedTraction)
{
  for (ContactLawType type : {ContactLawType::Halo, ContactLawType::Linear}) {
    ContactLaw law;
    law.type = type, law.k = 2e5, law.t = 0.01;
    double worst = 0.0;
    int clamped = 0, points = 0;
    for (double xn : {0.0, 0.002, 0.006})
      for (double a : {2e6, 2e7, 2e8})
        for (double x = 2e-4; x < 0.0095; x += 3.7e-4) {
          double p, dp;
          ASSERT_TRUE(law.pressure(x, p, dp));
          const bool c = AddDamping(a, x - xn, p, dp);
          const double d = 1e-6 * law.t;
          const double fd = (law.dampedEnergy(x + d, xn, a) - law.dampedEnergy(x - d, xn, a)) / (2 * d);
          // Right at the clamp's root the difference straddles the kink: skip those points.
          double pr, dpr, pl, dpl;
          law.pressure(x + d, pr, dpr), law.pressure(x - d, pl, dpl);
          if (AddDamping(a, x + d - xn, pr, dpr) != AddDamping(a, x - d - xn, pl, dpl)) continue;
          clamped += c, points++;
          if (c) EXPECT_EQ(fd, 0.0) << "x " << x << " xn " << xn << " a " << a;
          else worst = std::max(worst, std::abs(fd - p) / p);
        }
    std::printf("  %s law: %d points (%d clamped), worst |dΨ/dx − p_total|/p_total %.2e\n",
                type == ContactLawType::Halo ? "halo" : "linear", points, clamped, worst);
    EXPECT_LT(worst, 1e-7);
    EXPECT_GT(clamped, 3);
    // First touch: Ψ = φ + a x²/2.
    EXPECT_NEAR(law.dampedEnergy(0.004, 0.0, 2e7), law.energy(0.004) + 0.5 * 2e7 * 0.004 * 0.004,
                1e-12 * law.energy(0.004));
  }
}

// Requirement: a negative, infinite or nan -contact_damping is refused with one message naming
// the option (the integration test asserts the same line on stderr).
TEST(ContactDampingOption, BadValueIsRefusedNamingTheOption)
{
  for (const char *v : {"-1", "inf", "nan"}) {
    DiscSetup s;
    s.extra = std::string("-contact_damping ") + v;
    ScopedOptions options(SceneOptions(s).c_str());
    Scene scene;
    scene.name = "unit";
    ASSERT_EQ(scene.setFromOptions(PETSC_COMM_SELF), 0);
    RunSettings settings;
    PetscErrorCapture capture;
    EXPECT_NE(settings.setFromOptions(PETSC_COMM_SELF, scene), 0);
    EXPECT_EQ(capture.message(), std::string("-contact_damping = ") + v + " must be non-negative and finite");
  }
  DiscSetup s;
  s.extra = "-contact_damping 2.5";
  DiscModel dm(s);
  ASSERT_EQ(dm.ierr, 0);
  EXPECT_EQ(dm.settings.contact.damping, 2.5);
  EXPECT_TRUE(dm.model.contact().damped());
}

// ---------------------------------------------------------------------------------------------
// (b) Closed forms: flat on flat, uniform penetration.
//
// A block a x b = 1 x 0.5 mm (P2, h = 0.05) rests with its bottom face on the platen `bottom`,
// which moves up by d0 at t = 1 and d1 at t = 2 (linear in between). The block is held at u = 0
// (the forces are evaluated, not solved): the state at t = 1 is committed, the trial state is
// t = 1.5. Every bottom Gauss point then penetrates by x = (d0 + d1)/2 and moved by x − d0 over
// Δt = 0.5, v = (d1 − d0) per unit load time; the side faces' Gauss points are 0.0056 mm above
// the bottom, beyond the halo (0.005 mm), so they never touch. Σ dS over the bottom face is a
// exactly, so the platen force is fy = (p(x) + c·v)·a to round-off: with and without damping the
// difference is c·v·a, and the dissipation of the increment c·v²·Δt·a. Moving away faster than the
// law's pressure can follow, the clamp leaves no force (no adhesion).
constexpr double kBlockA = 1.0, kBlockB = 0.5, kBlockH = 0.05;

std::string BlockOptions(double d0, double d1, double c)
{
  std::ostringstream o;
  o.precision(17);
  const double R = 0.5 * std::hypot(kBlockA, kBlockB), yb = -0.5 * kBlockB;
  o << "-particles_layout list -particles_centers 0,0 -particles_radii " << R
    << " -particles_material block -mat_block_model elastic -mat_block_E " << kE
    << " -mat_block_nu 0.3 -mat_block_density 7.8e-9 -mesh_h_surface " << kBlockH
    << " -mesh_h_interior " << kBlockH << " -mesh_order 2 -kinematics finite"
    << " -rigid_bodies bottom -rigid_bottom_segment -3," << yb << ",3," << yb
    << " -rigid_bottom_normal 0,1 -rigid_bottom_times 0,1,2 -rigid_bottom_uy 0," << d0 << "," << d1
    << " -contact_damping " << c;
  return o.str();
}

struct BlockEval {
  double fy = 0.0, dissipation = 0.0;
  int active = 0, clamped = 0;
};

BlockEval EvalBlock(double d0, double d1, double c, double t)
{
  ScopedOptions options(BlockOptions(d0, d1, c).c_str());
  Scene scene;
  scene.name = "damping_block";
  BlockEval r;
  EXPECT_EQ(scene.setFromOptions(PETSC_COMM_SELF), 0);
  RunSettings settings;
  EXPECT_EQ(settings.setFromOptions(PETSC_COMM_SELF, scene), 0);
  std::string err;
  const TemplateMesh &mesh = RectangleMesher::get({kBlockA, kBlockB, kBlockH, 2, false}, err);
  EXPECT_GT(mesh.numCells(), 0) << err;
  scene.particles[0].mesh = &mesh;
  Model<2> model;
  EXPECT_EQ(model.setup(PETSC_COMM_SELF, scene, settings.model()), 0);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(model.disc().numDofs());
  EXPECT_EQ(Commit(model, u, 1.0), 0);
  model.setTrialTime(t);
  Eigen::VectorXd res;
  EXPECT_EQ(Residual(model, u, res), 0);
  EXPECT_TRUE(model.admissible());
  r.fy = model.contactResult().bodyForce[0](1);
  r.dissipation = model.contactResult().dampingDissipation;
  r.active = model.contactResult().active;
  r.clamped = model.contactResult().dampingClamped;
  return r;
}

// Requirement: platen force with damping minus without = c·v·a, dissipation c·v²·Δt·a, relative
// 1e-12 (sums of a few hundred equal terms), and no tension when the clamp acts.
TEST(ContactDampingClosedForm, RigidFlatOnBlock)
{
  const double halo = 0.1 * kBlockH, d0 = 0.2 * halo, d1 = 0.6 * halo, c = 3e6;
  const double v = d1 - d0, dt = 0.5, x = 0.5 * (d0 + d1);
  const BlockEval damped = EvalBlock(d0, d1, c, 1.5), plain = EvalBlock(d0, d1, 0.0, 1.5);
  ContactLaw law;
  law.k = kE, law.t = halo;
  double p, dp;
  ASSERT_TRUE(law.pressure(x, p, dp));
  std::printf("  %d active points: fy %.10g (undamped %.10g, law p·a %.10g), damping c·v·a %.10g\n",
              damped.active, damped.fy, plain.fy, p * kBlockA, c * v * kBlockA);
  ASSERT_GT(damped.active, 20);
  EXPECT_EQ(damped.active, plain.active);
  EXPECT_NEAR(plain.fy, p * kBlockA, 1e-12 * p);
  EXPECT_NEAR(damped.fy - plain.fy, c * v * kBlockA, 1e-12 * damped.fy);
  EXPECT_NEAR(damped.dissipation, c * v * v * dt * kBlockA, 1e-12 * damped.dissipation);
  EXPECT_EQ(plain.dissipation, 0.0);
  EXPECT_EQ(damped.clamped, 0);

  // Retreating: d1 < d0. c = 3e6: the total p(x) + c·v stays positive; c = 1e9 makes it
  // negative everywhere, and the clamp leaves exactly no force.
  const double r0 = 0.6 * halo, r1 = 0.2 * halo, xr = 0.5 * (r0 + r1), vr = r1 - r0;
  ASSERT_TRUE(law.pressure(xr, p, dp));
  const BlockEval slow = EvalBlock(r0, r1, c, 1.5), fast = EvalBlock(r0, r1, 1e9, 1.5);
  EXPECT_NEAR(slow.fy, (p + c * vr) * kBlockA, 1e-12 * p);
  EXPECT_GT(slow.fy, 0.0);
  EXPECT_EQ(slow.clamped, 0);
  EXPECT_EQ(fast.fy, 0.0);
  EXPECT_EQ(fast.clamped, fast.active);
  // Clamped: the damping traction is −p, its work over dx = xr − r0 < 0 is p·|dx|·a >= 0.
  EXPECT_NEAR(fast.dissipation, p * (r0 - xr) * kBlockA, 1e-12 * fast.dissipation);
}

// Two blocks a x b stacked at y = 0 (upper centred at b/2, lower at −b/2, same mesh), the upper
// translated down by d0 (committed at t = 1) and d1 (trial at t = 2, Δt = 1): both interface
// faces penetrate by d1 uniformly, each side is slave with half the weight, so the force on the
// lower block is (p(d1) + c·(d1 − d0))·a. The regularizing springs are off, and a rigid
// translation has no internal force, so the residual summed over the lower block's nodes is that
// force (R = f_int − f_contact: the lower block is pushed down, f_contact,y < 0).
struct PairEval {
  double fy = 0.0, dissipation = 0.0;
  int active = 0, clamped = 0;
};

PairEval EvalStack(double d0, double d1, double c, int order)
{
  std::ostringstream o;
  o.precision(17);
  o << "-particles_layout list -particles_centers 0," << 0.5 * kBlockB << ",0," << -0.5 * kBlockB
    << " -particles_radii " << 0.5 * kBlockB << " -particles_material block -mat_block_model elastic"
    << " -mat_block_E " << kE << " -mat_block_nu 0.3 -mat_block_density 7.8e-9"
    << " -mesh_h_surface " << kBlockH << " -mesh_h_interior " << kBlockH << " -mesh_order " << order
    << " -kinematics small -solver_regularization 0 -rigid_bodies far -rigid_far_segment -3,50,3,50"
    << " -rigid_far_normal 0,-1 -contact_damping " << c;
  ScopedOptions options(o.str().c_str());
  Scene scene;
  scene.name = "damping_stack";
  PairEval r;
  EXPECT_EQ(scene.setFromOptions(PETSC_COMM_SELF), 0);
  RunSettings settings;
  EXPECT_EQ(settings.setFromOptions(PETSC_COMM_SELF, scene), 0);
  std::string err;
  const TemplateMesh &mesh = RectangleMesher::get({kBlockA, kBlockB, kBlockH, order, false}, err);
  EXPECT_GT(mesh.numCells(), 0) << err;
  scene.particles[0].mesh = scene.particles[1].mesh = &mesh;
  Model<2> model;
  EXPECT_EQ(model.setup(PETSC_COMM_SELF, scene, settings.model()), 0);
  const std::vector<int> &np = model.disc().nodeParticle();
  const int nn = model.disc().numNodes();
  auto translated = [&](double d) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * nn);
    for (int n = 0; n < nn; ++n)
      if (np[n] == 0) u(2 * n + 1) = -d;
    return u;
  };
  EXPECT_EQ(Commit(model, translated(d0), 1.0), 0);
  model.setTrialTime(2.0);
  Eigen::VectorXd res;
  EXPECT_EQ(Residual(model, translated(d1), res), 0);
  EXPECT_TRUE(model.admissible());
  for (int n = 0; n < nn; ++n)
    if (np[n] == 1) r.fy += res(2 * n + 1);
  r.dissipation = model.particleContactResult().dampingDissipation;
  r.active = model.particleContactResult().active;
  r.clamped = model.particleContactResult().dampingClamped;
  return r;
}

// Requirement: the particle–particle damping force is c·v·a (relative 1e-9: the residual sum
// includes the internal forces of a rigid translation, zero to round-off ~1e-16 E d/h per node),
// its dissipation c·v²·Δt·a, and the clamp leaves no force.
TEST(ContactDampingClosedForm, TwoBlocksFlatOnFlat)
{
  const double halo = 0.1 * kBlockH, d0 = 0.2 * halo, d1 = 0.5 * halo, c = 3e6, v = d1 - d0;
  ContactLaw law;
  law.k = kE, law.t = halo;
  double p, dp;
  ASSERT_TRUE(law.pressure(d1, p, dp));
  for (int order : {1, 2}) {
    const PairEval damped = EvalStack(d0, d1, c, order), plain = EvalStack(d0, d1, 0.0, order);
    std::printf("  P%d, %d active slave points: force %.10g (undamped %.10g, p·a %.10g), c·v·a %.10g\n",
                order, damped.active, damped.fy, plain.fy, p * kBlockA, c * v * kBlockA);
    ASSERT_GT(damped.active, 20);
    EXPECT_NEAR(plain.fy, p * kBlockA, 1e-9 * p);
    EXPECT_NEAR(damped.fy - plain.fy, c * v * kBlockA, 1e-9 * damped.fy);
    EXPECT_NEAR(damped.dissipation, c * v * v * kBlockA, 1e-12 * damped.dissipation);
    EXPECT_EQ(damped.clamped, 0);
    // Separating fast (d1 < d0, c large): no tension.
    const PairEval fast = EvalStack(d1, d0 * 0.5, 1e10, order);
    EXPECT_EQ(fast.clamped, fast.active);
    EXPECT_NEAR(fast.fy, 0.0, 1e-9 * p);
  }
}

// ---------------------------------------------------------------------------------------------
// (b) A solved run: a disc (R = 1, P2, h = 0.1) squeezed by two platens moving at constant speed
// (0.01 mm each over t ∈ [0, 1], steps of up to Δt = 0.05), c = 1e6 MPa·s/mm. After every accepted
// step, from the committed states U_{k−1} (t_{k−1}) and U_k (t_k) alone: the penetration of every
// face Gauss point against each platen, x = max(0, −g), and the platen force predicted as
//   F = Σ p(x_k) n dS + c·Σ (x_k − x_{k−1})/Δt n dS   (clamped points: 0),
// both sums recomputed here from the Gauss points. The model's platen force must equal it, and the
// damping part must be a sizeable share of it.
TEST(ContactDampingSolved, PlatenForceIsLawPlusCTimesIntegralOfRate)
{
  DiscSetup s;
  s.h = 0.1, s.order = 2, s.kinematics = "finite", s.regularization = 1e-8;
  s.platens = true, s.squeeze = 0.01, s.tEnd = 1.0;
  const double c = 1e6;
  s.extra = "-contact_damping 1e6";
  DiscModel dm(s);
  ASSERT_EQ(dm.ierr, 0);
  Model<2> &model = dm.model;
  ContactLaw law;
  law.k = kE, law.t = 0.1 * s.h;
  ImplicitRun<2> solver;
  LoadSettings ld = dm.settings.load;
  ld.t_end = 1.0, ld.dt = 0.01, ld.dt_min = 1e-6, ld.dt_max = 0.05;
  ASSERT_EQ(solver.setup(&model, ld, kE * 2 * s.radius), 0);
  const SurfaceMesh &S = model.disc().surface();
  Eigen::VectorXd uPrev = Eigen::VectorXd::Zero(model.disc().numDofs());
  double tPrev = 0.0, worst = 0.0, share = 0.0;
  int steps = 0;
  auto penetration = [&](const Eigen::VectorXd &u, double t, int f, int q, int b) {
    double g;
    return model.bodies()[b].gap(GaussPoint(model, u, f, q), t, g) && g < 0.0 ? -g : 0.0;
  };
  PetscErrorCapture capture;
  const PetscErrorCode ierr = solver.run([&](const SolverStats &) -> PetscErrorCode {
    PetscFunctionBeginUser;
    Eigen::VectorXd u;
    PetscCall(ToEigen(model.committed(), u));
    const double t = model.committedTime(), a = c / (t - tPrev);
    for (int b = 0; b < 2; ++b) {
      const Eigen::Vector2d n = model.bodies()[b].normal();
      double law_ = 0.0, damp = 0.0;
      for (int f = 0; f < S.numFaces(); ++f)
        for (int q = 0; q < S.nqp; ++q) {
          const double x = penetration(u, t, f, q, b), dS = S.dS[(size_t)f * S.nqp + q];
          if (x <= 0.0) continue;
          double p, dp;
          if (!law.pressure(x, p, dp)) continue;
          law_ += p * dS;
          damp += std::max(a * (x - penetration(uPrev, tPrev, f, q, b)), -p) * dS;
        }
      const Eigen::Vector2d F = (law_ + damp) * n, Fm = model.bodyForce()[b];
      worst = std::max(worst, (Fm - F).norm() / F.norm());
      share = std::max(share, std::abs(damp) / F.norm());
      if (b == 0 && (steps % 5 == 4))
        std::printf("  t %.2f: top fy %.8g, law part %.8g, damping part %.8g (model − predicted %.2e)\n", t,
                    Fm(1), law_ * n(1), damp * n(1), (Fm - F).norm());
    }
    uPrev = u, tPrev = t, steps++;
    PetscFunctionReturn(0);
  });
  ASSERT_EQ(ierr, 0) << capture.message();
  ASSERT_NEAR(model.committedTime(), 1.0, 1e-12);
  std::printf("  %d steps, worst |F_model − F_predicted|/|F| %.2e, largest damping share %.3f, damping "
              "dissipation %.6g N·mm/mm, external work %.6g\n",
              steps, worst, share, model.energy().dampingDissipation(), model.energy().externalWork());
  // Both are the same sums of the same Gauss-point quantities, computed independently: round-off
  // (the rate x_k − x_{k−1} loses digits to cancellation, ~1e-16 x/Δx per point).
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(share, 0.05);
  EXPECT_GT(model.energy().dampingDissipation(), 0.0);
  EXPECT_LT(model.energy().dampingDissipation(), model.energy().externalWork());
}

// ---------------------------------------------------------------------------------------------
// (a) Tangent vs central finite differences with damping active.
//
// Rigid: the disc between platens of solver_tangent.cc (3 % compression with shear, rotation and
// nodal noise at t = 1, platens past the disc by up to half the halo), the committed state being
// half of it at t = 0.5 (Δt = 0.5, so every active point has moved and entering points count their
// whole penetration). c is chosen so that a = c/Δt equals the normal stiffness k/t at first
// touch: the damping part of the tangent is of the size of the law's.
//
// Active-set edge: instead of geometric margins, the model's active-set signature (contact points,
// stick/slip and clamp state, master faces) is required to be the same at every perturbed state
// u ± δv as at u: no point crosses a kink between the two evaluations of a central difference, so
// the difference sees a smooth function and its error is truncation ~(δ/t_halo)² plus round-off
// ~1e-16 |R|/(δ |Kv|) ~ 1e-9: 1e-6 leaves three orders of margin and fails any wrong term of that
// relative size.
struct Case {
  const char *kinematics;
  int order;
  const char *law;
};

void PrintTo(const Case &c, std::ostream *os) { *os << c.kinematics << " P" << c.order << " " << c.law; }

std::string Name(const ::testing::TestParamInfo<Case> &info)
{
  return std::string(info.param.kinematics) + "_P" + std::to_string(info.param.order) + "_" +
         info.param.law;
}

constexpr double kStrain = 0.03;

Eigen::VectorXd Deformation(const Model<2> &model, const Eigen::Matrix2d &G, double noise, unsigned seed,
                            const std::vector<Eigen::Vector2d> &shift = {})
{
  const std::vector<double> &X = model.disc().X();
  const std::vector<int> &np = model.disc().nodeParticle();
  const int n = model.disc().numDofs();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd u(n);
  for (int k = 0; k < n / 2; ++k) {
    Eigen::Vector2d d = G * Eigen::Vector2d(X[2 * k], X[2 * k + 1]);
    if (!shift.empty()) d += shift[np[k]];
    u(2 * k) = d(0) + noise * U(rng);
    u(2 * k + 1) = d(1) + noise * U(rng);
  }
  return u;
}

// The FD comparison shared by the rigid and particle cases: models with damping (dm) and without
// (dm0) at the same committed state; u the checked state.
struct FDResult {
  double worstRandom = 0.0, worstColumn = 0.0, share = 0.0, objective = 0.0;
  int columns = 0;
};

void CompareWithFD(Model<2> &model, Model<2> &model0, const Eigen::VectorXd &u, bool columns,
                   bool objective, FDResult &out)
{
  const int n = (int)u.size();
  const double delta = kEps * u.cwiseAbs().maxCoeff();
  Eigen::VectorXd r0;
  ASSERT_EQ(Residual(model, u, r0), 0);
  ASSERT_TRUE(model.admissible());
  const std::uint64_t sig = Signature(model);
  Mat K, K0;
  ASSERT_EQ(compax::test::Tangent(model, u, &K), 0);
  ASSERT_EQ(compax::test::Tangent(model0, u, &K0), 0);
  auto cd = [&](const Eigen::VectorXd &v) {
    Eigen::VectorXd rp, rm;
    EXPECT_EQ(Residual(model, u + delta * v, rp), 0);
    EXPECT_EQ(Signature(model), sig) << "a perturbation crossed an active-set edge";
    EXPECT_EQ(Residual(model, u - delta * v, rm), 0);
    EXPECT_EQ(Signature(model), sig) << "a perturbation crossed an active-set edge";
    return Eigen::VectorXd((rp - rm) / (2 * delta));
  };
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = U(rng);
    v /= v.cwiseAbs().maxCoeff();
    const Eigen::VectorXd Kv = Apply(K, v), fd = cd(v);
    out.worstRandom = std::max(out.worstRandom, (Kv - fd).norm() / Kv.norm());
    out.share = std::max(out.share, (Kv - Apply(K0, v)).norm() / Kv.norm());
    // The objective's directional derivative is R·v (energy line search): damping's incremental
    // potential included. Rigid contact only: particle contact with the smoothed master normal is
    // not the gradient of an energy at all.
    if (!objective) continue;
    // A 100x larger step: f is a total energy, so its difference loses digits to cancellation
    // (round-off ~1e-16 |f|/(δ |R·v|), measured 4e-7 at δ); truncation stays ~(100 δ/t_halo)² < 1e-8.
    double fp, fm;
    const double df = 100 * delta;
    ASSERT_EQ(Objective(model, u + df * v, fp), 0);
    EXPECT_EQ(Signature(model), sig) << "a perturbation crossed an active-set edge";
    ASSERT_EQ(Objective(model, u - df * v, fm), 0);
    EXPECT_EQ(Signature(model), sig) << "a perturbation crossed an active-set edge";
    const double dfd = (fp - fm) / (2 * df), rv = r0.dot(v);
    out.objective = std::max(out.objective, std::abs(dfd - rv) / std::abs(rv));
  }
  if (columns) {
    Eigen::MatrixXd Kd, K0d;
    ASSERT_EQ(ToDense(K, Kd), 0);
    ASSERT_EQ(ToDense(K0, K0d), 0);
    for (int j = 0; j < n; ++j) {
      const Eigen::VectorXd col = Kd.col(j);
      if ((col - K0d.col(j)).norm() == 0.0) continue;  // no damping in this column: solver_tangent's
      Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
      e(j) = 1.0;
      out.worstColumn = std::max(out.worstColumn, (col - cd(e)).norm() / col.norm());
      out.columns++;
    }
  }
  MatDestroy(&K);
  MatDestroy(&K0);
}

class DampingTangentRigid : public ::testing::TestWithParam<Case> {};

// Requirement: with damping active against rigid platens, K v equals the central difference of R
// along random directions and every damped column of K equals the central difference along its
// dof (relative < 1e-6); the damping part of Kv is > 1e-2 of it; dObjective·v = R·v (< 1e-6).
TEST_P(DampingTangentRigid, MatchesFiniteDifferences)
{
  const Case &c = GetParam();
  for (double h : {0.1, 0.25}) {
    DiscSetup s;
    s.h = h, s.order = c.order, s.kinematics = c.kinematics, s.law = c.law;
    s.regularization = 1e-8, s.platens = true;
    const double travel = kStrain + 0.5 * 0.1 * h, dt = 0.5;
    s.tEnd = 2.0, s.squeeze = 2.0 * travel;
    DiscSetup s0 = s;
    std::ostringstream o;
    o << "-contact_damping " << dt * kE / (0.1 * h);  // a = c/Δt = k/t
    s.extra = o.str();
    DiscModel dm(s), dm0(s0);
    ASSERT_EQ(dm.ierr, 0);
    ASSERT_EQ(dm0.ierr, 0);
    Eigen::Matrix2d G;
    G << 0.4 * kStrain, 0.2 * kStrain, -0.1 * kStrain, -kStrain;
    const Eigen::VectorXd u0 = Deformation(dm.model, 0.5 * G, 0.0, 1);
    const Eigen::VectorXd u = Deformation(dm.model, G, 1e-3 * h, 12345);
    for (DiscModel *d : {&dm, &dm0}) {
      ASSERT_EQ(Commit(d->model, u0, 1.0 - dt), 0);
      d->model.setTrialTime(1.0);
    }
    FDResult r;
    CompareWithFD(dm.model, dm0.model, u, h > 0.2, true, r);
    if (HasFatalFailure()) return;
    const auto &res = dm.model.contactResult();
    std::printf("%s P%d %s h %.2f, %d dofs: %d active points (%d clamped), damping share of Kv %.2e, "
                "worst FD random %.3e, columns (%d damped) %.3e, objective %.3e\n",
                c.kinematics, c.order, c.law, h, (int)u.size(), res.active, res.dampingClamped, r.share,
                r.worstRandom, r.columns, r.worstColumn, r.objective);
    ASSERT_GE(res.active, 4);
    EXPECT_LT(r.worstRandom, 1e-6);
    EXPECT_LT(r.worstColumn, 1e-6);
    EXPECT_LT(r.objective, 1e-6);
    EXPECT_GT(r.share, 1e-2);
    if (h > 0.2) EXPECT_GT(r.columns, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Damping, DampingTangentRigid,
                         ::testing::Values(Case{"small", 1, "halo"}, Case{"small", 2, "linear"},
                                           Case{"finite", 1, "linear"}, Case{"finite", 2, "halo"}),
                         Name);

// Particle–particle: two discs R = 1 touching at (0, 1) (centres (0, 0) and (0, 2)), halo
// 0.5 h so that the contact spans several faces. Committed: the upper disc moved down by 0.2 of
// the halo (t = 1); checked: moved by 0.5 of the halo and sideways by 0.02 mm, both discs
// compressed 0.2 % with nodal noise (t = 2, Δt = 1). a = c/Δt = k/t.
class DampingTangentParticles : public ::testing::TestWithParam<Case> {};

std::string TwoDiscOptions(const Case &c, double h, double damping)
{
  std::ostringstream o;
  o.precision(17);
  o << "-particles_layout list -particles_centers 0,0,0,2 -particles_radii 1"
    << " -particles_material steel -mat_steel_model elastic -mat_steel_E " << kE
    << " -mat_steel_nu " << kNu << " -mat_steel_density 7.8e-9"
    << " -mesh_h_surface " << h << " -mesh_h_interior " << h << " -mesh_order " << c.order
    << " -kinematics " << c.kinematics << " -contact_law " << c.law << " -contact_halo 0.5"
    << " -rigid_bodies far -rigid_far_segment -3,100,3,100 -rigid_far_normal 0,-1"
    << " -contact_damping " << damping;
  return o.str();
}

struct TwoDiscs {
  TwoDiscs(const Case &c, double h, double damping) : options(TwoDiscOptions(c, h, damping).c_str())
  {
    scene.name = "unit";
    ierr = SetupModel(model, scene, settings);
  }
  ScopedOptions options;
  Scene scene;
  RunSettings settings;
  Model<2> model;
  PetscErrorCode ierr = 0;
};

// Requirement: as for the rigid case, with particle–particle contact (the AD tangent of
// contact/ContactPair.hh picks up the damping term).
TEST_P(DampingTangentParticles, MatchesFiniteDifferences)
{
  const Case &c = GetParam();
  for (double h : {0.1, 0.25}) {
    const double halo = 0.5 * h, dt = 1.0;
    auto m = std::make_unique<TwoDiscs>(c, h, dt * kE / halo);
    Model<2> &model = m->model;
    ASSERT_EQ(m->ierr, 0);
    // The two models in turn: ScopedOptions are a stack, each model reads its own on setup.
    auto m0 = std::make_unique<TwoDiscs>(c, h, 0.0);
    ASSERT_EQ(m0->ierr, 0);
    ASSERT_TRUE(model.particleContact().active());
    Eigen::Matrix2d G = -0.002 * Eigen::Matrix2d::Identity();
    const Eigen::VectorXd u0 =
        Deformation(model, Eigen::Matrix2d::Zero(), 0.0, 1, {Eigen::Vector2d(0, 0), Eigen::Vector2d(0, -0.2 * halo)});
    const Eigen::VectorXd u = Deformation(model, G, 1e-3 * h, 4242,
                                          {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.02, -0.5 * halo)});
    for (Model<2> *md : {&model, &m0->model}) {
      ASSERT_EQ(Commit(*md, u0, 1.0), 0);
      md->setTrialTime(1.0 + dt);
    }
    FDResult r;
    CompareWithFD(model, m0->model, u, h > 0.2, false, r);
    if (HasFatalFailure()) return;
    const auto &res = model.particleContactResult();
    std::printf("%s P%d %s h %.2f, %d dofs: %d active slave points (%d clamped), damping share of Kv "
                "%.2e, worst FD random %.3e, columns (%d damped) %.3e\n",
                c.kinematics, c.order, c.law, h, (int)u.size(), res.active, res.dampingClamped, r.share,
                r.worstRandom, r.columns, r.worstColumn);
    ASSERT_GE(res.active, 4);
    EXPECT_LT(r.worstRandom, 1e-6);
    EXPECT_LT(r.worstColumn, 1e-6);
    EXPECT_GT(r.share, 1e-2);
    if (h > 0.2) EXPECT_GT(r.columns, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Damping, DampingTangentParticles,
                         ::testing::Values(Case{"small", 1, "halo"}, Case{"small", 2, "linear"},
                                           Case{"finite", 1, "linear"}, Case{"finite", 2, "halo"}),
                         Name);

// ---------------------------------------------------------------------------------------------
// (c) c = 0 costs nothing and changes nothing; c > 0 changes nothing without a rate or a motion.

// Requirement: the residual of a model with -contact_damping 0 and of one with c > 0 evaluated at
// Δt = 0, or at Δt > 0 but the committed state itself (x = x_n), equals the undamped residual bit
// for bit, rigid and particle contact. (Against the code before damping existed, the same is
// checked on whole runs by comparing outputs of the old and new executables: see the commit.)
TEST(ContactDampingZero, ResidualBitwiseIdentical)
{
  const Case c{"finite", 2, "halo"};
  const double h = 0.25;
  // Rigid: the platens reach their travel at t = 1 and hold it.
  DiscSetup s;
  s.h = h, s.order = 2, s.regularization = 1e-8, s.platens = true, s.tEnd = 2.0;
  const double travel = kStrain + 0.5 * 0.1 * h;
  std::ostringstream o;
  o.precision(17);
  o << "-rigid_top_times 0,1,2 -rigid_top_uy 0," << -travel << "," << -travel
    << " -rigid_bottom_times 0,1,2 -rigid_bottom_uy 0," << travel << "," << travel;
  s.extra = o.str();
  DiscSetup sz = s, sc = s;
  sz.extra += " -contact_damping 0", sc.extra += " -contact_damping 1e7";
  DiscModel plain(s), zero(sz), damped(sc);
  ASSERT_EQ(plain.ierr, 0);
  ASSERT_EQ(zero.ierr, 0);
  ASSERT_EQ(damped.ierr, 0);
  EXPECT_FALSE(zero.model.contact().damped());
  Eigen::Matrix2d G;
  G << 0.4 * kStrain, 0.2 * kStrain, -0.1 * kStrain, -kStrain;
  const Eigen::VectorXd u = Deformation(plain.model, G, 1e-3 * h, 9);
  Eigen::VectorXd rp, rz, rd;
  for (DiscModel *d : {&plain, &zero, &damped}) ASSERT_EQ(Commit(d->model, u, 1.0), 0);
  // Δt = 0 at the committed state, Δt > 0 at the committed state (the platens hold): no rate.
  for (double t : {1.0, 1.5}) {
    for (DiscModel *d : {&plain, &zero, &damped}) d->model.setTrialTime(t);
    ASSERT_EQ(Residual(plain.model, u, rp), 0);
    ASSERT_EQ(Residual(zero.model, u, rz), 0);
    ASSERT_EQ(Residual(damped.model, u, rd), 0);
    ASSERT_GT(plain.model.contactResult().active, 0);
    EXPECT_TRUE(rp == rz);
    EXPECT_TRUE(rp == rd);
  }
  // A moved state: here damping acts.
  const Eigen::VectorXd u2 = Deformation(plain.model, 1.01 * G, 1e-3 * h, 9);
  ASSERT_EQ(Residual(plain.model, u2, rp), 0);
  ASSERT_EQ(Residual(damped.model, u2, rd), 0);
  EXPECT_FALSE(rp == rd);

  // Particles.
  TwoDiscs p0(c, h, 0.0), pd(c, h, 1e7);
  ASSERT_EQ(p0.ierr, 0);
  ASSERT_EQ(pd.ierr, 0);
  const double halo = 0.5 * h;
  const Eigen::VectorXd v = Deformation(p0.model, -0.002 * Eigen::Matrix2d::Identity(), 1e-3 * h, 5,
                                        {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.01, -0.5 * halo)});
  for (TwoDiscs *d : {&p0, &pd}) ASSERT_EQ(Commit(d->model, v, 1.0), 0);
  for (double t : {1.0, 1.5}) {
    for (TwoDiscs *d : {&p0, &pd}) d->model.setTrialTime(t);
    ASSERT_EQ(Residual(p0.model, v, rp), 0);
    ASSERT_EQ(Residual(pd.model, v, rd), 0);
    ASSERT_GT(p0.model.particleContactResult().active, 0);
    EXPECT_TRUE(rp == rd) << "t = " << t;
  }
}

}  // namespace
