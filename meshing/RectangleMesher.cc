#include "meshing/RectangleMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "meshing/GmshSession.hh"

namespace compax {

namespace {

// gmsh element type numbers (fixed by the MSH format).
constexpr int kGmshTriangle3 = 2;
constexpr int kGmshTriangle6 = 9;

// Side flags of boundary nodes.
constexpr char kOnLeft = 1, kOnRight = 2, kOnBottom = 4, kOnTop = 8;

int divisions(double length, double h) { return std::max(1, static_cast<int>(std::lround(length / h))); }

void flagCurveNodes(int curve, const std::vector<int> &tagToLocal, std::vector<char> &flags, char value) {
  std::vector<std::size_t> tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(tags, coords, params, 1, curve, true, false);
  for (std::size_t t : tags)
    if (t < tagToLocal.size() && tagToLocal[t] >= 0) flags[tagToLocal[t]] |= value;
}

// Runs gmsh on the rectangle scaled so that its longer side is 1 (gmsh's geometric tolerances are
// absolute) and extracts the used nodes, scaled back, and the triangles. Exceptions from gmsh
// propagate to the caller.
bool meshWithGmsh(const RectangleMeshParams &p, std::vector<double> &X, std::vector<std::int32_t> &cells,
                  std::string &error) {
  namespace geo = gmsh::model::geo;
  const double L = std::max(p.width, p.height);
  const double ha = 0.5 * p.width / L, hb = 0.5 * p.height / L, hUnit = p.h / L;
  const int npc = p.order == 2 ? 6 : 3;
  GmshSession session("compax_rectangle");
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.Smoothing", 1);
  // Uniform size: every size gmsh computes is clamped to h.
  gmsh::option::setNumber("Mesh.MeshSizeMin", hUnit);
  gmsh::option::setNumber("Mesh.MeshSizeMax", hUnit);
  const int p0 = geo::addPoint(-ha, -hb, 0), p1 = geo::addPoint(ha, -hb, 0);
  const int p2 = geo::addPoint(ha, hb, 0), p3 = geo::addPoint(-ha, hb, 0);
  const int bottom = geo::addLine(p0, p1), right = geo::addLine(p1, p2);
  const int top = geo::addLine(p2, p3), left = geo::addLine(p3, p0);
  const int surface = geo::addPlaneSurface({geo::addCurveLoop({bottom, right, top, left})});
  if (p.structured) {
    const int nx = divisions(p.width, p.h), ny = divisions(p.height, p.h);
    for (int c : {bottom, top}) geo::mesh::setTransfiniteCurve(c, nx + 1);
    for (int c : {left, right}) geo::mesh::setTransfiniteCurve(c, ny + 1);
    // Alternating diagonals: no preferred shear direction in the structured grid.
    geo::mesh::setTransfiniteSurface(surface, "AlternateLeft", {p0, p1, p2, p3});
  }
  geo::synchronize();
  gmsh::model::mesh::generate(2);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<std::size_t> elemTags, elemNodes;
  gmsh::model::mesh::getElementsByType(p.order == 2 ? kGmshTriangle6 : kGmshTriangle3, elemTags,
                                       elemNodes, surface);
  std::vector<std::size_t> nodeTags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(nodeTags, coords, params, -1, -1, false, false);
  if (elemTags.empty() || elemNodes.size() != elemTags.size() * npc) {
    error = "gmsh produced no triangles";
    return false;
  }
  std::size_t maxTag = 0;
  for (std::size_t t : nodeTags) maxTag = std::max(maxTag, t);
  std::vector<std::size_t> tagToCoord(maxTag + 1, SIZE_MAX);
  for (std::size_t i = 0; i < nodeTags.size(); ++i) tagToCoord[nodeTags[i]] = i;
  std::vector<int> tagToLocal(maxTag + 1, -1);
  for (std::size_t t : elemNodes) {
    if (t > maxTag || tagToCoord[t] == SIZE_MAX) {
      error = "gmsh triangle references an unknown node";
      return false;
    }
    if (tagToLocal[t] < 0) {
      tagToLocal[t] = static_cast<int>(X.size() / 2);
      X.push_back(L * coords[3 * tagToCoord[t]]);
      X.push_back(L * coords[3 * tagToCoord[t] + 1]);
    }
    cells.push_back(tagToLocal[t]);
  }
  std::vector<char> flags(X.size() / 2, 0);
  flagCurveNodes(left, tagToLocal, flags, kOnLeft);
  flagCurveNodes(right, tagToLocal, flags, kOnRight);
  flagCurveNodes(bottom, tagToLocal, flags, kOnBottom);
  flagCurveNodes(top, tagToLocal, flags, kOnTop);
  // Boundary nodes exactly on their sides: a contact patch test needs the sides bitwise flat (a
  // large offset would reveal a misclassified node).
  const double side[4] = {-0.5 * p.width, 0.5 * p.width, -0.5 * p.height, 0.5 * p.height};
  const char sideFlag[4] = {kOnLeft, kOnRight, kOnBottom, kOnTop};
  for (std::size_t i = 0; i < flags.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      if (!(flags[i] & sideFlag[k])) continue;
      double &c = X[2 * i + k / 2];
      if (std::abs(c - side[k]) > 1e-12 * L) {
        error = "node on a side of the rectangle is off that side";
        return false;
      }
      c = side[k];
    }
  // Every edge is straight: its P2 node at the exact midpoint (after the snapping above, so edge
  // nodes of boundary edges are on the side too).
  if (p.order == 2)
    for (std::size_t c = 0; c < cells.size() / 6; ++c) {
      const std::int32_t *n = &cells[6 * c];
      for (int e = 0; e < 3; ++e) {
        const int va = n[e], vb = n[(e + 1) % 3], m = n[3 + e];
        for (int k = 0; k < 2; ++k) X[2 * m + k] = 0.5 * (X[2 * va + k] + X[2 * vb + k]);
      }
    }
  return true;
}

double signedArea(const std::vector<double> &X, const std::int32_t *n) {
  const double ax = X[2 * n[1]] - X[2 * n[0]], ay = X[2 * n[1] + 1] - X[2 * n[0] + 1];
  const double bx = X[2 * n[2]] - X[2 * n[0]], by = X[2 * n[2] + 1] - X[2 * n[0] + 1];
  return 0.5 * (ax * by - ay * bx);
}

// Orients the cells, numbers corners before edge nodes and extracts the boundary loop.
bool assemble(const RectangleMeshParams &p, const std::vector<double> &rawX,
              std::vector<std::int32_t> rawCells, TemplateMesh &out, std::string &error) {
  const int npc = p.order == 2 ? 6 : 3;
  const int nraw = static_cast<int>(rawX.size() / 2), nc = static_cast<int>(rawCells.size()) / npc;
  const double A = p.width * p.height;
  for (int c = 0; c < nc; ++c) {
    std::int32_t *n = &rawCells[npc * c];
    const double a = signedArea(rawX, n);
    if (!(std::abs(a) > 1e-14 * A)) {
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
  out.order = p.order;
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

  // Two nodes at the same place would split the body: refuse rather than hand it out.
  std::vector<std::pair<double, double>> pts(next);
  for (int i = 0; i < next; ++i) pts[i] = {out.X[2 * i], out.X[2 * i + 1]};
  std::sort(pts.begin(), pts.end());
  if (std::adjacent_find(pts.begin(), pts.end()) != pts.end()) {
    error = "duplicate nodes in the mesh";
    return false;
  }

  // Boundary edges: edges of exactly one cell; taken from that cell they run counter-clockwise
  // with the body on the left.
  struct Edge {
    std::int32_t lo, hi, cell, local;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * nc);
  for (int c = 0; c < nc; ++c) {
    const std::int32_t *n = &out.cells[npc * c];
    for (int e = 0; e < 3; ++e) {
      const std::int32_t a = n[e], b = n[(e + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), c, e});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge &a, const Edge &b) {
    return std::tie(a.lo, a.hi, a.cell) < std::tie(b.lo, b.hi, b.cell);
  });
  const int nfn = out.nodesPerFace;
  std::vector<std::int32_t> faceFrom(out.numVertices, -1), faces;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i > 2) {
      error = "an edge is shared by more than two cells";
      return false;
    }
    if (j - i == 1) {
      const std::int32_t *n = &out.cells[npc * edges[i].cell];
      const int e = edges[i].local;
      if (faceFrom[n[e]] >= 0) {
        error = "the boundary is not a simple closed curve";
        return false;
      }
      faceFrom[n[e]] = static_cast<std::int32_t>(faces.size() / nfn);
      faces.push_back(n[e]);
      faces.push_back(n[(e + 1) % 3]);
      if (npc == 6) faces.push_back(n[3 + e]);
    }
    i = j;
  }
  // One loop from the lower-left corner, which is a mesh node (a geometry point).
  const int nf = static_cast<int>(faces.size()) / nfn;
  int start = -1;
  for (int f = 0; f < nf; ++f) {
    const std::int32_t v = faces[f * nfn];
    if (out.X[2 * v] == -0.5 * p.width && out.X[2 * v + 1] == -0.5 * p.height) start = f;
  }
  if (start < 0) {
    error = "no boundary edge starts at the corner (-a/2, -b/2)";
    return false;
  }
  out.faces.clear();
  out.faces.reserve(faces.size());
  int f = start;
  for (int k = 0; k < nf; ++k) {
    out.faces.insert(out.faces.end(), faces.begin() + f * nfn, faces.begin() + (f + 1) * nfn);
    f = faceFrom[faces[f * nfn + 1]];
    if (f < 0 || (f == start) != (k == nf - 1)) {
      error = "the boundary edges do not form one closed loop";
      return false;
    }
  }
  return true;
}

using CacheKey = std::tuple<double, double, double, int, bool>;

}  // namespace

std::string RectangleMesher::validate(const RectangleMeshParams &p) {
  std::ostringstream msg;
  if (!(std::isfinite(p.width) && p.width > 0)) {
    msg << "rectangle mesh: width must be a finite positive number (got " << p.width << ")";
  } else if (!(std::isfinite(p.height) && p.height > 0)) {
    msg << "rectangle mesh: height must be a finite positive number (got " << p.height << ")";
  } else if (!(std::isfinite(p.h) && p.h > 0)) {
    msg << "rectangle mesh: h must be a finite positive number (got " << p.h << ")";
  } else if (p.h > std::min(p.width, p.height)) {
    // Coarser than the shorter side leaves no element across it.
    msg << "rectangle mesh: h must not exceed the shorter side (got h = " << p.h
        << ", width = " << p.width << ", height = " << p.height << ")";
  } else if (p.order != 1 && p.order != 2) {
    msg << "rectangle mesh: order must be 1 or 2 (got " << p.order << ")";
  }
  return msg.str();
}

bool RectangleMesher::build(const RectangleMeshParams &p, TemplateMesh &out, std::string &error) {
  out = TemplateMesh();
  error = validate(p);
  if (!error.empty()) return false;
  std::vector<double> X;
  std::vector<std::int32_t> cells;
  try {
    if (!meshWithGmsh(p, X, cells, error)) {
      error = "rectangle mesh: " + error;
      return false;
    }
  } catch (const std::exception &e) {
    error = std::string("rectangle mesh: gmsh failed: ") + e.what();
    return false;
  } catch (const std::string &e) {
    error = "rectangle mesh: gmsh failed: " + e;
    return false;
  } catch (...) {
    error = "rectangle mesh: gmsh failed with an unknown exception";
    return false;
  }
  if (!assemble(p, X, std::move(cells), out, error)) {
    error = "rectangle mesh: " + error;
    out = TemplateMesh();
    return false;
  }
  return true;
}

const TemplateMesh &RectangleMesher::get(const RectangleMeshParams &p, std::string &error) {
  static std::mutex cacheMutex;
  static std::map<CacheKey, TemplateMesh> cache;  // never moves its elements
  static const TemplateMesh empty;
  error = validate(p);
  if (!error.empty()) return empty;
  std::lock_guard<std::mutex> lock(cacheMutex);
  const CacheKey key{p.width, p.height, p.h, p.order, p.structured};
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  TemplateMesh mesh;
  if (!build(p, mesh, error)) return empty;
  return cache.emplace(key, std::move(mesh)).first->second;
}

}  // namespace compax
