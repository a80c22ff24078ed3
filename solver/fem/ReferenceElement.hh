// Lagrange reference elements and quadrature rules, with the element as a compile-time type so the
// element loops are fully unrolled for each (dimension, nodes-per-cell) pair.
//
// Node order follows gmsh (and XDMF/VTK): corners first, then edge nodes. Triangle6:
// v0 v1 v2 n01 n12 n20; Tetrahedron10: v0 v1 v2 v3 n01 n12 n20 n03 n23 n13. Faces of a 2D cell
// are lines [v0 v1] or [v0 v1 n01] on the parameter s in [-1, 1]; faces of a 3D cell are
// triangles [v0 v1 v2] or [v0 v1 v2 n01 n12 n20] on the reference triangle.
#pragma once

#include <array>
#include <cmath>

namespace compax {

template <int dim>
struct QuadraturePoint {
  double xi[dim];
  double w;
};
using QuadraturePoint2 = QuadraturePoint<2>;
using QuadraturePoint3 = QuadraturePoint<3>;

// Symmetric triangle rules on the reference triangle (0,0)-(1,0)-(0,1), weights summing to 1/2.
// degree 1: 1 point, degree 2: 3 points, degree 4: 6 points, degree 5: 7 points (Strang & Fix).
int TriangleRule(int degree, const QuadraturePoint2 **pts);
// Rules on the reference tetrahedron (0,0,0)-(1,0,0)-(0,1,0)-(0,0,1), weights summing to 1/6.
// degree 1: the centroid; degree 2: the symmetric 4-point rule; degree 3-7: the collapsed
// (Duffy) product of n = ceil((degree + 3) / 2) Gauss-Legendre points per direction, n^3 points,
// exact to degree 2n - 3 (the map's Jacobian (1-u)^2 (1-v) takes two of the 2n - 1 degrees).
int TetrahedronRule(int degree, const QuadraturePoint3 **pts);
// The simplex rule of a dimension: TriangleRule in 2D, TetrahedronRule in 3D.
template <int dim>
int SimplexRule(int degree, const QuadraturePoint<dim> **pts);
// Gauss-Legendre on [-1, 1] with n points (1..6).
int GaussLegendre(int n, const double **x, const double **w);

template <int NEN>
struct Triangle;  // NEN = 3 (P1) or 6 (P2)

template <>
struct Triangle<3> {
  static constexpr int dim = 2, nen = 3, order = 1, nfn = 2;
  static void shape(const double *xi, double *N, double (*dN)[2])
  {
    N[0] = 1.0 - xi[0] - xi[1];
    N[1] = xi[0];
    N[2] = xi[1];
    dN[0][0] = -1.0, dN[0][1] = -1.0;
    dN[1][0] = 1.0, dN[1][1] = 0.0;
    dN[2][0] = 0.0, dN[2][1] = 1.0;
  }
};

template <>
struct Triangle<6> {
  static constexpr int dim = 2, nen = 6, order = 2, nfn = 3;
  static void shape(const double *xi, double *N, double (*dN)[2])
  {
    const double L0 = 1.0 - xi[0] - xi[1], L1 = xi[0], L2 = xi[1];
    // dL/dxi: L0 (-1,-1), L1 (1,0), L2 (0,1)
    N[0] = L0 * (2 * L0 - 1);
    N[1] = L1 * (2 * L1 - 1);
    N[2] = L2 * (2 * L2 - 1);
    N[3] = 4 * L0 * L1;
    N[4] = 4 * L1 * L2;
    N[5] = 4 * L2 * L0;
    const double d0 = 4 * L0 - 1, d1 = 4 * L1 - 1, d2 = 4 * L2 - 1;
    dN[0][0] = -d0, dN[0][1] = -d0;
    dN[1][0] = d1, dN[1][1] = 0.0;
    dN[2][0] = 0.0, dN[2][1] = d2;
    dN[3][0] = 4 * (L0 - L1), dN[3][1] = -4 * L1;
    dN[4][0] = 4 * L2, dN[4][1] = 4 * L1;
    dN[5][0] = -4 * L2, dN[5][1] = 4 * (L0 - L2);
  }
};

template <int NEN>
struct Tetrahedron;  // NEN = 4 (P1) or 10 (P2)

template <>
struct Tetrahedron<4> {
  static constexpr int dim = 3, nen = 4, order = 1, nfn = 3;
  static void shape(const double *xi, double *N, double (*dN)[3])
  {
    N[0] = 1.0 - xi[0] - xi[1] - xi[2];
    N[1] = xi[0], N[2] = xi[1], N[3] = xi[2];
    for (int a = 0; a < 4; ++a)
      for (int j = 0; j < 3; ++j) dN[a][j] = a == 0 ? -1.0 : (a == j + 1 ? 1.0 : 0.0);
  }
};

template <>
struct Tetrahedron<10> {
  static constexpr int dim = 3, nen = 10, order = 2, nfn = 6;
  static void shape(const double *xi, double *N, double (*dN)[3])
  {
    // Barycentric L0..L3 with dL0/dξ = (-1,-1,-1) and dL_{k}/dξ_j = δ_{k-1,j}.
    const double L[4] = {1.0 - xi[0] - xi[1] - xi[2], xi[0], xi[1], xi[2]};
    static constexpr int edge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}};
    auto dL = [](int k, int j) { return k == 0 ? -1.0 : (k == j + 1 ? 1.0 : 0.0); };
    for (int a = 0; a < 4; ++a) {
      N[a] = L[a] * (2 * L[a] - 1);
      for (int j = 0; j < 3; ++j) dN[a][j] = (4 * L[a] - 1) * dL(a, j);
    }
    for (int e = 0; e < 6; ++e) {
      const int p = edge[e][0], q = edge[e][1];
      N[4 + e] = 4 * L[p] * L[q];
      for (int j = 0; j < 3; ++j) dN[4 + e][j] = 4 * (dL(p, j) * L[q] + L[p] * dL(q, j));
    }
  }
};

// Line faces of 2D cells, parameter s in [-1, 1].
template <int NFN>
struct Line;

template <>
struct Line<2> {
  static constexpr int nfn = 2;
  static void shape(double s, double *N, double *dN)
  {
    N[0] = 0.5 * (1 - s), N[1] = 0.5 * (1 + s);
    dN[0] = -0.5, dN[1] = 0.5;
  }
};

template <>
struct Line<3> {
  static constexpr int nfn = 3;
  static void shape(double s, double *N, double *dN)
  {
    N[0] = 0.5 * s * (s - 1), N[1] = 0.5 * s * (s + 1), N[2] = 1 - s * s;
    dN[0] = s - 0.5, dN[1] = s + 0.5, dN[2] = -2 * s;
  }
};

}  // namespace compax
