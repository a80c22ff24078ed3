// Homogeneous plane-strain compression of a J2 block with linear hardening, at finite strain, against
// the closed-form Kirchhoff-stress / log-strain relation (issue 29, item 1).
//
// Requirement: a block squeezed between frictionless platens to 40% height reduction (log strain
// 0.51) carries, at every step, the platen force that the closed form of J2 plasticity with
// σy = σy0 + H ε̄p gives for its measured height, within 0.5%, on the elastic and on the plastic
// branch.
//
// Scene: the block [-0.5, 0.5]² mm (RectangleMesher, structured P2, h = 0.25, through
// ParticleDesc::mesh) between the fixed platen `bottom` and the platen `top`, both frictionless
// and wide enough for the block's lateral growth (to 1.67 mm). `top` moves down by 0.001 mm over
// t ∈ [0, 0.1] (elastic: 83% of the yield strain) and then to 0.4 mm at t = 1. Material: the hard
// ductile particle of Table 1 (E 2e5, ν 0.3, σy0 240, H 500). Frictionless platens leave the
// state homogeneous (uniform pressure on flat faces is balanced exactly by a uniform stress, a
// field the P2 space holds), so the mesh does not matter and any error is the constitutive
// update's or the contact's. Regularisation 1e-8 holds the block's free x translation (its force
// is 1e-8 of the elastic one).
//
// Closed form (derived here). The principal axes are fixed (x lateral and free, y loaded, z plane
// strain), so the multiplicative model with Hencky elasticity and the exponential-map return
// (materials/VonMises.hh) is, in principal log strains, exactly the small-strain model:
// εe = ε − εp, τ = λ tr(εe) 1 + 2G εe (τ the Kirchhoff stress), dεp = dε̄ (3/2) s/q.
// Log strains ε1 = ln(w/w0) (free), ε2 = −e with e = ln(h0/h) > 0, ε3 = 0; stresses τ1 = 0,
// τ2 < 0, τ3.
//  - Elastic branch: εe3 = 0 gives τ3 = ν τ2 and τ2 = −E e/(1 − ν²) (exact in log strain);
//    q² = τ2² + τ3² − τ2 τ3 = τ2² (1 − ν + ν²), so yield at |τ2| = σy0/√(1 − ν + ν²),
//    e_y = (1 − ν²) σy0 / (E √(1 − ν + ν²)) = 1.21e-3.
//  - Plastic branch: with m = 2τ3 − τ2 (3 s3), q² = (3τ2² + m²)/4, and the constraint
//    dεe3 = −dεp3 reads (dm/2 + (1/2 − ν) dτ2)/E = −dε̄ m/(2q): m relaxes from (2ν − 1)τ2 at
//    yield to |m| ~ (1 − 2ν) H q/E ≈ 1e-3 q within a plastic strain of order q/E. With m = 0:
//    τ3 = τ2/2, q = (√3/2)|τ2|, dεp2 = −(√3/2) dε̄, so
//      |τ2| = (2/√3)(σy0 + H ε̄),   e = |εe2| + |εp2|,   |εe2| = (τ2 − ν τ3)/E = |τ2|(1 − ν/2)/E,
//    and eliminating ε̄ = (2/√3)(e − |τ2|(1 − ν/2)/E):
//      |τ2|(e) = (2/√3) (σy0 + (2/√3) H e) / (1 + (4/3)(1 − ν/2) H/E),
//    the plane-strain yield stress (2/√3)σy0 and hardening (4/3)H. What the m = 0 form leaves out
//    is the plastic strain the relaxing m adds during the transition: an independent fine
//    integration of the rate equations (radial return over 2e5 strain increments of 3e-6, in
//    Python, not compax) puts the closed form 3.0e-4 to 3.2e-4 above the exact relation for
//    e ≥ 0.006, and up to 1.6% above it inside the transition (e_y < e < 0.003). The plastic
//    branch is therefore checked from e = 0.01 on (8 e_y), the elastic one up to e_y. (Measured:
//    compax lies 3.07e-4 to 3.20e-4 below the closed form on the plastic branch, as the exact
//    relation does, and 5e-9 off it on the elastic one.)
//  - Force: the platen force per unit thickness is F = |σ2| w with σ2 = τ2/J and, plane strain,
//    J = (w h)/(w0 h0): F = |τ2| w0 h0/h exactly, whatever the elastic volume change. The test
//    measures h from the block's nodes (the platens' penalty penetration is not strain) and
//    compares |τ2|_FE = F h/(w0 h0) with |τ2|(e).
// Tolerance 0.5% (the issue's): the closed form is exact to 0.03% on the branches checked, and
// the FE state is homogeneous, so the tolerance bounds the return map's time-discretisation error
// (load steps ≤ 0.01 in e) and the contact's. Measured with bench/mutations.py: a +5% hardening
// modulus moves the stress by up to 2.7%, +3% yield stress by up to 2.9%, +5% Young's modulus the
// elastic branch by 5.0%; each fails the test.
//
// Mutations (bench/mutations.py): options in the environment variable COMPAX_MUTATION_OPTIONS are
// appended to the scene's (solver_support.hh, MutationOptions), the reference above is unchanged.
#include "PetscTestMain.hh"
#include "meshing/RectangleMesher.hh"
#include "solver_support.hh"

#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kW0 = 1.0, kH0 = 1.0, kMeshH = 0.25;
constexpr double kBlockE = 2.0e5, kBlockNu = 0.3, kSy0 = 240.0, kHard = 500.0;
constexpr double kElasticTravel = 1e-3, kTravel = 0.4;

// The scene; with `die`, frictionless walls `left` and `right` at x = ±w0/2 hold the block's sides
// (the die test below), and the top platen travels `travel` in all.
std::string BlockOptions(bool die = false, double travel = kTravel)
{
  std::ostringstream o;
  o.precision(17);
  const double yb = -0.5 * kH0, yt = 0.5 * kH0, xl = -0.5 * kW0, xr = 0.5 * kW0;
  o << "-particles_layout list -particles_centers 0,0 -particles_radii " << 0.5 * std::hypot(kW0, kH0)
    << " -particles_material work -mat_work_model von_mises -mat_work_E " << kBlockE
    << " -mat_work_nu " << kBlockNu << " -mat_work_density 7.9e-9 -mat_work_yield_stress " << kSy0
    << " -mat_work_hardening_modulus " << kHard << " -mesh_h_surface " << kMeshH
    << " -mesh_h_interior " << kMeshH << " -mesh_order 2 -kinematics finite -solver_regularization 1e-8"
    << " -rigid_bodies top,bottom" << (die ? ",left,right" : "")
    << " -rigid_top_segment -3," << yt << ",3," << yt << " -rigid_top_normal 0,-1"
    << " -rigid_top_times 0,0.1,1 -rigid_top_uy 0," << -kElasticTravel << "," << -travel
    << " -rigid_bottom_segment -3," << yb << ",3," << yb << " -rigid_bottom_normal 0,1";
  if (die)
    o << " -rigid_left_segment " << xl << "," << yb - 0.1 << "," << xl << "," << yt + 0.1
      << " -rigid_left_normal 1,0 -rigid_right_segment " << xr << "," << yt + 0.1 << "," << xr << ","
      << yb - 0.1 << " -rigid_right_normal -1,0 -contact_penalty 100";
  o << " -load_t_end 1" << MutationOptions();
  return o.str();
}

// |τ2| of the closed form above at log strain e = ln(h0/h), and the yield strain.
double YieldStrain()
{
  return (1 - kBlockNu * kBlockNu) * kSy0 / (kBlockE * std::sqrt(1 - kBlockNu + kBlockNu * kBlockNu));
}

double ClosedFormStress(double e)
{
  if (e <= YieldStrain()) return kBlockE * e / (1 - kBlockNu * kBlockNu);
  const double c = 2.0 / std::sqrt(3.0);
  return c * (kSy0 + c * kHard * e) / (1 + 4.0 / 3.0 * (1 - 0.5 * kBlockNu) * kHard / kBlockE);
}

TEST(PlaneStrainBlock, FollowsTheClosedFormJ2RelationTo40PercentCompression)
{
  std::string err;
  const TemplateMesh &mesh = RectangleMesher::get({kW0, kH0, kMeshH, 2, true}, err);
  ASSERT_GT(mesh.numCells(), 0) << err;
  SceneModel sm(BlockOptions(), [&](Scene &s) {
    s.particles[0].mesh = &mesh;
    return PetscErrorCode(0);
  });
  ASSERT_EQ(sm.ierr, 0);
  Model<2> &model = sm.model;

  // Top and bottom face nodes (exactly on y = ±h0/2 in the mesh).
  const std::vector<double> &X = model.disc().X();
  std::vector<int> top, bottom;
  for (int n = 0; n < model.disc().numNodes(); ++n) {
    if (X[2 * n + 1] == 0.5 * kH0) top.push_back(n);
    if (X[2 * n + 1] == -0.5 * kH0) bottom.push_back(n);
  }
  ASSERT_GE(top.size(), 5u);
  ASSERT_EQ(top.size(), bottom.size());

  ImplicitRun<2> solver;
  LoadSettings ld = sm.settings.load;
  ld.t_end = 1.0, ld.dt = 1e-3, ld.dt_min = 1e-8, ld.dt_max = 0.01;
  ASSERT_EQ(solver.setup(&model, ld, kBlockE * kH0), 0);
  struct Step {
    double t, e, tau, ref, spread;
  };
  std::vector<Step> steps;
  PetscErrorCapture capture;
  const PetscErrorCode ierr = solver.run([&](const SolverStats &) -> PetscErrorCode {
    const PetscScalar *u;
    PetscFunctionBeginUser;
    PetscCall(VecGetArrayRead(model.committed(), &u));
    double yt = 0.0, yb = 0.0, ytMin = 1e300, ytMax = -1e300;
    for (int n : top) {
      const double y = X[2 * n + 1] + u[2 * n + 1];
      yt += y, ytMin = std::min(ytMin, y), ytMax = std::max(ytMax, y);
    }
    for (int n : bottom) yb += X[2 * n + 1] + u[2 * n + 1];
    PetscCall(VecRestoreArrayRead(model.committed(), &u));
    yt /= top.size(), yb /= bottom.size();
    Step s;
    s.t = model.committedTime();
    const double h = yt - yb;
    s.e = std::log(kH0 / h);
    const double F = -model.bodyForce()[0](1);  // the top platen's push on the block (N/mm)
    s.tau = F * h / (kW0 * kH0);
    s.ref = ClosedFormStress(s.e);
    s.spread = (ytMax - ytMin) / h;  // a homogeneous state keeps the top face flat
    steps.push_back(s);
    PetscFunctionReturn(0);
  });
  ASSERT_EQ(ierr, 0) << capture.message();
  ASSERT_FALSE(steps.empty());
  ASSERT_NEAR(steps.back().t, 1.0, 1e-12);

  const double ey = YieldStrain();
  int elastic = 0, plastic = 0;
  double worstElastic = 0.0, worstPlastic = 0.0, worstSpread = 0.0;
  for (const Step &s : steps) {
    const double rel = s.tau / s.ref - 1.0;
    worstSpread = std::max(worstSpread, s.spread);
    if (s.e <= ey) {
      elastic++, worstElastic = std::max(worstElastic, std::abs(rel));
      EXPECT_LT(std::abs(rel), 0.005) << "elastic, e = " << s.e;
    } else if (s.e >= 0.01) {
      plastic++, worstPlastic = std::max(worstPlastic, std::abs(rel));
      EXPECT_LT(std::abs(rel), 0.005) << "plastic, e = " << s.e;
    }
  }
  for (size_t i = 0; i < steps.size(); i += std::max<size_t>(1, steps.size() / 25))
    std::printf("  t %.4f e %.5f |tau2| FE %9.3f closed form %9.3f (%+.2e)\n", steps[i].t, steps[i].e,
                steps[i].tau, steps[i].ref, steps[i].tau / steps[i].ref - 1.0);
  std::printf("  %zu steps: %d elastic (worst %.2e), %d plastic from e = 0.01 (worst %.2e); final e %.4f; top "
              "face flat to %.1e of h\n",
              steps.size(), elastic, worstElastic, plastic, worstPlastic, steps.back().e, worstSpread);
  EXPECT_GE(elastic, 5);
  EXPECT_GE(plastic, 50);
  // Beyond 30% height reduction (e = 0.357): the issue asks for "30% and beyond".
  EXPECT_GT(steps.back().e, 0.5);
  // Homogeneity: the top face stays flat to round-off of the solve (it is what makes the mesh
  // irrelevant above).
  EXPECT_LT(worstSpread, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// The one-particle cell (issue 29, item 4): the same block in a closed die, its sides held by the
// frictionless walls `left` and `right`, the top platen travelling 0.3 mm (log strain 0.36): a
// one-particle triaxial cell on the closed-die path, whose state is known in closed form.
//
// Requirement: at every step the block's stress state, read from the platen and wall forces,
// is the closed-form state of J2 with linear hardening for the block's measured strains, within
// 0.5% in the deviatoric part and in the mean of the two in-plane stresses.
//
// Closed form (derived here). Log strains ε1 = ln(w/w0) (≈ 0: only the walls' penalty
// penetration), ε2 = ln(h/h0), ε3 = 0, measured from the nodes at every step. With ε1/ε2 fixed
// the deviatoric strain keeps its direction, so the path is proportional and the radial return is
// exact for any step: with e = ε − tr(ε)/3 1 and ε_q = √(2/3 e:e),
//   elastic (3G ε_q ≤ σy0): τ = K tr(ε) 1 + 2G e;
//   plastic: q = σy0 + H ε̄ with ε̄ = ε_q − q/(3G), so q = (σy0 + H ε_q)/(1 + H/(3G)) and
//   τ = K tr(ε) 1 + (2q/(3ε_q)) e (plastic flow is isochoric, so the mean stress stays K tr(ε)).
// The path is proportional only while ε1/ε2 stays fixed, and ε1 is the walls' penalty
// penetration, which follows the pressure (K tr ε, up to 6e4 MPa): with the default penalty
// (k = E) ε1/ε2 grows from 2.7% to 3.1% and the proportional form drifts from the solution by up
// to 0.30% by the end; the scene therefore takes k = 100 E (-contact_penalty 100, a stress case
// that completes, docs/stability.md), which keeps |ε1/ε2| below 4.2e-4.
// Measured from the forces per unit thickness: τ1 = F_right w/(w0 h0) and τ2 = F_top h/(w0 h0)
// (Cauchy stress = force over the current face, times J = w h/(w0 h0)). τ3 acts on no body and is
// not measured, so the checks are on τ2 − τ1 (the deviatoric part, 2q/(3ε_q) (e2 − e1) plastic)
// and on τ1 + τ2. Tolerance 0.5% (as above): the state is homogeneous and the relation exact, so
// it bounds the contact's and the solve's errors (measured: 7.4e-6 deviatoric, 7.5e-7 in the sum,
// over 108 steps, 92 plastic, to ε2 = −0.356). At the end the pressure is K tr ε ≈ 6e4 MPa and
// q ≈ 360: the deviatoric check is what sees the hardening. Mutations (bench/mutations.py): +5% H
// moves τ2 − τ1 by up to 1.6%, +3% yield stress by 3.0%, +5% E both checks by 5.0%; each fails.
TEST(PlaneStrainBlock, ClosedDieCellFollowsTheClosedFormState)
{
  std::string err;
  const TemplateMesh &mesh = RectangleMesher::get({kW0, kH0, kMeshH, 2, true}, err);
  ASSERT_GT(mesh.numCells(), 0) << err;
  SceneModel sm(BlockOptions(true, 0.3), [&](Scene &s) {
    s.particles[0].mesh = &mesh;
    return PetscErrorCode(0);
  });
  ASSERT_EQ(sm.ierr, 0);
  Model<2> &model = sm.model;
  const std::vector<double> &X = model.disc().X();
  std::vector<int> top, bottom, left, right;
  for (int n = 0; n < model.disc().numNodes(); ++n) {
    if (X[2 * n + 1] == 0.5 * kH0) top.push_back(n);
    if (X[2 * n + 1] == -0.5 * kH0) bottom.push_back(n);
    if (X[2 * n] == -0.5 * kW0) left.push_back(n);
    if (X[2 * n] == 0.5 * kW0) right.push_back(n);
  }
  ASSERT_GE(top.size(), 5u);
  ASSERT_GE(left.size(), 5u);
  const double G = kBlockE / (2 * (1 + kBlockNu)), K = kBlockE / (3 * (1 - 2 * kBlockNu));

  ImplicitRun<2> solver;
  LoadSettings ld = sm.settings.load;
  ld.t_end = 1.0, ld.dt = 1e-3, ld.dt_min = 1e-8, ld.dt_max = 0.01;
  ASSERT_EQ(solver.setup(&model, ld, kBlockE * kH0), 0);
  struct Step {
    double t, e1, e2, dev, devRef, sum, sumRef, q;
  };
  std::vector<Step> steps;
  PetscErrorCapture capture;
  auto mean = [&](const PetscScalar *u, const std::vector<int> &nodes, int c) {
    double m = 0.0;
    for (int n : nodes) m += X[2 * n + c] + u[2 * n + c];
    return m / nodes.size();
  };
  const PetscErrorCode ierr = solver.run([&](const SolverStats &) -> PetscErrorCode {
    const PetscScalar *u;
    PetscFunctionBeginUser;
    PetscCall(VecGetArrayRead(model.committed(), &u));
    const double h = mean(u, top, 1) - mean(u, bottom, 1), w = mean(u, right, 0) - mean(u, left, 0);
    PetscCall(VecRestoreArrayRead(model.committed(), &u));
    Step s;
    s.t = model.committedTime();
    s.e1 = std::log(w / kW0), s.e2 = std::log(h / kH0);
    const double Ft = -model.bodyForce()[0](1), Fr = -model.bodyForce()[3](0);  // compressive, > 0
    const double tau1 = -Fr * w / (kW0 * kH0), tau2 = -Ft * h / (kW0 * kH0);
    // Closed form for (ε1, ε2, 0).
    const double tr = s.e1 + s.e2, d1 = s.e1 - tr / 3, d2 = s.e2 - tr / 3, d3 = -tr / 3;
    const double eq = std::sqrt(2.0 / 3.0 * (d1 * d1 + d2 * d2 + d3 * d3));
    double c = 2 * G;
    s.q = 3 * G * eq;
    if (s.q > kSy0) s.q = (kSy0 + kHard * eq) / (1 + kHard / (3 * G)), c = 2 * s.q / (3 * eq);
    s.dev = tau2 - tau1, s.devRef = c * (d2 - d1);
    s.sum = tau1 + tau2, s.sumRef = 2 * K * tr + c * (d1 + d2);
    steps.push_back(s);
    PetscFunctionReturn(0);
  });
  ASSERT_EQ(ierr, 0) << capture.message();
  ASSERT_FALSE(steps.empty());
  ASSERT_NEAR(steps.back().t, 1.0, 1e-12);
  double worstDev = 0.0, worstSum = 0.0, worstRatio = 0.0;
  int plastic = 0;
  for (const Step &s : steps) {
    const double rd = s.dev / s.devRef - 1.0, rs = s.sum / s.sumRef - 1.0;
    worstDev = std::max(worstDev, std::abs(rd)), worstSum = std::max(worstSum, std::abs(rs));
    worstRatio = std::max(worstRatio, std::abs(s.e1 / s.e2));
    plastic += s.q > kSy0 + 1e-9;
    EXPECT_LT(std::abs(rd), 0.005) << "t = " << s.t << " e2 = " << s.e2;
    EXPECT_LT(std::abs(rs), 0.005) << "t = " << s.t << " e2 = " << s.e2;
  }
  for (size_t i = 0; i < steps.size(); i += std::max<size_t>(1, steps.size() / 15))
    std::printf("  t %.4f e2 %+.5f e1 %+.2e | tau2-tau1 %9.3f closed form %9.3f (%+.2e) | tau1+tau2 %11.2f "
                "closed form %11.2f (%+.2e) | q %.2f\n",
                steps[i].t, steps[i].e2, steps[i].e1, steps[i].dev, steps[i].devRef,
                steps[i].dev / steps[i].devRef - 1.0, steps[i].sum, steps[i].sumRef,
                steps[i].sum / steps[i].sumRef - 1.0, steps[i].q);
  std::printf("  %zu steps (%d plastic): worst deviatoric %.2e, worst sum %.2e; |e1/e2| <= %.2e; final e2 %.4f\n",
              steps.size(), plastic, worstDev, worstSum, worstRatio, steps.back().e2);
  EXPECT_GE(plastic, 50);
  EXPECT_LT(steps.back().e2, -0.35);
}

}  // namespace
