// Point history of plastic particles (issue "Ductile particles", item 3): history lives per
// quadrature point, is committed only when a load step is accepted (Model::commit), and a step that
// is cut back leaves no trace.
//
// Set-up: the thick cylinder of solver_thick_cylinder.cc (quarter annulus a = 0.5, b = 1, plane
// strain, small strain, von Mises E 2e5, ν 0.3, σy 250, H 0; no contact), coarser: P2, uniform
// h = (b − a)/8, driven by the inner-boundary displacement δ in increments of 5e-4 (the elastic
// limit is δ_e = 5.2e-4, full plasticization δ ≈ 1.9e-3) with the Newton loop of
// solver_cylinder_support.hh.
#include "PetscTestMain.hh"
#include "materials/VonMises.hh"
#include "solver_cylinder_support.hh"

#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kStep = 5e-4;

CylinderSetup Coarse()
{
  CylinderSetup s;
  s.h = 1.0 / 16;
  return s;
}

PetscErrorCode Copy(Vec v, std::vector<double> &out)
{
  const PetscScalar *a;
  PetscInt n;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(v, &n));
  PetscCall(VecGetArrayRead(v, &a));
  out.assign(a, a + n);
  PetscCall(VecRestoreArrayRead(v, &a));
  PetscFunctionReturn(0);
}

// Residual at U as a std::vector (the model's last-evaluation state is left at U).
std::vector<double> ResidualAt(ThickCylinder &cyl, Vec U)
{
  std::vector<double> r;
  EXPECT_EQ(cyl.model.residual(U, cyl.R), 0);
  EXPECT_EQ(Copy(cyl.R, r), 0);
  return r;
}

// Takes n converged increments of kStep; every one must converge.
void Load(ThickCylinder &cyl, int n)
{
  for (int k = 0; k < n; ++k) {
    IncrementStats st;
    ASSERT_EQ(cyl.increment(kStep, st), 0);
    ASSERT_TRUE(st.converged) << "increment at δ = " << cyl.delta + kStep;
  }
}

double MaxEquivalentPlasticStrain(const Model<2> &model, const std::vector<double> &hist)
{
  const PointStorage &ps = model.cells().points();
  const int nqp = model.disc().quadraturePoints();
  double m = 0.0;
  for (int c = 0; c < model.disc().numCells(); ++c)
    for (int q = 0; q < nqp; ++q)
      m = std::max(m, model.cells().material(c).equivalentPlasticStrain(&hist[ps.histOffset[c] + (size_t)q * ps.histSize[c]]));
  return m;
}

}  // namespace

// Requirement (a): evaluating the residual and tangent at a plastic trial state leaves the
// committed history untouched, so the residual at the committed state and at a cut-back state is
// bitwise what it was before the trial.
TEST(History, PlasticTrialDoesNotLeakIntoCommittedState)
{
  ThickCylinder cyl(Coarse());
  ASSERT_EQ(cyl.ierr, 0);
  ASSERT_NO_FATAL_FAILURE(Load(cyl, 1));
  Vec Uprev, Utrial, Uhalf;
  ASSERT_EQ(cyl.model.createVector(&Uprev), 0);
  ASSERT_EQ(cyl.model.createVector(&Utrial), 0);
  ASSERT_EQ(cyl.model.createVector(&Uhalf), 0);
  VecCopy(cyl.U, Uprev);
  ASSERT_NO_FATAL_FAILURE(Load(cyl, 1));  // δ = 1e-3: committed state already plastic
  Model<2> &model = cyl.model;
  ASSERT_GT(MaxEquivalentPlasticStrain(model, model.cells().points().histOld), 0.0);
  // Trial: two more increments extrapolated at once; cut back: half an increment.
  VecWAXPY(Utrial, -1.0, Uprev, cyl.U);  // ΔU of the last increment
  VecWAXPY(Uhalf, 0.5, Utrial, cyl.U);
  VecAYPX(Utrial, 2.0, cyl.U);
  const std::vector<double> hist0 = model.cells().points().histOld;
  const double D0 = model.plasticDissipation();
  const std::vector<double> rCommitted = ResidualAt(cyl, cyl.U);
  const std::vector<double> rHalf = ResidualAt(cyl, Uhalf);

  ASSERT_EQ(model.jacobian(Utrial, cyl.K), 0);
  ASSERT_EQ(model.residual(Utrial, cyl.R), 0);
  int flowing = 0;
  for (unsigned char y : model.cells().points().yielded) flowing += y;
  EXPECT_GT(flowing, 0);
  EXPECT_NE(model.cells().points().histNew, hist0);  // the trial did flow ...
  EXPECT_EQ(model.cells().points().histOld, hist0);  // ... without touching the committed history
  EXPECT_EQ(model.plasticDissipation(), D0);

  EXPECT_EQ(ResidualAt(cyl, Uhalf), rHalf);
  EXPECT_EQ(ResidualAt(cyl, cyl.U), rCommitted);
  std::printf("trial state: %d of %zu points flowing; committed history and residuals unchanged\n",
              flowing, model.cells().points().yielded.size());
  VecDestroy(&Uprev);
  VecDestroy(&Utrial);
  VecDestroy(&Uhalf);
}

// Requirement (a'): a load step abandoned after a failed Newton attempt (here stopped after one
// iteration) and retried with half the increment ends bitwise in the same state, history and
// dissipation as taking the half increment directly: rolling back is exact.
TEST(History, CutBackStepLeavesNoTrace)
{
  ThickCylinder direct(Coarse()), cut(Coarse());
  ASSERT_EQ(direct.ierr, 0);
  ASSERT_EQ(cut.ierr, 0);
  ASSERT_NO_FATAL_FAILURE(Load(direct, 2));
  ASSERT_NO_FATAL_FAILURE(Load(cut, 2));
  IncrementStats st;
  cut.setup.maxIterations = 1;
  ASSERT_EQ(cut.increment(4 * kStep, st), 0);  // a large, failed attempt
  ASSERT_FALSE(st.converged);
  ASSERT_GT(st.yielded[0], 0);
  cut.setup.maxIterations = direct.setup.maxIterations;
  ASSERT_EQ(VecCopy(cut.model.committed(), cut.U), 0);  // roll back the iterate
  ASSERT_EQ(cut.increment(0.5 * kStep, st), 0);
  ASSERT_TRUE(st.converged);
  ASSERT_EQ(direct.increment(0.5 * kStep, st), 0);
  ASSERT_TRUE(st.converged);
  std::vector<double> ud, uc;
  ASSERT_EQ(Copy(direct.U, ud), 0);
  ASSERT_EQ(Copy(cut.U, uc), 0);
  EXPECT_EQ(uc, ud);
  EXPECT_EQ(cut.model.cells().points().histOld, direct.model.cells().points().histOld);
  EXPECT_EQ(cut.model.plasticDissipation(), direct.model.plasticDissipation());
  EXPECT_EQ(cut.model.energy().strainEnergy(), direct.model.energy().strainEnergy());
}

// Requirement (b): committing a plastic step changes the committed history (equivalent plastic
// strain > 0 somewhere), and re-evaluating (or re-committing) that converged state flows no
// further: the trial history equals the committed one bitwise and no point yields.
TEST(History, CommitUpdatesHistoryAndConvergedStateDoesNotFlow)
{
  ThickCylinder cyl(Coarse());
  ASSERT_EQ(cyl.ierr, 0);
  Model<2> &model = cyl.model;
  ASSERT_NO_FATAL_FAILURE(Load(cyl, 1));  // elastic
  EXPECT_EQ(MaxEquivalentPlasticStrain(model, model.cells().points().histOld), 0.0);
  for (int k = 0; k < 3; ++k) {  // δ = 1e-3 ... 2e-3, the plastic zone spreading
    const std::vector<double> before = model.cells().points().histOld;
    const double ebarBefore = MaxEquivalentPlasticStrain(model, before);
    ASSERT_NO_FATAL_FAILURE(Load(cyl, 1));
    const std::vector<double> after = model.cells().points().histOld;
    const double ebar = MaxEquivalentPlasticStrain(model, after);
    EXPECT_NE(after, before);
    EXPECT_GT(ebar, ebarBefore);
    const double D = model.plasticDissipation(), psi = model.energy().strainEnergy();

    ASSERT_EQ(model.residual(cyl.U, cyl.R), 0);
    ASSERT_EQ(model.jacobian(cyl.U, cyl.K), 0);
    int flowing = 0;
    for (unsigned char y : model.cells().points().yielded) flowing += y;
    EXPECT_EQ(flowing, 0);
    EXPECT_EQ(model.cells().points().histNew, after);
    ASSERT_EQ(model.commit(cyl.U), 0);
    EXPECT_EQ(model.cells().points().histOld, after);
    EXPECT_EQ(model.plasticDissipation(), D);
    // ψ is recomputed from ε − εp_{n+1} instead of the return's εe: equal to round-off only.
    EXPECT_NEAR(model.energy().strainEnergy(), psi, 1e-13 * psi);
    std::printf("δ = %.1e: max ε̄p %.4e, D_plastic %.6e; re-evaluated: %d points flowing\n", cyl.delta,
                ebar, D, flowing);
  }
}

// Requirement (c): D_plastic from Model::plasticDissipation() equals the incremental plastic work
// Σ_steps ∫ σ_{n+1}:Δε^p dV computed from the committed stresses and plastic strains (round-off),
// and closes the energy balance of the reactions: W_ext = ψ + D_plastic + Σ_steps ½∫Δσ:C⁻¹:Δσ dV,
// with W_ext = Σ_steps f_{n+1}·Δu over the prescribed dofs and the last term the algorithmic
// dissipation of the backward-Euler update (also to round-off, up to the Newton tolerance).
TEST(History, PlasticDissipationEqualsIncrementalPlasticWork)
{
  const CylinderSetup s = Coarse();
  ThickCylinder cyl(s);
  ASSERT_EQ(cyl.ierr, 0);
  Model<2> &model = cyl.model;
  const Discretization<2> &disc = model.disc();
  const PointStorage &ps = model.cells().points();
  const int nc = disc.numCells(), nqp = disc.quadraturePoints();
  const double *W = disc.wdetJ().data();
  constexpr int kEp = VonMises<2>::kPlasticTensor;
  std::vector<double> hOld = ps.histOld, sOld(ps.stress.size(), 0.0), uOld, rOld, u, r;
  ASSERT_EQ(Copy(cyl.U, uOld), 0);
  ASSERT_EQ(Copy(cyl.R, rOld), 0);
  double Wp = 0.0, Wext = 0.0, Wtrap = 0.0, Dalg = 0.0;
  std::printf("  %9s %12s %12s %12s %12s %12s\n", "δ", "W_ext", "ψ", "D_plastic", "Σ∫σ:Δεp",
              "(W_trap-ψ)/D-1");
  for (int k = 0; k < 8; ++k) {  // to δ = 4e-3, twice the displacement at full plasticization
    ASSERT_NO_FATAL_FAILURE(Load(cyl, 1));
    // After commit the point stresses are σ_{n+1} (commit re-evaluates the converged state).
    for (int c = 0; c < nc; ++c)
      for (int q = 0; q < nqp; ++q) {
        const size_t cq = (size_t)c * nqp + q;
        const size_t h = ps.histOffset[c] + (size_t)q * ps.histSize[c];
        const double *sn = &ps.stress[cq * 6], *so = &sOld[cq * 6];
        const double *en = &ps.histOld[h + kEp], *eo = &hOld[h + kEp];
        double work = 0.0, dss = 0.0;
        for (int i = 0; i < 6; ++i) {
          const double m = i < 3 ? 1.0 : 2.0;  // off-diagonal pairs of symmetric tensors
          work += m * sn[i] * (en[i] - eo[i]);
          dss += m * (sn[i] - so[i]) * (sn[i] - so[i]);
        }
        const double dtr = (sn[0] - so[0]) + (sn[1] - so[1]) + (sn[2] - so[2]);
        Wp += work * W[cq];
        Dalg += 0.5 * ((1 + s.nu) / s.E * dss - s.nu / s.E * dtr * dtr) * W[cq];
      }
    ASSERT_EQ(Copy(cyl.U, u), 0);
    ASSERT_EQ(Copy(cyl.R, r), 0);  // the residual at the converged state
    for (PetscInt row : cyl.rows) {
      Wext += r[row] * (u[row] - uOld[row]);
      Wtrap += 0.5 * (r[row] + rOld[row]) * (u[row] - uOld[row]);
    }
    hOld = ps.histOld;
    sOld = ps.stress;
    uOld = u;
    rOld = r;
    const double D = model.plasticDissipation(), psi = model.energy().strainEnergy();
    std::printf("  %9.2e %12.6e %12.6e %12.6e %12.6e %+12.3e\n", cyl.delta, Wext, psi, D, Wp,
                D > 0 ? (Wtrap - psi) / D - 1 : 0.0);
  }
  const double D = model.plasticDissipation(), psi = model.energy().strainEnergy();
  ASSERT_GT(D, 0.0);
  const double balance = (Wext - psi - Dalg - D) / Wext;
  std::printf("D_plastic %.12e, Σ∫σ:Δεp %.12e (rel. diff %.1e); W_ext %.6e = ψ %.6e + D %.6e + "
              "backward-Euler term %.6e, balance error %.1e\n",
              D, Wp, (Wp - D) / D, Wext, psi, D, Dalg, balance);
  EXPECT_NEAR(Wp / D, 1.0, 1e-12);
  EXPECT_LT(std::abs(balance), 1e-10);
}
