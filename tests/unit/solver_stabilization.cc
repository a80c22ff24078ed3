// The viscous stabilisation (-solver_stabilization η, Model::setStabilization) must be a dashpot
// c = η·E/L²·V·T at every node (V its lumped volume, L the particle diameter, T the load
// duration) to the node's last accepted position: in a load step of length Δt its force is
// (c/Δt)·Δu, its tangent the diagonal c/Δt, its work (c/Δt)·Δu² is what D_damping records, and it
// does nothing when switched off, in an explicit stage or at Δt = 0.
//
// Scene: one elastic disc (R = 1 mm, E = kE) without platens (one far rigid body), P2, h = R/4,
// finite kinematics, load duration T = 2 s; the trial state is a smooth, non-rigid displacement
// field of 1e-3 mm.
#include "PetscTestMain.hh"
#include "solver_support.hh"

#include <cmath>
#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kEta = 1e-4, kT = 2.0, kDt = 0.05;

DiscSetup Floating()
{
  DiscSetup s;
  s.order = 2, s.kinematics = "finite";
  s.tEnd = kT;
  s.extra = "-load_t_end 2 -solver_stabilization 1e-4";
  return s;
}

// The closed-form dashpot coefficient of every node.
Eigen::VectorXd Coefficients(Model<2> &model)
{
  const auto &V = model.disc().nodeVolume();
  const double L = 2.0;  // particle diameter (R = 1)
  Eigen::VectorXd c(V.size());
  for (size_t k = 0; k < V.size(); ++k) c(k) = kEta * kE / (L * L) * V[k] * kT;
  return c;
}

// Requirement: the dashpot's residual, tangent and work are (c/Δt)Δu, c/Δt and (c/Δt)Δu².
TEST(Stabilization, DashpotForceTangentAndWork)
{
  DiscModel dm(Floating());
  ASSERT_EQ(dm.ierr, 0);
  Model<2> &model = dm.model;
  ASSERT_TRUE(model.springs().stabilized());
  const Eigen::VectorXd u = SmoothField(model), c = Coefficients(model);
  const int n = model.disc().numNodes();
  model.setTrialTime(kDt);
  Eigen::VectorXd rOn, rOff;
  ASSERT_EQ(Residual(model, u, rOn), 0);
  Mat Kon, Koff;
  ASSERT_EQ(Tangent(model, u, &Kon), 0);
  model.springs().setStabilized(false);
  ASSERT_EQ(Residual(model, u, rOff), 0);
  ASSERT_EQ(Tangent(model, u, &Koff), 0);
  Eigen::MatrixXd Don, Doff;
  ASSERT_EQ(ToDense(Kon, Don), 0);
  ASSERT_EQ(ToDense(Koff, Doff), 0);
  MatDestroy(&Kon);
  MatDestroy(&Koff);

  Eigen::VectorXd expect(2 * n), diag(2 * n);
  double work = 0.0;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < 2; ++i) {
      diag(2 * k + i) = c(k) / kDt;
      expect(2 * k + i) = c(k) / kDt * u(2 * k + i);
      work += c(k) / kDt * u(2 * k + i) * u(2 * k + i);
    }
  const double forceErr = (rOn - rOff - expect).norm() / expect.norm();
  const Eigen::MatrixXd dK = Don - Doff;
  const double diagErr = (dK.diagonal() - diag).norm() / diag.norm();
  const double offDiag = (dK - Eigen::MatrixXd(dK.diagonal().asDiagonal())).norm() / diag.norm();
  std::printf("force %.3e, tangent diagonal %.3e, off-diagonal %.3e (relative), |dashpot force| %.4e\n",
              forceErr, diagErr, offDiag, expect.norm());
  // Both runs assemble the same element terms in the same order, so the difference is the dashpot
  // alone up to the round-off of subtracting the element terms (~1e-16 of them): the element
  // forces are at most ~1e3 times the dashpot's here, the element stiffness ~1e5 times c/Δt, so
  // 1e-10 and 1e-9 leave margins of 100 or more over round-off, and any other term fails them.
  EXPECT_LT(forceErr, 1e-10);
  EXPECT_LT(diagErr, 1e-9);
  EXPECT_EQ(offDiag, 0.0);  // the dashpot adds to the diagonal only

  // The work of the step, recorded at commit (the dashpot force is constant over a backward-Euler
  // step, so its work is force times increment).
  model.springs().setStabilized(true);
  Vec U;
  ASSERT_EQ(model.createVector(&U), 0);
  ASSERT_EQ(FromEigen(u, U), 0);
  ASSERT_EQ(model.commit(U), 0);
  VecDestroy(&U);
  std::printf("work %.6e, closed form %.6e\n", model.energy().stabilizationDissipation(), work);
  EXPECT_NEAR(model.energy().stabilizationDissipation(), work, 1e-12 * work);
}

// Requirement: no dashpot force at Δt = 0 (a solve at the committed time), or when switched off.
TEST(Stabilization, NothingAtZeroStepOrWhenOff)
{
  DiscModel dm(Floating());
  ASSERT_EQ(dm.ierr, 0);
  Model<2> &model = dm.model;
  const Eigen::VectorXd u = SmoothField(model);
  Eigen::VectorXd rOn, rOff;
  model.setTrialTime(model.committedTime());
  ASSERT_EQ(Residual(model, u, rOn), 0);
  EXPECT_EQ(model.springs().stabilizationForce(), 0.0);
  model.springs().setStabilized(false);
  model.setTrialTime(kDt);
  ASSERT_EQ(Residual(model, u, rOff), 0);
  EXPECT_EQ(model.springs().stabilizationForce(), 0.0);
  // Both are the elastic residual alone, to the last bit.
  EXPECT_EQ((rOn - rOff).cwiseAbs().maxCoeff(), 0.0);
  // Without the option the model has no dashpots to switch on.
  DiscSetup plain = Floating();
  plain.extra = "-load_t_end 2";
  DiscModel none(plain);
  ASSERT_EQ(none.ierr, 0);
  EXPECT_FALSE(none.model.springs().stabilizationAvailable());
  none.model.springs().setStabilized(true);
  EXPECT_FALSE(none.model.springs().stabilized());
}

}  // namespace
