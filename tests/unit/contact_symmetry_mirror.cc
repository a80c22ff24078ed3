// Particle contact at a symmetry plane (contact/LineFace.hh mirrorFace, foldMirrorColumns): a
// master face whose loop ends on the plane x = 0 takes its own mirror image as the neighbour there,
// so its smoothed normal is the full model's, and the image's columns of the tangent are folded
// onto the face's nodes by the chain rule.
//
// Set-up: a straight P2 master face sloping 10 degrees down from (0, 1) on the plane to x = 0.2,
// its body below (a roof whose mirror image completes it: the two faces meet at 20 degrees, within
// the smoothing angle); a flat slave face above, its middle node at x = 0.03 + shift, pen = 0.002
// below the roof, its body above; the halo law k = 1000, t = 0.01.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact/LineFace.hh"

using namespace compax;

namespace {

using Face = LineFace<3>;
constexpr double kPen = 0.002;

struct Scene {
  SurfaceMesh s;
  std::vector<double> x;
  ContactLaw law;
  PairParams prm;
  explicit Scene(bool mirror, double slaveShift = 0.0)
  {
    const double slope = std::tan(10.0 * M_PI / 180.0), xq = 0.03 + slaveShift, y = 1.0 - slope * xq - kPen;
    // Master nodes 0 (first), 1 (on the plane), 2 (P2 middle); slave nodes 3, 4, 5.
    x = {0.2, 1.0 - 0.2 * slope, 0.0, 1.0, 0.1, 1.0 - 0.1 * slope, xq + 0.1, y, xq - 0.1, y, xq, y};
    s.nfn = 3;
    s.faceNodes = {0, 1, 2, 3, 4, 5};
    s.faceParticle = {0, 1};
    s.facePrev = {-1, -1};
    s.faceNext = {-1, -1};
    if (mirror) s.mirrorEnd = {-1, 0, -1, -1};  // face 0 ends (node 1) on x = 0
    law.k = 1000.0, law.t = 0.01;
    prm.law = &law;
    prm.w = 1.0;
  }
  // The pair of the slave face's middle point (shape values N) against master face 0.
  bool evaluate(PairResult<3> &pr, Projection *out = nullptr) const
  {
    const double N[3] = {0.0, 0.0, 1.0};
    const int fs[3] = {3, 4, 5};
    const double *xs[3], *xm[3];
    for (int a = 0; a < 3; ++a) xs[a] = &x[2 * fs[a]], xm[a] = &x[2 * a];
    const double xq[2] = {x[10], x[11]};
    const Projection p = Face::project(s, 0, x.data(), xq);
    if (out) *out = p;
    if (!p.valid) return false;
    PetscInt idx[PairResult<3>::nodes];
    Face::stencil(s, fs, 0, idx);
    Face::evaluate(s, 0, x.data(), idx, xs, xm, xs, xm, N, p, prm, true, pr);
    return true;
  }
};

}  // namespace

// Requirement: at the plane the smoothed master normal is the plane's own direction (0, 1), as
// in the full model where the face meets its mirror image; an open end without the plane keeps
// the face's own normal, tilted by the 10-degree slope.
TEST(SymmetryMirror, NormalAtThePlaneIsTheFullModels)
{
  Projection mirrored, open;
  PairResult<3> pr;
  ASSERT_TRUE(Scene(true, 1e-9 - 0.03).evaluate(pr, &mirrored));
  ASSERT_TRUE(Scene(false, 1e-9 - 0.03).evaluate(pr, &open));
  // The slave point is 1e-9 off the plane, where the normal turns by O(1e-9 / 0.2 · 0.35 rad).
  EXPECT_NEAR(mirrored.n[0], 0.0, 1e-8);
  EXPECT_NEAR(mirrored.n[1], 1.0, 1e-12);
  EXPECT_NEAR(open.n[0], std::sin(10.0 * M_PI / 180.0), 1e-8);
}

// Requirement: the folded tangent is the derivative of the reduced model's contact force, where
// the image moves with the face it mirrors: every column of the slave and master nodes matches
// central differences (step 1e-7, error O(h²) ~ 1e-11 of entries ~ 1e5, round-off ~ 1e-16·f/h;
// tolerance 1e-5 of the largest entry).
TEST(SymmetryMirror, FoldedTangentIsTheReducedDerivative)
{
  Scene base(true, 0.03);
  PairResult<3> pr, plus, minus;
  ASSERT_TRUE(base.evaluate(pr));
  const double scale = pr.K.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  const int order[6] = {3, 4, 5, 0, 1, 2};  // stencil slot -> node: slave nodes, then master nodes
  double worst = 0.0;
  for (int slot = 0; slot < 6; ++slot)
    for (int d = 0; d < 2; ++d) {
      const double h = 1e-7;
      Scene p = base, m = base;
      p.prm.law = &p.law, m.prm.law = &m.law;
      p.x[2 * order[slot] + d] += h;
      m.x[2 * order[slot] + d] -= h;
      ASSERT_TRUE(p.evaluate(plus) && m.evaluate(minus));
      const auto fd = ((plus.f - minus.f) / (2.0 * h)).eval();
      worst = std::max(worst, (fd - pr.K.col(2 * slot + d)).cwiseAbs().maxCoeff());
    }
  EXPECT_LT(worst, 1e-5 * scale) << "largest entry " << scale;
  // The image's own columns are folded away (its stencil entries are -1: never assembled).
  EXPECT_EQ(pr.K.rightCols(PairResult<3>::n - 12).cwiseAbs().maxCoeff(), 0.0);
}

// Requirement: without the fold the tangent misses the image's share (the check above can fail:
// so does it with the fold's sign on the normal component flipped).
TEST(SymmetryMirror, UnfoldedTangentMissesTheImage)
{
  Scene base(true, 0.03);
  PairResult<3> pr;
  ASSERT_TRUE(base.evaluate(pr));
  // The master node on the plane moves the image's nodes too: its folded column differs from the
  // derivative through the face alone, which is what the unfolded columns hold. Recompute without
  // the fold by evaluating with the image given as explicit (frozen) neighbour coordinates.
  double xf[3][2], img[3][2];
  for (int b = 0; b < 3; ++b) xf[b][0] = base.x[2 * b], xf[b][1] = base.x[2 * b + 1];
  ASSERT_TRUE(Face::mirrorFace(base.s, 0, 1, xf, img));
  const double *xs[3], *xm[3], *xe[4] = {nullptr, nullptr, img[1], img[2]};
  for (int a = 0; a < 3; ++a) xs[a] = &base.x[2 * (3 + a)], xm[a] = &base.x[2 * a];
  const double N[3] = {0.0, 0.0, 1.0}, xq[2] = {base.x[10], base.x[11]};
  const Projection p = Face::project(base.s, 0, base.x.data(), xq);
  PairResult<3> unfolded;
  EvaluatePair<3>(xs, xm, xe, xs, xm, N, p, base.prm, true, unfolded);
  EXPECT_EQ(unfolded.f, pr.f);
  const double scale = pr.K.cwiseAbs().maxCoeff();
  EXPECT_GT((unfolded.K.leftCols(12) - pr.K.leftCols(12)).cwiseAbs().maxCoeff(), 1e-3 * scale);
}


int main(int argc, char **argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
