// The assembled tangent (element loop + rigid-platen contact + regularisation) is the derivative
// of the residual: compared with central finite differences of Model::residual in states where
// contact is active, for small and finite kinematics, P1 and P2, halo and linear contact laws.
//
// State: a disc of radius 1 between two platens, deformed by a prescribed field u = G·X + noise
// (3 % vertical compression, lateral expansion, some shear and rotation, plus random nodal noise
// of 1e-3 h so that no symmetry hides a wrong term), with the platens advanced past the compressed
// disc so that its top and bottom penetrate them by up to half the halo thickness.
//
// Active-set edge: FD is meaningless if a perturbation moves a Gauss point across g = 0. Every
// face Gauss point's gap against every platen is computed; the state is accepted only if all of
// them are at least 100 δ from zero, δ = ε·max|v| the largest nodal perturbation (a gap moves by
// at most Σ|N_a|·δ ≤ 1.25 δ). If not, the platen position is shifted (load time scanned) until it
// is. Faces change their broad-phase "near" status only far from the platen (node gaps ≈ h + t),
// where none of their Gauss points is active, so that test cannot flip active terms either.
#include "PetscTestMain.hh"
#include "solver_support.hh"

#include <cstdio>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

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

constexpr double kStrain = 0.03;  // vertical compression of the prescribed state
constexpr double kEps = 1e-7;     // FD step relative to the solution scale max|u|

// Smallest |gap| over all face Gauss points and platens at state u (trial time of the model).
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

class TangentFD : public ::testing::TestWithParam<Case> {
 protected:
  // Sets up the disc and the state; returns false (after failing) if no safe state was found.
  void build(double h)
  {
    const Case &c = GetParam();
    s_.h = h, s_.order = c.order, s_.kinematics = c.kinematics, s_.law = c.law;
    s_.regularization = 1e-8;  // the default: its spring is part of the tangent too
    s_.platens = true;
    // Platen travel at t = 1: the compression plus half the halo (0.1 h by default); histories
    // run to t = 2 so the load time can be scanned on both sides of 1.
    const double travel = kStrain + 0.5 * 0.1 * h;
    s_.tEnd = 2.0, s_.squeeze = 2.0 * travel;
    dm_ = std::make_unique<DiscModel>(s_);
    ASSERT_EQ(dm_->ierr, 0);
    Model<2> &model = dm_->model;
    const std::vector<double> &X = model.disc().X();
    const int n = model.disc().numDofs();
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    Eigen::Matrix2d G;
    G << 0.4 * kStrain, 0.2 * kStrain, -0.1 * kStrain, -kStrain;
    u_.resize(n);
    for (int k = 0; k < n / 2; ++k) {
      const Eigen::Vector2d x(X[2 * k], X[2 * k + 1]);
      const Eigen::Vector2d d = G * x;
      u_(2 * k) = d(0) + 1e-3 * h * U(rng);
      u_(2 * k + 1) = d(1) + 1e-3 * h * U(rng);
    }
    scale_ = u_.cwiseAbs().maxCoeff();
    const double delta = kEps * scale_;  // largest nodal perturbation (|v|∞ = 1, columns too)
    bool found = false;
    for (double t : {1.0, 0.98, 1.02, 0.96, 1.04, 0.94, 1.06}) {
      model.setTrialTime(t);
      margin_ = MinAbsGap(model, u_);
      if (margin_ >= 100 * delta) {
        found = true;
        break;
      }
    }
    ASSERT_TRUE(found) << "no load time puts every Gauss point 100 δ away from the active-set edge";
    ASSERT_EQ(Residual(model, u_, r0_), 0);
    ASSERT_TRUE(model.admissible()) << "the state is past a halo barrier";
    active_ = model.contactResult().active;
    penRatio_ = model.contactResult().maxPenetrationRatio;
    // Contact must really be active, on both platens.
    ASSERT_GE(active_, 4);
    ASSERT_GT(model.contactResult().bodyForce[0].norm(), 0.0);
    ASSERT_GT(model.contactResult().bodyForce[1].norm(), 0.0);
    ASSERT_EQ(compax::test::Tangent(model, u_, &K_), 0);
  }
  void TearDown() override
  {
    if (K_) MatDestroy(&K_);
  }

  static Eigen::VectorXd Apply(Mat A, const Eigen::VectorXd &v)
  {
    Vec x, y;
    Eigen::VectorXd r;
    EXPECT_EQ(MatCreateVecs(A, &x, &y), 0);
    EXPECT_EQ(FromEigen(v, x), 0);
    EXPECT_EQ(MatMult(A, x, y), 0);
    EXPECT_EQ(ToEigen(y, r), 0);
    VecDestroy(&x);
    VecDestroy(&y);
    return r;
  }

  // (R(u + δv) − R(u − δv)) / (2δ)
  Eigen::VectorXd centralDifference(const Eigen::VectorXd &v, double delta)
  {
    Eigen::VectorXd rp, rm;
    EXPECT_EQ(Residual(dm_->model, u_ + delta * v, rp), 0);
    EXPECT_EQ(Residual(dm_->model, u_ - delta * v, rm), 0);
    return (rp - rm) / (2 * delta);
  }

  DiscSetup s_;
  std::unique_ptr<DiscModel> dm_;
  Eigen::VectorXd u_, r0_;
  Mat K_ = nullptr;
  double scale_ = 0.0, margin_ = 0.0;
  int active_ = 0;
  double penRatio_ = 0.0;
};

// Requirement: K v equals the central-difference derivative of R along random directions v, with
// contact active (relative difference < 1e-6).
TEST_P(TangentFD, MatchesFiniteDifferencesAlongRandomDirections)
{
  build(0.1);
  if (HasFatalFailure()) return;
  const int n = (int)u_.size();
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double delta = kEps * scale_;
  double worst = 0.0;
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = U(rng);
    v /= v.cwiseAbs().maxCoeff();
    const Eigen::VectorXd Kv = Apply(K_, v), fd = centralDifference(v, delta);
    worst = std::max(worst, (Kv - fd).norm() / Kv.norm());
  }
  // The contact part of K must be large enough for the check to see it: compare with the
  // tangent of the same state before the platens moved (t = 0, no contact at all).
  Model<2> &model = dm_->model;
  const double t = model.trialTime();
  model.setTrialTime(0.0);
  Mat K0;
  ASSERT_EQ(compax::test::Tangent(model, u_, &K0), 0);
  model.setTrialTime(t);
  std::mt19937 rng2(777);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = U(rng2);
  const Eigen::VectorXd Kv = Apply(K_, v);
  const double contactShare = (Kv - Apply(K0, v)).norm() / Kv.norm();
  MatDestroy(&K0);
  std::printf("%s P%d %s, %d dofs: %d active Gauss points (max penetration ratio %.2f), gap margin "
              "%.2e (δ = %.2e), contact share of Kv %.2e, worst FD difference %.3e\n",
              GetParam().kinematics, GetParam().order, GetParam().law, n, active_, penRatio_, margin_,
              kEps * scale_, contactShare, worst);
  // With δ = 1e-7 max|u| the truncation error is ~(δ/t_halo)² < 1e-12 and round-off ~1e-16·
  // ||R||/(δ·||K||) ~ 1e-9: 1e-6 is the requirement with three orders of margin, and a
  // missing or wrong term of relative size > 1e-6 fails it.
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(contactShare, 1e-3);
}

// Requirement: every column of K equals the central-difference derivative of R along that dof,
// on a coarse mesh with contact active (relative difference per column < 1e-6).
TEST_P(TangentFD, MatchesFiniteDifferencesColumnByColumn)
{
  build(0.25);
  if (HasFatalFailure()) return;
  const int n = (int)u_.size();
  const double delta = kEps * scale_;
  Eigen::MatrixXd Kd;
  ASSERT_EQ(ToDense(K_, Kd), 0);
  double worst = 0.0, frob2 = 0.0, norm2 = 0.0;
  int worstCol = -1;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(j) = 1.0;
    const Eigen::VectorXd fd = centralDifference(e, delta), col = Kd.col(j);
    const double rel = (col - fd).norm() / col.norm();
    frob2 += (col - fd).squaredNorm(), norm2 += col.squaredNorm();
    if (rel > worst) worst = rel, worstCol = j;
  }
  std::printf("%s P%d %s, %d dofs: %d active Gauss points, worst column %d: %.3e, "
              "Frobenius %.3e\n",
              GetParam().kinematics, GetParam().order, GetParam().law, n, active_, worstCol, worst,
              std::sqrt(frob2 / norm2));
  // As above: 1e-6 is the requirement; per column, FD round-off is ~1e-16·|R|/(δ·|K_jj|) ~ 1e-8.
  EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Contact, TangentFD,
                         ::testing::Values(Case{"small", 1, "halo"}, Case{"small", 1, "linear"},
                                           Case{"small", 2, "halo"}, Case{"small", 2, "linear"},
                                           Case{"finite", 1, "halo"}, Case{"finite", 1, "linear"},
                                           Case{"finite", 2, "halo"}, Case{"finite", 2, "linear"}),
                         Name);

}  // namespace
