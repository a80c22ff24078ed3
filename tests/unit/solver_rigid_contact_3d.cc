// Contact of a tetrahedral sphere with flat rigid bodies in 3D (contact/RigidBody, RigidContact on
// triangle faces): the rectangle option and its errors, the contact area against a spherical cap,
// and the tangent of element loop plus contact (halo and linear laws, with and without friction)
// against central finite differences.
#include "PetscTestMain.hh"
#include "contact/RigidContact.hh"
#include "materials/LinearElastic.hh"
#include "solver_sphere_support.hh"
#include "solver_support.hh"

#include <cstdio>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

// Platens `top` (z = +R, normal −z) and `bottom` (z = −R, normal +z), 3R square, moving towards
// the centre by `squeeze` each at t = 1; friction mu on both.
std::string PlatenOptions(double R, double squeeze, double mu)
{
  const double W = 1.5 * R;
  std::ostringstream o;
  o.precision(17);
  o << "-rigid_top_rectangle " << -W << "," << -W << "," << R << "," << W << "," << -W << "," << R << "," << -W
    << "," << W << "," << R << " -rigid_top_normal 0,0,-1 -rigid_top_times 0,1 -rigid_top_uz 0," << -squeeze
    << " -rigid_bottom_rectangle " << -W << "," << -W << "," << -R << "," << W << "," << -W << "," << -R << "," << -W
    << "," << W << "," << -R << " -rigid_bottom_normal 0,0,1 -rigid_bottom_times 0,1 -rigid_bottom_uz 0," << squeeze
    << " -rigid_top_friction " << mu << " -rigid_bottom_friction " << mu;
  return o.str();
}

PetscErrorCode ReadPlatens(const std::string &opts, std::vector<RigidBody<3>> &bodies)
{
  ScopedOptions scoped(opts.c_str());
  PetscFunctionBeginUser;
  bodies.resize(2);
  PetscCall(bodies[0].setFromOptions(PETSC_COMM_SELF, "top"));
  PetscCall(bodies[1].setFromOptions(PETSC_COMM_SELF, "bottom"));
  PetscFunctionReturn(0);
}

std::string RectangleError(const char *rect, const char *normal)
{
  const std::string opts = std::string("-rigid_p_rectangle ") + rect + " -rigid_p_normal " + normal;
  ScopedOptions scoped(opts.c_str());
  PetscErrorCapture capture;
  RigidBody<3> b;
  b.setFromOptions(PETSC_COMM_SELF, "p");
  return capture.message();
}

}  // namespace

// Requirement: a 3D rigid face is the rectangle of a corner and its two edge ends; a wrong
// rectangle gets one message naming the option and the reason.
TEST(RigidBody3D, RectangleAndItsErrors)
{
  std::vector<RigidBody<3>> bodies;
  ASSERT_EQ(ReadPlatens(PlatenOptions(1.0, 0.1, 0.0), bodies), 0);
  const RigidBody<3> &top = bodies[0];
  EXPECT_NEAR(top.area(), 9.0, 1e-12);
  double g = 0.0;
  ASSERT_TRUE(top.gap(Eigen::Vector3d(0.2, -0.3, 0.5), 0.5, g));
  EXPECT_NEAR(g, 1.0 - 0.05 - 0.5, 1e-14);  // the platen at z = 1 − 0.1·0.5, the point 0.45 below it
  EXPECT_FALSE(top.gap(Eigen::Vector3d(1.6, 0.0, 0.5), 0.5, g));  // beyond the face's edge
  EXPECT_EQ(RectangleError("0,0,0,1,0,0", "0,0,1"),
            "rigid body 'p': -rigid_p_rectangle x0,y0,z0,x1,y1,z1,x2,y2,z2 is required (9 numbers)");
  EXPECT_EQ(RectangleError("0,0,0,1,0,0,1,1,0", "0,0,1"), "rigid body 'p': -rigid_p_rectangle needs perpendicular edges");
  EXPECT_EQ(RectangleError("0,0,0,1,0,0,0,1,0", "0,1,0"),
            "rigid body 'p': -rigid_p_normal must be perpendicular to the rectangle");
  EXPECT_EQ(RectangleError("0,0,0,0,0,0,0,1,0", "0,0,1"), "rigid body 'p': -rigid_p_rectangle has an edge of zero length");
}

// Requirement: the contact area of an undeformed sphere cut by a plane at depth d is the spherical
// cap's, 2π R d, for P1 and P2 faces.
TEST(RigidContact3D, AreaOfASphericalCap)
{
  for (int order : {1, 2}) {
    Discretization<3> disc;
    ASSERT_EQ(CreateSphere(1.0, 0.05, order, disc, 0.3), 0);
    std::vector<RigidBody<3>> bodies;
    const double d = 0.1;  // both platens moved in by d at t = 1
    ASSERT_EQ(ReadPlatens(PlatenOptions(1.0, d, 0.0), bodies), 0);
    RigidContact<3> rc;
    ContactLaw law;
    law.k = kE, law.t = 0.1 * 0.05;
    rc.setup(&disc.surface(), &bodies, std::vector<ContactLaw>(1, law));
    std::vector<double> area;
    rc.widths(disc.X().data(), 1.0, area);
    const double cap = 2 * M_PI * 1.0 * d;
    std::printf("  P%d: areas %.5f %.5f, cap %.5f\n", order, area[0], area[1], cap);
    // The faced sphere deviates from the true one by O(h^2) (P1: chords) or O(h^3) (P2); the cap's
    // rim cuts faces at a shallow angle, so a radial deviation δ shifts the rim by δ R / a with a
    // = sqrt(2 R d − d²) = 0.44 R: P1 at h = 0.05 (δ ≈ h²/8R = 3e-4 R) moves the area by about
    // 2 δ/d·(R/a) ~ 1.5%; P2 by 30 times less. Bounds: 2% (P1), 0.2% (P2).
    for (double a : area) EXPECT_NEAR(a / cap, 1.0, order == 1 ? 0.02 : 0.002);
  }
}

namespace {

struct Case {
  int order;
  ContactLawType law;
  double mu;
};

void PrintTo(const Case &c, std::ostream *os)
{
  *os << "P" << c.order << (c.law == ContactLawType::Halo ? " halo" : " linear") << " mu " << c.mu;
}

std::string Name(const ::testing::TestParamInfo<Case> &info)
{
  return "P" + std::to_string(info.param.order) + (info.param.law == ContactLawType::Halo ? "_halo" : "_linear") +
         (info.param.mu > 0 ? "_friction" : "");
}

class ContactTangent3D : public ::testing::TestWithParam<Case> {};

}  // namespace

// Requirement: the 3D tangent of element loop plus rigid contact (and friction) is the derivative
// of the residual.
//
// State: the sphere (R = 1, h = 0.4) compressed by 3 % along z with some shear and noise, the
// platens moved in past it by half the halo at t = 1 (load time scanned near 1 until every face
// Gauss point's gap is 100 δ from zero, δ the FD step: a point crossing g = 0 under a perturbation
// would compare two active sets). With friction (μ = 0.3) the history is started at u = 0, t = 0
// and the trial state slides over the platens, so the points stick or slip: the scan also keeps
// every point 100 times its largest perturbation away from the stick/slip boundary.
TEST_P(ContactTangent3D, MatchesCentralDifferences)
{
  const Case &c = GetParam();
  const double R = 1.0, h = 0.4, strain = 0.03, halo = 0.1 * h;
  Discretization<3> disc;
  ASSERT_EQ(CreateSphere(R, h, c.order, disc), 0);
  LinearElastic<3> mat("m", kE, kNu, 7.8e-9);
  std::vector<RigidBody<3>> bodies;
  const double travel = strain * R + 0.5 * halo;
  ASSERT_EQ(ReadPlatens(PlatenOptions(R, travel, c.mu), bodies), 0);
  ContactLaw law;
  law.type = c.law, law.k = kE, law.t = halo;
  RigidContact<3> rc;
  rc.setup(&disc.surface(), &bodies, std::vector<ContactLaw>(1, law));
  const int n = disc.numDofs();
  if (c.mu > 0) ASSERT_EQ(rc.commit(std::vector<double>(disc.X()).data(), 0.0), 0);
  Eigen::Matrix3d G;
  G << 0.5 * strain, 0.1 * strain, 0.2 * strain, -0.1 * strain, 0.5 * strain, 0.0, 0.1 * strain, 0.05 * strain, -strain;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd u(n);
  for (int k = 0; k < disc.numNodes(); ++k) {
    const Eigen::Vector3d X(disc.X()[3 * k], disc.X()[3 * k + 1], disc.X()[3 * k + 2]);
    const Eigen::Vector3d d = G * X;
    for (int i = 0; i < 3; ++i) u(3 * k + i) = d(i) + 1e-3 * h * U(rng);
  }
  const double delta = 1e-7 * u.cwiseAbs().maxCoeff();
  auto current = [&](const Eigen::VectorXd &v) {
    std::vector<double> x(disc.X());
    for (int i = 0; i < n; ++i) x[i] += v(i);
    return x;
  };
  // Scan the load time for a state away from the contact and stick/slip boundaries.
  const SurfaceMesh &S = disc.surface();
  double t = -1.0;
  int active = 0, sticking = 0, slipping = 0;
  for (int k = 0; k < 200 && t < 0; ++k) {
    const double tk = 1.0 + 0.002 * (k % 2 ? -(k + 1) / 2 : k / 2);
    const std::vector<double> x = current(u);
    double worst = 1e30;
    for (int f = 0; f < S.numFaces(); ++f)
      for (int q = 0; q < S.nqp; ++q) {
        Eigen::Vector3d xq = Eigen::Vector3d::Zero();
        for (int a = 0; a < S.nfn; ++a) xq += S.N[(size_t)q * S.nfn + a] * Eigen::Map<const Eigen::Vector3d>(&x[3 * S.faceNodes[(size_t)f * S.nfn + a]]);
        for (const RigidBody<3> &b : bodies) {
          double g;
          if (b.gap(xq, tk, g)) worst = std::min(worst, std::abs(g));
        }
      }
    if (worst < 100 * delta) continue;
    bool safe = true;
    if (c.mu > 0) {
      std::vector<RigidContact<3>::FrictionSample> fs;
      rc.frictionStates(x.data(), tk, fs);
      int st = 0, sl = 0;
      for (const auto &s : fs) {
        // |t_tr| − μp moves by at most 1.25 δ (ε_T + μ dp/dx) under a perturbation.
        const double bound = 1.25 * delta * (law.k / law.t + c.mu * s.dpdx);
        if (std::abs(s.trialNorm - s.limit) < 100 * bound) safe = false;
        (s.slipping ? sl : st)++;
      }
      if (st < 2 || sl < 2) safe = false;
      sticking = st, slipping = sl;
    }
    if (safe) t = tk;
  }
  ASSERT_GT(t, 0.0) << "no state away from the contact boundaries";
  PointStorage ps = MakeStorage(disc, mat);
  Mat K;
  ASSERT_EQ(CreateCellMatrix(disc, &K), 0);
  auto residual = [&](const Eigen::VectorXd &v, std::vector<double> &R, Mat Km, RigidContact<3>::Result &res) {
    EXPECT_EQ(AssembleSphere(disc, mat, Kinematics::Finite, v.data(), ps, &R, Km), 0);
    const std::vector<double> x = current(v);
    EXPECT_EQ(rc.evaluate(x.data(), t, R.data(), Km, res), 0);
    if (Km) {
      EXPECT_EQ(MatAssemblyBegin(Km, MAT_FINAL_ASSEMBLY), 0);
      EXPECT_EQ(MatAssemblyEnd(Km, MAT_FINAL_ASSEMBLY), 0);
    }
  };
  std::vector<double> R0;
  RigidContact<3>::Result res;
  residual(u, R0, K, res);
  active = res.active;
  EXPECT_TRUE(res.admissible);
  EXPECT_GT(active, 4);
  Eigen::MatrixXd Kd;
  ASSERT_EQ(ToDense(K, Kd), 0);
  ASSERT_EQ(MatDestroy(&K), 0);
  double worst = 0.0, contactWorst = 0.0;
  int contactCols = 0;
  std::vector<double> Rp, Rm, Rc0;
  // The contact part of each column alone (K minus the element loop's), so a wrong contact term
  // cannot hide under the bulk stiffness. Columns of nodes in the polar caps |Z| > 0.6 R only:
  // contact couples nothing else (the element loop's tangent is tested everywhere by
  // solver_tangent_3d).
  for (int j = 0; j < n; ++j) {
    if (std::abs(disc.X()[3 * (j / 3) + 2]) < 0.6 * R) continue;
    Eigen::VectorXd up = u, um = u;
    up(j) += delta, um(j) -= delta;
    RigidContact<3>::Result r1, r2;
    residual(up, Rp, nullptr, r1);
    residual(um, Rm, nullptr, r2);
    EXPECT_EQ(r1.signature, res.signature);
    EXPECT_EQ(r2.signature, res.signature);
    Eigen::VectorXd fd(n), fdCells(n);
    for (int i = 0; i < n; ++i) fd(i) = (Rp[i] - Rm[i]) / (2 * delta);
    worst = std::max(worst, (Kd.col(j) - fd).norm() / Kd.col(j).norm());
    std::vector<double> Cp, Cm;
    EXPECT_EQ(AssembleSphere(disc, mat, Kinematics::Finite, up.data(), ps, &Cp, nullptr), 0);
    EXPECT_EQ(AssembleSphere(disc, mat, Kinematics::Finite, um.data(), ps, &Cm, nullptr), 0);
    for (int i = 0; i < n; ++i) fdCells(i) = fd(i) - (Cp[i] - Cm[i]) / (2 * delta);
    const double part = fdCells.norm();
    if (part > 0.1 * Kd.col(j).norm()) {
      contactWorst = std::max(contactWorst, (Kd.col(j) - fd).norm() / part);
      contactCols++;
    }
  }
  std::printf("  P%d %s mu %.1f: t = %.4f, %d active points (%d sticking, %d slipping), worst column %.2e, "
              "relative to the contact part %.2e (%d columns)\n",
              c.order, c.law == ContactLawType::Halo ? "halo" : "linear", c.mu, t, active, sticking, slipping, worst,
              contactWorst, contactCols);
  // δ = 1e-7 max|u|: truncation ~(δ/t_halo)² < 1e-10 and round-off ~1e-9 per column; 1e-6 is the
  // 2D tests' requirement (tests/unit/solver_tangent.cc, solver_friction.cc).
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(contactWorst, 1e-6);
  EXPECT_GT(contactCols, 0);  // columns where contact is at least a tenth: the term is really tested
}

INSTANTIATE_TEST_SUITE_P(Sphere, ContactTangent3D,
                         ::testing::Values(Case{1, ContactLawType::Halo, 0.0}, Case{2, ContactLawType::Halo, 0.0},
                                           Case{2, ContactLawType::Linear, 0.0}, Case{2, ContactLawType::Halo, 0.3}),
                         Name);
