#include "meshing/AnnulusMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <array>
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

constexpr double kPi = 3.14159265358979323846;

constexpr char kOnArc = 1, kOnXAxis = 2, kOnYAxis = 4;

struct Geometry {
  int surface = -1;
  std::vector<int> arcs;   // inner and outer circle arcs
  int lineOnXAxis = -1;    // y = 0 (quarter only)
  int lineOnYAxis = -1;    // x = 0 (quarter only)
};

// The ring a <= r <= 1 (outer radius scaled to 1), or its first quadrant.
Geometry buildGeometry(double a, bool quarter) {
  namespace geo = gmsh::model::geo;
  Geometry g;
  const int centre = geo::addPoint(0, 0, 0);
  if (quarter) {
    const int pa = geo::addPoint(a, 0, 0), pb = geo::addPoint(1, 0, 0);
    const int pc = geo::addPoint(0, 1, 0), pd = geo::addPoint(0, a, 0);
    g.lineOnXAxis = geo::addLine(pa, pb);
    const int outer = geo::addCircleArc(pb, centre, pc);
    g.lineOnYAxis = geo::addLine(pc, pd);
    const int inner = geo::addCircleArc(pd, centre, pa);
    g.arcs = {outer, inner};
    g.surface = geo::addPlaneSurface({geo::addCurveLoop({g.lineOnXAxis, outer, g.lineOnYAxis, inner})});
  } else {
    // Quarter arcs: gmsh arcs must be smaller than pi.
    std::vector<int> loops;
    for (double r : {1.0, a}) {
      const std::array<int, 4> q = {geo::addPoint(r, 0, 0), geo::addPoint(0, r, 0),
                                    geo::addPoint(-r, 0, 0), geo::addPoint(0, -r, 0)};
      std::vector<int> loop;
      for (int i = 0; i < 4; ++i) loop.push_back(geo::addCircleArc(q[i], centre, q[(i + 1) % 4]));
      g.arcs.insert(g.arcs.end(), loop.begin(), loop.end());
      loops.push_back(geo::addCurveLoop(loop));
    }
    g.surface = geo::addPlaneSurface(loops);  // the second loop is the hole
  }
  geo::synchronize();
  return g;
}

}  // namespace

std::string AnnulusMesher::invalid(const AnnulusMeshParams &p) {
  std::ostringstream msg;
  if (!(std::isfinite(p.inner_radius) && p.inner_radius > 0)) {
    msg << "inner_radius must be a finite positive number (got " << p.inner_radius << ")";
  } else if (!(std::isfinite(p.outer_radius) && p.outer_radius > p.inner_radius)) {
    msg << "outer_radius must be finite and > inner_radius (got outer_radius = " << p.outer_radius
        << ", inner_radius = " << p.inner_radius << ")";
  } else if (!(std::isfinite(p.h) && p.h > 0)) {
    msg << "h must be a finite positive number (got " << p.h << ")";
  } else if (p.h > p.outer_radius - p.inner_radius) {
    msg << "h must not exceed the wall thickness (got h = " << p.h
        << ", thickness = " << p.outer_radius - p.inner_radius << ")";
  } else if (p.order != 1 && p.order != 2) {
    msg << "order must be 1 or 2 (got " << p.order << ")";
  }
  return msg.str();
}

std::tuple<double, double, double, int, bool> AnnulusMesher::key(const AnnulusMeshParams &p) {
  return {p.inner_radius, p.outer_radius, p.h, p.order, p.quarter};
}

// Runs gmsh on the unit-scaled ring and extracts the used nodes (scaled back) and the triangles.
bool AnnulusMesher::meshWithGmsh(const AnnulusMeshParams &p, RawMesh &raw, std::string &error) {
  // gmsh's geometric tolerances are absolute: mesh the ring with outer radius 1.
  const double R = p.outer_radius, hUnit = p.h / R;
  GmshSession session("compax_annulus");
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.Smoothing", 1);
  // Uniform size: every size gmsh computes is clamped to h.
  gmsh::option::setNumber("Mesh.MeshSizeMin", hUnit);
  gmsh::option::setNumber("Mesh.MeshSizeMax", hUnit);
  const Geometry g = buildGeometry(p.inner_radius / R, p.quarter);
  gmsh::model::mesh::generate(2);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<int> tagToLocal;
  if (!session.extractCells(2, p.order, g.surface, R, raw, tagToLocal, error)) return false;
  std::vector<char> flags(raw.numNodes(), 0);
  for (int arc : g.arcs) session.flagNodes(1, arc, tagToLocal, flags, kOnArc);
  if (p.quarter) {
    session.flagNodes(1, g.lineOnXAxis, tagToLocal, flags, kOnXAxis);
    session.flagNodes(1, g.lineOnYAxis, tagToLocal, flags, kOnYAxis);
  }
  // Nodes on the straight edges get an exact zero coordinate (a large offset would reveal a
  // misclassified node).
  for (std::size_t i = 0; i < flags.size(); ++i)
    for (int axis = 0; axis < 2; ++axis) {
      if (!(flags[i] & (axis == 0 ? kOnYAxis : kOnXAxis))) continue;
      double &c = raw.X[2 * i + axis];
      if (std::abs(c) > 1e-12 * R) {
        error = "node on a symmetry edge is off the axis";
        return false;
      }
      c = 0.0;
    }
  // Straight edges get their edge node at the exact midpoint; edges on the circles keep gmsh's
  // node on the arc.
  if (p.order == 2)
    for (std::size_t c = 0; c < raw.cells.size() / 6; ++c) {
      const std::int32_t *n = &raw.cells[6 * c];
      for (int e = 0; e < 3; ++e) {
        const int va = n[e], vb = n[(e + 1) % 3], m = n[3 + e];
        if ((flags[m] & kOnArc) && (flags[va] & kOnArc) && (flags[vb] & kOnArc)) continue;
        for (int k = 0; k < 2; ++k) raw.X[2 * m + k] = 0.5 * (raw.X[2 * va + k] + raw.X[2 * vb + k]);
      }
    }
  return true;
}

// Orients the cells, numbers corners before edge nodes and extracts the boundary loops.
bool AnnulusMesher::assemble(RawMesh raw, const AnnulusMeshParams &p, TemplateMesh &out, std::string &error) {
  if (!AssembleTriangles(p.order, raw.X, std::move(raw.cells), p.outer_radius, out, error)) return false;
  std::vector<std::int32_t> faces, faceFrom;
  if (!BoundaryFaces(out, faces, faceFrom, error)) return false;
  const int nfn = out.nodesPerFace;
  const int nf = static_cast<int>(faces.size()) / nfn;
  const int expectedLoops = p.quarter ? 1 : 2;
  // Loops one after the other, each from its vertex of smallest (polar angle, radius).
  auto key = [&](int f) {
    const std::int32_t v = faces[f * nfn];
    const double x = out.X[2 * v], y = out.X[2 * v + 1];
    double t = std::atan2(y, x);
    if (t < 0) t += 2 * kPi;
    return std::make_pair(t, std::hypot(x, y));
  };
  std::vector<int> order(nf);
  for (int f = 0; f < nf; ++f) order[f] = f;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<char> used(nf, 0);
  out.faces.clear();
  out.faces.reserve(faces.size());
  int loops = 0;
  for (int start : order) {
    if (used[start]) continue;
    ++loops;
    int f = start;
    do {
      if (used[f]) {
        error = "the boundary edges do not form closed loops";
        return false;
      }
      used[f] = 1;
      out.faces.insert(out.faces.end(), faces.begin() + f * nfn, faces.begin() + (f + 1) * nfn);
      f = faceFrom[faces[f * nfn + 1]];
    } while (f >= 0 && f != start);
    if (f < 0) {
      error = "the boundary edges do not form closed loops";
      return false;
    }
  }
  if (loops != expectedLoops) {
    std::ostringstream msg;
    msg << "the boundary has " << loops << " loops, expected " << expectedLoops;
    error = msg.str();
    return false;
  }
  return true;
}

}  // namespace compax
