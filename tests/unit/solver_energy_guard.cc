// Energy guard of explicit stages (solver/stages/EnergyGuard): a run whose energy_error passes
// -explicit_energy_tolerance in an explicit stage stops with a "failed: ..." diagnosis; the first
// rows of a run from rest (error 1 by definition) and implicit stages do not trigger it.
#include "PetscTestMain.hh"
#include "solver/stages/EnergyGuard.hh"

#include <string>

using namespace compax;
using namespace compax::test;

namespace {
PetscErrorCode Make(const char *tol, EnergyGuard &g)
{
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsClearValue(nullptr, "-explicit_energy_tolerance"));
  if (tol) PetscCall(PetscOptionsSetValue(nullptr, "-explicit_energy_tolerance", tol));
  PetscCall(g.setFromOptions(PETSC_COMM_SELF));
  PetscFunctionReturn(0);
}
}  // namespace

// Requirement: the default tolerance is 0.1, and rows before the balance first closes to half of
// it (a run from rest: error 1) never stop the run.
TEST(EnergyGuard, ArmsOnlyOnceTheBalanceHasClosed)
{
  EnergyGuard g;
  ASSERT_EQ(Make(nullptr, g), 0);
  EXPECT_DOUBLE_EQ(g.tolerance(), 0.1);
  StopReason stop;
  for (double e : {1.0, 0.7, 0.2, 0.051}) g.check(e, true, 0.0, stop);
  EXPECT_FALSE(stop.set());
  EXPECT_FALSE(g.armed());
  g.check(0.05, true, 0.0, stop);
  EXPECT_TRUE(g.armed());
  g.check(0.1, true, 0.1, stop);  // at the tolerance: still within it
  EXPECT_FALSE(stop.set());
}

// Requirement: once armed, an explicit row above the tolerance stops the run with the diagnosis;
// an implicit row above it does not.
TEST(EnergyGuard, StopsAnExplicitStageAboveTheTolerance)
{
  EnergyGuard g;
  ASSERT_EQ(Make("0.2", g), 0);
  StopReason stop;
  g.check(0.01, false, 0.0, stop);
  g.check(0.5, false, 0.3, stop);
  EXPECT_FALSE(stop.set());
  g.check(0.25, true, 0.55, stop);
  EXPECT_EQ(stop.kind, StopReason::Kind::Failed);
  EXPECT_EQ(stop.str(), "failed: energy balance lost at t = 0.55: energy_error 0.25 exceeds -explicit_energy_tolerance "
                  "0.2: work unaccounted for (the balance's terms are in history.csv)");
  // A stop already set (a density reached in the same row) is kept.
  StopReason other{StopReason::Kind::Completed, "relative density reached"};
  g.check(0.9, true, 0.6, other);
  EXPECT_EQ(other.str(), "completed: relative density reached");
}

// Requirement: -explicit_energy_tolerance 0 switches the check off.
TEST(EnergyGuard, ZeroIsOff)
{
  EnergyGuard g;
  ASSERT_EQ(Make("0", g), 0);
  StopReason stop;
  for (double e : {0.0, 0.9, 0.99}) g.check(e, true, 1.0, stop);
  EXPECT_FALSE(stop.set());
}

// Requirement: a tolerance outside [0, 1) is refused with the option named.
TEST(EnergyGuard, BadToleranceIsRefused)
{
  EnergyGuard g;
  PetscErrorCapture capture;
  EXPECT_NE(Make("1.5", g), 0);
  EXPECT_EQ(capture.message(), "-explicit_energy_tolerance = 1.5 must be in [0, 1) (0: no check)");
}
