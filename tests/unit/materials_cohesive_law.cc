// Unit tests of the cohesive traction–separation law (materials/CohesiveLaw.hh): the energy it
// dissipates, its unloading, its compression and shear branches, and the derivatives that the
// tangent of the links is built from.
#include <gtest/gtest.h>

#include <cmath>

#include "materials/CohesiveLaw.hh"

namespace {

using compax::CohesiveLaw;

// Table 1's brittle strength and fracture energy, K0 = 50 E/h with E = 5e5 MPa, h = 0.01 mm.
CohesiveLaw Law()
{
  CohesiveLaw law;
  law.K0 = 50 * 5e5 / 0.01;
  law.ft = 0.2;
  law.Gf = 0.002;
  return law;
}

// Normal traction at opening dn from committed history k.
double Traction(const CohesiveLaw &law, double dn, double k, double &kNew)
{
  const CohesiveLaw::Normal r = law.normal(dn, k);
  kNew = r.kNew;
  return r.t;
}

TEST(CohesiveLaw, SeparationDissipatesTheFractureEnergy)
{
  // Requirement: opening a link until it fails takes exactly G_f per unit area (the area under the
  // law), and the history then reports G_f dissipated. The work is integrated by the trapezoidal
  // rule over 20000 increments of a piecewise linear law: exact except in the two increments that
  // contain a kink, each off by less than f_t·Δ/2 — a relative 2e-4 here.
  const CohesiveLaw law = Law();
  const double dEnd = 1.2 * law.deltaC();
  const int n = 20000;
  double k = 0.0, W = 0.0, tPrev = 0.0;
  for (int i = 1; i <= n; ++i) {
    double kNew;
    const double t = Traction(law, dEnd * i / n, k, kNew);
    W += 0.5 * (t + tPrev) * dEnd / n;
    tPrev = t;
    k = kNew;
  }
  EXPECT_NEAR(W, law.Gf, 2e-4 * law.Gf);
  EXPECT_TRUE(law.failed(k));
  EXPECT_DOUBLE_EQ(law.dissipation(k), law.Gf);
  EXPECT_DOUBLE_EQ(law.damage(k), 1.0);
  EXPECT_EQ(tPrev, 0.0);
}

TEST(CohesiveLaw, PeakTractionIsTheTensileStrength)
{
  // Requirement: the normal traction reaches f_t at δ0 = f_t/K0 and never exceeds it (Rankine on
  // the facet). Exact arithmetic up to round-off.
  const CohesiveLaw law = Law();
  double kNew, peak = 0.0;
  for (int i = 0; i <= 1000; ++i) peak = std::max(peak, Traction(law, 2.0 * law.delta0() * i / 1000, 0.0, kNew));
  EXPECT_NEAR(peak, law.ft, 1e-12 * law.ft);
}

TEST(CohesiveLaw, UnloadsAlongTheSecantWithoutDissipating)
{
  // Requirement: after softening to κ, closing follows t = S(κ) δ back to the origin, the history
  // does not change and nothing more is dissipated; reloading retraces the secant up to κ.
  const CohesiveLaw law = Law();
  const double kappa = 0.5 * (law.delta0() + law.deltaC());
  double k;
  const double tk = Traction(law, kappa, 0.0, k);
  ASSERT_DOUBLE_EQ(k, kappa);
  EXPECT_NEAR(tk, 0.5 * law.ft, 1e-9 * law.ft);
  for (double f : {0.75, 0.5, 0.1}) {
    double kNew;
    EXPECT_NEAR(Traction(law, f * kappa, k, kNew), f * tk, 1e-12 * law.ft);
    EXPECT_EQ(kNew, kappa);
  }
  EXPECT_NEAR(law.dissipation(kappa), law.envelopeWork(kappa) - 0.5 * tk * kappa, 1e-15);
  EXPECT_LT(law.dissipation(kappa), law.Gf);
}

TEST(CohesiveLaw, CompressionIsResistedAtAnyDamage)
{
  // Requirement: a closing link (δn < 0) pushes back with K0 whatever its damage, so crack faces
  // held by the link cannot pass through each other, and closing does not damage it.
  const CohesiveLaw law = Law();
  for (double k : {0.0, 0.5 * law.deltaC(), 2.0 * law.deltaC()}) {
    double kNew;
    EXPECT_DOUBLE_EQ(Traction(law, -1e-6, k, kNew), -law.K0 * 1e-6);
    EXPECT_EQ(kNew, k);
  }
}

TEST(CohesiveLaw, ShearDegradesWithDamageButDoesNotCauseIt)
{
  // Requirement (the stated mixed-mode treatment): the history follows the normal opening only, so
  // slip alone never damages a link (Rankine), and the slip's stiffness is the committed secant of
  // the normal opening's damage, its energy ½ S δs².
  const CohesiveLaw law = Law();
  EXPECT_EQ(law.normal(0.0, 0.0).kNew, 0.0);
  const double kappa = 0.25 * (law.delta0() + 3 * law.deltaC());
  EXPECT_LT(law.secant(kappa), 0.3 * law.secant(0.0));
  EXPECT_DOUBLE_EQ(law.stored(0.0, 1e-4, kappa, kappa), 0.5 * law.secant(kappa) * 1e-8);
  EXPECT_DOUBLE_EQ(law.secant(2 * law.deltaC()), 0.0);
}

TEST(CohesiveLaw, PotentialSlopeAndCurvatureMatchFiniteDifferences)
{
  // Requirement: the links' forces and tangent are built from Φn, its slope and its curvature:
  // they must agree with central differences of Φn and of the slope, on the closure, elastic,
  // softening (loading) and secant (unloading) branches. Step 1e-6 of the opening: the branches
  // are polynomials of degree <= 2 in δn, so truncation is nil and round-off ~1e-16/1e-6 = 1e-10
  // relative; bound 1e-6.
  const CohesiveLaw law = Law();
  const double d0 = law.delta0(), dc = law.deltaC();
  struct Case {
    double dn, k;
  };
  for (const Case &c : {Case{-0.5 * d0, 0.0}, Case{0.5 * d0, 0.0}, Case{0.3 * dc, 0.2 * dc}, Case{0.2 * dc, 0.5 * dc}}) {
    const double step = 1e-6 * std::abs(c.dn);
    const CohesiveLaw::Normal r = law.normal(c.dn, c.k), p = law.normal(c.dn + step, c.k),
                              m = law.normal(c.dn - step, c.k);
    EXPECT_NEAR(r.t, (p.phi - m.phi) / (2 * step), 1e-6 * std::abs(r.t)) << "dn " << c.dn;
    EXPECT_NEAR(r.k, (p.t - m.t) / (2 * step), 1e-6 * std::abs(r.k)) << "dn " << c.dn;
  }
}

}  // namespace

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
