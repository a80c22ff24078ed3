// The 3D element loop's tangent is the derivative of its residual: AssembleCells<3, nen> compared
// column by column with central finite differences of the residual, for 4- and 10-node
// tetrahedra, small and finite kinematics, elastic (Hencky) and von Mises particles in a plastic
// step.
//
// State: a sphere of radius 1 deformed by u = G·X + noise (3 % compression along z, lateral
// expansion, shear and rotation, plus random nodal noise of 1e-3 h so that no symmetry hides a wrong
// term). For von Mises the yield stress is set so that the trial stress is about three times it
// everywhere: every point returns to the yield surface, and none is within a perturbation of it
// (an FD step that moved a point across the surface would compare two branches).
#include "PetscTestMain.hh"
#include "materials/LinearElastic.hh"
#include "materials/VonMises.hh"
#include "solver_sphere_support.hh"
#include "solver_support.hh"

#include <cstdio>
#include <memory>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kStrain = 0.03;
constexpr double kEps = 1e-7;  // FD step relative to max|u|

struct Case {
  const char *kinematics;
  int order;
  const char *model;
};

void PrintTo(const Case &c, std::ostream *os) { *os << c.kinematics << " P" << c.order << " " << c.model; }

std::string Name(const ::testing::TestParamInfo<Case> &info)
{
  return std::string(info.param.kinematics) + "_P" + std::to_string(info.param.order) + "_" + info.param.model;
}

class Tangent3D : public ::testing::TestWithParam<Case> {};

TEST_P(Tangent3D, MatchesCentralDifferences)
{
  const Case &c = GetParam();
  const Kinematics kin = std::string(c.kinematics) == "finite" ? Kinematics::Finite : Kinematics::Small;
  const double h = 0.5;
  Discretization<3> disc;
  ASSERT_EQ(CreateSphere(1.0, h, c.order, disc), 0);
  // Trial von Mises stress of the prescribed strain ~ E·strain; σ_y a third of that.
  std::unique_ptr<Material<3>> mat;
  if (std::string(c.model) == "elastic") mat = std::make_unique<LinearElastic<3>>("m", kE, kNu, 7.8e-9);
  else mat = std::make_unique<VonMises<3>>("m", kE, kNu, 7.8e-9, kE * kStrain / 3.0, 0.01 * kE);
  const int n = disc.numDofs();
  Eigen::Matrix3d G;
  G << 0.4 * kStrain, 0.2 * kStrain, 0.1 * kStrain,  //
      -0.1 * kStrain, 0.5 * kStrain, 0.05 * kStrain,  //
      0.15 * kStrain, -0.05 * kStrain, -kStrain;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd u(n);
  for (int k = 0; k < disc.numNodes(); ++k) {
    const Eigen::Vector3d X(disc.X()[3 * k], disc.X()[3 * k + 1], disc.X()[3 * k + 2]);
    const Eigen::Vector3d d = G * X;
    for (int i = 0; i < 3; ++i) u(3 * k + i) = d(i) + 1e-3 * h * U(rng);
  }
  PointStorage ps = MakeStorage(disc, *mat);
  Mat K;
  ASSERT_EQ(CreateCellMatrix(disc, &K), 0);
  std::vector<double> R;
  ASSERT_EQ(AssembleSphere(disc, *mat, kin, u.data(), ps, &R, K), 0);
  int yielded = 0;
  for (unsigned char y : ps.yielded) yielded += y;
  const int npts = (int)ps.yielded.size();
  if (std::string(c.model) == "elastic") EXPECT_EQ(yielded, 0);
  else EXPECT_EQ(yielded, npts);  // a plastic step everywhere: the consistent tangent is what is tested
  Eigen::MatrixXd Kd;
  ASSERT_EQ(ToDense(K, Kd), 0);
  ASSERT_EQ(MatDestroy(&K), 0);
  const double delta = kEps * u.cwiseAbs().maxCoeff();
  double worst = 0.0;
  int worstCol = -1;
  std::vector<double> Rp, Rm;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd up = u, um = u;
    up(j) += delta, um(j) -= delta;
    ASSERT_EQ(AssembleSphere(disc, *mat, kin, up.data(), ps, &Rp, nullptr), 0);
    ASSERT_EQ(AssembleSphere(disc, *mat, kin, um.data(), ps, &Rm, nullptr), 0);
    Eigen::VectorXd fd(n);
    for (int i = 0; i < n; ++i) fd(i) = (Rp[i] - Rm[i]) / (2 * delta);
    const double rel = (Kd.col(j) - fd).norm() / Kd.col(j).norm();
    if (rel > worst) worst = rel, worstCol = j;
  }
  std::printf("  %s P%d %s: %d dofs, %d of %d points yielded, worst column %d: relative difference %.2e\n",
              c.kinematics, c.order, c.model, n, yielded, npts, worstCol, worst);
  // With δ = 1e-7 max|u| the truncation error is ~δ² times the tangent's curvature (< 1e-12
  // relative) and the round-off ~1e-16·|R|/(δ·|K e_j|) ~ 1e-9; 1e-6 is the requirement of the 2D
  // test (tests/unit/solver_tangent.cc), and a wrong term of relative size > 1e-6 fails it.
  EXPECT_LT(worst, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Tetrahedra, Tangent3D,
                         ::testing::Values(Case{"small", 1, "elastic"}, Case{"finite", 1, "elastic"},
                                           Case{"finite", 2, "elastic"}, Case{"small", 2, "von_mises"},
                                           Case{"finite", 1, "von_mises"}, Case{"finite", 2, "von_mises"}),
                         Name);

}  // namespace
