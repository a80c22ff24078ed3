// The hybrid controller's hook for energy-releasing events (solver/stages/StageController.hh
// requestExplicitStage, used by fracture): a requested switch runs one explicit stage after the
// current implicit step and hands back to Newton, and the run still ends in the static solution.
// In implicit mode a request is ignored. A stage entered again within -hybrid_recurrence_steps
// implicit steps of a hand-back carries the load -hybrid_span_growth times as far as the last.
#include <algorithm>
#include <functional>
#include <vector>

#include "PetscTestMain.hh"
#include "solver/stages/StageController.hh"
#include "solver_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

struct HookRun {
  int switches = 0, explicitSteps = 0, explicitRows = 0, rows = 0;
  std::vector<double> spans, dts;  // per explicit stage: load span carried; the step before it
  double finalTime = 0.0;
  Eigen::Vector2d topForce = Eigen::Vector2d::Zero();
  PetscErrorCode ierr = 0;
};

// An elastic disc squeezed by 1% between platens; `request` asks for a switch after step 3, and
// again after each implicit step listed in `again`.
HookRun RunDisc(const char *mode, bool request, const std::vector<int> &again = {}, const char *extra = "")
{
  DiscSetup s;
  s.h = 0.1, s.order = 2, s.kinematics = "finite", s.regularization = 1e-8;
  s.platens = true, s.squeeze = 0.01, s.tEnd = 1.0;
  s.extra = std::string("-solver_mode ") + mode + " " + extra;
  DiscModel dm(s);
  HookRun r;
  if ((r.ierr = dm.ierr)) return r;
  // The controller in the given mode; `request` events come from the test, as fracture's would.
  struct Observer : StepObserver<2> {
    std::function<PetscErrorCode(const SolverStats &)> fn;
    PetscErrorCode record(const SolverStats &st, const StateMeasures<2>::Values &, bool) override { return fn(st); }
  } observer;
  StageController<2> sc;
  LoadSettings ld = dm.settings.load;
  ld.t_end = 1.0, ld.dt = 0.01, ld.dt_min = 1e-6, ld.dt_max = 0.05;
  if ((r.ierr = sc.setFromOptions(PETSC_COMM_SELF))) return r;
  if ((r.ierr = sc.setup(&dm.model, ld, StopSettings(), kE * 2 * s.radius, nullptr))) return r;
  int implicitRows = 0;
  double lastImplicit = 0.0, lastImplicitDt = 0.0;
  bool inStage = false;
  observer.fn = [&](const SolverStats &st) -> PetscErrorCode {
    PetscFunctionBeginUser;
    r.rows++;
    r.explicitRows += st.stage == Stage::Explicit;
    if (st.stage == Stage::Explicit) {
      if (!inStage) r.spans.push_back(0.0), r.dts.push_back(lastImplicitDt);
      r.spans.back() = dm.model.committedTime() - lastImplicit;
      inStage = true;
      PetscFunctionReturn(0);
    }
    inStage = false;
    lastImplicit = dm.model.committedTime(), lastImplicitDt = st.lastDt;
    ++implicitRows;
    if (request && (implicitRows == 3 || std::find(again.begin(), again.end(), implicitRows) != again.end()))
      sc.requestExplicitStage("test event");
    PetscFunctionReturn(0);
  };
  r.ierr = sc.run(observer);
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

// Requirement: a stage entered again within -hybrid_recurrence_steps implicit steps of the last
// hand-back carries -hybrid_span_growth times the last stage's span (a mechanism still not passed
// must be carried further, not re-entered one small step at a time); a later one carries only the
// step Newton was at.
TEST(StageController, RecurringStageCarriesTheLoadFurther)
{
  // Requests after implicit rows 3, 5 (two rows after the first hand-back: recurring) and 14 (far
  // beyond -hybrid_recurrence_steps 5 of the second hand-back).
  const HookRun g = RunDisc("hybrid", true, {5, 14}, "-hybrid_span_growth 4");
  ASSERT_EQ(g.ierr, 0);
  ASSERT_EQ(g.spans.size(), 3u);
  // First stage: the step after row 3 (the stage's own span; the end time of the explicit steps
  // matches it to round-off of the time sum).
  EXPECT_NEAR(g.spans[1] / g.spans[0], 4.0, 1e-6);
  // Third: not recurring, the implicit step size at that point.
  EXPECT_NEAR(g.spans[2] / g.dts[2], 1.0, 1e-6);
  // Growth 1: the recurring stage carries what the last one did, at least (the step there has
  // grown by at most 1.5^2 since; it is the larger of the two).
  const HookRun n = RunDisc("hybrid", true, {5}, "-hybrid_span_growth 1");
  ASSERT_EQ(n.ierr, 0);
  ASSERT_EQ(n.spans.size(), 2u);
  EXPECT_NEAR(n.spans[1] / std::max(n.spans[0], n.dts[1]), 1.0, 1e-6);
}
