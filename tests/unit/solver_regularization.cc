// The regularising spring (-solver_regularization α: a spring of stiffness α·E/L² per unit volume
// from each node to its last accepted position) must make the tangent of a floating or
// point-touching particle non-singular without changing the converged equilibrium beyond what the
// spring itself can exert.
//
// Scene: one elastic disc (R = 1, L = 2R) between two frictionless platens that touch it at one
// point each at t = 0 and squeeze it by 3 % of R each by t = 1, in 10 equal load steps (halo law,
// h = R/4, finite kinematics unless stated).
#include "PetscTestMain.hh"
#include "solver_support.hh"

#include <Eigen/Eigenvalues>
#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kSqueeze = 0.03;  // platen travel (mm) each
constexpr int kSteps = 10;

DiscSetup Squeeze(int order, double alpha, const char *kinematics = "finite")
{
  DiscSetup s;
  s.h = 0.25, s.order = order, s.kinematics = kinematics, s.law = "halo";
  s.regularization = alpha;
  s.platens = true, s.squeeze = kSqueeze, s.tEnd = 1.0;
  std::ostringstream o;
  o << "-load_t_end 1 -load_dt " << 1.0 / kSteps << " -load_dt_max " << 1.0 / kSteps
    << " -load_grow 1 -load_entry_factor 0";  // equal steps in every run: entry control off
  s.extra = o.str();
  return s;
}

// Runs the real quasi-static solver to t_end; records the largest nodal increment of the last
// accepted step (what the spring acts on at convergence).
struct Run {
  PetscErrorCode ierr = 0;
  int steps = 0;
  double topForce = 0.0, lastIncrement = 0.0;
  Eigen::VectorXd increment;  // u_N − u_{N−1} of the last accepted step
  std::string stop;
};

Run Solve(DiscModel &dm)
{
  Run r;
  Model<2> &model = dm.model;
  ImplicitRun<2> solver;
  Vec prev;
  LoadSettings ld = dm.settings.load;
  ld.dt_min = 1e-6;
  r.ierr = model.createVector(&prev);
  if (r.ierr) return r;
  r.ierr = solver.setup(&model, ld, kE * 2 * dm.setup.radius);
  if (r.ierr) return r;
  PetscErrorCapture capture;  // a failed run reports its error here instead of a traceback
  r.ierr = solver.run([&](const SolverStats &st) -> PetscErrorCode {
    Eigen::VectorXd un, up;
    PetscFunctionBeginUser;
    PetscCall(ToEigen(model.committed(), un));
    PetscCall(ToEigen(prev, up));
    r.increment = un - up;
    r.lastIncrement = r.increment.cwiseAbs().maxCoeff();
    PetscCall(VecCopy(model.committed(), prev));
    r.steps = st.steps;
    PetscFunctionReturn(0);
  });
  if (r.ierr) r.stop = capture.message();
  r.topForce = model.bodyForce()[0](1);
  VecDestroy(&prev);
  return r;
}

// Eigenvalues of the (symmetric) tangent at state u and the model's trial time.
Eigen::VectorXd Spectrum(Model<2> &model, const Eigen::VectorXd &u)
{
  Mat K;
  Eigen::MatrixXd D;
  EXPECT_EQ(compax::test::Tangent(model, u, &K), 0);
  EXPECT_EQ(ToDense(K, D), 0);
  MatDestroy(&K);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (D + D.transpose()), Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

// The solver's factorisation (MUMPS Cholesky, symmetric indefinite LDLᵀ as PETSc configures it)
// with MUMPS's null-pivot detection on: the number of pivots whose row is below
// 1e-14·‖K‖∞. Round-off pivots of an exactly singular K are ~1e-16‖K‖, the spring's ~1e-12‖K‖
// and more (α = 1e-8): the threshold separates them by two orders either way.
int NullPivots(Model<2> &model, const Eigen::VectorXd &u)
{
  Mat K, F;
  MatFactorInfo info;
  PetscInt nnull = -1, status = -1;
  EXPECT_EQ(compax::test::Tangent(model, u, &K), 0);
  EXPECT_EQ(MatGetFactor(K, MATSOLVERMUMPS, MAT_FACTOR_CHOLESKY, &F), 0);
  EXPECT_EQ(MatMumpsSetIcntl(F, 24, 1), 0);
  EXPECT_EQ(MatMumpsSetCntl(F, 3, 1e-14), 0);
  EXPECT_EQ(MatFactorInfoInitialize(&info), 0);
  EXPECT_EQ(MatCholeskyFactorSymbolic(F, K, nullptr, &info), 0);
  EXPECT_EQ(MatCholeskyFactorNumeric(F, K, &info), 0);
  EXPECT_EQ(MatMumpsGetInfog(F, 1, &status), 0);
  EXPECT_EQ(MatMumpsGetInfog(F, 28, &nnull), 0);
  EXPECT_GE(status, 0) << "MUMPS factorisation error INFOG(1) = " << status;
  MatDestroy(&F);
  MatDestroy(&K);
  return (int)nnull;
}

// Part (a): singular without the spring, regular with it; and the real solver converges with it.
void SingularityRemoved(int order, const char *kin)
{
  const double alpha = 1e-8;
  DiscModel reg(Squeeze(order, alpha, kin));
  ASSERT_EQ(reg.ierr, 0);
  const int n = reg.model.disc().numDofs();
  // Rigid-mode scale: the spring's Rayleigh quotient for a uniform translation, α·E/L²·V/nodes.
  double V = 0.0;
  for (double v : reg.model.disc().nodeVolume()) V += v;
  const double L = 2 * reg.setup.radius, springScale = alpha * kE / (L * L) * V / (n / 2);

  // Touching at one point (t = 0, u = 0: no Gauss point penetrates): three rigid modes.
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n);
  reg.model.setTrialTime(0.0);
  const Eigen::VectorXd eReg0 = Spectrum(reg.model, u0);
  const int nullReg0 = NullPivots(reg.model, u0);

  // Squeezed: the converged state of the real solver at t = 1.
  const Run run = Solve(reg);
  ASSERT_EQ(run.ierr, 0) << run.stop;
  ASSERT_EQ(run.steps, kSteps);
  Eigen::VectorXd u1, r1;
  ASSERT_EQ(ToEigen(reg.model.committed(), u1), 0);
  reg.model.setTrialTime(1.0);
  const Eigen::VectorXd eReg1 = Spectrum(reg.model, u1);
  const int nullReg1 = NullPivots(reg.model, u1);
  ASSERT_EQ(Residual(reg.model, u1, r1), 0);
  const int active = reg.model.contactResult().active;

  // The same two states without the spring.
  DiscModel free(Squeeze(order, 0.0, kin));
  ASSERT_EQ(free.ierr, 0);
  free.model.setTrialTime(0.0);
  const Eigen::VectorXd eFree0 = Spectrum(free.model, u0);
  const int nullFree0 = NullPivots(free.model, u0);
  free.model.setTrialTime(1.0);
  const Eigen::VectorXd eFree1 = Spectrum(free.model, u1);
  const int nullFree1 = NullPivots(free.model, u1);
  // x-translation: exactly a zero-energy mode of the squeezed, frictionless disc.
  Eigen::VectorXd tx = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n / 2; ++k) tx(2 * k) = 1.0;
  Mat K1;
  ASSERT_EQ(compax::test::Tangent(free.model, u1, &K1), 0);
  Eigen::MatrixXd D1;
  ASSERT_EQ(ToDense(K1, D1), 0);
  MatDestroy(&K1);
  const double txResidual = (D1 * tx).norm() / (D1.norm() * tx.norm());

  const double lmax = eFree0(n - 1);
  auto show = [&](const char *what, const Eigen::VectorXd &e, int nnull) {
    std::printf("  %-20s λ1..4 / λmax = %10.3e %10.3e %10.3e %10.3e, MUMPS null pivots: %d\n", what,
                e(0) / lmax, e(1) / lmax, e(2) / lmax, e(3) / lmax, nnull);
  };
  std::printf("P%d %s, %d dofs, spring scale α·E/L²·V/nodes = %.3e = %.2e λmax:\n", order, kin, n,
              springScale, springScale / lmax);
  show("touching, α = 0", eFree0, nullFree0);
  show("touching, α = 1e-8", eReg0, nullReg0);
  show("squeezed, α = 0", eFree1, nullFree1);
  show("squeezed, α = 1e-8", eReg1, nullReg1);
  std::printf("  squeezed: %d active Gauss points, |K0·t_x| / (|K0||t_x|) = %.3e\n", active, txResidual);

  // Eigenvalues counted as zero: below 1e-12 λmax. Round-off of an assembled stiffness is ~1e-16
  // λmax per entry, while the spring's modes sit at ≥ 2e-12 λmax (α = 1e-8) and the softest
  // elastic or contact mode at ≥ 1e-6 λmax.
  auto zeros = [&](const Eigen::VectorXd &e, double tol) {
    return (int)(e.array().abs() < tol).count();
  };
  // Without the spring: three zero-energy modes when touching (two translations, rotation), one
  // (x-translation, K·t_x = 0 exactly) when squeezed between the frictionless platens.
  EXPECT_EQ(zeros(eFree0, 1e-12 * lmax), 3);
  EXPECT_EQ(zeros(eFree1, 1e-12 * lmax), 1);
  EXPECT_LT(txResidual, 1e-12);
  // With the spring: no eigenvalue left within a tenth of the spring's scale of zero (the rigid
  // modes are not exactly uniform translations of equal nodal weight, hence the factor).
  EXPECT_EQ(zeros(eReg0, 0.1 * springScale), 0);
  EXPECT_EQ(zeros(eReg1, 0.1 * springScale), 0);
  // Positive definite when touching; squeezed at small strain too. At finite strain the squeezed
  // disc's rotation can have negative stiffness on this coarse mesh (initial-stress softening
  // ~ −2FR beats the rotational stiffness of a contact patch seen by 4 Gauss points): a saddle no
  // spring of this size could (or should) remove, so it is only reported.
  EXPECT_GT(eReg0(0), 0.1 * springScale);
  if (std::string(kin) == "small") EXPECT_GT(eReg1(0), 0.1 * springScale);
  std::printf("  squeezed, α = 1e-8: %d negative eigenvalue(s)\n", (int)(eReg1.array() < 0).count());
  // The solver's own factorisation sees the same: null pivots without the spring, none with it.
  EXPECT_EQ(nullFree0, 3);
  EXPECT_EQ(nullFree1, 1);
  EXPECT_EQ(nullReg0, 0);
  EXPECT_EQ(nullReg1, 0);

  // For the record: the real solver without the spring (MUMPS factors the singular matrix with a
  // round-off pivot; the x-force of the frictionless residual is zero, so the drift along the
  // null mode is what the round-off makes of it).
  DiscModel free2(Squeeze(order, 0.0, kin));
  ASSERT_EQ(free2.ierr, 0);
  const Run bad = Solve(free2);
  Eigen::VectorXd ub;
  ASSERT_EQ(ToEigen(free2.model.committed(), ub), 0);
  std::printf("  quasi-static solve, α = 1e-8: %d steps, mean u_x = %.3e; α = 0: %d steps, %s, mean "
              "u_x = %.3e\n",
              run.steps, tx.dot(u1) / (n / 2), bad.steps, bad.ierr ? bad.stop.c_str() : "converged",
              tx.dot(ub) / (n / 2));
  // With the spring the translation mode is held: the lateral drift stays at round-off level
  // (measured ~1e-10 mm); 1e-3 of the platen travel is a loose ceiling.
  EXPECT_LT(std::abs(tx.dot(u1) / (n / 2)), 1e-3 * kSqueeze);
}

// Part (b): the converged platen force barely depends on α.
void EquilibriumUnchanged(int order)
{
  const double a1 = 1e-8, a2 = 1e-6;
  DiscModel m1(Squeeze(order, a1));
  ASSERT_EQ(m1.ierr, 0);
  const Run r1 = Solve(m1);
  ASSERT_EQ(r1.ierr, 0) << r1.stop;
  DiscModel m2(Squeeze(order, a2));
  ASSERT_EQ(m2.ierr, 0);
  const Run r2 = Solve(m2);
  ASSERT_EQ(r2.ierr, 0) << r2.stop;
  ASSERT_EQ(r1.steps, kSteps);
  ASSERT_EQ(r2.steps, kSteps);
  double V = 0.0;
  for (double v : m1.model.disc().nodeVolume()) V += v;
  const double L = 2 * m1.setup.radius;
  // At convergence the springs hold the last increment only: they exert g_n = s_n·Δu_n,
  // s_n = α·E/L²·V_n, of total magnitude S = Σ|g_n| ≤ α·E/L²·V·max|Δu_last|. The body is elastic,
  // so the two runs' final states differ only through those loads; a load on a body held by two
  // platens is carried by them in shares of at most its own size, so the top platen forces can
  // differ by at most S(α1) + S(α2). Asserted: |ΔF| ≤ S(α1) + S(α2), the spring forces actually
  // acting (a spring to the reference instead of the last accepted state exceeds it 1.5 times).
  const std::vector<double> &Vn = m1.model.disc().nodeVolume();
  double S1 = 0.0, S2 = 0.0;
  for (size_t k = 0; k < Vn.size(); ++k) {
    S1 += a1 * kE / (L * L) * Vn[k] * r1.increment.segment<2>(2 * k).norm();
    S2 += a2 * kE / (L * L) * Vn[k] * r2.increment.segment<2>(2 * k).norm();
  }
  const double apriori = (a1 * r1.lastIncrement + a2 * r2.lastIncrement) * kE / (L * L) * V;
  const double diff = std::abs(r1.topForce - r2.topForce);
  std::printf("P%d: top platen force %.12g (α = 1e-8), %.12g (α = 1e-6): difference %.3e "
              "(relative %.3e); spring forces S = %.3e + %.3e = %.3e; a-priori α·E/L²·V·max|Δu| "
              "= %.3e (max|Δu_last| = %.3e)\n",
              order, r1.topForce, r2.topForce, diff, diff / std::abs(r1.topForce), S1, S2, S1 + S2,
              apriori, r2.lastIncrement);
  EXPECT_LE(diff, S1 + S2);
  EXPECT_LE(S1 + S2, apriori * (1 + 1e-12));
}

}  // namespace

// Requirement: the spring makes the tangent of a point-touching or squeezed frictionless disc
// non-singular (and is what does it), and the quasi-static solve converges with it.
TEST(Regularization, RemovesRigidModesP1Small) { SingularityRemoved(1, "small"); }
TEST(Regularization, RemovesRigidModesP2Small) { SingularityRemoved(2, "small"); }
TEST(Regularization, RemovesRigidModesP1Finite) { SingularityRemoved(1, "finite"); }
TEST(Regularization, RemovesRigidModesP2Finite) { SingularityRemoved(2, "finite"); }

// Requirement: the converged platen force with α = 1e-8 and 1e-6 differs by no more than the
// springs can exert.
TEST(Regularization, DoesNotChangeEquilibriumP1) { EquilibriumUnchanged(1); }
TEST(Regularization, DoesNotChangeEquilibriumP2) { EquilibriumUnchanged(2); }
