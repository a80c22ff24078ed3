// The die region of DieMeasures (the intersection of the particle-side half-planes of the
// -die_walls bodies): its area and the length of its edge on each wall, against hand-computed
// polygons, and the refusal of walls that do not bound a finite region. Requirement: issue
// "Particle–particle contact", item 4 (die compaction quantities).
#include "PetscTestMain.hh"
#include "solver/model/DieMeasures.hh"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace compax;
using namespace compax::test;

namespace {

// The exact values below are sums and products of a few decimal numbers: equal to round-off.
constexpr double kTol = 1e-12;

struct Die {
  PetscErrorCode ierr = 0;
  std::string message;
  DieMeasures<2> die;
};

// Bodies from an options string, then DieMeasures::setup over the listed walls at t = 0.
void Build(Die &d, const char *options, const std::vector<std::string> &names,
           const std::vector<std::string> &walls)
{
  ScopedOptions opts(options);
  PetscErrorCapture capture;
  std::vector<RigidBody<2>> bodies(names.size());
  for (size_t b = 0; b < names.size() && !d.ierr; ++b) d.ierr = bodies[b].setFromOptions(PETSC_COMM_SELF, names[b]);
  if (!d.ierr) d.ierr = d.die.setup(PETSC_COMM_SELF, walls, bodies, 0.0);
  d.message = capture.message();
}

// A rectangular die [0,2]x[0,2] whose punch (top) moves down by 0.5 from t = 0 to 1. The
// segments are shorter than the die's sides on purpose: the region uses the faces' lines.
const char *kRect =
  "-rigid_left_segment 0,0.5,0,1 -rigid_left_normal 1,0 "
  "-rigid_right_segment 2,1,2,0.5 -rigid_right_normal -1,0 "
  "-rigid_bottom_segment 0.5,0,1,0 -rigid_bottom_normal 0,1 "
  "-rigid_punch_segment 1.5,2,0.5,2 -rigid_punch_normal 0,-1 -rigid_punch_times 0,1 "
  "-rigid_punch_uy 0,-0.5 -rigid_punch_ux 0,0.3";
const std::vector<std::string> kRectNames = {"left", "right", "bottom", "punch"};

}  // namespace

// Requirement: the region of a rectangular die is the rectangle between the walls' current lines
// (the punch's sideways motion along its own line changes nothing), its edges the die's current
// height and width.
TEST(DieRegion, RectangleFollowsThePunch)
{
  Die d;
  Build(d, kRect, kRectNames, kRectNames);
  ASSERT_EQ(d.ierr, 0) << d.message;
  for (double t : {0.0, 0.5, 1.0}) {
    DieMeasures<2>::Region r;
    ASSERT_EQ(d.die.region(t, r), 0);
    const double h = 2.0 - 0.5 * t;
    EXPECT_NEAR(r.area, 2.0 * h, kTol) << t;
    ASSERT_EQ(r.wallLength.size(), 4u);
    EXPECT_NEAR(r.wallLength[0], h, kTol);
    EXPECT_NEAR(r.wallLength[1], h, kTol);
    EXPECT_NEAR(r.wallLength[2], 2.0, kTol);
    EXPECT_NEAR(r.wallLength[3], 2.0, kTol);
    EXPECT_EQ(r.vertices.size(), 4u);
  }
}

// Requirement: oblique walls cut the die's corners: y in [-0.25, 0.25], x in [-1, 1], x - y >= -1
// and x + y <= 1 is a hexagon of area 1 - 2 (0.25^2 / 2) = 0.9375, with the left and right walls
// touching it over 0.25, the oblique ones over 0.25 sqrt(2), the bottom over 2 and the punch 1.5.
TEST(DieRegion, ObliqueWallsCutCorners)
{
  std::ostringstream o;
  o.precision(17);
  const double s = std::sqrt(0.5);
  o << "-rigid_left_segment -1,-1,-1,1 -rigid_left_normal 1,0 "
       "-rigid_right_segment 1,1,1,-1 -rigid_right_normal -1,0 "
       "-rigid_bottom_segment -1,-0.25,1,-0.25 -rigid_bottom_normal 0,1 "
       "-rigid_punch_segment 1,0.25,-1,0.25 -rigid_punch_normal 0,-1 "
    << "-rigid_d1_segment -2,-1,0,1 -rigid_d1_normal " << s << "," << -s
    << " -rigid_d2_segment 2,-1,0,1 -rigid_d2_normal " << -s << "," << -s;
  const std::vector<std::string> names = {"left", "right", "bottom", "punch", "d1", "d2"};
  Die d;
  Build(d, o.str().c_str(), names, {"d1", "bottom", "left", "d2", "punch", "right"});
  ASSERT_EQ(d.ierr, 0) << d.message;
  DieMeasures<2>::Region r;
  ASSERT_EQ(d.die.region(0.0, r), 0);
  EXPECT_NEAR(r.area, 0.9375, kTol);
  EXPECT_EQ(r.vertices.size(), 6u);
  const double expected[6] = {0.25 * std::sqrt(2.0), 2.0, 0.25, 0.25 * std::sqrt(2.0), 1.5, 0.25};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(r.wallLength[k], expected[k], kTol) << k;
}

// Requirement: a unit square rotated by 30 degrees has area 1 and edges 1 (nothing in the
// construction depends on the axes).
TEST(DieRegion, RotatedSquare)
{
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  // Unit square [0,1]^2 rotated about the origin: edge k has inward normal n_k.
  const double nx[4] = {0, -1, 0, 1}, ny[4] = {1, 0, -1, 0};
  const double px[4] = {0, 1, 1, 0}, py[4] = {0, 0, 1, 1};  // a corner on each edge
  std::ostringstream o;
  o.precision(17);
  const std::vector<std::string> names = {"a", "b", "c", "d"};
  for (int k = 0; k < 4; ++k) {
    const double qx = px[k], qy = py[k];
    const double ex = px[(k + 1) % 4], ey = py[(k + 1) % 4];
    auto rot = [&](double x, double y, double &X, double &Y) { X = c * x - s * y, Y = s * x + c * y; };
    double ax, ay, bx, by, mx, my;
    rot(qx, qy, ax, ay), rot(ex, ey, bx, by), rot(nx[k], ny[k], mx, my);
    o << " -rigid_" << names[k] << "_segment " << ax << "," << ay << "," << bx << "," << by
      << " -rigid_" << names[k] << "_normal " << mx << "," << my;
  }
  ScopedOptions opts(o.str().c_str());
  std::vector<RigidBody<2>> walls(4);
  for (int k = 0; k < 4; ++k) ASSERT_EQ(walls[k].setFromOptions(PETSC_COMM_SELF, names[k]), 0);
  DieMeasures<2>::Region r;
  ASSERT_EQ(DieMeasures<2>::region("rotated", walls, 0.0, r), 0);
  EXPECT_NEAR(r.area, 1.0, kTol);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.wallLength[k], 1.0, kTol) << k;
  // As a die it is refused: no wall has its normal along x or y, so sigma_x, sigma_y are undefined.
  Die d;
  Build(d, o.str().c_str(), names, names);
  EXPECT_NE(d.ierr, 0);
  EXPECT_EQ(d.message, "-die_walls a,b,c,d: no wall has its normal along x (needed for sigma_x)");
}

// Requirement: walls that leave the region open, walls whose particle sides do not overlap, and a
// wall that does not touch the region of the others are refused with one clear message each.
TEST(DieRegion, RefusesBadWalls)
{
  {
    Die d;
    Build(d, kRect, kRectNames, {"bottom", "punch"});
    EXPECT_NE(d.ierr, 0);
    EXPECT_EQ(d.message, "-die_walls bottom,punch: the walls do not bound a finite region (their particle "
                         "sides must enclose the die, e.g. left,right,bottom,punch)");
  }
  {
    Die d;
    Build(d, kRect, kRectNames, {"left", "right", "bottom"});
    EXPECT_NE(d.ierr, 0);
    EXPECT_EQ(d.message, "-die_walls left,right,bottom: the walls do not bound a finite region (their "
                         "particle sides must enclose the die, e.g. left,right,bottom,punch)");
  }
  {
    Die d;
    const std::string o = std::string(kRect) + " -rigid_left_normal -1,0 -rigid_right_normal 1,0";
    Build(d, o.c_str(), kRectNames, kRectNames);
    EXPECT_NE(d.ierr, 0);
    EXPECT_EQ(d.message, "-die_walls left,right,bottom,punch: the particle sides of the walls do not "
                         "overlap: there is no die region (check the -rigid_<name>_normal directions)");
  }
  {
    Die d;
    const std::string o = std::string(kRect) + " -rigid_far_segment -5,0,-5,1 -rigid_far_normal 1,0";
    std::vector<std::string> names = kRectNames;
    names.push_back("far");
    Build(d, o.c_str(), names, names);
    EXPECT_NE(d.ierr, 0);
    EXPECT_EQ(d.message, "-die_walls left,right,bottom,punch,far: wall 'far' does not bound the die region "
                         "(the other walls' region lies entirely on its particle side)");
  }
}
