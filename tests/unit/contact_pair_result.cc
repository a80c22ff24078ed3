// One pair evaluation (contact/ContactPair.hh, EvaluatePair) must not inherit anything from the
// previous one: the contact loops reuse a single result for every pair of a pass.
//
// Set-up: a flat master face from (1, 0) to (-1, 0) (its body below y = 0), a flat slave face
// at y = -pen above it (body above), the slave point at its middle; halo law k = 1, t = 0.1;
// Coulomb friction mu = 0.3 with penalty 100. A slip of 0.1 of the step against p ~ 0.1 gives a
// trial traction 10 far beyond mu p (slipping); a slip of 1e-6 gives 1e-4, below mu p (sticking).
#include <gtest/gtest.h>

#include "contact/ContactPair.hh"

using namespace compax;

namespace {

struct Pair {
  double xm[2][2] = {{1.0, 0.0}, {-1.0, 0.0}};
  double xs[2][2], xsn[2][2];
  const double *ps[2], *pm[2], *psn[2], *pe[2] = {nullptr, nullptr};
  const double Ns[2] = {0.5, 0.5};
  Projection pr;
  Pair(double pen, double slip)
  {
    for (int a = 0; a < 2; ++a) {
      xs[a][0] = a == 0 ? -0.5 : 0.5, xs[a][1] = -pen;
      xsn[a][0] = xs[a][0] - slip, xsn[a][1] = xs[a][1];
      ps[a] = xs[a], pm[a] = xm[a], psn[a] = xsn[a];
    }
    MasterFace<double, 2> mf;
    BuildMasterFace<double, 2>(xm, nullptr, nullptr, mf);
    const double x[2] = {0.0, -pen};
    pr = ProjectOnFace<2>(x, mf);
  }
  void evaluate(const PairParams &prm, PairResult<2> &out) const
  {
    EvaluatePair<2>(ps, pm, pe, psn, pm, Ns, pr, prm, false, out);
  }
};

PairParams Params(const ContactLaw &law)
{
  PairParams prm;
  prm.law = &law;
  prm.w = 1.0;
  prm.mu = 0.3;
  prm.epsT = 100.0;
  return prm;
}

ContactLaw Halo()
{
  ContactLaw law;
  law.k = 1.0;
  law.t = 0.1;
  return law;
}

}  // namespace

// Requirement: after a slipping pair, a sticking pair reports no slip and no friction
// dissipation, and the same forces as when evaluated on its own.
TEST(PairResult, SlipDoesNotCarryOver)
{
  const ContactLaw law = Halo();
  const PairParams prm = Params(law);
  const Pair slipping(0.05, 0.1), sticking(0.05, 1e-6);
  ASSERT_TRUE(slipping.pr.valid && sticking.pr.valid);
  PairResult<2> reused, fresh;
  slipping.evaluate(prm, reused);
  ASSERT_TRUE(reused.slipping);
  ASSERT_GT(reused.dissipation, 0.0);
  sticking.evaluate(prm, reused);
  sticking.evaluate(prm, fresh);
  EXPECT_FALSE(reused.slipping);
  EXPECT_EQ(reused.dissipation, 0.0);
  EXPECT_EQ(reused.f, fresh.f);
  EXPECT_EQ(reused.tT, fresh.tT);
}

// Requirement: after a pair past the halo barrier (inadmissible), an admissible pair is reported
// admissible.
TEST(PairResult, InadmissibleDoesNotCarryOver)
{
  const ContactLaw law = Halo();
  const PairParams prm = Params(law);
  const Pair past(0.15, 0.0), inside(0.05, 0.0);
  ASSERT_TRUE(past.pr.valid && inside.pr.valid);
  PairResult<2> reused;
  past.evaluate(prm, reused);
  ASSERT_FALSE(reused.admissible);
  inside.evaluate(prm, reused);
  EXPECT_TRUE(reused.admissible);
  EXPECT_GT(reused.p, 0.0);
}

int main(int argc, char **argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
