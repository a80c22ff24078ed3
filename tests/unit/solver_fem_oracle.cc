// PETSc's pointwise finite-element route (PetscFE + PetscDS g3 kernel + DMPlexSNESComputeJacobianFEM)
// as an independent oracle of compax's custom element loop: the same DMPlex (cloned from the
// model), isotropic plane-strain small-strain elasticity, both stiffness matrices compared entry
// by entry.
//
// P2: PETSc's coordinates are the affine P1 vertex coordinates while compax's boundary cells are
// curved (edge nodes on the circle). We compare the full rows of the nodes whose every cell is
// straight-sided (each of its edge nodes at the midpoint of its corners, checked from X): every
// entry of such a row comes from straight cells only, where both routes integrate the same
// polynomial exactly.
#include "PetscTestMain.hh"
#include "solver_support.hh"

#include <petscdmplex.h>
#include <petscds.h>
#include <petscfe.h>
#include <petscsnes.h>
#include <petsctime.h>

#include <algorithm>
#include <cstdio>
#include <map>

using namespace compax;
using namespace compax::test;

namespace {

// g3[((i·Nc + k)·dim + J)·dim + L] = ∂σ_iJ/∂(∂_L u_k) = λ δ_iJ δ_kL + μ (δ_ik δ_JL + δ_iL δ_Jk),
// with constants[0] = λ, constants[1] = μ.
void G3Elasticity(PetscInt dim, PetscInt Nf, PetscInt NfAux, const PetscInt uOff[],
                  const PetscInt uOff_x[], const PetscScalar u[], const PetscScalar u_t[],
                  const PetscScalar u_x[], const PetscInt aOff[], const PetscInt aOff_x[],
                  const PetscScalar a[], const PetscScalar a_t[], const PetscScalar a_x[],
                  PetscReal t, PetscReal u_tShift, const PetscReal x[], PetscInt numConstants,
                  const PetscScalar constants[], PetscScalar g3[])
{
  const PetscReal lambda = constants[0], mu = constants[1];
  for (PetscInt i = 0; i < dim; ++i)
    for (PetscInt k = 0; k < dim; ++k)
      for (PetscInt J = 0; J < dim; ++J)
        for (PetscInt L = 0; L < dim; ++L)
          g3[((i * dim + k) * dim + J) * dim + L] =
              lambda * (i == J) * (k == L) + mu * ((i == k) * (J == L) + (i == L) * (J == k));
}

// The oracle: a clone of the model's DMPlex carrying a vector Lagrange PetscFE of the same order.
struct PetscFemRoute {
  DM dm = nullptr;
  PetscFE fe = nullptr;
  Mat J = nullptr;
  Vec X = nullptr;
  int quadPoints = 0;

  PetscErrorCode setup(DM base, int order)
  {
    PetscDS ds;
    PetscFunctionBeginUser;
    PetscCall(DMClone(base, &dm));
    // Drop any section the clone may share with compax's DM: the FE must build its own.
    PetscCall(DMSetLocalSection(dm, nullptr));
    // The smallest collapsed Gauss-Jacobi rule exact for ∇N·C·∇N on straight cells (degree
    // 2k − 2): PETSc's order q has (q + 1)² points, exact to degree 2q + 1 (P1: q = 0, P2: q = 1).
    PetscCall(PetscFECreateLagrange(PETSC_COMM_SELF, 2, 2, PETSC_TRUE, order, order - 1, &fe));
    PetscCall(PetscObjectSetName((PetscObject)fe, "u"));
    PetscQuadrature q;
    PetscInt nq;
    PetscCall(PetscFEGetQuadrature(fe, &q));
    PetscCall(PetscQuadratureGetData(q, nullptr, nullptr, &nq, nullptr, nullptr));
    quadPoints = (int)nq;
    PetscCall(DMSetField(dm, 0, nullptr, (PetscObject)fe));
    PetscCall(DMCreateDS(dm));
    PetscCall(DMGetDS(dm, &ds));
    PetscCall(PetscDSSetJacobian(ds, 0, 0, nullptr, nullptr, nullptr, G3Elasticity));
    const PetscScalar constants[2] = {kLambda, kMu};
    PetscCall(PetscDSSetConstants(ds, 2, const_cast<PetscScalar *>(constants)));
    PetscCall(DMCreateMatrix(dm, &J));
    PetscCall(DMCreateLocalVector(dm, &X));
    PetscCall(VecZeroEntries(X));
    PetscFunctionReturn(0);
  }
  PetscErrorCode assemble()
  {
    PetscFunctionBeginUser;
    PetscCall(MatZeroEntries(J));
    PetscCall(DMPlexSNESComputeJacobianFEM(dm, X, J, J, nullptr));
    PetscFunctionReturn(0);
  }
  ~PetscFemRoute()
  {
    if (X) VecDestroy(&X);
    if (J) MatDestroy(&J);
    if (fe) PetscFEDestroy(&fe);
    if (dm) DMDestroy(&dm);
  }
};

// Both sections must give every mesh point the same number of dofs at the same offset (then the
// matrices share one index space: serial, no constraints, global = local offsets).
PetscErrorCode SameLayout(DM compaxDm, DM feDm, int &mismatches, int &points)
{
  PetscSection a, b, g;
  PetscInt pStart, pEnd;
  PetscFunctionBeginUser;
  PetscCall(DMGetLocalSection(compaxDm, &a));
  PetscCall(DMGetLocalSection(feDm, &b));
  PetscCall(DMGetGlobalSection(feDm, &g));
  // The FE's section must be its own (built from the PetscFE), not compax's shared by the clone.
  PetscCheck(a != b, PETSC_COMM_SELF, PETSC_ERR_PLIB, "the clone shares compax's section");
  PetscCall(DMPlexGetChart(feDm, &pStart, &pEnd));
  points = (int)(pEnd - pStart);
  mismatches = 0;
  for (PetscInt p = pStart; p < pEnd; ++p) {
    PetscInt da, db, dg, oa = 0, ob = 0, og = 0;
    PetscCall(PetscSectionGetDof(a, p, &da));
    PetscCall(PetscSectionGetDof(b, p, &db));
    PetscCall(PetscSectionGetDof(g, p, &dg));
    if (da) PetscCall(PetscSectionGetOffset(a, p, &oa));
    if (db) PetscCall(PetscSectionGetOffset(b, p, &ob));
    if (dg) PetscCall(PetscSectionGetOffset(g, p, &og));
    if (da != db || da != dg || oa != ob || oa != og) ++mismatches;
  }
  PetscFunctionReturn(0);
}

// Σ (A − B)² and Σ B² over the rows with mask[row] set.
PetscErrorCode RowDifference(Mat A, Mat B, const std::vector<char> &mask, double &diff2, double &norm2)
{
  PetscInt m;
  PetscFunctionBeginUser;
  PetscCall(MatGetSize(A, &m, nullptr));
  diff2 = norm2 = 0.0;
  std::map<PetscInt, double> row;
  for (PetscInt i = 0; i < m; ++i) {
    if (!mask[i]) continue;
    row.clear();
    PetscInt nc;
    const PetscInt *cols;
    const PetscScalar *vals;
    PetscCall(MatGetRow(A, i, &nc, &cols, &vals));
    for (PetscInt k = 0; k < nc; ++k) row[cols[k]] += vals[k];
    PetscCall(MatRestoreRow(A, i, &nc, &cols, &vals));
    PetscCall(MatGetRow(B, i, &nc, &cols, &vals));
    for (PetscInt k = 0; k < nc; ++k) {
      row[cols[k]] -= vals[k];
      norm2 += vals[k] * vals[k];
    }
    PetscCall(MatRestoreRow(B, i, &nc, &cols, &vals));
    for (const auto &kv : row) diff2 += kv.second * kv.second;
  }
  PetscFunctionReturn(0);
}

// Rows (dofs) of nodes all of whose cells are straight-sided. A P2 cell is straight when each edge
// node is the midpoint of its two corners (to 1e-12 of the edge length).
std::vector<char> StraightRows(const Discretization<2> &disc)
{
  const int nen = disc.nodesPerCell();
  const std::vector<double> &X = disc.X();
  std::vector<char> mask(disc.numDofs(), 1);
  if (nen == 3) return mask;
  static const int edge[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (int c = 0; c < disc.numCells(); ++c) {
    const int *cn = &disc.cellNodes()[(size_t)c * nen];
    bool curved = false;
    for (int e = 0; e < 3; ++e) {
      const double *a = &X[2 * cn[edge[e][0]]], *b = &X[2 * cn[edge[e][1]]], *m = &X[2 * cn[3 + e]];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      const double off = std::hypot(m[0] - 0.5 * (a[0] + b[0]), m[1] - 0.5 * (a[1] + b[1]));
      curved = curved || off > 1e-12 * len;
    }
    if (curved)
      for (int a = 0; a < nen; ++a) mask[2 * cn[a]] = mask[2 * cn[a] + 1] = 0;
  }
  return mask;
}

void CompareWithOracle(int order, double h)
{
  DiscSetup s;
  s.h = h, s.order = order, s.kinematics = "small", s.regularization = 0.0;
  DiscModel dm(s);
  ASSERT_EQ(dm.ierr, 0);
  Model<2> &model = dm.model;
  Mat K;
  ASSERT_EQ(Tangent(model, Eigen::VectorXd::Zero(model.disc().numDofs()), &K), 0);

  PetscFemRoute fem;
  ASSERT_EQ(fem.setup(model.disc().dm(), order), 0);
  int mismatches = -1, points = 0;
  ASSERT_EQ(SameLayout(model.disc().dm(), fem.dm, mismatches, points), 0);
  std::printf("P%d dof layout: %d of %d mesh points differ in dof count or offset\n", order,
              mismatches, points);
  ASSERT_EQ(mismatches, 0) << "dof layouts differ: the matrices would need a mapping";
  ASSERT_EQ(fem.assemble(), 0);

  const std::vector<char> straight = StraightRows(model.disc());
  const long compared = std::count(straight.begin(), straight.end(), 1);
  double d2, n2, d2all, n2all;
  ASSERT_EQ(RowDifference(fem.J, K, straight, d2, n2), 0);
  ASSERT_EQ(RowDifference(fem.J, K, std::vector<char>(straight.size(), 1), d2all, n2all), 0);
  const double rel = std::sqrt(d2 / n2), relAll = std::sqrt(d2all / n2all);
  std::printf("P%d, %d dofs, PETSc FE with %d quadrature points: relative Frobenius difference "
              "%.3e over %ld compared rows (all rows: %.3e)\n",
              order, model.disc().numDofs(), fem.quadPoints, rel, compared, relAll);
  // Straight cells: both routes integrate the same polynomial exactly; what remains is round-off
  // of sums of O(10) terms of size ~E, i.e. ~1e-15 relative: 1e-10 leaves a wide margin while a
  // wrong Lamé constant, B-matrix term or node ordering shows up at 1e-3 or more.
  EXPECT_LT(rel, 1e-10);
  // The comparison must cover the bulk of the matrix, not a few rows.
  EXPECT_GT(compared, (long)straight.size() / 2);
  MatDestroy(&K);
}

// Assembly time of both routes for the same tangent (best of 3), printed only: timing depends on
// the machine.
void TimeRoutes(int order, double h)
{
  DiscSetup s;
  s.h = h, s.order = order, s.kinematics = "small", s.regularization = 0.0;
  DiscModel dm(s);
  ASSERT_EQ(dm.ierr, 0);
  Model<2> &model = dm.model;
  Vec U;
  Mat K;
  ASSERT_EQ(model.createVector(&U), 0);
  ASSERT_EQ(model.createMatrix(&K), 0);
  PetscFemRoute fem;
  ASSERT_EQ(fem.setup(model.disc().dm(), order), 0);
  double tc = 1e30, tp = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    PetscLogDouble t0, t1, t2;
    PetscTime(&t0);
    ASSERT_EQ(model.jacobian(U, K), 0);
    PetscTime(&t1);
    ASSERT_EQ(fem.assemble(), 0);
    PetscTime(&t2);
    tc = std::min(tc, t1 - t0), tp = std::min(tp, t2 - t1);
  }
  std::printf("P%d, %d dofs, %d cells: Jacobian assembly compax %.4f s, PETSc FE %.4f s "
              "(PETSc / compax = %.2f)\n",
              order, model.disc().numDofs(), model.disc().numCells(), tc, tp, tp / tc);
  VecDestroy(&U);
  MatDestroy(&K);
}

}  // namespace

// Requirement: on affine P1 cells compax's stiffness equals PETSc FE's to round-off.
TEST(FemOracle, P1StiffnessMatchesPetscFE) { CompareWithOracle(1, 0.1); }

// Requirement: on straight-sided P2 cells compax's stiffness equals PETSc FE's to round-off.
TEST(FemOracle, P2StiffnessMatchesPetscFEOnStraightCells) { CompareWithOracle(2, 0.1); }

// Not a requirement: reports the assembly time of both routes on ~50k-dof meshes.
TEST(FemOracle, AssemblyTiming)
{
  TimeRoutes(1, 0.0125);
  TimeRoutes(2, 0.025);
}
