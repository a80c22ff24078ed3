#include "meshing/AnnulusMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <array>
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

constexpr double kPi = 3.14159265358979323846;

// gmsh element type numbers (fixed by the MSH format).
constexpr int kGmshTriangle3 = 2;
constexpr int kGmshTriangle6 = 9;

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

void flagCurveNodes(int curve, const std::vector<int> &tagToLocal, std::vector<char> &flags, char value) {
  std::vector<std::size_t> tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(tags, coords, params, 1, curve, true, false);
  for (std::size_t t : tags)
    if (t < tagToLocal.size() && tagToLocal[t] >= 0) flags[tagToLocal[t]] |= value;
}

// Runs gmsh on the unit-scaled ring and extracts the used nodes (scaled back) and the triangles.
// Exceptions from gmsh propagate to the caller.
bool meshWithGmsh(const AnnulusMeshParams &p, std::vector<double> &X, std::vector<std::int32_t> &cells,
                  std::string &error) {
  // gmsh's geometric tolerances are absolute: mesh the ring with outer radius 1.
  const double R = p.outer_radius, hUnit = p.h / R;
  const int npc = p.order == 2 ? 6 : 3;
  {
    GmshSession session("compax_annulus");
    gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
    gmsh::option::setNumber("Mesh.Smoothing", 1);
    // Uniform size: every size gmsh computes is clamped to h.
    gmsh::option::setNumber("Mesh.MeshSizeMin", hUnit);
    gmsh::option::setNumber("Mesh.MeshSizeMax", hUnit);
    const Geometry g = buildGeometry(p.inner_radius / R, p.quarter);
    gmsh::model::mesh::generate(2);
    if (p.order == 2) gmsh::model::mesh::setOrder(2);

    std::vector<std::size_t> elemTags, elemNodes;
    gmsh::model::mesh::getElementsByType(p.order == 2 ? kGmshTriangle6 : kGmshTriangle3, elemTags,
                                         elemNodes, g.surface);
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
    // Only nodes used by triangles (not the arcs' centre).
    std::vector<int> tagToLocal(maxTag + 1, -1);
    for (std::size_t t : elemNodes) {
      if (t > maxTag || tagToCoord[t] == SIZE_MAX) {
        error = "gmsh triangle references an unknown node";
        return false;
      }
      if (tagToLocal[t] < 0) {
        tagToLocal[t] = static_cast<int>(X.size() / 2);
        X.push_back(R * coords[3 * tagToCoord[t]]);
        X.push_back(R * coords[3 * tagToCoord[t] + 1]);
      }
      cells.push_back(tagToLocal[t]);
    }
    std::vector<char> flags(X.size() / 2, 0);
    for (int arc : g.arcs) flagCurveNodes(arc, tagToLocal, flags, kOnArc);
    if (p.quarter) {
      flagCurveNodes(g.lineOnXAxis, tagToLocal, flags, kOnXAxis);
      flagCurveNodes(g.lineOnYAxis, tagToLocal, flags, kOnYAxis);
    }
    // Nodes on the straight edges get an exact zero coordinate (a large offset would reveal a
    // misclassified node).
    for (std::size_t i = 0; i < flags.size(); ++i)
      for (int axis = 0; axis < 2; ++axis) {
        if (!(flags[i] & (axis == 0 ? kOnYAxis : kOnXAxis))) continue;
        double &c = X[2 * i + axis];
        if (std::abs(c) > 1e-12 * R) {
          error = "node on a symmetry edge is off the axis";
          return false;
        }
        c = 0.0;
      }
    // Straight edges get their edge node at the exact midpoint; edges on the circles keep gmsh's
    // node on the arc.
    if (p.order == 2)
      for (std::size_t c = 0; c < cells.size() / 6; ++c) {
        const std::int32_t *n = &cells[6 * c];
        for (int e = 0; e < 3; ++e) {
          const int va = n[e], vb = n[(e + 1) % 3], m = n[3 + e];
          if ((flags[m] & kOnArc) && (flags[va] & kOnArc) && (flags[vb] & kOnArc)) continue;
          for (int k = 0; k < 2; ++k) X[2 * m + k] = 0.5 * (X[2 * va + k] + X[2 * vb + k]);
        }
      }
  }
  return true;
}

// Orients the cells, numbers corners before edge nodes and extracts the boundary loops.
bool assemble(const AnnulusMeshParams &p, const std::vector<double> &rawX,
              std::vector<std::int32_t> rawCells, TemplateMesh &out, std::string &error) {
  if (!AssembleTriangles(p.order, rawX, std::move(rawCells), p.outer_radius, out, error)) return false;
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

using CacheKey = std::tuple<double, double, double, int, bool>;

}  // namespace

std::string AnnulusMesher::validate(const AnnulusMeshParams &p) {
  std::ostringstream msg;
  if (!(std::isfinite(p.inner_radius) && p.inner_radius > 0)) {
    msg << "annulus mesh: inner_radius must be a finite positive number (got " << p.inner_radius << ")";
  } else if (!(std::isfinite(p.outer_radius) && p.outer_radius > p.inner_radius)) {
    msg << "annulus mesh: outer_radius must be finite and > inner_radius (got outer_radius = "
        << p.outer_radius << ", inner_radius = " << p.inner_radius << ")";
  } else if (!(std::isfinite(p.h) && p.h > 0)) {
    msg << "annulus mesh: h must be a finite positive number (got " << p.h << ")";
  } else if (p.h > p.outer_radius - p.inner_radius) {
    msg << "annulus mesh: h must not exceed the wall thickness (got h = " << p.h
        << ", thickness = " << p.outer_radius - p.inner_radius << ")";
  } else if (p.order != 1 && p.order != 2) {
    msg << "annulus mesh: order must be 1 or 2 (got " << p.order << ")";
  }
  return msg.str();
}

bool AnnulusMesher::build(const AnnulusMeshParams &p, TemplateMesh &out, std::string &error) {
  out = TemplateMesh();
  error = validate(p);
  if (!error.empty()) return false;
  std::vector<double> X;
  std::vector<std::int32_t> cells;
  try {
    if (!meshWithGmsh(p, X, cells, error)) {
      error = "annulus mesh: " + error;
      return false;
    }
  } catch (const std::exception &e) {
    error = std::string("annulus mesh: gmsh failed: ") + e.what();
    return false;
  } catch (const std::string &e) {
    error = "annulus mesh: gmsh failed: " + e;
    return false;
  } catch (...) {
    error = "annulus mesh: gmsh failed with an unknown exception";
    return false;
  }
  if (!assemble(p, X, std::move(cells), out, error)) {
    error = "annulus mesh: " + error;
    out = TemplateMesh();
    return false;
  }
  return true;
}

const TemplateMesh &AnnulusMesher::get(const AnnulusMeshParams &p, std::string &error) {
  static std::mutex cacheMutex;
  static std::map<CacheKey, TemplateMesh> cache;  // never moves its elements
  static const TemplateMesh empty;
  error = validate(p);
  if (!error.empty()) return empty;
  std::lock_guard<std::mutex> lock(cacheMutex);
  const CacheKey key{p.inner_radius, p.outer_radius, p.h, p.order, p.quarter};
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  TemplateMesh mesh;
  if (!build(p, mesh, error)) return empty;
  return cache.emplace(key, std::move(mesh)).first->second;
}

}  // namespace compax
