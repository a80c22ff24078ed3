// Plastic limit load of a thick-walled cylinder under internal pressure (issue "Ductile particles",
// locking): plane strain, small strain, perfectly plastic von Mises (E 2e5, ν 0.3, σy 250, H 0),
// a = 0.5, b = 1 (b/a = 2). Limit analysis gives p_lim = (2/√3) σy ln(b/a) = 200.10 MPa, reached
// when the plastic zone covers the whole wall; the elastic limit is p_e = σy/√3 (1 − a²/b²).
//
// Mesh: a quarter annulus, uniform h = (b − a)/16 = 1/32 (AnnulusMesher), u_y = 0 on y = 0 and
// u_x = 0 on x = 0. Load: displacement control, u = δ·e_r at every inner-boundary node (corners
// and P2 edge nodes), 20 equal increments Δδ = 5e-4 up to δ = 1e-2 (Δδ is just under the elastic
// limit displacement 5.2e-4; full plasticization needs δ ≈ 1.9e-3, so δ_max is ≈ 5x that).
// p = Σ over inner nodes of R·e_r divided by the length of the inner boundary of the model, R the
// internal force (reaction) at the converged state.
//
// Newton: full steps, no line search, Model::jacobian (consistent tangent) and MUMPS LU;
// prescribed dofs by MatZeroRowsColumns (increment in the first iteration, zero afterwards);
// converged when ‖R_free‖ <= max(1e-10 r0, 1e-9), r0 the lifted right-hand side of the first
// solve. Iteration counts and residual histories are printed for both elements.
#include "PetscTestMain.hh"
#include "solver_cylinder_support.hh"

#include <chrono>
#include <cstdio>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

constexpr int kIncrements = 20;
constexpr double kStep = 5e-4;

struct Curve {
  std::vector<double> delta, p;
  std::vector<IncrementStats> stats;
  int cells = 0, dofs = 0;
  double seconds = 0.0, innerLength = 0.0, area = 0.0;
};

PetscErrorCode RunCylinder(int order, Curve &c)
{
  const auto t0 = std::chrono::steady_clock::now();
  CylinderSetup s;
  s.order = order;
  ThickCylinder cyl(s);
  PetscFunctionBeginUser;
  PetscCall(cyl.ierr);
  c.cells = cyl.model.disc().numCells();
  c.dofs = cyl.model.disc().numDofs();
  c.innerLength = cyl.innerLength;
  c.area = cyl.area;
  for (int n = 0; n < kIncrements; ++n) {
    IncrementStats st;
    PetscCall(cyl.increment(kStep, st));
    c.stats.push_back(st);
    PetscCheck(st.converged, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED,
               "P%d increment %d: Newton did not converge in %d iterations", order, n + 1, st.iterations);
    double p;
    PetscCall(cyl.pressure(p));
    c.delta.push_back(cyl.delta);
    c.p.push_back(p);
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PetscFunctionReturn(0);
}

// Observed order of convergence from three successive residuals: log(r2/r1)/log(r1/r0).
double Order(double r0, double r1, double r2) { return std::log(r2 / r1) / std::log(r1 / r0); }

void PrintNewton(const char *name, const Curve &c, int qpTotal)
{
  std::printf("%s Newton (full steps): iterations, yielded points / total, ‖R_free‖ history "
              "(r0 = lifted first right-hand side), observed orders log(r_k+1/r_k)/log(r_k/r_k-1), "
              "r_k+1/r_k², correction norms ‖du‖, points switching elastic<->plastic per iteration\n",
              name);
  for (size_t n = 0; n < c.stats.size(); ++n) {
    const IncrementStats &st = c.stats[n];
    std::printf("  inc %2zu: %2d its, %4d/%d yielded  r:", n + 1, st.iterations, st.yieldedPoints, qpTotal);
    for (double r : st.res) std::printf(" %.2e", r);
    std::printf("  orders:");
    // r0 is a right-hand side, not a residual of an iterate: orders from r1 on.
    for (size_t k = 3; k < st.res.size(); ++k) std::printf(" %.2f", Order(st.res[k - 2], st.res[k - 1], st.res[k]));
    std::printf("  r_k+1/r_k^2:");
    for (size_t k = 2; k < st.res.size(); ++k) std::printf(" %.1e", st.res[k] / (st.res[k - 1] * st.res[k - 1]));
    std::printf("  ‖du‖:");
    for (double d : st.du) std::printf(" %.1e", d);
    std::printf("  switched:");
    for (int n : st.switched) std::printf(" %d", n);
    std::printf("\n");
  }
}

}  // namespace

// Requirement: with the default ductile element (P2, 3-point rule) the pressure at the largest
// imposed expansion is within 2% of the limit pressure and the curve has flattened (the last
// increments change p by < 0.5%); the naive P1 element (1 point) is further from p_lim and still
// rising (locking).
TEST(ThickCylinder, P2ReachesLimitPressureAndP1Locks)
{
  CylinderSetup s;
  const double pLim = LimitPressure(s), pE = ElasticLimitPressure(s), C = ElasticCompliance(s);
  Curve p1, p2;
  ASSERT_EQ(RunCylinder(1, p1), 0);
  ASSERT_EQ(RunCylinder(2, p2), 0);
  std::printf("Thick cylinder a = %g, b = %g, σy = %g, H = 0, E = %g, ν = %g, quarter annulus, h = %g\n",
              s.a, s.b, s.yield, s.E, s.nu, s.h);
  std::printf("  p_lim = %.4f, p_e = %.4f (δ_e = %.4e)\n", pLim, pE, pE * C);
  std::printf("  P1: %d cells, %d dofs, inner length %.6f (π a/2 = %.6f), area %.6f, %.2f s\n", p1.cells,
              p1.dofs, p1.innerLength, M_PI * s.a / 2, p1.area, p1.seconds);
  std::printf("  P2: %d cells, %d dofs, inner length %.6f, area %.6f (exact %.6f), %.2f s\n", p2.cells,
              p2.dofs, p2.innerLength, p2.area, M_PI / 4 * (s.b * s.b - s.a * s.a), p2.seconds);
  std::printf("  %10s %10s %10s %10s %10s\n", "δ", "p_el(δ)", "P1 p/p_lim", "P2 p/p_lim", "P1/P2");
  for (size_t n = 0; n < p2.p.size(); ++n)
    std::printf("  %10.4e %10.4f %10.5f %10.5f %10.5f\n", p2.delta[n], p2.delta[n] / C / pLim,
                p1.p[n] / pLim, p2.p[n] / pLim, p1.p[n] / p2.p[n]);
  PrintNewton("P2", p2, p2.cells * 3);
  PrintNewton("P1", p1, p1.cells);

  // The first increment is elastic (Δδ < δ_e): both elements match Lamé, which checks the
  // pressure measurement itself.
  EXPECT_EQ(p2.stats[0].yieldedPoints, 0);
  EXPECT_NEAR(p2.p[0] / (p2.delta[0] / C), 1.0, 2e-3);
  EXPECT_NEAR(p1.p[0] / (p1.delta[0] / C), 1.0, 2e-2);

  const size_t last = p2.p.size() - 1;
  const double e2 = p2.p[last] / pLim - 1.0, e1 = p1.p[last] / pLim - 1.0;
  std::printf("  at δ = %.4e: P2 error %+.3f%%, P1 error %+.3f%%; last-increment change P2 %+.4f%%, "
              "P1 %+.4f%%\n",
              p2.delta[last], 100 * e2, 100 * e1, 100 * (p2.p[last] / p2.p[last - 1] - 1),
              100 * (p1.p[last] / p1.p[last - 1] - 1));
  EXPECT_LT(std::abs(e2), 0.02);
  for (size_t n = last - 2; n <= last; ++n)
    EXPECT_LT(std::abs(p2.p[n] / p2.p[n - 1] - 1.0), 0.005) << "P2 increment " << n + 1;
  EXPECT_GT(std::abs(e1), std::abs(e2));
  EXPECT_GT(p1.p[last] / p1.p[last - 1], p2.p[last] / p2.p[last - 1]);  // P1 still rising

  // Newton (P2): once the plastic zone covers the wall and no point changes status after the first
  // iteration, each increment takes at most 5 iterations and converges at an observed order near
  // 2 (measured 1.65-1.87 from r1, r2, r3); increments in which the elastic-plastic boundary
  // sweeps through quadrature points are slower (measured 5-6 iterations) but converge.
  for (size_t n = 0; n < p2.stats.size(); ++n) {
    const IncrementStats &st = p2.stats[n];
    EXPECT_LE(st.iterations, 8) << "P2 increment " << n + 1;
    bool stable = st.yieldedPoints > 0;
    for (size_t k = 1; k < st.switched.size(); ++k) stable = stable && st.switched[k] == 0;
    if (!stable) continue;
    EXPECT_LE(st.iterations, 5) << "P2 increment " << n + 1;
    ASSERT_GE(st.res.size(), 4u);
    EXPECT_GT(Order(st.res[1], st.res[2], st.res[3]), 1.5) << "P2 increment " << n + 1;
  }
}

// Requirement: pure plasticity (no contact) needs no small increments: reaching δ = 1e-2 (19 δ_e,
// about 5 times the displacement at full plasticization) in one increment, or in four, each
// increment converges in at most 5 full Newton iterations, and lands on p_lim within 2%.
TEST(ThickCylinder, LargeIncrementsConvergeInFewNewtonIterations)
{
  CylinderSetup s;
  const double pLim = LimitPressure(s);
  for (int n : {1, 4}) {
    const auto t0 = std::chrono::steady_clock::now();
    ThickCylinder cyl(s);
    ASSERT_EQ(cyl.ierr, 0);
    Curve c;
    for (int k = 0; k < n; ++k) {
      IncrementStats st;
      ASSERT_EQ(cyl.increment(1e-2 / n, st), 0);
      ASSERT_TRUE(st.converged) << n << " increments, increment " << k + 1;
      double p;
      ASSERT_EQ(cyl.pressure(p), 0);
      c.stats.push_back(st);
      c.delta.push_back(cyl.delta);
      c.p.push_back(p);
      EXPECT_LE(st.iterations, 5) << n << " increments, increment " << k + 1;
    }
    c.cells = cyl.model.disc().numCells();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("P2, %d increment(s) of Δδ = %.2e (%.2f s): p/p_lim =", n, 1e-2 / n, seconds);
    for (double p : c.p) std::printf(" %.5f", p / pLim);
    std::printf("\n");
    PrintNewton("P2", c, c.cells * 3);
    EXPECT_NEAR(c.p.back() / pLim, 1.0, 0.02);
  }
}

// Requirement: the assembled consistent tangent is the derivative of the residual at a plastic
// trial state: central differences of Model::residual along a random direction v approach K·v
// with an error falling as ε² (exact tangent: only the O(ε²) truncation remains).
TEST(ThickCylinder, ConsistentTangentMatchesFiniteDifferences)
{
  CylinderSetup s;
  s.maxIterations = 1;  // stop at the first iterate of the increment: a trial state, not committed
  ThickCylinder cyl(s);
  ASSERT_EQ(cyl.ierr, 0);
  IncrementStats st;
  ASSERT_EQ(cyl.increment(5e-3, st), 0);
  ASSERT_FALSE(st.converged);
  const int nqp = cyl.model.disc().numCells() * cyl.model.disc().quadraturePoints();
  ASSERT_EQ(st.yielded[0], nqp);  // every point flows at this trial state
  Model<2> &model = cyl.model;
  Vec v, Kv, Up, Um, Rp, Rm;
  for (Vec *w : {&v, &Kv, &Up, &Um, &Rp, &Rm}) ASSERT_EQ(model.createVector(w), 0);
  {
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    PetscScalar *a;
    PetscInt n;
    VecGetLocalSize(v, &n);
    VecGetArray(v, &a);
    for (PetscInt i = 0; i < n; ++i) a[i] = 1e-3 * uni(gen);
    VecRestoreArray(v, &a);
  }
  ASSERT_EQ(model.jacobian(cyl.U, cyl.K), 0);
  MatMult(cyl.K, v, Kv);
  double nKv;
  VecNorm(Kv, NORM_2, &nKv);
  std::vector<double> err;
  std::printf("FD check of the tangent at a fully plastic trial state (%d points):", nqp);
  for (double eps : {1e-2, 1e-3, 1e-4, 1e-5}) {
    VecWAXPY(Up, eps, v, cyl.U);
    VecWAXPY(Um, -eps, v, cyl.U);
    ASSERT_EQ(model.residual(Up, Rp), 0);
    ASSERT_EQ(model.residual(Um, Rm), 0);
    VecAXPY(Rp, -1.0, Rm);
    VecAXPBY(Rp, 1.0, -1.0 / (2 * eps), Kv);  // Kv − (R+ − R−)/(2ε)
    double d;
    VecNorm(Rp, NORM_2, &d);
    err.push_back(d / nKv);
    std::printf("  ε = %.0e: %.3e", eps, err.back());
  }
  std::printf("\n");
  for (size_t k = 1; k < err.size(); ++k) EXPECT_NEAR(err[k - 1] / err[k], 100.0, 20.0);
  EXPECT_LT(err.back(), 1e-8);
  for (Vec *w : {&v, &Kv, &Up, &Um, &Rp, &Rm}) VecDestroy(w);
}
