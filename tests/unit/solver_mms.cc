// Method of manufactured solutions for the element loop: plane-strain small-strain linear
// elasticity on a disc, P1 and isoparametric P2, on uniform meshes (h_surface = h_interior).
//
// u*(x, y) is trigonometric/exponential (in no polynomial space), the body force f = −div σ(u*)
// is evaluated analytically, and u = u* is imposed at every node of the boundary faces. The
// stiffness is compax's own (Model::jacobian at U = 0, regularisation 0, the only rigid body far
// away); the load vector and the L2 error are integrated here with the degree-5 triangle rule
// through the isoparametric map, so curved P2 boundary cells are integrated on their true shape.
#include "PetscTestMain.hh"
#include "solver/fem/ReferenceElement.hh"
#include "solver_convergence.hh"
#include "solver_support.hh"

#include <cstdio>
#include <set>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kA = 1e-3;  // amplitude (mm): the problem is linear, only rates matter

// u*_1 = A sin(2x + y), u*_2 = A e^{x/2} cos(3y/2): value and second derivatives d2[i][j][k] =
// ∂²u_i/∂x_j∂x_k.
void Exact(const double *x, double u[2], double d2[2][2][2])
{
  const double s = std::sin(2 * x[0] + x[1]);
  const double e = std::exp(0.5 * x[0]), c = std::cos(1.5 * x[1]), sn = std::sin(1.5 * x[1]);
  u[0] = kA * s;
  u[1] = kA * e * c;
  d2[0][0][0] = -4 * kA * s, d2[0][0][1] = d2[0][1][0] = -2 * kA * s, d2[0][1][1] = -kA * s;
  d2[1][0][0] = 0.25 * kA * e * c, d2[1][0][1] = d2[1][1][0] = -0.75 * kA * e * sn;
  d2[1][1][1] = -2.25 * kA * e * c;
}

// f = −div σ(u*) with σ = λ tr(ε) I + 2μ ε: f_i = −[(λ + μ) ∂_i div u + μ Δu_i].
void BodyForce(const double *x, double f[2])
{
  double u[2], d2[2][2][2];
  Exact(x, u, d2);
  for (int i = 0; i < 2; ++i) {
    double graddiv = 0.0, lap = 0.0;
    for (int j = 0; j < 2; ++j) graddiv += d2[j][i][j], lap += d2[i][j][j];
    f[i] = -((kLambda + kMu) * graddiv + kMu * lap);
  }
}

// Isoparametric map of cell c at ξ: shape values N, position x and det J.
template <class Cell>
void MapPoint(const Discretization<2> &disc, int c, const double *xi, double *N, double x[2],
              double &detJ)
{
  double dN[Cell::nen][2];
  Cell::shape(xi, N, dN);
  const int *cn = &disc.cellNodes()[(size_t)c * Cell::nen];
  const std::vector<double> &X = disc.X();
  double J[2][2] = {{0, 0}, {0, 0}};
  x[0] = x[1] = 0.0;
  for (int a = 0; a < Cell::nen; ++a)
    for (int i = 0; i < 2; ++i) {
      x[i] += N[a] * X[(size_t)cn[a] * 2 + i];
      for (int j = 0; j < 2; ++j) J[i][j] += X[(size_t)cn[a] * 2 + i] * dN[a][j];
    }
  detJ = J[0][0] * J[1][1] - J[0][1] * J[1][0];
}

template <class Cell>
PetscErrorCode Solve(const DiscSetup &s, Level &lev)
{
  constexpr int nen = Cell::nen;
  DiscModel dm(s);
  PetscFunctionBeginUser;
  PetscCall(dm.ierr);
  Model<2> &model = dm.model;
  const Discretization<2> &disc = model.disc();
  const int nc = disc.numCells();
  Mat K;
  Vec U, F, Ub;
  PetscCall(model.createVector(&U));
  PetscCall(model.createVector(&F));
  PetscCall(model.createVector(&Ub));
  PetscCall(model.createMatrix(&K));
  PetscCall(model.jacobian(U, K));  // U = 0: the linear stiffness

  // Load vector ∫ N_a f dV, degree-5 rule on the isoparametric cell.
  const QuadraturePoint2 *qp;
  const int nq = TriangleRule(5, &qp);
  PetscScalar *fa;
  double area = 0.0;
  PetscCall(VecGetArray(F, &fa));
  for (int c = 0; c < nc; ++c) {
    const int *cn = &disc.cellNodes()[(size_t)c * nen];
    for (int q = 0; q < nq; ++q) {
      double N[nen], x[2], detJ, f[2];
      MapPoint<Cell>(disc, c, qp[q].xi, N, x, detJ);
      BodyForce(x, f);
      area += qp[q].w * detJ;
      for (int a = 0; a < nen; ++a)
        for (int i = 0; i < 2; ++i) fa[(size_t)cn[a] * 2 + i] += qp[q].w * detJ * N[a] * f[i];
    }
  }
  PetscCall(VecRestoreArray(F, &fa));

  // u = u* at every node of every boundary face (corners and P2 mid-nodes).
  const SurfaceMesh &surf = disc.surface();
  std::set<int> bnodes(surf.faceNodes.begin(), surf.faceNodes.end());
  std::vector<PetscInt> rows;
  PetscScalar *ub;
  PetscCall(VecGetArray(Ub, &ub));
  for (int n : bnodes) {
    double u[2], d2[2][2][2];
    Exact(&disc.X()[(size_t)n * 2], u, d2);
    for (int i = 0; i < 2; ++i) {
      rows.push_back(n * 2 + i);
      ub[n * 2 + i] = u[i];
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
  PetscCall(PCSetType(pc, PCLU));
  PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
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
      double N[nen], x[2], detJ, u[2], d2[2][2][2];
      MapPoint<Cell>(disc, c, qp[q].xi, N, x, detJ);
      Exact(x, u, d2);
      for (int i = 0; i < 2; ++i) {
        double v = 0.0;
        for (int a = 0; a < nen; ++a) v += N[a] * uh[(size_t)cn[a] * 2 + i];
        e2 += qp[q].w * detJ * (v - u[i]) * (v - u[i]);
        n2 += qp[q].w * detJ * u[i] * u[i];
      }
    }
  }
  PetscCall(VecRestoreArrayRead(U, &uh));
  lev.h = s.h;
  lev.hEff = std::sqrt(area / nc);  // gmsh meets the size only on average: rates use the real one
  lev.err = std::sqrt(e2);
  lev.relErr = std::sqrt(e2 / n2);
  lev.dofs = disc.numDofs();
  PetscCall(KSPDestroy(&ksp));
  PetscCall(MatDestroy(&K));
  PetscCall(VecDestroy(&U));
  PetscCall(VecDestroy(&F));
  PetscCall(VecDestroy(&Ub));
  PetscFunctionReturn(0);
}

template <class Cell>
void ConvergenceStudy(int order, double expected)
{
  std::vector<double> hs;
  for (int k = 0; k <= 6; ++k) hs.push_back(0.2 * std::pow(0.5, 0.5 * k));  // 0.2 ... 0.025
  std::vector<Level> levels(hs.size());
  for (size_t k = 0; k < hs.size(); ++k) {
    DiscSetup s;
    s.radius = 1.0, s.h = hs[k], s.order = order, s.kinematics = "small", s.regularization = 0.0;
    ASSERT_EQ(Solve<Cell>(s, levels[k]), 0);
  }
  char title[96];
  std::snprintf(title, sizeof title, "P%d manufactured solution, L2 error (uniform disc meshes, R = 1):", order);
  const double fit = ReportConvergence(title, levels);
  // Asserted: the least-squares rate over all seven levels (h from 0.2 to 0.025, a factor 8), with
  // the tolerance ±0.2. On unstructured gmsh meshes the error constant fluctuates from
  // level to level (P2 pairwise rates range over 2.75-3.52), so a two-level rate measures mesh
  // quality as much as order; the fit averages that out. Rates use h_eff = sqrt(|Ω_h| / cells).
  EXPECT_NEAR(fit, expected, 0.2);
}

}  // namespace

// Requirement: P1 elements converge at the optimal L2 rate 2 for a smooth solution.
TEST(ManufacturedSolution, P1ConvergesAtRateTwo) { ConvergenceStudy<Triangle<3>>(1, 2.0); }

// Requirement: isoparametric P2 elements converge at the optimal L2 rate 3 on the curved disc.
// (The data are exact on the discrete domain, so this checks the element loop on curved cells,
// not the geometric approximation of the circle: stiffness from the corners' affine map instead
// of the isoparametric one drops the rate to 2.)
TEST(ManufacturedSolution, P2ConvergesAtRateThree) { ConvergenceStudy<Triangle<6>>(2, 3.0); }
