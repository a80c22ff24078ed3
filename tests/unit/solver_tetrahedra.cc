// The 3D reference elements and the tetrahedral discretization of a sphere: quadrature rules on
// the reference tetrahedron, the 4- and 10-node shape functions, and the geometry Discretization<3>
// computes from a gmsh sphere (volume, surface area, lumped node volumes, outward faces, P2 nodes
// on the sphere).
#include "PetscTestMain.hh"
#include "solver/fem/ReferenceElement.hh"
#include "solver_sphere_support.hh"

#include <cmath>
#include <cstdio>
#include <random>

using namespace compax;
using namespace compax::test;

namespace {

double Factorial(int n) { return n <= 1 ? 1.0 : n * Factorial(n - 1); }

// ∫ x^a y^b z^c over the reference tetrahedron = a! b! c! / (a + b + c + 3)!.
double ExactMonomial(int a, int b, int c) { return Factorial(a) * Factorial(b) * Factorial(c) / Factorial(a + b + c + 3); }

template <class Cell>
void CheckShapes()
{
  constexpr int nen = Cell::nen;
  // Node coordinates on the reference tetrahedron, gmsh order.
  const double corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}};
  double nodes[nen][3];
  for (int a = 0; a < nen; ++a)
    for (int j = 0; j < 3; ++j)
      nodes[a][j] = a < 4 ? corners[a][j] : 0.5 * (corners[edge[a - 4][0]][j] + corners[edge[a - 4][1]][j]);
  double N[nen], dN[nen][3];
  // Kronecker property at the nodes.
  for (int b = 0; b < nen; ++b) {
    Cell::shape(nodes[b], N, dN);
    for (int a = 0; a < nen; ++a) EXPECT_NEAR(N[a], a == b ? 1.0 : 0.0, 1e-15) << "N" << a << " at node " << b;
  }
  // Partition of unity, zero gradient sum and the gradients against central differences at random
  // interior points. The shapes are polynomials of degree <= 2, so a central difference is exact
  // up to round-off (~1e-16 / 1e-6 = 1e-10).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int t = 0; t < 20; ++t) {
    double xi[3] = {U(rng), U(rng), U(rng)};
    const double s = xi[0] + xi[1] + xi[2];
    if (s > 1.0)
      for (double &v : xi) v /= 1.1 * s;
    Cell::shape(xi, N, dN);
    double sum = 0.0, gsum[3] = {0, 0, 0};
    for (int a = 0; a < nen; ++a) {
      sum += N[a];
      for (int j = 0; j < 3; ++j) gsum[j] += dN[a][j];
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(gsum[j], 0.0, 1e-13);
    for (int j = 0; j < 3; ++j) {
      double xp[3] = {xi[0], xi[1], xi[2]}, xm[3] = {xi[0], xi[1], xi[2]}, Np[nen], Nm[nen], d[nen][3];
      xp[j] += 1e-6, xm[j] -= 1e-6;
      Cell::shape(xp, Np, d);
      Cell::shape(xm, Nm, d);
      for (int a = 0; a < nen; ++a) EXPECT_NEAR(dN[a][j], (Np[a] - Nm[a]) / 2e-6, 1e-8) << "dN" << a << "/dxi" << j;
    }
  }
}

// Volume of the discrete (isoparametric) domain: det J is a polynomial of degree 3 (P2) or 0
// (P1) on each cell, which the degree-3 rule integrates exactly.
template <class Cell>
double DiscreteVolume(const Discretization<3> &disc)
{
  const QuadraturePoint3 *qp;
  const int nq = TetrahedronRule(3, &qp);
  double vol = 0.0, N[Cell::nen], dN[Cell::nen][3];
  for (int c = 0; c < disc.numCells(); ++c) {
    const int *cn = &disc.cellNodes()[(size_t)c * Cell::nen];
    for (int q = 0; q < nq; ++q) {
      Cell::shape(qp[q].xi, N, dN);
      Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
      for (int a = 0; a < Cell::nen; ++a)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) J(i, j) += disc.X()[(size_t)cn[a] * 3 + i] * dN[a][j];
      vol += qp[q].w * J.determinant();
    }
  }
  return vol;
}

struct Geometry {
  double h = 0.0, volErr = 0.0, areaErr = 0.0;
};

// Relative errors of the discrete sphere's volume and area, and the per-mesh checks.
Geometry SphereGeometry(int order, double h)
{
  Geometry g;
  g.h = h;
  Discretization<3> disc;
  EXPECT_EQ(CreateSphere(1.0, h, order, disc), 0);
  const double vol = order == 1 ? DiscreteVolume<Tetrahedron<4>>(disc) : DiscreteVolume<Tetrahedron<10>>(disc);
  double area = 0.0, lumped = 0.0, stiffnessVol = 0.0;
  for (double w : disc.wdetJ()) stiffnessVol += w;
  for (double v : disc.nodeVolume()) {
    EXPECT_GT(v, 0.0);  // HRZ lumping is positive, also at P2 corners
    lumped += v;
  }
  const SurfaceMesh &S = disc.surface();
  for (double d : S.dS) area += d;
  const std::vector<double> &X = disc.X();
  int inward = 0;
  double offSphere = 0.0;
  for (int f = 0; f < S.numFaces(); ++f) {
    const int *fn = &S.faceNodes[(size_t)f * S.nfn];
    Eigen::Vector3d x[3];
    for (int a = 0; a < 3; ++a) x[a] = Eigen::Vector3d(X[3 * fn[a]], X[3 * fn[a] + 1], X[3 * fn[a] + 2]);
    // Outward: the right-hand normal points away from the centre.
    inward += (x[1] - x[0]).cross(x[2] - x[0]).dot(x[0] + x[1] + x[2]) <= 0.0;
    for (int a = 0; a < S.nfn; ++a) {
      const double r = std::sqrt(X[3 * fn[a]] * X[3 * fn[a]] + X[3 * fn[a] + 1] * X[3 * fn[a] + 1] +
                                 X[3 * fn[a] + 2] * X[3 * fn[a] + 2]);
      offSphere = std::max(offSphere, std::abs(r - 1.0));
    }
  }
  EXPECT_EQ(inward, 0);
  // Every face node (corners and P2 edge nodes) is on the sphere to gmsh's round-off.
  EXPECT_LT(offSphere, 1e-12);
  // The lumping distributes each cell's exact volume (degree-4 rule): round-off only.
  EXPECT_NEAR(lumped / vol, 1.0, 1e-12);
  // The stiffness rule (centroid for P1, 4 points for P2) is exact for P1's constant det J; for
  // curved P2 cells it misses det J's cubic part, an O(h^4) relative error (measured 8e-7 at
  // h = 0.4): 1e-5 bounds it with a margin of 10 at the coarsest mesh used.
  EXPECT_NEAR(stiffnessVol / vol, 1.0, order == 1 ? 1e-12 : 1e-5);
  g.volErr = std::abs(vol / (4.0 * M_PI / 3.0) - 1.0);
  g.areaErr = std::abs(area / (4.0 * M_PI) - 1.0);
  std::printf("  P%d h %.3f: %d cells, %d faces, volume error %.3e, area error %.3e\n", order, h,
              disc.numCells(), S.numFaces(), g.volErr, g.areaErr);
  return g;
}

}  // namespace

// Requirement: each tetrahedron rule integrates every monomial up to its degree exactly.
TEST(TetrahedronRule, ExactToItsDegree)
{
  for (int degree = 1; degree <= 7; ++degree) {
    const QuadraturePoint3 *qp;
    const int n = TetrahedronRule(degree, &qp);
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b)
        for (int c = 0; a + b + c <= degree; ++c) {
          double s = 0.0;
          for (int q = 0; q < n; ++q) s += qp[q].w * std::pow(qp[q].xi[0], a) * std::pow(qp[q].xi[1], b) * std::pow(qp[q].xi[2], c);
          // Round-off of a sum of at most 125 positive terms.
          EXPECT_NEAR(s / ExactMonomial(a, b, c), 1.0, 1e-13) << "degree " << degree << " monomial " << a << b << c;
        }
  }
}

// Requirement: a rule is not exact one degree above what it claims (the degree is not overstated
// by a rule that is secretly higher, which would hide a wrong table behind a lucky pick).
TEST(TetrahedronRule, DegreeIsSharp)
{
  const int claimed[] = {1, 2, 3, 5, 7};  // the distinct rules
  for (int degree : claimed) {
    const QuadraturePoint3 *qp;
    const int n = TetrahedronRule(degree, &qp);
    double worst = 0.0;
    const int d = degree + 1;
    for (int a = 0; a <= d; ++a)
      for (int b = 0; a + b <= d; ++b) {
        const int c = d - a - b;
        double s = 0.0;
        for (int q = 0; q < n; ++q) s += qp[q].w * std::pow(qp[q].xi[0], a) * std::pow(qp[q].xi[1], b) * std::pow(qp[q].xi[2], c);
        worst = std::max(worst, std::abs(s / ExactMonomial(a, b, c) - 1.0));
      }
    EXPECT_GT(worst, 1e-6) << "rule of degree " << degree;
  }
}

// Requirement: the 4- and 10-node tetrahedra are interpolating, sum to one, and their gradients
// are the derivatives of their values.
TEST(Tetrahedron, FourNodeShapes) { CheckShapes<Tetrahedron<4>>(); }
TEST(Tetrahedron, TenNodeShapes) { CheckShapes<Tetrahedron<10>>(); }

// Requirement: the discretized sphere has outward faces, its P2 face nodes on the sphere, positive
// lumped volumes summing to its volume, and a volume and area that converge to the sphere's at
// the geometric order of the element (P1: 2, isoparametric P2: 4 for the volume).
TEST(SphereDiscretization, GeometryConvergesAtTheElementOrder)
{
  for (int order : {1, 2}) {
    const Geometry a = SphereGeometry(order, 0.4), b = SphereGeometry(order, 0.2);
    const double rateV = std::log(a.volErr / b.volErr) / std::log(2.0);
    const double rateA = std::log(a.areaErr / b.areaErr) / std::log(2.0);
    std::printf("  P%d: volume rate %.2f, area rate %.2f\n", order, rateV, rateA);
    // A chordal (P1) surface misses the sphere by O(h^2); the quadratic (P2) one by O(h^3) in the
    // distance and O(h^4) in the enclosed volume and area (the errors of opposite sign cancel at
    // leading order). Unstructured meshes do not halve h exactly, so the rates are asserted with a
    // margin of 0.5 below the theoretical order.
    EXPECT_GT(rateV, order == 1 ? 1.5 : 3.5);
    EXPECT_GT(rateA, order == 1 ? 1.5 : 3.5);
  }
}
