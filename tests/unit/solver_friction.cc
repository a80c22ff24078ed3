// Coulomb friction between particles and rigid bodies (contact/RigidContact, contact/Friction.hh).
//
// (i) The assembled tangent with friction active, sticking and slipping Gauss points both
//     present, is the derivative of the residual: compared with central finite differences.
// (ii) A block pressed onto a frictional platen and pushed sideways carries μN while sliding and
//      no more; while it sticks the force stays below μN and the bottom does not slip beyond the
//      penalty's elastic slip. Driven by the real QuasiStaticSolver.
#include "PetscTestMain.hh"
#include "meshing/RectangleMesher.hh"
#include "solver_support.hh"

#include <cstdio>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

// ---------------------------------------------------------------------------------------------
// (i) Tangent against finite differences.
//
// A disc of radius 1 between two platens (solver_support.hh) with friction μ = 0.5 on the top
// platen and 0.3 on the bottom one; the top platen also moves sideways. The history is built by
// two commits: the initial state (u = 0, t = 0: starts the slip measure) and a deformed state u1
// (t = 1: 3 % compression with shear and rotation, both platens penetrating by up to half the
// halo), where the return map leaves a non-zero traction history, sticking at the middle of each
// contact patch (high pressure) and slipping towards its edges. The checked trial state u2 adds a
// further shear increment and noise, at a load time scanned until the state is safe.
//
// Edges: FD is meaningless if a perturbation moves a Gauss point across the contact boundary
// (g = 0) or the stick/slip boundary (|t_tr| = μp). With δ = ε·max|u| the largest nodal
// perturbation, a Gauss point's gap and slip move by at most Σ|N_a|·δ ≤ 1.25 δ, so |t_tr| − μp
// moves by at most 1.25 δ (ε_T + μ dp/dx). The state is accepted only if every gap is 100 δ from
// zero and every point's |t_tr| − μp is 100 times that bound from zero, with at least two
// sticking and two slipping points.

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
constexpr double kEps = 1e-7;  // FD step relative to max|u|
constexpr double kMuTop = 0.5, kMuBottom = 0.3;

double MinAbsGap(const Model<2> &model, const Eigen::VectorXd &u)
{
  const SurfaceMesh &S = model.disc().surface();
  const std::vector<double> &X = model.disc().X();
  double m = 1e30;
  for (int f = 0; f < S.numFaces(); ++f)
    for (int q = 0; q < S.nqp; ++q) {
      Eigen::Vector2d xq = Eigen::Vector2d::Zero();
      for (int a = 0; a < S.nfn; ++a) {
        const int n = S.faceNodes[(size_t)f * S.nfn + a];
        xq += S.N[(size_t)q * S.nfn + a] * Eigen::Vector2d(X[2 * n] + u(2 * n), X[2 * n + 1] + u(2 * n + 1));
      }
      for (const RigidBody<2> &b : model.bodies()) {
        double g;
        if (b.gap(xq, model.trialTime(), g)) m = std::min(m, std::abs(g));
      }
    }
  return m;
}

struct StickSlip {
  int sticking = 0, slipping = 0;
  double margin = 1e30;  // smallest | |t_tr| − μp | / (1.25 (ε_T + μ dp/dx)): a displacement
};

StickSlip Classify(const Model<2> &model, const Eigen::VectorXd &u, double epsT)
{
  std::vector<double> x(model.disc().X());
  for (size_t i = 0; i < x.size(); ++i) x[i] += u(i);
  std::vector<RigidContact<2>::FrictionSample> s;
  model.contact().frictionStates(x.data(), model.trialTime(), s);
  StickSlip r;
  for (const auto &p : s) {
    (p.slipping ? r.slipping : r.sticking)++;
    const double mu = model.bodies()[p.body].friction();
    r.margin = std::min(r.margin, std::abs(p.trialNorm - p.limit) / (1.25 * (epsT + mu * p.dpdx)));
  }
  return r;
}

Eigen::VectorXd Deformation(const Model<2> &model, const Eigen::Matrix2d &G, double noise, unsigned seed)
{
  const std::vector<double> &X = model.disc().X();
  const int n = model.disc().numDofs();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd u(n);
  for (int k = 0; k < n / 2; ++k) {
    const Eigen::Vector2d d = G * Eigen::Vector2d(X[2 * k], X[2 * k + 1]);
    u(2 * k) = d(0) + noise * U(rng);
    u(2 * k + 1) = d(1) + noise * U(rng);
  }
  return u;
}

class FrictionTangentFD : public ::testing::TestWithParam<Case> {
 protected:
  DiscSetup Setup(double h, bool friction) const
  {
    const Case &c = GetParam();
    DiscSetup s;
    s.h = h, s.order = c.order, s.kinematics = c.kinematics, s.law = c.law;
    s.regularization = 1e-8;
    s.platens = true;
    // Platens: normal travel up to t = 1 (the compression plus half the halo), held after; the top
    // one then slides by 0.004 mm per unit load time (about the slip a sticking point can store).
    const double travel = kStrain + 0.5 * 0.1 * h;
    s.tEnd = 2.0;
    std::ostringstream o;
    o.precision(17);
    o << "-rigid_top_times 0,1,2 -rigid_top_uy 0," << -travel << "," << -travel
      << " -rigid_top_ux 0,0,0.004 -rigid_bottom_times 0,1,2 -rigid_bottom_uy 0," << travel << ","
      << travel;
    if (friction) o << " -rigid_top_friction " << kMuTop << " -rigid_bottom_friction " << kMuBottom;
    s.extra = o.str();
    return s;
  }

  // Builds the history and the checked state on one model; returns false if no safe state.
  void build(double h)
  {
    dm_ = std::make_unique<DiscModel>(Setup(h, true));
    ASSERT_EQ(dm_->ierr, 0);
    dm0_ = std::make_unique<DiscModel>(Setup(h, false));
    ASSERT_EQ(dm0_->ierr, 0);
    Model<2> &model = dm_->model;
    epsT_ = kE / (0.1 * h);  // k/t with the default penalty, halo and friction penalty factor
    Eigen::Matrix2d G1, G2;
    G1 << 0.4 * kStrain, 0.2 * kStrain, -0.1 * kStrain, -kStrain;
    G2 << 0.0, 0.05 * kStrain, -0.02 * kStrain, 0.0;  // a further shear and rotation
    const Eigen::VectorXd u1 = Deformation(model, G1, 1e-3 * h, 12345);
    for (DiscModel *d : {dm_.get(), dm0_.get()}) {
      ASSERT_EQ(Commit(d->model, Eigen::VectorXd::Zero(u1.size()), 0.0), 0);
      d->model.setTrialTime(1.0);
      if (d == dm_.get()) committed_ = Classify(model, u1, epsT_);
      ASSERT_EQ(Commit(d->model, u1, 1.0), 0);
    }
    u_ = u1 + Deformation(model, G2, 1e-3 * h, 777);
    scale_ = u_.cwiseAbs().maxCoeff();
    const double delta = kEps * scale_;
    bool found = false;
    for (double t : {1.25, 1.2, 1.3, 1.15, 1.35, 1.1, 1.4, 1.05, 1.45, 1.5}) {
      model.setTrialTime(t);
      ASSERT_EQ(Residual(model, u_, r0_), 0);
      if (!model.admissible()) continue;
      gapMargin_ = MinAbsGap(model, u_);
      state_ = Classify(model, u_, epsT_);
      if (gapMargin_ >= 100 * delta && state_.margin >= 100 * delta && state_.sticking >= 2 &&
          state_.slipping >= 2) {
        found = true;
        break;
      }
    }
    ASSERT_TRUE(found) << "no load time gives a safe state with sticking and slipping points";
    std::printf("  state at t = %.2f: gap margin %.2e, stick/slip margin %.2e (δ = %.2e)\n",
                model.trialTime(), gapMargin_, state_.margin, delta);
    dm0_->model.setTrialTime(model.trialTime());
    ASSERT_EQ(Residual(model, u_, r0_), 0);
    ASSERT_TRUE(model.admissible());
    ASSERT_EQ(model.contactResult().sticking, state_.sticking);
    ASSERT_EQ(model.contactResult().slipping, state_.slipping);
    // Both platens carry a tangential force.
    ASSERT_GT(std::abs(model.contactResult().bodyForce[0](0)), 0.0);
    ASSERT_GT(std::abs(model.contactResult().bodyForce[1](0)), 0.0);
    ASSERT_EQ(compax::test::Tangent(model, u_, &K_), 0);
    ASSERT_EQ(compax::test::Tangent(dm0_->model, u_, &K0_), 0);
  }
  void TearDown() override
  {
    if (K_) MatDestroy(&K_);
    if (K0_) MatDestroy(&K0_);
  }

  Eigen::VectorXd centralDifference(const Eigen::VectorXd &v, double delta)
  {
    Eigen::VectorXd rp, rm;
    EXPECT_EQ(Residual(dm_->model, u_ + delta * v, rp), 0);
    EXPECT_EQ(Residual(dm_->model, u_ - delta * v, rm), 0);
    return (rp - rm) / (2 * delta);
  }

  std::unique_ptr<DiscModel> dm_, dm0_;  // with friction, and the same scene frictionless
  Eigen::VectorXd u_, r0_;
  Mat K_ = nullptr, K0_ = nullptr;
  double scale_ = 0.0, gapMargin_ = 0.0, epsT_ = 0.0;
  StickSlip state_, committed_;
};

// Requirement: K v equals the central-difference derivative of R along random directions v, with
// sticking and slipping friction points (relative difference < 1e-6).
TEST_P(FrictionTangentFD, MatchesFiniteDifferencesAlongRandomDirections)
{
  build(0.1);
  if (HasFatalFailure()) return;
  const int n = (int)u_.size();
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double delta = kEps * scale_;
  double worst = 0.0, share = 0.0;
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = U(rng);
    v /= v.cwiseAbs().maxCoeff();
    const Eigen::VectorXd Kv = Apply(K_, v), fd = centralDifference(v, delta);
    worst = std::max(worst, (Kv - fd).norm() / Kv.norm());
    share = std::max(share, (Kv - Apply(K0_, v)).norm() / Kv.norm());
  }
  Eigen::MatrixXd Kd;
  ASSERT_EQ(ToDense(K_, Kd), 0);
  const double asym = (Kd - Kd.transpose()).norm() / Kd.norm();
  std::printf("%s P%d %s, %d dofs: %d sticking + %d slipping points (committed: %d + %d), friction "
              "share of Kv %.2e, asymmetry |K − Kᵀ|/|K| %.2e, worst FD difference %.3e\n",
              GetParam().kinematics, GetParam().order, GetParam().law, n, state_.sticking,
              state_.slipping, committed_.sticking, committed_.slipping, share, asym, worst);
  // As in solver_tangent.cc: δ = 1e-7 max|u| gives truncation ~(δ/t)² and round-off ~1e-9, so a
  // wrong friction term larger than 1e-6 of Kv fails; the friction terms are > 1e-3 of Kv.
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(share, 1e-3);
  EXPECT_GT(asym, 1e-6);
}

// Requirement: every column of K equals the central-difference derivative of R along that dof
// (relative difference per column < 1e-6), on a coarse mesh, friction sticking and slipping.
TEST_P(FrictionTangentFD, MatchesFiniteDifferencesColumnByColumn)
{
  build(0.25);
  if (HasFatalFailure()) return;
  const int n = (int)u_.size();
  const double delta = kEps * scale_;
  Eigen::MatrixXd Kd, K0d;
  ASSERT_EQ(ToDense(K_, Kd), 0);
  ASSERT_EQ(ToDense(K0_, K0d), 0);
  // Friction columns: FD noise ~1e-7 of the column is then ≤ 1e-6 of the friction part.
  const ColumnCheck c = CompareColumns(Kd, K0d, [&](const Eigen::VectorXd &e) { return centralDifference(e, delta); });
  const double worst = c.worst, worstFriction = c.worstPart;
  const int worstCol = c.worstCol, frictionCols = c.partCols;
  std::printf("%s P%d %s, %d dofs: %d sticking + %d slipping points, worst column %d: %.3e; in the %d "
              "columns where friction is > 10%%, worst relative to the friction part: %.3e\n",
              GetParam().kinematics, GetParam().order, GetParam().law, n, state_.sticking,
              state_.slipping, worstCol, worst, frictionCols, worstFriction);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(frictionCols, 0);
  EXPECT_LT(worstFriction, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Friction, FrictionTangentFD,
                         ::testing::Values(Case{"small", 1, "halo"}, Case{"small", 2, "linear"},
                                           Case{"finite", 1, "linear"}, Case{"finite", 2, "halo"}),
                         Name);


// ---------------------------------------------------------------------------------------------
// (ii) A block sliding on a frictional platen.
//
// Design: an elastic block 1 x 0.5 mm (RectangleMesher, P2, h = 0.05, through ParticleDesc::mesh)
// rests on the fixed platen `bottom` (μ = 0.3) and is pressed by the frictionless platen `top`
// moving down by 0.002 mm (0.4 % strain) over t ∈ [0, 1]. Then (t ∈ [1, 2]) the frictionless wall
// `side`, 0.001 mm left of the block at the start, moves +x by 0.011 mm and pushes the block's
// left face. Top and side being frictionless, the bottom friction is the only horizontal force on
// the block besides the side's push, and the bottom normal force equals the top's: the side must
// push with exactly μN to slide the block, and can never transmit more.
//
// ν = 0 makes the pressed state exactly uniform (no lateral expansion, Hencky elasticity with
// λ = 0): the pressing phase leaves no tangential traction, so every slip and traction measured in
// the push is the push's own.
constexpr double kBlockA = 1.0, kBlockB = 0.5, kBlockH = 0.05, kMu = 0.3;
constexpr double kPress = 0.002, kGap = 0.001, kPush = 0.011;

std::string BlockOptions()
{
  std::ostringstream o;
  o.precision(17);
  const double R = 0.5 * std::hypot(kBlockA, kBlockB);  // circumscribing radius: length scale only
  const double yb = -0.5 * kBlockB, yt = 0.5 * kBlockB, xl = -0.5 * kBlockA - kGap;
  o << "-particles_layout list -particles_centers 0,0 -particles_radii " << R
    << " -particles_material block -mat_block_model elastic -mat_block_E " << kE
    << " -mat_block_nu 0 -mat_block_density 7.8e-9 -mesh_h_surface " << kBlockH
    << " -mesh_h_interior " << kBlockH << " -mesh_order 2 -kinematics finite"
    << " -rigid_bodies top,bottom,side"
    << " -rigid_top_segment -3," << yt << ",3," << yt << " -rigid_top_normal 0,-1"
    << " -rigid_top_times 0,1,2 -rigid_top_uy 0," << -kPress << "," << -kPress
    << " -rigid_bottom_segment -3," << yb << ",3," << yb << " -rigid_bottom_normal 0,1"
    << " -rigid_bottom_friction " << kMu
    << " -rigid_side_segment " << xl << "," << yb - 0.05 << "," << xl << "," << yt + 0.05
    << " -rigid_side_normal 1,0 -rigid_side_times 0,1,2 -rigid_side_ux 0,0," << kPush
    << " -load_t_end 2 -load_dt_max 0.02" << MutationOptions();  // bench/mutations.py
  return o.str();
}

struct BlockStep {
  double t = 0.0, sideUx = 0.0;
  double sideFx = 0.0, topFy = 0.0, bottomFx = 0.0, bottomFy = 0.0;
  int sticking = 0, slipping = 0;  // bottom Gauss points (the only frictional body)
  double slip = 0.0;       // largest |x-displacement| of a bottom Gauss point since t = 1 (mm)
  double meanSlip = 0.0;   // mean of it over the bottom Gauss points in contact
  double elasticSlip = 0.0;  // largest μp/ε_T over them: the most a sticking point can creep
};

TEST(FrictionBlock, SlidesAtMuNAndSticksBelow)
{
  ScopedOptions options(BlockOptions().c_str());
  Scene scene;
  scene.name = "friction_block";
  ASSERT_EQ(scene.setFromOptions(PETSC_COMM_SELF), 0);
  RunSettings settings;
  ASSERT_EQ(settings.setFromOptions(PETSC_COMM_SELF, scene), 0);
  std::string err;
  const TemplateMesh &mesh = RectangleMesher::get({kBlockA, kBlockB, kBlockH, 2, false}, err);
  ASSERT_GT(mesh.numCells(), 0) << err;
  scene.particles[0].mesh = &mesh;
  Model<2> model;
  ASSERT_EQ(model.setup(PETSC_COMM_SELF, scene, settings.model()), 0);
  ASSERT_FALSE(model.symmetricTangent());
  // The accepted initial state starts the friction history (Model::setup does not commit it).
  ASSERT_EQ(model.commit(model.committed()), 0);

  // Bottom-face Gauss points: faces whose nodes all lie on y = −b/2 (exact in the mesh).
  const Discretization<2> &disc = model.disc();
  const SurfaceMesh &S = disc.surface();
  const std::vector<double> &X = disc.X();
  std::vector<int> bottomFaces;
  for (int f = 0; f < S.numFaces(); ++f) {
    bool on = true;
    for (int a = 0; a < S.nfn; ++a) on = on && X[2 * S.faceNodes[(size_t)f * S.nfn + a] + 1] == -0.5 * kBlockB;
    if (on) bottomFaces.push_back(f);
  }
  ASSERT_GT(bottomFaces.size(), 10u);
  auto bottomUx = [&](const PetscScalar *u, int f, int q) {
    double v = 0.0;
    for (int a = 0; a < S.nfn; ++a) v += S.N[(size_t)q * S.nfn + a] * u[2 * S.faceNodes[(size_t)f * S.nfn + a]];
    return v;
  };
  const double epsT = kE / (0.1 * kBlockH);  // k/t: default penalty, halo and friction penalty

  ImplicitRun<2> solver;
  LoadSettings ld = settings.load;
  ld.t_end = 2.0, ld.dt = 2e-3, ld.dt_min = 1e-8, ld.dt_max = 0.02;
  ASSERT_EQ(solver.setup(&model, ld, kE * 2 * scene.particles[0].radius), 0);
  std::vector<BlockStep> steps;
  std::vector<double> ux1;  // bottom Gauss point x-displacements at the end of the pressing
  PetscErrorCapture capture;
  const PetscErrorCode ierr = solver.run([&](const SolverStats &) -> PetscErrorCode {
    const PetscScalar *u;
    PetscFunctionBeginUser;
    BlockStep s;
    s.t = model.committedTime();
    s.sideUx = model.bodies()[2].displacement(s.t)(0);
    s.topFy = model.bodyForce()[0](1);
    s.bottomFx = model.bodyForce()[1](0), s.bottomFy = model.bodyForce()[1](1);
    s.sideFx = model.bodyForce()[2](0);
    s.sticking = model.contactResult().sticking, s.slipping = model.contactResult().slipping;
    PetscCall(VecGetArrayRead(model.committed(), &u));
    std::vector<double> ux;
    for (int f : bottomFaces)
      for (int q = 0; q < S.nqp; ++q) ux.push_back(bottomUx(u, f, q));
    PetscCall(VecRestoreArrayRead(model.committed(), &u));
    if (s.t <= 1.0 + 1e-12) ux1 = ux;
    int n = 0;
    for (size_t i = 0; i < ux.size() && !ux1.empty(); ++i) {
      s.slip = std::max(s.slip, std::abs(ux[i] - ux1[i]));
      s.meanSlip += ux[i] - ux1[i], n++;
    }
    if (n) s.meanSlip /= n;
    std::vector<double> x(X);
    PetscCall(VecGetArrayRead(model.committed(), &u));
    for (size_t i = 0; i < x.size(); ++i) x[i] += u[i];
    PetscCall(VecRestoreArrayRead(model.committed(), &u));
    std::vector<RigidContact<2>::FrictionSample> fs;
    model.contact().frictionStates(x.data(), s.t, fs);
    for (const auto &p : fs) s.elasticSlip = std::max(s.elasticSlip, p.limit / epsT);
    steps.push_back(s);
    PetscFunctionReturn(0);
  });
  ASSERT_EQ(ierr, 0) << capture.message();
  ASSERT_FALSE(steps.empty());
  ASSERT_NEAR(steps.back().t, 2.0, 1e-12);

  for (const BlockStep &s : steps)
    std::printf("  t %.4f side ux %.5f | side fx %10.4f top fy %10.4f bottom fx %10.4f fy %10.4f | "
                "stick %3d slip %3d | slip max %.3e mean %.3e (elastic %.3e)\n",
                s.t, s.sideUx, s.sideFx, s.topFy, s.bottomFx, s.bottomFy, s.sticking, s.slipping,
                s.slip, s.meanSlip, s.elasticSlip);

  // Requirement: while the whole bottom slides, the push equals μN within 1% (the bound;
  // Coulomb's law is enforced exactly at every slipping Gauss point, so the measured error is
  // round-off), and no step transmits more than μN. 1e-6 relative: a body force is a sum of nodal
  // residual entries, so it is balanced only to the solve's tolerance times √(number of nodes)
  // (rtol 1e-9 on ~10³ nodes; measured imbalance 1.4e-8 of N).
  int sliding = 0, stickingPushed = 0;
  for (const BlockStep &s : steps) {
    const double muN = kMu * s.bottomFy;
    EXPECT_LE(s.sideFx, muN * (1 + 1e-6)) << "t = " << s.t;
    EXPECT_NEAR(s.bottomFy, -s.topFy, 1e-6 * s.bottomFy) << "t = " << s.t;
    if (s.slipping > 0 && s.sticking == 0) {
      sliding++;
      EXPECT_NEAR(s.sideFx, muN, 0.01 * muN) << "t = " << s.t;
    }
    // Sticking: the push is carried without sliding, the bottom moves only by the penalty's
    // elastic slip μp/ε_T (the regularization of the stick condition; 1.25: the largest sum of
    // |N_a| of the P2 face shape functions at a Gauss point).
    if (s.sideFx > 0.0 && s.slipping == 0) {
      stickingPushed++;
      EXPECT_LE(s.slip, 1.25 * s.elasticSlip) << "t = " << s.t;
    }
  }
  EXPECT_GE(sliding, 10) << "the block must slide for several steps";
  // The last step moved the side by more than the elastic slip can absorb: it must be sliding.
  EXPECT_EQ(steps.back().sticking, 0);
  std::printf("  %d sliding steps, %d pushed steps with every point sticking\n", sliding, stickingPushed);
}

}  // namespace
