// Lagrange reference elements and quadrature rules, with the element as a compile-time type so the
// element loops are fully unrolled for each (dimension, nodes-per-cell) pair.
//
// Node order follows gmsh (and XDMF/VTK): corners first, then edge nodes. Triangle6:
// v0 v1 v2 n01 n12 n20. Faces (the boundary of a 2D cell) are lines [v0 v1] or [v0 v1 n01] on the
// parameter s in [-1, 1].
#pragma once

#include <array>
#include <cmath>

namespace compax {

struct QuadraturePoint2 {
  double xi[2];
  double w;
};

// Symmetric triangle rules on the reference triangle (0,0)-(1,0)-(0,1), weights summing to 1/2.
// degree 1: 1 point, degree 2: 3 points, degree 4: 6 points, degree 5: 7 points (Strang & Fix).
int TriangleRule(int degree, const QuadraturePoint2 **pts);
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
