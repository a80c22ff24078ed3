// Method of manufactured solutions for the 3D element loop: small-strain linear elasticity on a
// sphere of tetrahedra, 4-node and isoparametric 10-node, on uniform meshes.
//
// u* is trigonometric/exponential in all three coordinates (in no polynomial space), the body force
// f = −div σ(u*) is analytic, and u = u* is imposed at every node of the boundary faces. The
// stiffness is compax's own (AssembleCells<3, nen> at u = 0); the load vector and the L2 error are
// integrated here with the degree-5 collapsed rule through the isoparametric map, so curved P2
// boundary cells are integrated on their true shape.
#include "PetscTestMain.hh"
#include "materials/LinearElastic.hh"
#include "solver/fem/ReferenceElement.hh"
#include "solver_convergence.hh"
#include "solver_sphere_support.hh"
#include "solver_support.hh"

#include <petscksp.h>

#include <cmath>
#include <cstdio>
#include <set>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kA = 1e-3;  // amplitude (mm): only rates matter (E, nu, Lamé: solver_support.hh)

// u*_1 = A sin(2x + y + z/2), u*_2 = A e^{x/2} cos(3y/2 − z), u*_3 = A cos(x − 2y) e^{z/2}: value
// and second derivatives d2[i][j][k] = ∂²u_i/∂x_j∂x_k.
void Exact(const double *x, double u[3], double d2[3][3][3])
{
  const double c1[3] = {2.0, 1.0, 0.5};
  const double phi = 2 * x[0] + x[1] + 0.5 * x[2], sp = std::sin(phi);
  const double g = std::exp(0.5 * x[0]), psi = 1.5 * x[1] - x[2], cps = std::cos(psi), sps = std::sin(psi);
  const double e = std::exp(0.5 * x[2]), chi = x[0] - 2 * x[1], cch = std::cos(chi), sch = std::sin(chi);
  u[0] = kA * sp;
  u[1] = kA * g * cps;
  u[2] = kA * cch * e;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) d2[0][j][k] = -kA * sp * c1[j] * c1[k];
  const double u2[3][3] = {{0.25 * cps, -0.75 * sps, 0.5 * sps}, {-0.75 * sps, -2.25 * cps, 1.5 * cps}, {0.5 * sps, 1.5 * cps, -cps}};
  const double u3[3][3] = {{-cch, 2 * cch, -0.5 * sch}, {2 * cch, -4 * cch, sch}, {-0.5 * sch, sch, 0.25 * cch}};
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) d2[1][j][k] = kA * g * u2[j][k], d2[2][j][k] = kA * e * u3[j][k];
}

// f = −div σ(u*) with σ = λ tr(ε) I + 2μ ε: f_i = −[(λ + μ) ∂_i div u + μ Δu_i].
void BodyForce(const double *x, double f[3])
{
  double u[3], d2[3][3][3];
  Exact(x, u, d2);
  for (int i = 0; i < 3; ++i) {
    double graddiv = 0.0, lap = 0.0;
    for (int j = 0; j < 3; ++j) graddiv += d2[j][i][j], lap += d2[i][j][j];
    f[i] = -((kLambda + kMu) * graddiv + kMu * lap);
  }
}

// Isoparametric map of cell c at ξ: shape values N, position x and det J.
template <class Cell>
void MapPoint(const Discretization<3> &disc, int c, const double *xi, double *N, double x[3], double &detJ)
{
  double dN[Cell::nen][3];
  Cell::shape(xi, N, dN);
  const int *cn = &disc.cellNodes()[(size_t)c * Cell::nen];
  const std::vector<double> &X = disc.X();
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  x[0] = x[1] = x[2] = 0.0;
  for (int a = 0; a < Cell::nen; ++a)
    for (int i = 0; i < 3; ++i) {
      x[i] += N[a] * X[(size_t)cn[a] * 3 + i];
      for (int j = 0; j < 3; ++j) J(i, j) += X[(size_t)cn[a] * 3 + i] * dN[a][j];
    }
  detJ = J.determinant();
}

template <class Cell>
PetscErrorCode Solve(int order, double h, Level &lev)
{
  constexpr int nen = Cell::nen;
  Discretization<3> disc;
  LinearElastic<3> mat("steel", kE, kNu, 7.8e-9);
  Mat K;
  Vec U, F, Ub;
  PetscFunctionBeginUser;
  PetscCall(CreateSphere(1.0, h, order, disc));
  const int nc = disc.numCells(), n = disc.numDofs();
  PetscCall(CreateCellMatrix(disc, &K));
  PointStorage ps = MakeStorage(disc, mat);
  const std::vector<double> zero(n, 0.0);
  PetscCall(AssembleSphere(disc, mat, Kinematics::Small, zero.data(), ps, nullptr, K));
  PetscCall(MatCreateVecs(K, &U, &F));
  PetscCall(VecDuplicate(F, &Ub));

  // Load vector ∫ N_a f dV, degree-5 rule on the isoparametric cell.
  const QuadraturePoint3 *qp;
  const int nq = TetrahedronRule(5, &qp);
  PetscScalar *fa;
  double vol = 0.0;
  PetscCall(VecGetArray(F, &fa));
  for (int c = 0; c < nc; ++c) {
    const int *cn = &disc.cellNodes()[(size_t)c * nen];
    for (int q = 0; q < nq; ++q) {
      double N[nen], x[3], detJ, f[3];
      MapPoint<Cell>(disc, c, qp[q].xi, N, x, detJ);
      BodyForce(x, f);
      vol += qp[q].w * detJ;
      for (int a = 0; a < nen; ++a)
        for (int i = 0; i < 3; ++i) fa[(size_t)cn[a] * 3 + i] += qp[q].w * detJ * N[a] * f[i];
    }
  }
  PetscCall(VecRestoreArray(F, &fa));

  // u = u* at every node of every boundary face (corners and P2 edge nodes).
  const SurfaceMesh &surf = disc.surface();
  std::set<int> bnodes(surf.faceNodes.begin(), surf.faceNodes.end());
  std::vector<PetscInt> rows;
  PetscScalar *ub;
  PetscCall(VecGetArray(Ub, &ub));
  for (int node : bnodes) {
    double u[3], d2[3][3][3];
    Exact(&disc.X()[(size_t)node * 3], u, d2);
    for (int i = 0; i < 3; ++i) {
      rows.push_back(node * 3 + i);
      ub[node * 3 + i] = u[i];
    }
  }
  PetscCall(VecRestoreArray(Ub, &ub));
  PetscCall(MatZeroRowsColumns(K, (PetscInt)rows.size(), rows.data(), 1.0, Ub, F));

  KSP ksp;
  PC pc;
  PetscCall(KSPCreate(PETSC_COMM_SELF, &ksp));
  PetscCall(KSPSetOperators(ksp, K, K));
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCCHOLESKY));
  PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERCHOLMOD));
  PetscCall(KSPSolve(ksp, F, U));
  KSPConvergedReason reason;
  PetscCall(KSPGetConvergedReason(ksp, &reason));
  PetscCheck(reason > 0, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "direct solve failed (%d)", (int)reason);

  // L2 error ||u_h − u*|| and ||u*||, degree-5 rule through the isoparametric map.
  const PetscScalar *uh;
  double e2 = 0.0, n2 = 0.0;
  PetscCall(VecGetArrayRead(U, &uh));
  for (int c = 0; c < nc; ++c) {
    const int *cn = &disc.cellNodes()[(size_t)c * nen];
    for (int q = 0; q < nq; ++q) {
      double N[nen], x[3], detJ, u[3], d2[3][3][3];
      MapPoint<Cell>(disc, c, qp[q].xi, N, x, detJ);
      Exact(x, u, d2);
      for (int i = 0; i < 3; ++i) {
        double v = 0.0;
        for (int a = 0; a < nen; ++a) v += N[a] * uh[(size_t)cn[a] * 3 + i];
        e2 += qp[q].w * detJ * (v - u[i]) * (v - u[i]);
        n2 += qp[q].w * detJ * u[i] * u[i];
      }
    }
  }
  PetscCall(VecRestoreArrayRead(U, &uh));
  lev.h = h;
  lev.hEff = std::cbrt(vol / nc);  // gmsh meets the size only on average: rates use the real one
  lev.err = std::sqrt(e2);
  lev.relErr = std::sqrt(e2 / n2);
  lev.dofs = n;
  PetscCall(KSPDestroy(&ksp));
  PetscCall(MatDestroy(&K));
  PetscCall(VecDestroy(&U));
  PetscCall(VecDestroy(&F));
  PetscCall(VecDestroy(&Ub));
  PetscFunctionReturn(0);
}

template <class Cell>
void ConvergenceStudy(int order, const std::vector<double> &hs, double expected)
{
  std::vector<Level> levels(hs.size());
  for (size_t k = 0; k < hs.size(); ++k) ASSERT_EQ(Solve<Cell>(order, hs[k], levels[k]), 0);
  char title[96];
  std::snprintf(title, sizeof title, "P%d manufactured solution in 3D, L2 error (uniform sphere meshes, R = 1):", order);
  const double fit = ReportConvergence(title, levels);
  // Asserted: the least-squares rate over all levels (h over a factor 4), with the tolerance ±0.2
  // of the 2D study (tests/unit/solver_mms.cc): on unstructured gmsh meshes the error constant
  // fluctuates from level to level, and the fit averages that out.
  EXPECT_NEAR(fit, expected, 0.2);
}

}  // namespace

// Requirement: the manufactured data are what they claim, the second derivatives of u* (checked
// against central differences of its values, truncation ~1e-4² and round-off ~1e-16/1e-8 of A).
TEST(ManufacturedSolution3D, SecondDerivativesMatchDifferences)
{
  const double x[3] = {0.3, -0.2, 0.4}, d = 1e-4;
  double u[3], d2[3][3][3];
  Exact(x, u, d2);
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      double pp[3], pm[3], mp[3], mm[3], t[3][3][3];
      double x1[3] = {x[0], x[1], x[2]}, x2[3] = {x[0], x[1], x[2]}, x3[3] = {x[0], x[1], x[2]}, x4[3] = {x[0], x[1], x[2]};
      x1[j] += d, x1[k] += d;
      x2[j] += d, x2[k] -= d;
      x3[j] -= d, x3[k] += d;
      x4[j] -= d, x4[k] -= d;
      Exact(x1, pp, t), Exact(x2, pm, t), Exact(x3, mp, t), Exact(x4, mm, t);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(d2[i][j][k], (pp[i] - pm[i] - mp[i] + mm[i]) / (4 * d * d), 1e-9);
    }
}

// Requirement: 4-node tetrahedra converge at the optimal L2 rate 2 for a smooth solution.
TEST(ManufacturedSolution3D, P1ConvergesAtRateTwo)
{
  ConvergenceStudy<Tetrahedron<4>>(1, {0.4, 0.283, 0.2, 0.141, 0.1}, 2.0);
}

// Requirement: isoparametric 10-node tetrahedra converge at the optimal L2 rate 3 on the curved
// sphere (the stiffness is integrated through the curved map, as in 2D).
TEST(ManufacturedSolution3D, P2ConvergesAtRateThree)
{
  ConvergenceStudy<Tetrahedron<10>>(2, {0.5, 0.354, 0.25, 0.177, 0.125}, 3.0);
}
