// Unit tests of EstimateEta: the progress line's time left is the first stop rule met, each
// extrapolated linearly from the run so far.
#include <gtest/gtest.h>

#include "solver/output/ProgressEta.hh"

namespace compax {

// Requirement: without stop rules the estimate is the time to the end of the load, elapsed
// (1 − f)/f: 30 s for 10 s at a quarter of the load.
TEST(ProgressEta, LoadEndWithoutRules)
{
  const Eta e = EstimateEta(ProgressState{10.0, 12.0, 0.25, 0.6, 0.7, 40}, ProgressLimits{});
  EXPECT_DOUBLE_EQ(e.seconds, 30.0);
  EXPECT_EQ(e.rule, "load end");
}

// Requirement: a density target ends the run when the density, rising from 0.6 to 0.7 in 10 s,
// reaches 0.8: 10 s more, before the load's end (30 s).
TEST(ProgressEta, DensityTargetComesFirst)
{
  const Eta e = EstimateEta(ProgressState{10.0, 12.0, 0.25, 0.6, 0.7, 40}, ProgressLimits{0.8, 0, 0.0});
  EXPECT_NEAR(e.seconds, 10.0, 1e-12);
  EXPECT_EQ(e.rule, "density 0.8");
}

// Requirement: the step limit (40 of 50 implicit steps in 10 s: 2.5 s more) and the wall-time
// limit (12 of 20 s since start-up: 8 s more) are extrapolated too, and the earliest wins.
TEST(ProgressEta, LimitsComeFirst)
{
  Eta e = EstimateEta(ProgressState{10.0, 12.0, 0.25, 0.6, 0.7, 40}, ProgressLimits{0.8, 50, 20.0});
  EXPECT_DOUBLE_EQ(e.seconds, 2.5);
  EXPECT_EQ(e.rule, "step limit");
  e = EstimateEta(ProgressState{10.0, 12.0, 0.25, 0.6, 0.7, 40}, ProgressLimits{0.8, 1000, 20.0});
  EXPECT_DOUBLE_EQ(e.seconds, 8.0);
  EXPECT_EQ(e.rule, "wall-time limit");
}

// Requirement: a density that has not risen yet (first rows of a die run) does not give an estimate.
TEST(ProgressEta, NoDensityRateYet)
{
  const Eta e = EstimateEta(ProgressState{1.0, 2.0, 0.1, 0.6, 0.6, 3}, ProgressLimits{0.8, 0, 0.0});
  EXPECT_DOUBLE_EQ(e.seconds, 9.0);
  EXPECT_EQ(e.rule, "load end");
}

}  // namespace compax

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
