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
#include "meshing/TriangleAssembly.hh"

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

// Orients the cells, numbers corners before edge nodes and extracts the boundary loop.
bool assemble(const RectangleMeshParams &p, const std::vector<double> &rawX,
              std::vector<std::int32_t> rawCells, TemplateMesh &out, std::string &error) {
  if (!AssembleTriangles(p.order, rawX, std::move(rawCells), std::sqrt(p.width * p.height), out, error))
    return false;
  std::vector<std::int32_t> faces, faceFrom;
  if (!BoundaryFaces(out, faces, faceFrom, error)) return false;
  const int nfn = out.nodesPerFace;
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
