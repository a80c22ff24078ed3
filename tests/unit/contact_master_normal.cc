// The smoothed master normal at a node (contact/ContactPair.hh, BuildMasterFace) must be the
// bisector of the two faces' normals below 30°, each face's own normal above 45° (a corner), and
// change continuously with the angle in between, with a derivative that the automatic tangent
// sees. Before the ramp one threshold (30°) made the node normal, and the force of every point
// projected near it, jump when a deforming surface's kink crossed it.
//
// Set-up: P1 faces of unit length, the master face from (1, 0) to (0, 0) (outward normal +y), its
// neighbour from (0, 0) to (-cos θ, -sin θ): the surface turns by θ at the shared node.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "contact/ContactPair.hh"

using namespace compax;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Normal at the shared node (the face's end ξ = +1) for a kink of theta (radians) at it.
template <class U>
void NodeNormal(const U &theta, U n[2])
{
  const U xf[2][2] = {{U(1.0), U(0.0)}, {U(0.0), U(0.0)}};
  const U xq[2][2] = {{U(0.0), U(0.0)}, {-cos(theta), -sin(theta)}};
  MasterFace<U, 2> mf;
  BuildMasterFace<U, 2>(xf, nullptr, xq, mf);
  n[0] = mf.nb[1][0], n[1] = mf.nb[1][1];
}

double Angle(double theta)
{
  double n[2];
  NodeNormal<double>(theta, n);
  return std::atan2(n[0], n[1]);  // rotation of the node normal from the face's own (+y)
}

// Requirement: bisector below 30°, own normal above 45°.
TEST(MasterNormal, BisectorBelowThirtyOwnNormalAboveFortyFive)
{
  for (double deg : {0.5, 10.0, 29.9}) {
    const double t = deg * kPi / 180;
    // The neighbour's normal is turned by θ: the bisector by θ/2 (sign: towards the neighbour).
    EXPECT_NEAR(std::abs(Angle(t)), 0.5 * t, 1e-14) << deg;
  }
  for (double deg : {45.1, 60.0, 90.0}) EXPECT_NEAR(Angle(deg * kPi / 180), 0.0, 1e-15) << deg;
}

// Requirement: the node normal is continuous in θ across 30° and 45° and between (no step larger
// than a Lipschitz bound), and its automatic derivative matches central differences in the ramp.
TEST(MasterNormal, ContinuousAcrossTheRamp)
{
  double worstStep = 0.0, prev = Angle(25 * kPi / 180);
  const double dtheta = 1e-4 * kPi / 180;
  for (double deg = 25.0 + 1e-4; deg <= 50.0; deg += 1e-4) {
    const double a = Angle(deg * kPi / 180);
    worstStep = std::max(worstStep, std::abs(a - prev));
    prev = a;
  }
  // The ramp is a smoothstep in cos θ from θ/2 (at 30°: 0.26 rad) to 0 over 15°: its slope is at
  // most 1.5 × 0.26 / (cos 30° − cos 45°) × sin 45° ≈ 1.8 rad/rad, so a step of 1e-4° moves the
  // angle by at most ~3.1e-6 rad; a jump (the old threshold: 0.26 rad) fails this by five orders.
  std::printf("largest change per 1e-4 deg: %.3e rad\n", worstStep);
  EXPECT_LT(worstStep, 2.0 * dtheta * 1.8);
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  for (double deg : {32.0, 37.5, 43.0}) {
    const double t = deg * kPi / 180, h = 1e-6;
    AD th(t, Eigen::Matrix<double, 1, 1>::Ones());
    AD n[2];
    NodeNormal<AD>(th, n);
    double np[2], nm[2];
    NodeNormal<double>(t + h, np);
    NodeNormal<double>(t - h, nm);
    for (int d = 0; d < 2; ++d) {
      const double fd = (np[d] - nm[d]) / (2 * h);
      // Central differences of a smooth function at h = 1e-6: error ~h² f''' ~ 1e-12, plus
      // round-off 1e-16/h ~ 1e-10.
      EXPECT_NEAR(n[d].derivatives()(0), fd, 1e-8) << deg << " component " << d;
    }
  }
}

}  // namespace

int main(int argc, char **argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
