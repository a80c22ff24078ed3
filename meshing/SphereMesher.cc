#include "meshing/SphereMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "meshing/GmshSession.hh"
#include "meshing/ShapeMeshSteps.hh"

namespace compax {

namespace {

// Corner pairs of the Tetrahedron10 edge nodes 4..9, in gmsh order.
constexpr int kTetEdge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}};
// Faces of a positively oriented tetrahedron with outward right-hand normals.
constexpr int kTetFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

int tetEdgeNode(int a, int b) {
  for (int e = 0; e < 6; ++e) {
    if ((kTetEdge[e][0] == a && kTetEdge[e][1] == b) ||
        (kTetEdge[e][0] == b && kTetEdge[e][1] == a)) {
      return 4 + e;
    }
  }
  return -1;
}

struct Geometry {
  int centre = -1;
  int volume = -1;
  std::vector<int> spherePatches;
  std::array<int, 3> mirrorPlanes = {-1, -1, -1};  // surfaces x = 0, y = 0, z = 0 (octant only)
  std::vector<int> poles;  // points (0, 0, ±1) of the geometry (the octant has one)
};

// Unit sphere, or its octant x, y, z >= 0, in gmsh's built-in kernel. Every surface loop
// is oriented with the outward normal, as the volume mesher expects a consistent shell.
Geometry buildGeometry(bool octant) {
  namespace geo = gmsh::model::geo;
  Geometry g;
  const int centre = geo::addPoint(0, 0, 0);
  g.centre = centre;
  std::vector<int> shell;
  if (octant) {
    const int px = geo::addPoint(1, 0, 0), py = geo::addPoint(0, 1, 0), pz = geo::addPoint(0, 0, 1);
    g.poles = {pz};
    const int lx = geo::addLine(centre, px), ly = geo::addLine(centre, py),
              lz = geo::addLine(centre, pz);
    const int axy = geo::addCircleArc(px, centre, py), ayz = geo::addCircleArc(py, centre, pz),
              azx = geo::addCircleArc(pz, centre, px);
    g.mirrorPlanes[0] = geo::addPlaneSurface({geo::addCurveLoop({lz, -ayz, -ly})});
    g.mirrorPlanes[1] = geo::addPlaneSurface({geo::addCurveLoop({lx, -azx, -lz})});
    g.mirrorPlanes[2] = geo::addPlaneSurface({geo::addCurveLoop({ly, -axy, -lx})});
    g.spherePatches.push_back(
        geo::addSurfaceFilling({geo::addCurveLoop({axy, ayz, azx})}, -1, centre));
    shell = {g.mirrorPlanes[0], g.mirrorPlanes[1], g.mirrorPlanes[2], g.spherePatches[0]};
  } else {
    // Eight octant patches bounded by quarter arcs (gmsh arcs must be smaller than pi).
    int axis[3][2];  // axis[k][s]: point at (+1 or -1) on axis k
    for (int k = 0; k < 3; ++k) {
      for (int s = 0; s < 2; ++s) {
        double c[3] = {0, 0, 0};
        c[k] = s == 0 ? 1 : -1;
        axis[k][s] = geo::addPoint(c[0], c[1], c[2]);
      }
    }
    g.poles = {axis[2][0], axis[2][1]};
    std::map<std::pair<int, int>, int> arcs;
    auto arc = [&](int a, int b) {  // signed tag of the arc a -> b
      auto it = arcs.find({b, a});
      if (it != arcs.end()) return -it->second;
      auto jt = arcs.find({a, b});
      if (jt != arcs.end()) return jt->second;
      const int t = geo::addCircleArc(a, centre, b);
      arcs[{a, b}] = t;
      return t;
    };
    for (int o = 0; o < 8; ++o) {
      const int s[3] = {o & 1, (o >> 1) & 1, (o >> 2) & 1};
      const int x = axis[0][s[0]], y = axis[1][s[1]], z = axis[2][s[2]];
      // x -> y -> z is counter-clockwise seen from outside when the octant has an even
      // number of negative axes; otherwise go the other way round.
      const bool even = (s[0] + s[1] + s[2]) % 2 == 0;
      const std::vector<int> loop = even ? std::vector<int>{arc(x, y), arc(y, z), arc(z, x)}
                                         : std::vector<int>{arc(x, z), arc(z, y), arc(y, x)};
      g.spherePatches.push_back(geo::addSurfaceFilling({geo::addCurveLoop(loop)}, -1, centre));
    }
    shell = g.spherePatches;
  }
  g.volume = geo::addVolume({geo::addSurfaceLoop(shell)});
  geo::synchronize();
  return g;
}

// Size as a function of the distance r to the centre, which gmsh computes exactly (a
// distance to the sphere would be sampled on a point cloud): h_interior for r <= 1 - d,
// then linear down to h_surface at r = 1. Threshold interpolates linearly between its two
// sizes whichever is larger, so the sizes are simply given in reverse.
// With pole refinement, the smaller of that and a second threshold on the distance to the poles
// (exact too): h_pole up to pole_radius, then linear up to h_surface at 2 pole_radius.
void setSizeField(const SphereMeshParams &unit, const Geometry &g) {
  namespace field = gmsh::model::mesh::field;
  const int dist = field::add("Distance");
  field::setNumbers(dist, "PointsList", {static_cast<double>(g.centre)});
  const int thr = field::add("Threshold");
  field::setNumber(thr, "InField", dist);
  field::setNumber(thr, "SizeMin", unit.h_interior);
  field::setNumber(thr, "SizeMax", unit.h_surface);
  field::setNumber(thr, "DistMin", 1.0 - SphereMesher::gradingDistance(unit));
  field::setNumber(thr, "DistMax", 1.0);
  field::setNumber(thr, "Sigmoid", 0);
  field::setNumber(thr, "StopAtDistMax", 0);
  if (!(unit.h_pole > 0.0 && unit.h_pole < unit.h_surface)) {
    field::setAsBackgroundMesh(thr);
    return;
  }
  const int pdist = field::add("Distance");
  field::setNumbers(pdist, "PointsList", std::vector<double>(g.poles.begin(), g.poles.end()));
  const int pthr = field::add("Threshold");
  field::setNumber(pthr, "InField", pdist);
  field::setNumber(pthr, "SizeMin", unit.h_pole);
  field::setNumber(pthr, "SizeMax", unit.h_surface);
  field::setNumber(pthr, "DistMin", unit.pole_radius);
  field::setNumber(pthr, "DistMax", 2.0 * unit.pole_radius);
  field::setNumber(pthr, "Sigmoid", 0);
  const int both = field::add("Min");
  field::setNumbers(both, "FieldsList", {static_cast<double>(thr), static_cast<double>(pthr)});
  field::setAsBackgroundMesh(both);
}

constexpr char kOnSphere = 1;
constexpr char kOnPlane[3] = {2, 4, 8};

// Reverses a tetrahedron: swap corners 1 and 2, hence edge nodes 01 <-> 20 and 31 <-> 32.
void flipCell(std::int32_t *n, int nodesPerCell) {
  std::swap(n[1], n[2]);
  if (nodesPerCell == 10) {
    std::swap(n[4], n[6]);
    std::swap(n[8], n[9]);
  }
}

// Whole sphere from the octant by the 8 combinations of reflections; nodes on a mirror
// plane are their own images and are shared, zeros are never negated.
RawMesh mirrorOctant(const RawMesh &q, int cut) {
  RawMesh full;
  full.dim = 3;
  full.nodesPerCell = q.nodesPerCell;
  std::vector<std::int32_t> image(8 * q.numNodes(), -1);
  auto imageOf = [&](int node, int octant) {
    int effective = 0;
    for (int k = 0; k < 3; ++k) {
      if ((octant >> k & 1) && q.X[3 * node + k] != 0.0) effective |= 1 << k;
    }
    std::int32_t &id = image[8 * node + effective];
    if (id < 0) {
      id = full.numNodes();
      for (int k = 0; k < 3; ++k) {
        const double x = q.X[3 * node + k];
        full.X.push_back(effective >> k & 1 ? -x : x);
      }
    }
    return id;
  };
  const int npc = q.nodesPerCell;
  for (int o = 0; o < 8; ++o) {
    if (o & cut) continue;  // not mirrored about a symmetry plane of the scene
    const bool odd = ((o & 1) + (o >> 1 & 1) + (o >> 2 & 1)) % 2 == 1;
    for (int c = 0; c < q.numCells(); ++c) {
      std::int32_t n[10] = {};
      for (int j = 0; j < npc; ++j) n[j] = imageOf(q.cells[npc * c + j], o);
      if (odd) flipCell(n, npc);
      full.cells.insert(full.cells.end(), n, n + npc);
    }
  }
  return full;
}

double signedVolume6(const std::vector<double> &X, const std::int32_t *n) {
  double d[3][3];
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) d[r][k] = X[3 * n[r + 1] + k] - X[3 * n[0] + k];
  }
  return d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
         d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
         d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
}

bool assembleTetrahedra(RawMesh raw, const SphereMeshParams &p, TemplateMesh &out, std::string &error) {
  const int npc = raw.nodesPerCell;
  const double R3 = p.radius * p.radius * p.radius;
  for (int c = 0; c < raw.numCells(); ++c) {
    std::int32_t *n = &raw.cells[npc * c];
    const double v = signedVolume6(raw.X, n);
    if (!(std::abs(v) > 1e-14 * R3)) {
      error = "degenerate tetrahedron in the mesh";
      return false;
    }
    if (v < 0) flipCell(n, npc);
  }
  // Corners in order of first use, then edge nodes in order of first use.
  std::vector<std::int32_t> newId(raw.numNodes(), -1);
  int next = 0;
  for (int pass = 0; pass < (npc == 10 ? 2 : 1); ++pass) {
    for (int c = 0; c < raw.numCells(); ++c) {
      for (int j = pass * 4; j < (pass == 0 ? 4 : 10); ++j) {
        std::int32_t &id = newId[raw.cells[npc * c + j]];
        if (id < 0) id = next++;
      }
    }
    if (pass == 0) out.numVertices = next;
  }
  for (std::size_t i = 0; i < raw.cells.size(); ++i) {
    if ((newId[raw.cells[i]] < out.numVertices) != (static_cast<int>(i % npc) < 4)) {
      error = "a node is used both as a corner and as an edge node";
      return false;
    }
  }
  out.dim = 3;
  out.order = p.order;
  out.nodesPerCell = npc;
  out.nodesPerFace = npc == 10 ? 6 : 3;
  out.X.assign(3 * static_cast<std::size_t>(next), 0.0);
  for (int i = 0; i < raw.numNodes(); ++i) {
    for (int k = 0; k < 3 && newId[i] >= 0; ++k) out.X[3 * newId[i] + k] = raw.X[3 * i + k];
  }
  out.cells.resize(raw.cells.size());
  for (std::size_t i = 0; i < raw.cells.size(); ++i) out.cells[i] = newId[raw.cells[i]];

  std::vector<std::array<double, 3>> pts(next);
  for (int i = 0; i < next; ++i) pts[i] = {out.X[3 * i], out.X[3 * i + 1], out.X[3 * i + 2]};
  std::sort(pts.begin(), pts.end());
  if (std::adjacent_find(pts.begin(), pts.end()) != pts.end()) {
    error = "duplicate nodes in the mesh";
    return false;
  }

  // Boundary faces are the faces of exactly one tetrahedron.
  struct Face {
    std::array<std::int32_t, 3> key;
    std::int32_t cell, local;
  };
  std::vector<Face> faces;
  faces.reserve(4 * out.numCells());
  for (int c = 0; c < out.numCells(); ++c) {
    const std::int32_t *n = &out.cells[npc * c];
    for (int f = 0; f < 4; ++f) {
      std::array<std::int32_t, 3> key = {n[kTetFace[f][0]], n[kTetFace[f][1]], n[kTetFace[f][2]]};
      std::sort(key.begin(), key.end());
      faces.push_back({key, c, f});
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face &a, const Face &b) {
    return std::tie(a.key, a.cell, a.local) < std::tie(b.key, b.cell, b.local);
  });
  std::vector<std::pair<std::int32_t, std::int32_t>> boundary;  // (cell, local face)
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2) {
      error = "a face is shared by more than two tetrahedra";
      return false;
    }
    if (j - i == 1) boundary.emplace_back(faces[i].cell, faces[i].local);
    i = j;
  }
  if (boundary.empty()) {
    error = "the mesh has no boundary";
    return false;
  }
  std::sort(boundary.begin(), boundary.end());
  out.faces.clear();
  out.faces.reserve(boundary.size() * out.nodesPerFace);
  for (const auto &[c, f] : boundary) {
    const std::int32_t *n = &out.cells[npc * c];
    const int *v = kTetFace[f];
    for (int a = 0; a < 3; ++a) out.faces.push_back(n[v[a]]);
    if (npc == 10) {
      for (int a = 0; a < 3; ++a) out.faces.push_back(n[tetEdgeNode(v[a], v[(a + 1) % 3])]);
    }
  }
  return true;
}

}  // namespace

std::string SphereMesher::invalid(const SphereMeshParams &p) {
  const std::string why = GradedSizesProblem(p);
  if (!why.empty()) return why;
  std::ostringstream msg;
  if (!std::isfinite(p.h_pole) || p.h_pole > p.h_surface) {
    msg << "h_pole must be finite and <= h_surface (got h_pole = " << p.h_pole << ", h_surface = " << p.h_surface
        << "; <= 0: no pole refinement)";
  } else if (p.h_pole > 0 && !(std::isfinite(p.pole_radius) && p.pole_radius > 0 && p.pole_radius <= 0.5 * p.radius)) {
    msg << "pole_radius must be in (0, radius / 2] with h_pole set (got " << p.pole_radius << ")";
  } else if (p.cut && !p.symmetric) {
    msg << "a sphere cut by a symmetry plane needs symmetric = true (-mesh_symmetric)";
  } else if (p.cut < 0 || p.cut > 7) {
    msg << "cut must be a mask of bits 0 (x = 0), 1 (y = 0) and 2 (z = 0)";
  }
  return msg.str();
}

std::tuple<double, double, double, double, int, bool, double, double, int> SphereMesher::key(const SphereMeshParams &p) {
  const bool poles = p.h_pole > 0.0 && p.h_pole < p.h_surface;
  return {p.radius, p.h_surface, p.h_interior, gradingDistance(p), p.order, p.symmetric,
          poles ? p.h_pole : 0.0, poles ? p.pole_radius : 0.0, p.cut};
}

// Runs gmsh on the unit octant or sphere and extracts used nodes (scaled by the radius)
// and tetrahedra.
bool SphereMesher::meshWithGmsh(const SphereMeshParams &p, RawMesh &raw, std::string &error) {
  // Unit sphere: gmsh's tolerances are absolute (see DiscMesher).
  SphereMeshParams unit = p;
  unit.radius = 1.0;
  unit.h_surface = p.h_surface / p.radius;
  unit.h_interior = p.h_interior / p.radius;
  unit.grading_distance = std::min(1.0, gradingDistance(p) / p.radius);
  unit.h_pole = p.h_pole / p.radius;
  unit.pole_radius = p.pole_radius / p.radius;
  GmshSession session("compax_sphere");
  gmsh::option::setNumber("Mesh.Algorithm", 6);    // Frontal-Delaunay surfaces
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);  // Delaunay volumes
  gmsh::option::setNumber("Mesh.Optimize", 1);
  gmsh::option::setNumber("Mesh.OptimizeNetgen", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", unit.h_interior);
  const Geometry g = buildGeometry(p.symmetric);
  setSizeField(unit, g);
  gmsh::model::mesh::generate(3);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<int> tagToLocal;
  if (!session.extractCells(3, p.order, g.volume, p.radius, raw, tagToLocal, error)) return false;

  std::vector<char> flags(raw.numNodes(), 0);
  for (int s : g.spherePatches) session.flagNodes(2, s, tagToLocal, flags, kOnSphere);
  for (int k = 0; k < 3 && p.symmetric; ++k)
    session.flagNodes(2, g.mirrorPlanes[k], tagToLocal, flags, kOnPlane[k]);
  // Exact zeros on the mirror planes, so that mirrored copies merge bitwise.
  for (int i = 0; i < raw.numNodes(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!(flags[i] & kOnPlane[k])) continue;
      double &c = raw.X[3 * i + k];
      if (std::abs(c) > 1e-12 * p.radius) {
        error = "node on a mirror plane is off the plane";
        return false;
      }
      c = 0.0;
    }
  }
  if (p.order == 2) {
    for (int c = 0; c < raw.numCells(); ++c) {
      const std::int32_t *n = &raw.cells[10 * c];
      for (int e = 0; e < 6; ++e) {
        const int a = n[kTetEdge[e][0]], b = n[kTetEdge[e][1]], m = n[4 + e];
        if (flags[m] & kOnSphere) continue;
        for (int k = 0; k < 3; ++k) raw.X[3 * m + k] = 0.5 * (raw.X[3 * a + k] + raw.X[3 * b + k]);
      }
    }
  }
  return true;
}

bool SphereMesher::assemble(RawMesh raw, const SphereMeshParams &p, TemplateMesh &out, std::string &error) {
  if (p.symmetric) raw = mirrorOctant(raw, p.cut);
  if (!assembleTetrahedra(std::move(raw), p, out, error)) return false;
  DropFacesOnCuts(out, p.cut);
  return true;
}

}  // namespace compax
