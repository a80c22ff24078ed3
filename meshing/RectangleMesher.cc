#include "meshing/RectangleMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <utility>
#include <vector>

#include "meshing/GmshSession.hh"
#include "meshing/TriangleAssembly.hh"

namespace compax {

namespace {

// Side flags of boundary nodes.
constexpr char kOnLeft = 1, kOnRight = 2, kOnBottom = 4, kOnTop = 8;

int divisions(double length, double h) { return std::max(1, static_cast<int>(std::lround(length / h))); }

}  // namespace

std::string RectangleMesher::invalid(const RectangleMeshParams &p) {
  std::ostringstream msg;
  if (!(std::isfinite(p.width) && p.width > 0)) {
    msg << "width must be a finite positive number (got " << p.width << ")";
  } else if (!(std::isfinite(p.height) && p.height > 0)) {
    msg << "height must be a finite positive number (got " << p.height << ")";
  } else if (!(std::isfinite(p.h) && p.h > 0)) {
    msg << "h must be a finite positive number (got " << p.h << ")";
  } else if (p.h > std::min(p.width, p.height)) {
    // Coarser than the shorter side leaves no element across it.
    msg << "h must not exceed the shorter side (got h = " << p.h << ", width = " << p.width
        << ", height = " << p.height << ")";
  } else if (p.order != 1 && p.order != 2) {
    msg << "order must be 1 or 2 (got " << p.order << ")";
  }
  return msg.str();
}

std::tuple<double, double, double, int, bool> RectangleMesher::key(const RectangleMeshParams &p) {
  return {p.width, p.height, p.h, p.order, p.structured};
}

// Runs gmsh on the rectangle scaled so that its longer side is 1 (gmsh's geometric tolerances are
// absolute) and extracts the used nodes, scaled back, and the triangles.
bool RectangleMesher::meshWithGmsh(const RectangleMeshParams &p, RawMesh &raw, std::string &error) {
  namespace geo = gmsh::model::geo;
  const double L = std::max(p.width, p.height);
  const double ha = 0.5 * p.width / L, hb = 0.5 * p.height / L, hUnit = p.h / L;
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

  std::vector<int> tagToLocal;
  if (!session.extractCells(2, p.order, surface, L, raw, tagToLocal, error)) return false;
  std::vector<char> flags(raw.numNodes(), 0);
  session.flagNodes(1, left, tagToLocal, flags, kOnLeft);
  session.flagNodes(1, right, tagToLocal, flags, kOnRight);
  session.flagNodes(1, bottom, tagToLocal, flags, kOnBottom);
  session.flagNodes(1, top, tagToLocal, flags, kOnTop);
  // Boundary nodes exactly on their sides: a contact patch test needs the sides bitwise flat (a
  // large offset would reveal a misclassified node).
  const double side[4] = {-0.5 * p.width, 0.5 * p.width, -0.5 * p.height, 0.5 * p.height};
  const char sideFlag[4] = {kOnLeft, kOnRight, kOnBottom, kOnTop};
  for (std::size_t i = 0; i < flags.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      if (!(flags[i] & sideFlag[k])) continue;
      double &c = raw.X[2 * i + k / 2];
      if (std::abs(c - side[k]) > 1e-12 * L) {
        error = "node on a side of the rectangle is off that side";
        return false;
      }
      c = side[k];
    }
  // Every edge is straight: its P2 node at the exact midpoint (after the snapping above, so edge
  // nodes of boundary edges are on the side too).
  if (p.order == 2)
    for (std::size_t c = 0; c < raw.cells.size() / 6; ++c) {
      const std::int32_t *n = &raw.cells[6 * c];
      for (int e = 0; e < 3; ++e) {
        const int va = n[e], vb = n[(e + 1) % 3], m = n[3 + e];
        for (int k = 0; k < 2; ++k) raw.X[2 * m + k] = 0.5 * (raw.X[2 * va + k] + raw.X[2 * vb + k]);
      }
    }
  return true;
}

// Orients the cells, numbers corners before edge nodes and extracts the boundary loop.
bool RectangleMesher::assemble(RawMesh raw, const RectangleMeshParams &p, TemplateMesh &out, std::string &error) {
  if (!AssembleTriangles(p.order, raw.X, std::move(raw.cells), std::sqrt(p.width * p.height), out, error))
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

}  // namespace compax
