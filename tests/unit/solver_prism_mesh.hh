// A structured tetrahedral mesh of a quarter-annulus prism, a <= r <= b, 0 <= θ <= π/2,
// 0 <= z <= thickness: the 3D thick cylinder of the plasticity tests (solver_cylinder_support.hh).
// Each cell of the (r, θ, z) grid is split into the six tetrahedra of its Kuhn subdivision (one
// per ordering of the three axes, all sharing the cell's main diagonal), which conform across
// cells. Quadratic meshes put edge nodes at the parameter midpoint, so edges along θ follow the
// circles. Cells are positively oriented, faces outward, node order as SphereMesher's (corners
// first; tetrahedron edges n01 n12 n20 n03 n23 n13, triangle edges n01 n12 n20).
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "meshing/TemplateMesh.hh"

namespace compax::test {

inline TemplateMesh AnnulusPrismMesh(double a, double b, double h, double thickness, int order)
{
  const int nr = std::max(1, (int)std::lround((b - a) / h)), nt = std::max(1, (int)std::lround(M_PI / 2 * b / h));
  const int nz = std::max(1, (int)std::lround(thickness / h));
  TemplateMesh T;
  T.dim = 3, T.order = order, T.nodesPerCell = order == 1 ? 4 : 10, T.nodesPerFace = order == 1 ? 3 : 6;
  // Parameter coordinates (r, θ, z) of every node; positions follow from them.
  std::vector<std::array<double, 3>> param;
  auto vertex = [&](int i, int j, int k) { return (k * (nt + 1) + j) * (nr + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= nt; ++j)
      for (int i = 0; i <= nr; ++i) param.push_back({a + (b - a) * i / nr, M_PI / 2 * j / nt, thickness * k / nz});
  T.numVertices = (int)param.size();
  auto position = [](const std::array<double, 3> &p) {
    return Eigen::Vector3d(p[0] * std::cos(p[1]), p[0] * std::sin(p[1]), p[2]);
  };
  std::vector<std::array<int, 4>> tets;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i < nr; ++i)
        for (const auto &p : perms) {
          int c[3] = {i, j, k};
          std::array<int, 4> t;
          t[0] = vertex(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            c[p[s]]++;
            t[s + 1] = vertex(c[0], c[1], c[2]);
          }
          const Eigen::Vector3d x0 = position(param[t[0]]);
          const double vol = (position(param[t[1]]) - x0).cross(position(param[t[2]]) - x0).dot(position(param[t[3]]) - x0);
          if (vol < 0.0) std::swap(t[1], t[2]);
          tets.push_back(t);
        }
  // Edge nodes, one per distinct edge.
  std::map<std::pair<int, int>, int> edgeNode;
  auto edge = [&](int u, int v) {
    const std::pair<int, int> key(std::min(u, v), std::max(u, v));
    auto it = edgeNode.find(key);
    if (it != edgeNode.end()) return it->second;
    std::array<double, 3> m;
    for (int d = 0; d < 3; ++d) m[d] = 0.5 * (param[u][d] + param[v][d]);
    param.push_back(m);
    return edgeNode[key] = (int)param.size() - 1;
  };
  static const int tetEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}};
  // Boundary faces: the tetrahedron faces met once, oriented away from their tetrahedron.
  std::map<std::array<int, 3>, std::pair<std::array<int, 3>, int>> faces;  // sorted key -> (face, count)
  for (const auto &t : tets) {
    for (int a = 0; a < 4; ++a) T.cells.push_back(t[a]);
    if (order == 2)
      for (const auto &e : tetEdges) T.cells.push_back(edge(t[e[0]], t[e[1]]));
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      for (int a = 0, n = 0; a < 4; ++a)
        if (a != skip) f[n++] = t[a];
      const Eigen::Vector3d p0 = position(param[f[0]]);
      const Eigen::Vector3d nrm = (position(param[f[1]]) - p0).cross(position(param[f[2]]) - p0);
      if (nrm.dot(p0 - position(param[t[skip]])) < 0.0) std::swap(f[1], f[2]);
      std::array<int, 3> key = f;
      std::sort(key.begin(), key.end());
      auto &entry = faces[key];
      entry.first = f;
      entry.second++;
    }
  }
  for (const auto &[key, entry] : faces) {
    if (entry.second != 1) continue;
    const std::array<int, 3> &f = entry.first;
    for (int a = 0; a < 3; ++a) T.faces.push_back(f[a]);
    if (order == 2)
      for (int e = 0; e < 3; ++e) T.faces.push_back(edge(f[e], f[(e + 1) % 3]));
  }
  for (const auto &p : param) {
    const Eigen::Vector3d x = position(p);
    for (int d = 0; d < 3; ++d) T.X.push_back(x(d));
  }
  return T;
}

}  // namespace compax::test
