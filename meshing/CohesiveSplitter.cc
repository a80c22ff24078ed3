#include "meshing/CohesiveSplitter.hh"

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace compax {

bool CohesiveSplitter::split(const TemplateMesh &T, SplitMesh &out, std::string &error)
{
  out = SplitMesh();
  if (T.dim != 2 || (T.order != 1 && T.order != 2)) {
    error = "only P1 and P2 triangle meshes can be split";
    return false;
  }
  const int nc = T.numCells(), nen = T.nodesPerCell, nfn = T.nodesPerFace;
  TemplateMesh &M = out.mesh;
  M.dim = 2, M.order = T.order, M.nodesPerCell = nen, M.nodesPerFace = nfn;
  // Corners first (3 per cell), then edge nodes (3 per cell for P2): the TemplateMesh convention.
  M.numVertices = 3 * nc;
  const int nn = nc * nen;
  M.X.resize((size_t)nn * 2);
  M.cells.resize((size_t)nc * nen);
  out.origin.resize(nn);
  for (int c = 0; c < nc; ++c)
    for (int a = 0; a < nen; ++a) {
      const int node = a < 3 ? 3 * c + a : 3 * nc + 3 * c + (a - 3);
      const int src = T.cells[(size_t)c * nen + a];
      M.cells[(size_t)c * nen + a] = node;
      out.origin[node] = src;
      M.X[(size_t)node * 2] = T.X[(size_t)src * 2];
      M.X[(size_t)node * 2 + 1] = T.X[(size_t)src * 2 + 1];
    }
  // Edges by their (sorted) corner pair: the cells using them.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
  for (int c = 0; c < nc; ++c)
    for (int e = 0; e < 3; ++e) {
      const int a = T.cells[(size_t)c * nen + e], b = T.cells[(size_t)c * nen + (e + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].emplace_back(c, e);
    }
  for (const auto &[key, uses] : edges) {
    if (uses.size() > 2) {
      error = "edge " + std::to_string(key.first) + "-" + std::to_string(key.second) + " is shared by " +
              std::to_string(uses.size()) + " triangles";
      return false;
    }
    if (uses.size() == 2)
      for (const auto &u : {uses[0], uses[1]}) out.links.push_back(u.first), out.links.push_back(u.second);
  }
  // Outer faces: the same edges, on the private nodes of the one cell that owns each.
  for (int f = 0; f < T.numFaces(); ++f) {
    const int a = T.faces[(size_t)f * nfn], b = T.faces[(size_t)f * nfn + 1];
    const auto it = edges.find({std::min(a, b), std::max(a, b)});
    if (it == edges.end() || it->second.size() != 1) {
      error = "boundary face " + std::to_string(f) + " is not the edge of exactly one triangle";
      return false;
    }
    const auto [c, e] = it->second[0];
    const int *cn = &M.cells[(size_t)c * nen];
    // The cell is counter-clockwise, so its edge e runs with the body on the left, as faces do.
    M.faces.push_back(cn[e]);
    M.faces.push_back(cn[(e + 1) % 3]);
    if (nfn == 3) M.faces.push_back(cn[3 + e]);
  }
  return true;
}

const SplitMesh &CohesiveSplitter::get(const TemplateMesh &T, std::string &error)
{
  static std::mutex lock;
  static std::map<const TemplateMesh *, std::unique_ptr<SplitMesh>> cache;
  std::lock_guard<std::mutex> guard(lock);
  auto &slot = cache[&T];
  if (!slot) {
    slot = std::make_unique<SplitMesh>();
    if (!split(T, *slot, error)) slot->mesh = TemplateMesh();
  }
  return *slot;
}

}  // namespace compax
