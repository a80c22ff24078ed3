// Volumetric locking of the tetrahedra in plastic flow (issue "Three dimensions", item 2): the
// plastic limit load of the thick-walled cylinder of unit.solver_thick_cylinder, now meshed with
// tetrahedra: a quarter-annulus prism (a = 0.5, b = 1, one element of h = (b − a)/8 thick) with
// u_z = 0 on both z faces, which is the same plane-strain problem. Small strain, perfectly plastic
// von Mises (E 2e5, ν 0.3, σy 250, H 0). Limit analysis: p_lim = (2/√3) σy ln(b/a) = 200.10 MPa,
// reached when the plastic zone covers the wall (flow there is isochoric: the locking test).
//
// Load: radial displacement δ e_r of the inner-surface nodes, 20 increments of 5e-4 up to
// δ = 1e-2 (about 5 times the displacement at full plasticization); p = Σ_inner R·e_r over the
// discrete inner area, R the internal force at the converged state. Newton with full steps and
// MUMPS LU (solver_cylinder_support.hh).
#include "PetscTestMain.hh"
#include "solver_cylinder_support.hh"

#include <chrono>
#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

constexpr int kIncrements = 20;
constexpr double kStep = 5e-4;

struct Curve {
  std::vector<double> p;
  std::vector<int> iterations, yielded;
  int cells = 0, dofs = 0;
  double seconds = 0.0, innerArea = 0.0, volume = 0.0;
};

PetscErrorCode RunPrism(int order, double h, Curve &c)
{
  const auto t0 = std::chrono::steady_clock::now();
  CylinderSetup s;
  s.order = order;
  s.h = h;
  ThickCylinderT<3> cyl(s);
  PetscFunctionBeginUser;
  PetscCall(cyl.ierr);
  c.cells = cyl.model.disc().numCells();
  c.dofs = cyl.model.disc().numDofs();
  c.innerArea = cyl.innerLength;
  c.volume = cyl.area;
  for (int n = 0; n < kIncrements; ++n) {
    IncrementStats st;
    PetscCall(cyl.increment(kStep, st));
    PetscCheck(st.converged, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
               "P%d increment %d: Newton did not converge in %d iterations", order, n + 1, st.iterations);
    double p;
    PetscCall(cyl.pressure(p));
    c.p.push_back(p);
    c.iterations.push_back(st.iterations);
    c.yielded.push_back(st.yieldedPoints);
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PetscFunctionReturn(0);
}

}  // namespace

// Requirement: with the 3D ductile element (10-node tetrahedra, 4-point rule) the pressure at the
// largest imposed expansion is within 2% of the limit pressure and the curve has flattened (the
// last increments change p by < 0.5%), as the 6-node triangle does in 2D; the 4-node tetrahedron
// (1 point) locks: it lies further from p_lim and is still rising. The first increment is elastic
// and matches Lamé, which checks the pressure measurement and the mesh.
TEST(ThickCylinder3D, TenNodeTetrahedraReachTheLimitPressureAndFourNodeOnesLock)
{
  const double h = 1.0 / 16;
  CylinderSetup s;
  const double pLim = LimitPressure(s), C = ElasticCompliance(s);
  Curve p1, p2;
  ASSERT_EQ(RunPrism(1, h, p1), 0);
  ASSERT_EQ(RunPrism(2, h, p2), 0);
  const double exactArea = M_PI / 2 * s.a * h, exactVolume = M_PI / 4 * (s.b * s.b - s.a * s.a) * h;
  std::printf("Thick cylinder as a prism of tetrahedra, a = %g, b = %g, h = thickness = %g: p_lim = %.4f\n", s.a, s.b,
              h, pLim);
  std::printf("  P1: %d cells, %d dofs, inner area %.6f (exact %.6f), volume %.6f (exact %.6f), %.2f s\n", p1.cells,
              p1.dofs, p1.innerArea, exactArea, p1.volume, exactVolume, p1.seconds);
  std::printf("  P2: %d cells, %d dofs, inner area %.6f, volume %.6f, %.2f s\n", p2.cells, p2.dofs, p2.innerArea,
              p2.volume, p2.seconds);
  std::printf("  %10s %10s %10s %6s %6s\n", "δ", "P1 p/p_lim", "P2 p/p_lim", "P1 its", "P2 its");
  for (int n = 0; n < kIncrements; ++n)
    std::printf("  %10.4e %10.5f %10.5f %6d %6d\n", (n + 1) * kStep, p1.p[n] / pLim, p2.p[n] / pLim, p1.iterations[n],
                p2.iterations[n]);
  // P2 faces follow the circles to O(h³): the discrete inner area and volume are exact to 1e-4.
  EXPECT_NEAR(p2.innerArea / exactArea, 1.0, 1e-4);
  EXPECT_NEAR(p2.volume / exactVolume, 1.0, 1e-4);
  // Elastic first increment (Δδ = 5e-4 is below the elastic limit 5.2e-4): Lamé, to the mesh's
  // accuracy (2D: 2e-3 for P2 at h = 1/32 and 2e-2 for P1; here the mesh is twice as coarse).
  EXPECT_EQ(p2.yielded[0], 0);
  EXPECT_NEAR(p2.p[0] / (kStep / C), 1.0, 5e-3);
  EXPECT_NEAR(p1.p[0] / (kStep / C), 1.0, 5e-2);
  const int last = kIncrements - 1;
  const double e2 = p2.p[last] / pLim - 1.0, e1 = p1.p[last] / pLim - 1.0;
  std::printf("  at δ = %.4e: P2 error %+.3f%%, P1 error %+.3f%%; last-increment change P2 %+.4f%%, P1 %+.4f%%\n",
              kIncrements * kStep, 100 * e2, 100 * e1, 100 * (p2.p[last] / p2.p[last - 1] - 1),
              100 * (p1.p[last] / p1.p[last - 1] - 1));
  EXPECT_LT(std::abs(e2), 0.02);
  for (int n = last - 2; n <= last; ++n) EXPECT_LT(std::abs(p2.p[n] / p2.p[n - 1] - 1.0), 0.005) << "P2 increment " << n + 1;
  EXPECT_GT(std::abs(e1), std::abs(e2));
  EXPECT_GT(p1.p[last] / p1.p[last - 1], p2.p[last] / p2.p[last - 1]);  // P1 still rising
}
