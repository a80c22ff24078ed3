// Particle–particle contact in 3D (contact/ParticleContact.cc on TriangleFace.hh and
// TriangleContactPair.hh) through the whole Model<3>:
//
// (i)  Tangent: two spheres pressed into each other and against two platens; the assembled tangent
//      against central finite differences of the residual (P1/P2, halo/linear law, with and
//      without Coulomb friction between the spheres, sticking and slipping points both present).
// (ii) The kink between neighbouring P2 faces of a meshed sphere, which the face-own master
//      normal of TriangleContactPair.hh relies on being small.
#include "PetscTestMain.hh"
#include "contact/TriangleContactPair.hh"
#include "solver_sphere_support.hh"
#include "solver_support.hh"

#include <cstdio>
#include <map>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

struct SphereScene {
  explicit SphereScene(const std::string &opts) : options(opts.c_str())
  {
    scene.name = "unit";
    ierr = scene.setFromOptions(PETSC_COMM_SELF);
    if (!ierr) ierr = settings.setFromOptions(PETSC_COMM_SELF, scene);
    if (!ierr) ierr = model.setup(PETSC_COMM_SELF, scene, settings.model());
  }
  ScopedOptions options;
  Scene scene;
  RunSettings settings;
  Model<3> model;
  PetscErrorCode ierr = 0;
};

// (i) Tangent against finite differences, the 3D counterpart of unit.solver_particle_contact's
// two-disc test. Two spheres of radius 1 (particle 0 centred at (0,0,−1), particle 1 at (0,0,1))
// touch at the origin; platens at z = ±2. The checked state, particle by particle:
//   u = G (X − c_k) ± (slide, ½ slide, −δ) ∓ flat·w(z)·(x² + y²)/2 e_z + noise,
// G a 3 % compression with shear, δ moving the spheres into each other (overlap 0.4 t at the
// origin, t the halo), the flattening (β = 0.9, weighted by exp(−(z/0.4)²)) widening the patch,
// noise 1e-3 h per dof. Friction (μ = 0.5): history from commits u = 0 (t = 0) and u1 (t = 1);
// the trial state adds a small slide so the patch centre sticks and its rim slips. A state is
// accepted only if random perturbations of 100 δ (δ the FD step) leave the particle contact's
// signature (active points, their master faces, stick/slip states) unchanged and every platen gap
// is 100 δ from zero; each FD evaluation must then still see that signature.
struct TCase {
  int order;
  const char *law;
  bool friction;
};

void PrintTo(const TCase &c, std::ostream *os) { *os << "P" << c.order << " " << c.law << (c.friction ? " friction" : ""); }

std::string TName(const ::testing::TestParamInfo<TCase> &info)
{
  return "P" + std::to_string(info.param.order) + "_" + info.param.law + (info.param.friction ? "_friction" : "");
}

constexpr double kStrain = 0.03, kEps = 1e-7, kMuP = 0.5, kFlat = 0.9;

std::string TwoSphereOptions(const TCase &c, double h, bool friction)
{
  const double t = 0.1 * h, travel = 2 * kStrain + 0.2 * t + 0.5 * t;
  std::ostringstream o;
  o.precision(17);
  o << "-dimension 3 -particles_layout list -particles_centers 0,0,-1,0,0,1 -particles_radii 1"
    << " -particles_material steel -mat_steel_model elastic -mat_steel_E " << kE << " -mat_steel_nu " << kNu
    << " -mat_steel_density 7.8e-9 -mesh_h_surface " << h << " -mesh_h_interior " << h << " -mesh_order " << c.order
    << " -kinematics small -contact_law " << c.law << " -solver_regularization 1e-8 -rigid_bodies top,bottom"
    << " -rigid_top_rectangle -8,-8,2,8,-8,2,-8,8,2 -rigid_top_normal 0,0,-1 -rigid_top_times 0,1,2 -rigid_top_uz 0,"
    << -travel << "," << -2 * travel << " -rigid_bottom_rectangle -8,-8,-2,-8,8,-2,8,-8,-2 -rigid_bottom_normal 0,0,1"
    << " -rigid_bottom_times 0,1,2 -rigid_bottom_uz 0," << travel << "," << 2 * travel;
  if (friction) o << " -contact_friction " << kMuP;
  return o.str();
}

Eigen::VectorXd SphereState(const Model<3> &model, const Eigen::Matrix3d &G, double delta, double slide, double flat,
                            double noise, unsigned seed)
{
  const std::vector<double> &X = model.disc().X();
  const std::vector<int> &np = model.disc().nodeParticle();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd u(X.size());
  for (size_t k = 0; k < np.size(); ++k) {
    const double s = np[k] == 1 ? 1.0 : -1.0;
    const Eigen::Vector3d x(X[3 * k], X[3 * k + 1], X[3 * k + 2]);
    const Eigen::Vector3d d = G * (x - Eigen::Vector3d(0.0, 0.0, s));
    const double w = std::exp(-std::pow(x(2) / 0.4, 2));  // flattening near z = 0 only
    u(3 * k) = d(0) + s * slide + noise * U(rng);
    u(3 * k + 1) = d(1) + 0.5 * s * slide + noise * U(rng);
    u(3 * k + 2) = d(2) - s * delta - s * 0.5 * flat * w * (x(0) * x(0) + x(1) * x(1)) + noise * U(rng);
  }
  return u;
}

double MinAbsPlatenGap(const Model<3> &model, const Eigen::VectorXd &u)
{
  const SurfaceMesh &S = model.disc().surface();
  std::vector<double> x(model.disc().X());
  for (size_t i = 0; i < x.size(); ++i) x[i] += u(i);
  double m = 1e30;
  for (int f = 0; f < S.numFaces(); ++f)
    for (int q = 0; q < S.nqp; ++q) {
      Eigen::Vector3d xq = Eigen::Vector3d::Zero();
      for (int a = 0; a < S.nfn; ++a)
        xq += S.N[(size_t)q * S.nfn + a] * Eigen::Map<const Eigen::Vector3d>(&x[3 * S.faceNodes[(size_t)f * S.nfn + a]]);
      for (const RigidBody<3> &b : model.bodies()) {
        double g;
        if (b.gap(xq, model.trialTime(), g)) m = std::min(m, std::abs(g));
      }
    }
  return m;
}

class SphereTangentFD : public ::testing::TestWithParam<TCase> {
 protected:
  void build(double h)
  {
    const TCase &c = GetParam();
    sm_ = std::make_unique<SphereScene>(TwoSphereOptions(c, h, c.friction));
    ASSERT_EQ(sm_->ierr, 0);
    if (c.friction) {
      sm0_ = std::make_unique<SphereScene>(TwoSphereOptions(c, h, false));
      ASSERT_EQ(sm0_->ierr, 0);
    }
    Model<3> &model = sm_->model;
    ASSERT_TRUE(model.particleContact().active());
    ASSERT_EQ(model.particleContact().friction(), c.friction);
    const double t = 0.1 * h;
    const int n = model.disc().numDofs();
    Eigen::Matrix3d G1, G2;
    G1 << 0.4 * kStrain, 0.1 * kStrain, 0.2 * kStrain, -0.1 * kStrain, 0.3 * kStrain, 0.0, 0.1 * kStrain,
        0.05 * kStrain, -kStrain;
    G2 << 1e-3, 0.0, 0.0, 0.0, 5e-4, 0.0, 5e-4, 2e-4, 0.0;  // zero third column: vanishes at the contact point
    const Eigen::VectorXd u1 = SphereState(model, G1, kStrain + 0.2 * t, 0.1 * kStrain, kFlat, 1e-3 * h, 12345);
    if (c.friction) {
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      for (SphereScene *s : {sm_.get(), sm0_.get()}) {
        ASSERT_EQ(Commit(s->model, zero, 0.0), 0);
        ASSERT_EQ(Commit(s->model, u1, 1.0), 0);
      }
    }
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    bool found = false;
    Eigen::VectorXd r;
    const std::vector<double> slides = c.friction ? std::vector<double>{0.04, 0.03, 0.05, 0.02, 0.06, 0.015, 0.08, 0.01}
                                                  : std::vector<double>{0.0};
    for (double slide2 : slides) {
      for (unsigned seed : {777u, 778u, 779u}) {
        u_ = u1 + SphereState(model, G2, 0.0, slide2 * t, 0.0, 1e-3 * h, seed);
        scale_ = u_.cwiseAbs().maxCoeff();
        const double delta = kEps * scale_;
        for (double time : {1.0, 0.98, 1.02, 0.96, 1.04, 0.94, 1.06}) {
          model.setTrialTime(time);
          if (MinAbsPlatenGap(model, u_) < 100 * delta) continue;
          ASSERT_EQ(Residual(model, u_, r), 0);
          if (!model.admissible()) continue;
          const auto &res = model.particleContactResult();
          active_ = res.active, sticking_ = res.sticking, slipping_ = res.slipping, signature_ = res.signature;
          if (active_ < 4 || (c.friction && (sticking_ < 2 || slipping_ < 2))) break;
          bool robust = true;
          for (int k = 0; k < 4 && robust; ++k) {
            Eigen::VectorXd w(n);
            for (int i = 0; i < n; ++i) w(i) = 100 * delta * U(rng);
            ASSERT_EQ(Residual(model, u_ + w, r), 0);
            robust = model.particleContactResult().signature == signature_;
          }
          if (!robust) continue;
          found = true;
          break;
        }
        if (found) break;
      }
      if (found) break;
    }
    ASSERT_TRUE(found) << "no safe state (last: active " << active_ << ", sticking " << sticking_ << ", slipping "
                       << slipping_ << ")";
    ASSERT_EQ(Residual(model, u_, r), 0);
    ASSERT_GT(model.contactResult().bodyForce[0].norm(), 0.0);
    ASSERT_GT(model.contactResult().bodyForce[1].norm(), 0.0);
    ASSERT_EQ(Tangent(model, u_, &K_), 0);
    // The same state with the top sphere moved 4 mm sideways: everything but the particle contact.
    Eigen::VectorXd shifted = u_;
    for (int k = 0; k < n / 3; ++k)
      if (model.disc().nodeParticle()[k] == 1) shifted(3 * k) += 4.0;
    ASSERT_EQ(Tangent(model, shifted, &Kfar_), 0);
    ASSERT_EQ(model.particleContactResult().active, 0);
    if (c.friction) {
      sm0_->model.setTrialTime(model.trialTime());
      ASSERT_EQ(Tangent(sm0_->model, u_, &K0_), 0);
    }
    std::printf("  state at t = %.2f: %d active particle-contact points (%d sticking, %d slipping), %d dofs\n",
                model.trialTime(), active_, sticking_, slipping_, n);
  }
  void TearDown() override
  {
    for (Mat *A : {&K_, &Kfar_, &K0_})
      if (*A) MatDestroy(A);
  }
  Eigen::VectorXd centralDifference(const Eigen::VectorXd &v, double delta)
  {
    Eigen::VectorXd rp, rm;
    Model<3> &model = sm_->model;
    EXPECT_EQ(Residual(model, u_ + delta * v, rp), 0);
    EXPECT_EQ(model.particleContactResult().signature, signature_) << "the + perturbation switched a point";
    EXPECT_EQ(Residual(model, u_ - delta * v, rm), 0);
    EXPECT_EQ(model.particleContactResult().signature, signature_) << "the − perturbation switched a point";
    return (rp - rm) / (2 * delta);
  }

  std::unique_ptr<SphereScene> sm_, sm0_;
  Eigen::VectorXd u_;
  Mat K_ = nullptr, Kfar_ = nullptr, K0_ = nullptr;
  double scale_ = 0.0;
  int active_ = 0, sticking_ = 0, slipping_ = 0;
  std::uint64_t signature_ = 0;
};

}  // namespace

// Requirement: K v equals the central-difference derivative of R along random directions v, with
// 3D particle–particle contact (and friction) active (relative difference < 1e-6).
TEST_P(SphereTangentFD, MatchesFiniteDifferencesAlongRandomDirections)
{
  build(GetParam().order == 1 ? 0.25 : 0.4);
  if (HasFatalFailure()) return;
  const int n = (int)u_.size();
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double delta = kEps * scale_;
  double worst = 0.0, share = 0.0, fshare = 0.0;
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = U(rng);
    v /= v.cwiseAbs().maxCoeff();
    const Eigen::VectorXd Kv = Apply(K_, v), fd = centralDifference(v, delta);
    worst = std::max(worst, (Kv - fd).norm() / Kv.norm());
    share = std::max(share, (Kv - Apply(Kfar_, v)).norm() / Kv.norm());
    if (K0_) fshare = std::max(fshare, (Kv - Apply(K0_, v)).norm() / Kv.norm());
  }
  std::printf("P%d %s%s: particle-contact share of Kv %.2e, friction share %.2e, worst FD difference %.3e\n",
              GetParam().order, GetParam().law, GetParam().friction ? " friction" : "", share, fshare, worst);
  // As in 2D: δ = 1e-7 max|u| makes truncation ~(δ/t)² < 1e-12 and round-off ~1e-9, so 1e-6 has
  // three orders of margin; the contact (and friction) parts must be > 1e-3 of Kv for the
  // comparison to see them.
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(share, 1e-3);
  if (GetParam().friction) EXPECT_GT(fshare, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(ParticleContact3D, SphereTangentFD,
                         ::testing::Values(TCase{1, "halo", false}, TCase{1, "linear", false}, TCase{2, "halo", false},
                                           TCase{2, "linear", false}, TCase{1, "halo", true}, TCase{1, "linear", true},
                                           TCase{2, "halo", true}, TCase{2, "linear", true}),
                         TName);

// Requirement: neighbouring P2 faces of a meshed sphere meet at kinks far below the 2D smoothing
// angle (30°), so a point switching master faces changes its normal by little: the largest angle
// between the two faces' normals along a shared edge, at h = R/10, is below 1°, and it falls as
// O(h²) (P2 faces are C⁰ quadratic interpolants, normal error O(h²)).
TEST(ParticleContact3D, KinksBetweenP2FacesAreSmall)
{
  double previous = 0.0;
  for (double h : {0.2, 0.1}) {
    Discretization<3> disc;
    ASSERT_EQ(CreateSphere(1.0, h, 2, disc, 0.3), 0);
    const SurfaceMesh &S = disc.surface();
    const std::vector<double> &X = disc.X();
    // Normal of face f at barycentric point (s, r).
    auto normal = [&](int f, double s, double r) {
      double xf[6][3], p[3], t0[3], t1[3], N[6];
      for (int b = 0; b < 6; ++b)
        for (int d = 0; d < 3; ++d) xf[b][d] = X[3 * S.faceNodes[(size_t)f * 6 + b] + d];
      TriangleShape<6>::map(s, r, xf, p, t0, t1, N);
      return Eigen::Vector3d(Eigen::Vector3d(t0[0], t0[1], t0[2]).cross(Eigen::Vector3d(t1[0], t1[1], t1[2]))).normalized();
    };
    // Edges by their corner pair: (face, local edge). Edge e runs from corner e to corner e + 1.
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
    for (int f = 0; f < S.numFaces(); ++f)
      for (int e = 0; e < 3; ++e) {
        const int a = S.faceNodes[(size_t)f * 6 + e], b = S.faceNodes[(size_t)f * 6 + (e + 1) % 3];
        edges[{std::min(a, b), std::max(a, b)}].push_back({f, e});
      }
    // Barycentric (s, r) of points along local edge e at parameter u in [0, 1], from corner e.
    const double corner[3][2] = {{0, 0}, {1, 0}, {0, 1}};
    auto along = [&](int e, double u, bool reversed, double *sr) {
      const double v = reversed ? 1.0 - u : u;
      for (int i = 0; i < 2; ++i) sr[i] = (1 - v) * corner[e][i] + v * corner[(e + 1) % 3][i];
    };
    double worst = 0.0;
    for (const auto &[key, fe] : edges) {
      ASSERT_EQ(fe.size(), 2u) << "a closed surface: every edge has two faces";
      const int f0 = fe[0].first, e0 = fe[0].second, f1 = fe[1].first, e1 = fe[1].second;
      const bool rev = S.faceNodes[(size_t)f0 * 6 + e0] != S.faceNodes[(size_t)f1 * 6 + e1];
      for (double u : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        double a[2], b[2];
        along(e0, u, false, a);
        along(e1, u, rev, b);
        worst = std::max(worst, std::acos(std::min(1.0, normal(f0, a[0], a[1]).dot(normal(f1, b[0], b[1])))));
      }
    }
    const double deg = worst * 180.0 / M_PI;
    std::printf("  h = %.2f R: largest kink between P2 faces %.3f deg\n", h, deg);
    if (h == 0.1) {
      EXPECT_LT(deg, 1.0);
      // Halving h: O(h²) predicts a quarter; unstructured meshes scatter, so at most half.
      EXPECT_LT(deg, 0.5 * previous);
    }
    previous = deg;
  }
}
