// Unit tests of FieldFrames: the default field output is bounded by the load time, not the step
// count, and a row cadence overrides it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/output/FieldFrames.hh"

namespace compax {

// Requirement: with N intervals, 10000 adaptive steps of random length over the load write N frames,
// one as each interval's end k t_end / N (k = 1..N) is passed (the last state is the N-th).
TEST(FieldFrames, BoundedByIntervalsWhateverTheStepCount)
{
  FieldFrames f(0, 100, 2.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 1.9);
  std::vector<double> dt(10000);
  double sum = 0.0;
  for (double &d : dt) sum += (d = u(rng));
  int frames = 0, k = 0;
  std::vector<int> perBoundary(101, 0);
  double t = 0.0;
  for (double d : dt) {
    t += d * 2.0 / sum;
    const bool last = ++k == (int)dt.size();
    if (f.due(t, last)) {
      ++frames;
      perBoundary[std::min(100, (int)std::floor(t / 2.0 * 100 * (1 + 1e-12)))]++;
    }
  }
  EXPECT_EQ(frames, 100);  // the last state falls at t_end, the 100th interval's end: one frame
  EXPECT_EQ(perBoundary[0], 0);
  for (int k = 1; k <= 100; ++k) EXPECT_EQ(perBoundary[k], 1) << "boundary " << k;
}

// Requirement: states at a held load (explicit settling) write no frame, and a state exactly at an
// interval's end (in round-off) has its frame.
TEST(FieldFrames, HeldLoadWritesNoneAndIntervalEndsCount)
{
  FieldFrames f(0, 10, 1.0);
  EXPECT_FALSE(f.due(0.05, false));
  EXPECT_TRUE(f.due(0.1 * (1 - 1e-15), false));
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(f.due(0.15, false));
  EXPECT_TRUE(f.due(0.35, false));  // two intervals passed at once: one frame
  EXPECT_FALSE(f.due(0.38, false));
  EXPECT_TRUE(f.due(0.38, true));   // the last state always
}

// Requirement: a row cadence M writes every M-th state and the last, whatever the load time.
TEST(FieldFrames, RowCadenceOverrides)
{
  FieldFrames f(3, 100, 1.0);
  std::vector<bool> got;
  for (int i = 1; i <= 7; ++i) got.push_back(f.due(0.0, i == 7));
  EXPECT_EQ(got, (std::vector<bool>{false, false, true, false, false, true, true}));
}

}  // namespace compax

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
