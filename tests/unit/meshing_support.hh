// Helpers the mesher tests share: the exact area of a P1 or isoparametric P2 triangle mesh.
#pragma once

#include <array>
#include <cstdint>

#include "meshing/TemplateMesh.hh"

namespace compax {
namespace {

// Jacobian determinant of the (P1 or isoparametric P2) map of cell c at reference point
// (xi, eta); node order of gmsh: corners (0,0) (1,0) (0,1), then edges 01 12 20.
inline double jacobianDet(const TemplateMesh &m, int c, double xi, double eta) {
  const std::int32_t *n = &m.cells[m.nodesPerCell * c];
  const double l[3] = {1 - xi - eta, xi, eta};
  const double dl[3][2] = {{-1, -1}, {1, 0}, {0, 1}};
  double J[2][2] = {{0, 0}, {0, 0}};  // J[i][k] = d x_i / d ref_k
  auto add = [&](int node, double dxi, double deta) {
    for (int i = 0; i < 2; ++i) {
      J[i][0] += m.X[2 * node + i] * dxi;
      J[i][1] += m.X[2 * node + i] * deta;
    }
  };
  if (m.nodesPerCell == 3) {
    for (int a = 0; a < 3; ++a) add(n[a], dl[a][0], dl[a][1]);
  } else {
    for (int a = 0; a < 3; ++a) add(n[a], (4 * l[a] - 1) * dl[a][0], (4 * l[a] - 1) * dl[a][1]);
    for (int e = 0; e < 3; ++e) {
      const int a = e, b = (e + 1) % 3;
      add(n[3 + e], 4 * (l[a] * dl[b][0] + l[b] * dl[a][0]),
          4 * (l[a] * dl[b][1] + l[b] * dl[a][1]));
    }
  }
  return J[0][0] * J[1][1] - J[0][1] * J[1][0];
}

// det J is a polynomial of degree <= 2 in (xi, eta), so this 3-point rule (exact for
// degree 2) gives the area of the isoparametric cell exactly, up to rounding.
const std::array<std::array<double, 2>, 3> kQuadPoints = {
    {{1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6}, {1.0 / 6, 2.0 / 3}}};

inline double meshArea(const TemplateMesh &m) {
  double area = 0;
  for (int c = 0; c < m.numCells(); ++c) {
    for (const auto &q : kQuadPoints) area += jacobianDet(m, c, q[0], q[1]) / 6.0;
  }
  return area;
}

}  // namespace
}  // namespace compax
