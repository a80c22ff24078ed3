// Newton's round-off floor (solver/stages/QuasiStaticSolver.cc roundOffFloor): a load step whose
// residual cannot fall below the absolute tolerance in floating point is converged at the floor
// ε·√n·k_max·L times -solver_roundoff_floor, not cut back until the path counts as lost.
#include "PetscTestMain.hh"
#include "solver_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

struct FloorRun {
  PetscErrorCode ierr = 0;
  int steps = 0, cutbacks = 0;
  double topForce = 0.0;
  std::string error;
};

// An elastic P2 disc squeezed by 1% between platens, at the given Newton tolerances.
FloorRun Squeeze(const std::string &extra)
{
  DiscSetup s;
  s.h = 0.1, s.order = 2, s.kinematics = "finite", s.regularization = 1e-8;
  s.platens = true, s.squeeze = 0.01, s.tEnd = 1.0;
  s.extra = extra;
  DiscModel dm(s);
  FloorRun r;
  if ((r.ierr = dm.ierr)) return r;
  ImplicitRun<2> run;
  LoadSettings ld = dm.settings.load;
  ld.t_end = 1.0, ld.dt = 0.05, ld.dt_min = 1e-6, ld.dt_max = 0.1;
  if ((r.ierr = run.setup(&dm.model, ld, kE * 2 * s.radius))) return r;
  PetscErrorCapture capture;
  r.ierr = run.run();
  r.error = capture.message();
  r.steps = run.stats().steps, r.cutbacks = run.stats().cutbacks;
  r.topForce = dm.model.bodyForce()[0](1);
  return r;
}

}  // namespace

// Requirement: with an absolute tolerance below what floating point can reach (1e-30 N/mm) and no
// relative one, every step converges at the round-off floor without a cut-back, to the force of a
// run at the default tolerances.
TEST(RoundOffFloor, StepsBelowTheReachableToleranceConvergeWithoutCutbacks)
{
  const FloorRun ref = Squeeze("");
  const FloorRun tight = Squeeze("-snes_atol 1e-30 -snes_rtol 1e-300");
  ASSERT_EQ(ref.ierr, 0) << ref.error;
  ASSERT_EQ(tight.ierr, 0) << tight.error;
  EXPECT_EQ(tight.cutbacks, 0);
  // Both states are balanced far beyond this: the default tolerance 1e-11·E·L is ~4e-6 N/mm
  // against a force of ~1e2 N/mm, so 1e-7 of the force separates a converged step from one left
  // iterations short.
  EXPECT_NEAR(tight.topForce / ref.topForce, 1.0, 1e-7);
}

// Requirement: without the floor (-solver_roundoff_floor 0) the same unreachable tolerance makes
// the steps fail, so the test above depends on the floor.
TEST(RoundOffFloor, WithoutTheFloorTheUnreachableToleranceFails)
{
  const FloorRun r = Squeeze("-snes_atol 1e-30 -snes_rtol 1e-300 -solver_roundoff_floor 0");
  EXPECT_NE(r.ierr, 0);
  EXPECT_GT(r.cutbacks, 0);
  EXPECT_NE(r.error.find("would fall below -load_dt_min"), std::string::npos) << r.error;
}
