#include "meshing/TriangleAssembly.hh"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <utility>

namespace compax {

namespace {

double SignedArea(const std::vector<double> &X, const std::int32_t *n)
{
  const double ax = X[2 * n[1]] - X[2 * n[0]], ay = X[2 * n[1] + 1] - X[2 * n[0] + 1];
  const double bx = X[2 * n[2]] - X[2 * n[0]], by = X[2 * n[2] + 1] - X[2 * n[0] + 1];
  return 0.5 * (ax * by - ay * bx);
}

}  // namespace

bool AssembleTriangles(int order, const std::vector<double> &rawX, std::vector<std::int32_t> rawCells,
                       double lengthScale, TemplateMesh &out, std::string &error)
{
  const int npc = order == 2 ? 6 : 3;
  const int nraw = static_cast<int>(rawX.size() / 2), nc = static_cast<int>(rawCells.size()) / npc;
  for (int c = 0; c < nc; ++c) {
    std::int32_t *n = &rawCells[npc * c];
    const double a = SignedArea(rawX, n);
    if (!(std::abs(a) > 1e-14 * lengthScale * lengthScale)) {
      error = "degenerate triangle in the mesh";
      return false;
    }
    if (a < 0) {
      std::swap(n[1], n[2]);
      if (npc == 6) std::swap(n[3], n[5]);  // n01 <-> n20, n12 stays
    }
  }
  std::vector<std::int32_t> newId(nraw, -1);
  int next = 0;
  for (int pass = 0; pass < (npc == 6 ? 2 : 1); ++pass) {
    for (int c = 0; c < nc; ++c)
      for (int j = pass * 3; j < pass * 3 + 3; ++j) {
        std::int32_t &id = newId[rawCells[npc * c + j]];
        if (id < 0) id = next++;
      }
    if (pass == 0) out.numVertices = next;
  }
  for (int c = 0; c < nc && npc == 6; ++c)
    for (int j = 0; j < 6; ++j)
      if ((newId[rawCells[npc * c + j]] < out.numVertices) != (j < 3)) {
        error = "a node is used both as a corner and as an edge node";
        return false;
      }
  out.dim = 2;
  out.order = order;
  out.nodesPerCell = npc;
  out.nodesPerFace = npc == 6 ? 3 : 2;
  out.X.assign(2 * static_cast<std::size_t>(next), 0.0);
  for (int i = 0; i < nraw; ++i) {
    if (newId[i] < 0) continue;
    out.X[2 * newId[i]] = rawX[2 * i];
    out.X[2 * newId[i] + 1] = rawX[2 * i + 1];
  }
  out.cells.resize(rawCells.size());
  for (std::size_t i = 0; i < rawCells.size(); ++i) out.cells[i] = newId[rawCells[i]];

  std::vector<std::pair<double, double>> pts(next);
  for (int i = 0; i < next; ++i) pts[i] = {out.X[2 * i], out.X[2 * i + 1]};
  std::sort(pts.begin(), pts.end());
  if (std::adjacent_find(pts.begin(), pts.end()) != pts.end()) {
    error = "duplicate nodes in the mesh";
    return false;
  }
  return true;
}

bool BoundaryFaces(const TemplateMesh &m, std::vector<std::int32_t> &faces,
                   std::vector<std::int32_t> &faceFrom, std::string &error)
{
  struct Edge {
    std::int32_t lo, hi, cell, local;
  };
  const int npc = m.nodesPerCell, nfn = m.nodesPerFace, nc = m.numCells();
  std::vector<Edge> edges;
  edges.reserve(3 * static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const std::int32_t *n = &m.cells[npc * c];
    for (int e = 0; e < 3; ++e) {
      const std::int32_t a = n[e], b = n[(e + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), c, e});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge &a, const Edge &b) {
    return std::tie(a.lo, a.hi, a.cell) < std::tie(b.lo, b.hi, b.cell);
  });
  faces.clear();
  faceFrom.assign(m.numVertices, -1);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i > 2) {
      error = "an edge is shared by more than two cells";
      return false;
    }
    if (j - i == 1) {
      const std::int32_t *n = &m.cells[npc * edges[i].cell];
      const int e = edges[i].local;
      if (faceFrom[n[e]] >= 0) {
        error = "the boundary is not a set of simple closed curves";
        return false;
      }
      faceFrom[n[e]] = static_cast<std::int32_t>(faces.size() / nfn);
      faces.push_back(n[e]);
      faces.push_back(n[(e + 1) % 3]);
      if (npc == 6) faces.push_back(n[3 + e]);
    }
    i = j;
  }
  return true;
}

}  // namespace compax
