// Contact patch test for particle-particle contact (contact/ParticleContact: two half-passes of
// Gauss-point-to-segment, with the unbiased weighting -contact_weighting unbiased: each surface
// integrates its own traction). The balanced weighting (the default, exact action = reaction)
// integrates the master's reaction at the slave's points and does not pass this test on
// non-matching meshes (measured 2.1 % in σyy and 6.6 % in the nodal pressure with P2, 1.4 % and
// 10 % with P1); see the Settings comment in contact/ParticleContact.hh.
//
// Two equal elastic blocks 1 x 0.5 mm (RectangleMesher, unstructured) are stacked with a flat
// interface at y = 0 and squeezed between two frictionless rigid platens (top moving down by
// 0.2 % of the stack height, bottom fixed). The blocks' meshes do not match: the upper block has
// h = 0.05, the lower h = 0.085 (ratio 1.7, Frontal-Delaunay), so the interface nodes of the two
// sides do not coincide and the master faces' element boundaries fall between slave Gauss points.
//
// The exact solution is a homogeneous state, σyy = −p uniform in both blocks and along the
// interface: with ν = 0 there is no lateral expansion at all; with ν ≠ 0 the blocks (same
// material, same width) expand laterally by the same amount, which the frictionless platens and
// interface do not resist. P1 and P2 triangles represent that linear displacement field exactly,
// so any non-uniformity of the computed pressure is the contact discretization's own error: a
// node-to-segment scheme on P2 faces (equal penalty per node against the 1/6, 2/3, 1/6 consistent
// nodal loads) or a one-pass scheme on non-matching meshes (master loads integrated at the slave's
// points) produces pressure oscillations along the interface of several per cent or more.
//
// Measures (both must be uniform within 1 %):
//  (a) σyy at every Gauss point of every cell touching the interface, in both blocks, against the
//      mean pressure the top platen transmits, σ̄ = F_top,y / a. The bulk stress next to the
//      interface is what the contact tractions produce; it shows a traction error directly.
//  (b) the contact pressure p(x) of the penalty law at the interface (nodal values, each the
//      largest over the Gauss points of the faces sharing the node: ParticleContact::nodalPressure),
//      against |σ̄|: in the uniform state the gap, hence p, is the same at every contact Gauss point
//      of both half-passes, so every nodal value equals |σ̄| (to the penetration's share, see
//      below); an oscillating gap shows here even where the bulk smooths it out.
//
// Tolerance 1 % (the requirement): the exact solution is uniform and lies in the FE space, the only
// other error sources are the regularizing springs (relative 1e-8) and the Newton tolerance
// (relative 1e-9), so a contact discretization error of 1 % cannot hide. σ̄ is the pressure the
// platen actually transmits (it already contains the three penetrations, 1.5 % of the travel), so
// it is the right reference for both measures. Control (same test, both blocks h = 0.05, matching
// meshes): both measures 4e-9.
#include "PetscTestMain.hh"
#include "meshing/RectangleMesher.hh"
#include "solver_support.hh"

#include <algorithm>
#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

constexpr double kA = 1.0, kB = 0.5;             // block width and height (mm)
// Element sizes, ratio 1.7: 20 faces along the interface above, 12 below.
constexpr double kHUpper = 0.05, kHLower = 0.085;
constexpr double kSqueeze = 0.002;                // top platen travel: 0.2 % of the stack height

struct PatchCase {
  int order;
  double nu;
};

void PrintTo(const PatchCase &c, std::ostream *os) { *os << "P" << c.order << " nu " << c.nu; }

std::string PatchName(const ::testing::TestParamInfo<PatchCase> &info)
{
  return "P" + std::to_string(info.param.order) + (info.param.nu == 0.0 ? "_nu0" : "_nu03");
}

std::string PatchOptions(const PatchCase &c)
{
  std::ostringstream o;
  o.precision(17);
  const double W = 1.5 * kA;
  // The radii (b/2: the blocks' circles just touch) serve the scene's overlap check and the
  // regularization length scale only; the particles are the block meshes.
  o << "-particles_layout list -particles_centers 0," << 0.5 * kB << ",0," << -0.5 * kB
    << " -particles_radii " << 0.5 * kB << " -particles_material block -mat_block_model elastic"
    << " -mat_block_E " << kE << " -mat_block_nu " << c.nu << " -mat_block_density 7.8e-9"
    << " -mesh_h_surface " << kHUpper << " -mesh_h_interior " << kHUpper << " -mesh_order "
    << c.order << " -kinematics small -rigid_bodies top,bottom"
    << " -rigid_top_segment " << W << "," << kB << "," << -W << "," << kB
    << " -rigid_top_normal 0,-1 -rigid_top_times 0,1 -rigid_top_uy 0," << -kSqueeze
    << " -rigid_bottom_segment " << -W << "," << -kB << "," << W << "," << -kB
    << " -rigid_bottom_normal 0,1 -load_t_end 1 -contact_weighting unbiased";
  return o.str();
}

class ContactPatch : public ::testing::TestWithParam<PatchCase> {};

// Requirement: across the flat interface of two blocks with non-matching meshes, the transmitted
// contact pressure is uniform within 1 % (σyy of the cells at the interface and the contact
// pressure at the interface nodes), for P2 and P1 triangles.
TEST_P(ContactPatch, PressureUniformAcrossNonMatchingInterface)
{
  const PatchCase &c = GetParam();
  ScopedOptions options(PatchOptions(c).c_str());
  Scene scene;
  scene.name = "contact_patch";
  ASSERT_EQ(scene.setFromOptions(PETSC_COMM_SELF), 0);
  ASSERT_EQ(scene.particles.size(), 2u);
  RunSettings settings;
  ASSERT_EQ(settings.setFromOptions(PETSC_COMM_SELF, scene), 0);
  std::string err;
  const TemplateMesh &upper = RectangleMesher::get({kA, kB, kHUpper, c.order, false}, err);
  ASSERT_GT(upper.numCells(), 0) << err;
  const TemplateMesh &lower = RectangleMesher::get({kA, kB, kHLower, c.order, false}, err);
  ASSERT_GT(lower.numCells(), 0) << err;
  scene.particles[0].mesh = &upper;
  scene.particles[1].mesh = &lower;
  Model<2> model;
  ASSERT_EQ(model.setup(PETSC_COMM_SELF, scene, settings.model()), 0);
  ASSERT_TRUE(model.particleContact().active());

  ImplicitRun<2> solver;
  LoadSettings ld = settings.load;
  ld.t_end = 1.0, ld.dt = 0.1, ld.dt_min = 1e-8, ld.dt_max = 0.5;
  ASSERT_EQ(solver.setup(&model, ld, kE * kA), 0);
  PetscErrorCapture capture;
  const PetscErrorCode ierr =
      solver.run([&](const SolverStats &) -> PetscErrorCode { return 0; });
  ASSERT_EQ(ierr, 0) << capture.message();
  ASSERT_NEAR(model.committedTime(), 1.0, 1e-12);

  // Refresh the trial state (Gauss-point stresses, contact pressures) at the accepted solution.
  Eigen::VectorXd u, r;
  ASSERT_EQ(ToEigen(model.committed(), u), 0);
  model.setTrialTime(model.committedTime());
  ASSERT_EQ(Residual(model, u, r), 0);
  ASSERT_TRUE(model.admissible());
  ASSERT_GT(model.particleContactResult().active, 0);

  const double Ftop = model.bodyForce()[0](1), Fbot = model.bodyForce()[1](1);
  const double sbar = Ftop / kA;  // mean σyy (compression negative; top fy < 0)
  ASSERT_LT(sbar, 0.0);
  // Global balance of the platens: the solve's tolerance (1e-9 relative) over the ~10³ nodes.
  EXPECT_NEAR(Ftop + Fbot, 0.0, 1e-6 * std::abs(Ftop));

  const Discretization<2> &disc = model.disc();
  const std::vector<double> &X = disc.X();
  const int nen = disc.nodesPerCell(), nqp = disc.quadraturePoints(), nc = disc.numCells();
  auto onInterface = [&](int n) { return X[2 * n + 1] == 0.0; };  // exact: block sides are bitwise

  // (a) σyy of the cells touching the interface.
  double worstS = 0.0;
  int cells[2] = {0, 0}, points = 0;
  for (int e = 0; e < nc; ++e) {
    bool touches = false;
    for (int a = 0; a < nen; ++a) touches = touches || onInterface(disc.cellNodes()[(size_t)e * nen + a]);
    if (!touches) continue;
    cells[disc.cellParticle()[e]]++;
    for (int q = 0; q < nqp; ++q) {
      const double syy = model.cells().points().stress[((size_t)e * nqp + q) * 6 + 1];
      worstS = std::max(worstS, std::abs(syy / sbar - 1.0));
      points++;
    }
  }
  ASSERT_GT(cells[0], 10);
  ASSERT_GT(cells[1], 5);

  // (b) the contact pressure at the interface nodes.
  std::vector<double> p(disc.numNodes(), 0.0);
  model.particleContact().nodalPressure(p);
  double worstP = 0.0, pmin = 1e300, pmax = 0.0;
  int nodes[2] = {0, 0};
  for (int n = 0; n < disc.numNodes(); ++n) {
    if (!onInterface(n)) continue;
    nodes[disc.nodeParticle()[n]]++;
    worstP = std::max(worstP, std::abs(p[n] / -sbar - 1.0));
    pmin = std::min(pmin, p[n]), pmax = std::max(pmax, p[n]);
  }
  ASSERT_GT(nodes[0], nodes[1]);  // the finer mesh has more interface nodes: non-matching

  std::printf("P%d nu %.1f: %d dofs, mean pressure %.4f MPa (E' strain %.1f), platen imbalance %.2e; "
              "interface cells %d + %d (%d Gauss points): worst |syy/mean - 1| %.3e; interface nodes "
              "%d + %d: contact pressure %.4f..%.4f, worst |p/mean - 1| %.3e; %d steps\n",
              c.order, c.nu, disc.numDofs(), -sbar, kE / (1 - c.nu * c.nu) * kSqueeze / (2 * kB),
              std::abs(Ftop + Fbot) / std::abs(Ftop), cells[0], cells[1], points, worstS, nodes[0],
              nodes[1], pmin, pmax, worstP, solver.stats().steps);
  EXPECT_LT(worstS, 0.01);
  EXPECT_LT(worstP, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Patch, ContactPatch,
                         ::testing::Values(PatchCase{2, 0.0}, PatchCase{2, 0.3}, PatchCase{1, 0.0},
                                           PatchCase{1, 0.3}),
                         PatchName);

}  // namespace
