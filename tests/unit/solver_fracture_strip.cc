// Mode-I fracture of a strip, the exactness of the cohesive links' tangent and links whose sides
// turn against each other (solver/fracture/CohesiveZone).
//
// The strip: a brittle bar b = 1 mm high and a = 2h long (a structured mesh of h x h squares, each
// split into two triangles), pulled apart along x by prescribed end displacements. Its only
// vertical interior line of edges is x = 0; links there carry the full stress σ, the diagonal
// links σ/2 and the horizontal ones none, so the crack forms at x = 0, across the whole height,
// in pure mode I. Pulled until the crack has fully opened, the work of the end force and the
// fracture dissipation must both be G_f·b at every mesh size (mesh objectivity).
#include <petscksp.h>

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "meshing/RectangleMesher.hh"
#include "solver_support.hh"

namespace {

using namespace compax;
using namespace compax::test;

constexpr double kB = 1.0, kFt = 0.2, kGf = 0.002, kEb = 5e5;

std::string StripOptions(double h, int order, const char *kinematics = "small")
{
  std::ostringstream o;
  o.precision(17);
  o << "-particles_layout list -particles_centers 0,0 -particles_radii 0.6 -particles_material rock"
    << " -mat_rock_model rankine -mat_rock_E " << kEb << " -mat_rock_nu 0.2 -mat_rock_density 2e-9"
    << " -mat_rock_tensile_strength " << kFt << " -mat_rock_fracture_energy " << kGf
    << " -mesh_h_surface " << h << " -mesh_h_interior " << h << " -mesh_order " << order
    << " -kinematics " << kinematics << " -solver_regularization 0"
    << " -rigid_bodies far -rigid_far_segment -3,100,3,100 -rigid_far_normal 0,-1";
  return o.str();
}

struct StripModel {
  StripModel(double h, int order, const char *kinematics = "small")
      : options(StripOptions(h, order, kinematics).c_str())
  {
    std::string err;
    const TemplateMesh &T = RectangleMesher::get({2 * h, kB, h, order, true}, err);
    scene.name = "strip";
    ierr = scene.setFromOptions(PETSC_COMM_SELF);
    if (!ierr) ierr = settings.setFromOptions(PETSC_COMM_SELF, scene);
    if (ierr || T.numCells() == 0) return;
    scene.particles[0].mesh = &T;
    ierr = model.setup(PETSC_COMM_SELF, scene, settings.model());
  }
  ScopedOptions options;
  Scene scene;
  RunSettings settings;
  Model<2> model;
  PetscErrorCode ierr = 1;
};

struct StripResult {
  double work = 0.0, dissipation = 0.0, peak = 0.0;
  int fragments = 0;
};

// Pulls the strip's right end to 1.2 δc in `steps` increments, Newton with the model's tangent on
// the free dofs (dense LU: a few hundred dofs).
void Pull(StripModel &sm, int steps, StripResult &res)
{
  Model<2> &m = sm.model;
  const std::vector<double> &X = m.disc().X();
  const int n = m.disc().numDofs();
  double xmin = 1e300, xmax = -1e300;
  for (int i = 0; i < n / 2; ++i) xmin = std::min(xmin, X[2 * i]), xmax = std::max(xmax, X[2 * i]);
  // Ends: u_x prescribed on every node copy; u_y pinned at both bottom corners (each piece keeps
  // one, so the broken strip stays determinate; the Poisson contraction is free).
  std::vector<int> left, right, pins;
  for (int i = 0; i < n / 2; ++i) {
    if (X[2 * i] == xmin) left.push_back(2 * i);
    if (X[2 * i] == xmax) right.push_back(2 * i);
    if ((X[2 * i] == xmin || X[2 * i] == xmax) && X[2 * i + 1] == -0.5 * kB) pins.push_back(2 * i + 1);
  }
  ASSERT_FALSE(left.empty());
  ASSERT_FALSE(right.empty());
  ASSERT_GE(pins.size(), 2u);
  std::vector<char> fixed(n, 0);
  for (int i : left) fixed[i] = 1;
  for (int i : right) fixed[i] = 1;
  for (int i : pins) fixed[i] = 1;
  const double dEnd = 1.2 * 2 * kGf / kFt;  // 1.2 δc
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), r;
  Vec U;
  ASSERT_EQ(m.createVector(&U), 0);
  // Increments growing as (s/steps)³: δ0 = f_t/K0 is 1e-7 of δc, and the peak (at the bulk's
  // elongation f_t a/E) must be approached in small increments for Newton to find the softening
  // branch; past it the law is linear and large increments are exact.
  double fPrev = 0.0, dPrev = 0.0;
  for (int s = 1; s <= steps; ++s) {
    const double d = dEnd * std::pow((double)s / steps, 3);
    for (int i : right) u(i) = d;
    bool converged = false;
    for (int it = 0; it < 40 && !converged; ++it) {
      ASSERT_EQ(Residual(m, u, r), 0);
      double rn = 0.0;
      for (int i = 0; i < n; ++i)
        if (!fixed[i]) rn = std::max(rn, std::abs(r(i)));
      // Balanced to 1e-6 of the peak end force f_t·b: above the round-off floor of the link forces,
      // K0·(x_B − x_A) with x ~ 1 mm, i.e. 1e8 MPa/mm · 1e-16 mm ~ 1e-8 N, and far below the 3%
      // asked of the energies.
      if (rn < 1e-6 * kFt * kB) {
        converged = true;
        break;
      }
      Mat K;
      Eigen::MatrixXd Kd;
      ASSERT_EQ(Tangent(m, u, &K), 0);
      ASSERT_EQ(ToDense(K, Kd), 0);
      MatDestroy(&K);
      for (int i = 0; i < n; ++i)
        if (fixed[i]) {
          Kd.row(i).setZero();
          Kd.col(i).setZero();
          Kd(i, i) = 1.0;
          r(i) = 0.0;
        }
      // Backtracking on the residual: a full Newton step from near the kink at δ0 can land far on
      // the other branch and cycle (measured: |r| 1e5 → 5 → 0.04 → 1e5 ...).
      const Eigen::VectorXd du = Kd.partialPivLu().solve(r);
      double alpha = 1.0;
      for (int ls = 0; ls < 30; ++ls, alpha *= 0.5) {
        Eigen::VectorXd trial = u - alpha * du, rt;
        ASSERT_EQ(Residual(m, trial, rt), 0);
        double rtn = 0.0;
        for (int i = 0; i < n; ++i)
          if (!fixed[i]) rtn = std::max(rtn, std::abs(rt(i)));
        if (rtn < rn) break;
      }
      u -= alpha * du;
    }
    ASSERT_TRUE(converged) << "step " << s << " of " << steps;
    ASSERT_EQ(Residual(m, u, r), 0);
    double f = 0.0;
    for (int i : right) f += r(i);
    res.work += 0.5 * (f + fPrev) * (d - dPrev);
    res.peak = std::max(res.peak, f);
    fPrev = f, dPrev = d;
    ASSERT_EQ(FromEigen(u, U), 0);
    ASSERT_EQ(m.commit(U), 0);
  }
  VecDestroy(&U);
  res.dissipation = m.fractureDissipation();
  res.fragments = m.fracture().numFragments();
}

class FractureStrip : public ::testing::TestWithParam<std::pair<double, int>> {};

TEST_P(FractureStrip, DissipatesTheFractureEnergyAtEveryMeshSize)
{
  // Requirement: pulled apart in mode I, the strip dissipates G_f times the crack area (b per unit
  // thickness) within 3% (the bound) at each mesh size, the work of the end force equals it
  // (the bulk and link elastic energy is returned once the crack is open), the end force peaks at
  // f_t·b, and the strip ends in two pieces. The trapezoidal work over 600 increments of a
  // piecewise linear response is off by less than f_t b Δ in the increments with a kink (1e-3
  // relative), so the 3% bound has a wide margin; the measured errors are printed.
  const auto [h, order] = GetParam();
  StripModel sm(h, order);
  ASSERT_EQ(sm.ierr, 0);
  ASSERT_TRUE(sm.model.fracture().active());
  StripResult res;
  Pull(sm, 600, res);
  const double ref = kGf * kB;
  std::printf("strip h = %g P%d: work %.6g, dissipation %.6g, reference %.6g (errors %.2e, %.2e), peak %.6g\n", h,
              order, res.work, res.dissipation, ref, res.work / ref - 1, res.dissipation / ref - 1, res.peak);
  EXPECT_NEAR(res.dissipation, ref, 0.03 * ref);
  EXPECT_NEAR(res.work, ref, 0.03 * ref);
  // The peak force is reached at the increment nearest δ0, within the elastic compliance of the
  // strip over one increment: 1%.
  EXPECT_NEAR(res.peak, kFt * kB, 0.01 * kFt * kB);
  EXPECT_EQ(res.fragments, 2);
}

INSTANTIATE_TEST_SUITE_P(MeshSizes, FractureStrip,
                         ::testing::Values(std::make_pair(0.25, 1), std::make_pair(0.125, 1),
                                           std::make_pair(0.0625, 1), std::make_pair(0.125, 2)));

TEST(CohesiveZoneTangent, MatchesFiniteDifferencesInARotatedOpenState)
{
  // Requirement: the tangent of the links is the exact derivative of their forces, frame rotation
  // included, on the softening branch: the strip is turned by 30 degrees and its crack opened to
  // mid-softening, and slid by a third of that (as the trial state of a step from the virgin
  // history): the slip makes the frame-rotation terms of both openings count. Central differences with
  // step 1e-9 mm on link openings ~1e-2 mm: truncation O(step²) is nil on these smooth branches,
  // round-off ~1e-16·|f|/1e-9; the columns of the links must agree to 1e-5.
  StripModel sm(0.25, 1);
  ASSERT_EQ(sm.ierr, 0);
  Model<2> &m = sm.model;
  const std::vector<double> &X = m.disc().X();
  const int n = m.disc().numDofs();
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), open = 0.01, slide = open / 3;
  // Every cell has its own node copies: those of the cells right of the crack line x = 0 move, so
  // the links on x = 0 open and slide (and only they: all other links join two cells of one side).
  const Discretization<2> &disc = m.disc();
  const int nen = disc.nodesPerCell();
  std::vector<char> right(n / 2, 0);
  for (int e = 0; e < disc.numCells(); ++e) {
    double xc = 0.0;
    for (int a = 0; a < nen; ++a) xc += X[2 * disc.cellNodes()[(size_t)e * nen + a]] / nen;
    if (xc > 0.0)
      for (int a = 0; a < nen; ++a) right[disc.cellNodes()[(size_t)e * nen + a]] = 1;
  }
  Eigen::VectorXd u(n);
  for (int i = 0; i < n / 2; ++i) {
    const double x = X[2 * i] + (right[i] ? open : 0.0), y = X[2 * i + 1] + (right[i] ? slide : 0.0);
    u(2 * i) = c * x - s * y - X[2 * i];
    u(2 * i + 1) = s * x + c * y - X[2 * i + 1];
  }
  Mat K;
  Eigen::MatrixXd Kd;
  ASSERT_EQ(Tangent(m, u, &K), 0);
  ASSERT_EQ(ToDense(K, Kd), 0);
  MatDestroy(&K);
  const double step = 1e-9;
  double worst = 0.0;
  int checked = 0;
  for (int j = 0; j < n; ++j) {
    if (Kd.col(j).norm() == 0.0) continue;
    Eigen::VectorXd up = u, um = u, rp, rm;
    up(j) += step, um(j) -= step;
    ASSERT_EQ(Residual(m, up, rp), 0);
    ASSERT_EQ(Residual(m, um, rm), 0);
    const Eigen::VectorXd fd = (rp - rm) / (2 * step);
    worst = std::max(worst, (Kd.col(j) - fd).norm() / Kd.col(j).norm());
    checked++;
  }
  EXPECT_GT(checked, n / 2);
  EXPECT_LT(worst, 1e-5);
}

// Per node of the strip: whether it belongs to a cell right of the crack line x = 0 (every cell has
// its own node copies, so moving these opens the links on x = 0 and only them).
std::vector<char> RightOfCrack(const Model<2> &m)
{
  const Discretization<2> &disc = m.disc();
  const std::vector<double> &X = disc.X();
  const int nen = disc.nodesPerCell();
  std::vector<char> right(disc.numDofs() / 2, 0);
  for (int e = 0; e < disc.numCells(); ++e) {
    double xc = 0.0;
    for (int a = 0; a < nen; ++a) xc += X[2 * disc.cellNodes()[(size_t)e * nen + a]] / nen;
    if (xc > 0.0)
      for (int a = 0; a < nen; ++a) right[disc.cellNodes()[(size_t)e * nen + a]] = 1;
  }
  return right;
}

// The strip's right half opened by `open` along x, then turned by `angle` (radians, counter-
// clockwise) about the crack's top end (0, b/2), as a rigid body; the left half stays.
Eigen::VectorXd HingedStrip(const Model<2> &m, double open, double angle)
{
  const std::vector<double> &X = m.disc().X();
  const std::vector<char> right = RightOfCrack(m);
  const int n = m.disc().numDofs();
  const double c = std::cos(angle), s = std::sin(angle), yh = 0.5 * kB;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n / 2; ++i) {
    if (!right[i]) continue;
    const double x = X[2 * i] + open, y = X[2 * i + 1] - yh;
    u(2 * i) = c * x - s * y - X[2 * i];
    u(2 * i + 1) = s * x + c * y + yh - X[2 * i + 1];
  }
  return u;
}

class TurnedLink : public ::testing::TestWithParam<double> {};

INSTANTIATE_TEST_SUITE_P(Angles, TurnedLink, ::testing::Values(60.0, 120.0));

TEST_P(TurnedLink, HoldsNothingOnceItsSidesFaceAway)
{
  // Requirement: a link whose two sides have turned 90 degrees or more against each other holds
  // nothing, and once committed it has failed, its piece splits off, and what it had stored and
  // dissipated at the committed state is its dissipation from then on; below 90 degrees it is
  // still a link. The strip's crack is opened to half of δc and committed (softened links), then
  // its right half turned about the crack's top end by 60 or 120 degrees. The halves move as rigid
  // bodies (finite kinematics), so the cells' forces are round-off, ~1e-16 E h = 1e-11 N, and any
  // force above that is the links': the bound 1e-6 N for a link that holds nothing sits between.
  const double angle = GetParam();
  StripModel sm(0.25, 1, "finite");
  ASSERT_EQ(sm.ierr, 0);
  Model<2> &m = sm.model;
  const double dc = 2 * kGf / kFt;
  ASSERT_EQ(Commit(m, HingedStrip(m, 0.5 * dc, 0.0), 0.0), 0);
  const double stored = m.fracture().stored(), dissipated = m.fracture().dissipation();
  ASSERT_GT(stored, 0.0);
  ASSERT_GT(dissipated, 0.0);
  ASSERT_EQ(m.fracture().numFragments(), 1);
  const Eigen::VectorXd u = HingedStrip(m, 0.5 * dc, angle * M_PI / 180.0);
  Eigen::VectorXd r;
  ASSERT_EQ(Residual(m, u, r), 0);
  const double force = r.cwiseAbs().maxCoeff();
  const int failedBefore = m.fracture().numFailed();
  ASSERT_EQ(Commit(m, u, 0.0), 0);
  if (angle < 90.0) {
    // The turn opens the crack's points past δc (it separates them by up to b), so the links fail
    // by opening, but their slip is still resisted at the committed secant: measured 2.5e-2 N.
    EXPECT_GT(force, 1e-3);
    return;
  }
  EXPECT_LT(force, 1e-6);
  // The crack line x = 0 has b/h = 4 links; the halves are two fragments.
  EXPECT_EQ(m.fracture().numFailed() - failedBefore, 4);
  EXPECT_EQ(m.fracture().numFragments(), 2);
  EXPECT_EQ(m.fracture().stored(), 0.0);
  // Sums of the same terms in another order: round-off only.
  EXPECT_NEAR(m.fracture().dissipation(), stored + dissipated, 1e-12 * (stored + dissipated));
}

}  // namespace
