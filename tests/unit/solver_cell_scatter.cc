// The cell tangent's direct insertion (solver/fem/CellScatter.hh, -assembly_cached_positions) must put
// every cell entry where MatSetValuesBlocked would, notice when the matrix or its nonzero pattern
// changes, and leave the assembled tangent identical to the last bit.
//
// Scenes: a hand-made pattern of three P1 triangles (dim 2) for the positions; one elastic disc
// squeezed between platens (P1 and P2, finite strain, test::SmoothField) for the
// tangent.
#include "PetscTestMain.hh"
#include "solver_support.hh"

#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

constexpr int kDim = 2, kNen = 3;
const int kCells[] = {0, 1, 2, 1, 3, 2, 2, 3, 4};  // three triangles over five nodes

PetscErrorCode PatternMatrix(Mat *K)
{
  const int nn = 5, ndof = kNen * kDim;
  PetscScalar ones[ndof * ndof];
  PetscFunctionBeginUser;
  std::fill(ones, ones + ndof * ndof, 1.0);
  PetscCall(MatCreateSeqAIJ(PETSC_COMM_SELF, nn * kDim, nn * kDim, 12, nullptr, K));
  PetscCall(MatSetOption(*K, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE));
  PetscCall(MatSetBlockSize(*K, kDim));
  for (int c = 0; c < 3; ++c) {
    PetscInt idx[kNen];
    for (int a = 0; a < kNen; ++a) idx[a] = kCells[c * kNen + a];
    PetscCall(MatSetValuesBlocked(*K, kNen, idx, kNen, idx, ones, ADD_VALUES));
  }
  PetscCall(MatAssemblyBegin(*K, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*K, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

// The tangent after two evaluations (the first builds the positions, the second uses them).
PetscErrorCode TwiceAssembled(int order, bool cached, Eigen::MatrixXd &D, bool &used)
{
  DiscSetup s;
  s.order = order, s.kinematics = "finite", s.platens = true, s.squeeze = 0.01;
  s.extra = std::string("-assembly_cached_positions ") + (cached ? "true" : "false");
  DiscModel dm(s);
  Mat K;
  Vec U;
  PetscFunctionBeginUser;
  PetscCall(dm.ierr);
  PetscCall(dm.model.createVector(&U));
  PetscCall(FromEigen(SmoothField(dm.model), U));
  PetscCall(dm.model.createMatrix(&K));
  PetscCall(dm.model.jacobian(U, K));
  PetscCall(dm.model.cells().cachedPositionsValid(K, used));
  PetscCall(dm.model.jacobian(U, K));
  PetscCall(ToDense(K, D));
  PetscCall(MatDestroy(&K));
  PetscCall(VecDestroy(&U));
  PetscFunctionReturn(0);
}

}  // namespace

TEST(CellScatter, PositionsAreTheEntriesOfEachCell)
{
  Mat K;
  ASSERT_EQ(PatternMatrix(&K), 0);
  CellScatter sc;
  bool yes = true;
  ASSERT_EQ(sc.valid(K, yes), 0);
  EXPECT_FALSE(yes) << "nothing built yet";
  ASSERT_EQ(sc.update(K, kCells, 3, kNen, kDim), 0);
  ASSERT_EQ(sc.valid(K, yes), 0);
  ASSERT_TRUE(yes);
  PetscInt n;
  const PetscInt *ia, *ja;
  PetscBool done;
  ASSERT_EQ(MatGetRowIJ(K, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done), 0);
  const int ndof = kNen * kDim;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < ndof; ++r)
      for (int s = 0; s < ndof; ++s) {
        const PetscInt row = kCells[c * kNen + r / kDim] * kDim + r % kDim;
        const PetscInt col = kCells[c * kNen + s / kDim] * kDim + s % kDim;
        const PetscInt p = sc.cell(c)[r * ndof + s];
        EXPECT_TRUE(p >= ia[row] && p < ia[row + 1] && ja[p] == col)
          << "cell " << c << " entry (" << row << ", " << col << ") at position " << p;
      }
  ASSERT_EQ(MatRestoreRowIJ(K, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done), 0);
  MatDestroy(&K);
}

TEST(CellScatter, ANewNonzeroOrANewMatrixInvalidatesThePositions)
{
  Mat K, K2;
  ASSERT_EQ(PatternMatrix(&K), 0);
  CellScatter sc;
  bool yes;
  ASSERT_EQ(sc.update(K, kCells, 3, kNen, kDim), 0);
  // Zeroing keeps the pattern (the positions stay good) ...
  ASSERT_EQ(MatZeroEntries(K), 0);
  ASSERT_EQ(sc.valid(K, yes), 0);
  EXPECT_TRUE(yes);
  // ... a contact coupling nodes 0 and 4 adds a nonzero outside it, which moves entries of row 0.
  ASSERT_EQ(MatSetValue(K, 0, 8, 1.0, ADD_VALUES), 0);
  ASSERT_EQ(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY), 0);
  ASSERT_EQ(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY), 0);
  ASSERT_EQ(sc.valid(K, yes), 0);
  EXPECT_FALSE(yes);
  ASSERT_EQ(sc.update(K, kCells, 3, kNen, kDim), 0);
  ASSERT_EQ(sc.valid(K, yes), 0);
  EXPECT_TRUE(yes);
  // Another matrix of the same pattern is another matrix.
  ASSERT_EQ(PatternMatrix(&K2), 0);
  ASSERT_EQ(sc.valid(K2, yes), 0);
  EXPECT_FALSE(yes);
  MatDestroy(&K);
  MatDestroy(&K2);
}

TEST(CellScatter, TangentIsIdenticalToMatSetValues)
{
  for (int order : {1, 2}) {
    Eigen::MatrixXd Dc, Dm;
    bool used = false, unused = true;
    ASSERT_EQ(TwiceAssembled(order, true, Dc, used), 0);
    ASSERT_EQ(TwiceAssembled(order, false, Dm, unused), 0);
    EXPECT_TRUE(used) << "P" << order << ": the second assembly did not take the direct path";
    EXPECT_FALSE(unused) << "P" << order << ": -assembly_cached_positions false still built positions";
    ASSERT_EQ(Dc.rows(), Dm.rows());
    std::printf("P%d: %d dofs, max |K_cached - K| = %g (|K| max %g)\n", order, (int)Dc.rows(),
                (Dc - Dm).cwiseAbs().maxCoeff(), Dm.cwiseAbs().maxCoeff());
    // The same additions in the same order: equal to the last bit, not within a tolerance.
    EXPECT_TRUE(Dc == Dm) << "P" << order;
  }
}
