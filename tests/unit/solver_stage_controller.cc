// The hybrid controller's hook for energy-releasing events (solver/StageController.hh
// requestExplicitStage, used by fracture): a requested switch runs one explicit stage after the
// current implicit step and hands back to Newton, and the run still ends in the static solution.
// In implicit mode a request is ignored.
#include "PetscTestMain.hh"
#include "solver/StageController.hh"
#include "solver_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

struct HookRun {
  int switches = 0, explicitSteps = 0, explicitRows = 0, rows = 0;
  double finalTime = 0.0;
  Eigen::Vector2d topForce = Eigen::Vector2d::Zero();
  PetscErrorCode ierr = 0;
};

// An elastic disc squeezed by 1% between platens; `request` asks for a switch after step 3.
HookRun RunDisc(const char *mode, bool request)
{
  DiscSetup s;
  s.h = 0.1, s.order = 2, s.kinematics = "finite", s.regularization = 1e-8;
  s.platens = true, s.squeeze = 0.01, s.tEnd = 1.0;
  s.extra = std::string("-solver_mode ") + mode;
  DiscModel dm(s);
  HookRun r;
  if ((r.ierr = dm.ierr)) return r;
  StageController<2> sc;
  LoadSettings ld = dm.scene.load;
  ld.t_end = 1.0, ld.dt = 0.01, ld.dt_min = 1e-6, ld.dt_max = 0.05;
  if ((r.ierr = sc.setFromOptions(PETSC_COMM_SELF))) return r;
  if ((r.ierr = sc.setup(&dm.model, ld, kE * 2 * s.radius, nullptr))) return r;
  r.ierr = sc.run([&](const SolverStats &st, std::string &) -> PetscErrorCode {
    PetscFunctionBeginUser;
    r.rows++;
    r.explicitRows += st.stage == "explicit";
    if (request && st.steps == 3) sc.requestExplicitStage("test event");
    PetscFunctionReturn(0);
  });
  r.switches = sc.stats().stageSwitches;
  r.explicitSteps = sc.stats().explicitSteps;
  r.finalTime = dm.model.committedTime();
  r.topForce = dm.model.bodyForce()[0];
  return r;
}

}  // namespace

TEST(StageController, RequestedSwitchRunsOneExplicitStageAndEndsInTheStaticSolution)
{
  const HookRun ref = RunDisc("implicit", false);
  const HookRun hy = RunDisc("hybrid", true);
  ASSERT_EQ(ref.ierr, 0);
  ASSERT_EQ(hy.ierr, 0);
  EXPECT_EQ(ref.switches, 0);
  EXPECT_EQ(ref.explicitSteps, 0);
  EXPECT_EQ(hy.switches, 1);
  EXPECT_GT(hy.explicitSteps, 0);
  EXPECT_GT(hy.explicitRows, 0);  // the stage was recorded
  EXPECT_DOUBLE_EQ(hy.finalTime, 1.0);
  // Elastic: the static state at t_end does not depend on the path. What separates the two runs is
  // Newton's tolerance (1e-11 E L ~ 4e-6 N/mm against ~1e2 N/mm) and the regularising springs
  // (relative 1e-8 of a step's motion): 1e-6 of the force is far above both.
  EXPECT_NEAR((hy.topForce - ref.topForce).norm() / ref.topForce.norm(), 0.0, 1e-6);
}

TEST(StageController, ImplicitModeIgnoresARequest)
{
  const HookRun r = RunDisc("implicit", true);
  ASSERT_EQ(r.ierr, 0);
  EXPECT_EQ(r.switches, 0);
  EXPECT_EQ(r.explicitSteps, 0);
  EXPECT_EQ(r.explicitRows, 0);
}
