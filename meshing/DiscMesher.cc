#include "meshing/DiscMesher.hh"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "meshing/GmshSession.hh"
#include "meshing/TriangleAssembly.hh"

namespace compax {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The domain gmsh meshes: the whole disc, the quarter disc (sector between +x and +y,
// mirrored about both axes) or the octant (sector between +x and the diagonal x = y,
// mirrored about the diagonal, then about both axes).
enum class Domain { Disc, Quarter, Octant };

Domain domainOf(const DiscMeshParams &p) {
  if (!p.symmetric) return Domain::Disc;
  return p.diagonal ? Domain::Octant : Domain::Quarter;
}

struct Geometry {
  int surface = -1;
  std::vector<int> arcs;
  double arcAngle = 0.5 * kPi;  // angle spanned by each arc
  int lineOnXAxis = -1;         // y = 0 mirror line (quarter and octant)
  int lineOnYAxis = -1;         // x = 0 mirror line (quarter only)
  int lineOnDiagonal = -1;      // x = y mirror line (octant only)
};

Geometry buildGeometry(double R, Domain domain) {
  namespace geo = gmsh::model::geo;
  Geometry g;
  const int centre = geo::addPoint(0, 0, 0);
  std::vector<int> loop;
  if (domain == Domain::Octant) {
    // Both coordinates of the arc's end are the same double (sqrt is correctly rounded),
    // so the diagonal starts exactly on x = y; cos(pi/4) and sin(pi/4) differ by an ulp.
    const double s = R * std::sqrt(0.5);
    const int a = geo::addPoint(R, 0, 0);
    const int b = geo::addPoint(s, s, 0);
    g.lineOnXAxis = geo::addLine(centre, a);
    g.arcs.push_back(geo::addCircleArc(a, centre, b));
    g.lineOnDiagonal = geo::addLine(b, centre);
    g.arcAngle = 0.25 * kPi;
    loop = {g.lineOnXAxis, g.arcs[0], g.lineOnDiagonal};
  } else if (domain == Domain::Quarter) {
    const int a = geo::addPoint(R, 0, 0);
    const int b = geo::addPoint(0, R, 0);
    g.lineOnXAxis = geo::addLine(centre, a);
    g.arcs.push_back(geo::addCircleArc(a, centre, b));
    g.lineOnYAxis = geo::addLine(b, centre);
    loop = {g.lineOnXAxis, g.arcs[0], g.lineOnYAxis};
  } else {
    // Four quarter arcs: gmsh arcs must be smaller than pi.
    const std::array<int, 4> q = {geo::addPoint(R, 0, 0), geo::addPoint(0, R, 0),
                                  geo::addPoint(-R, 0, 0), geo::addPoint(0, -R, 0)};
    for (int i = 0; i < 4; ++i) g.arcs.push_back(geo::addCircleArc(q[i], centre, q[(i + 1) % 4]));
    loop = g.arcs;
  }
  g.surface = geo::addPlaneSurface({geo::addCurveLoop(loop)});
  geo::synchronize();
  return g;
}

void setSizeField(const DiscMeshParams &p, const Geometry &g) {
  namespace field = gmsh::model::mesh::field;
  // The Distance field measures the distance to points sampled on the curves; spacing
  // them at h_surface / 4 keeps the size error near the circle at a few percent.
  const double arcLength = g.arcAngle * p.radius;
  const double samples = std::min(1e6, std::ceil(arcLength / (0.25 * p.h_surface)) + 1);
  const int dist = field::add("Distance");
  field::setNumbers(dist, "CurvesList", std::vector<double>(g.arcs.begin(), g.arcs.end()));
  field::setNumber(dist, "NumPointsPerCurve", samples);
  const int thr = field::add("Threshold");
  field::setNumber(thr, "InField", dist);
  field::setNumber(thr, "SizeMin", p.h_surface);
  field::setNumber(thr, "SizeMax", p.h_interior);
  field::setNumber(thr, "DistMin", 0);
  field::setNumber(thr, "DistMax", DiscMesher::gradingDistance(p));
  field::setNumber(thr, "Sigmoid", 0);
  field::setNumber(thr, "StopAtDistMax", 0);
  field::setAsBackgroundMesh(thr);
}

constexpr char kOnArc = 1, kOnXAxis = 2, kOnYAxis = 4, kOnDiagonal = 8;

// Reverses a cell's orientation (swaps corners 1 and 2 and the edge nodes to match).
void flipCell(std::int32_t *n, int nodesPerCell) {
  std::swap(n[1], n[2]);
  if (nodesPerCell == 6) std::swap(n[3], n[5]);  // n01 <-> n20, n12 stays
}

// Builds the quarter disc from the octant mesh by the reflection x <-> y. Nodes on the
// diagonal (x == y exactly) are their own image and shared by both halves; swapping is
// exact, so straight edge nodes stay exact midpoints and arc nodes stay on the circle.
RawMesh mirrorOctant(const RawMesh &o) {
  RawMesh q;
  q.nodesPerCell = o.nodesPerCell;
  q.X = o.X;
  std::vector<std::int32_t> image(o.numNodes());
  for (int i = 0; i < o.numNodes(); ++i) {
    const double x = o.X[2 * i], y = o.X[2 * i + 1];
    if (x == y) {
      image[i] = i;
    } else {
      image[i] = q.numNodes();
      q.X.push_back(y);
      q.X.push_back(x);
    }
  }
  const int npc = o.nodesPerCell;
  q.cells = o.cells;
  for (int c = 0; c < o.numCells(); ++c) {
    std::int32_t n[6];
    for (int j = 0; j < npc; ++j) n[j] = image[o.cells[npc * c + j]];
    flipCell(n, npc);  // one reflection reverses orientation
    q.cells.insert(q.cells.end(), n, n + npc);
  }
  return q;
}

// Builds the whole disc from the quarter mesh by reflections about x = 0 and y = 0.
// A node on a mirror line is its own image, so it is created once and shared by the
// copies on both sides; zeros are never negated, so no -0.0 appears.
RawMesh mirrorQuarter(const RawMesh &q) {
  // Quadrants counter-clockwise: (+,+), (-,+), (-,-), (+,-).
  static const int sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  auto quadrantOf = [](int x, int y) { return y > 0 ? (x > 0 ? 0 : 1) : (x < 0 ? 2 : 3); };
  RawMesh full;
  full.nodesPerCell = q.nodesPerCell;
  std::vector<std::int32_t> image(4 * q.numNodes(), -1);
  auto imageOf = [&](int node, int quadrant) {
    const double x = q.X[2 * node], y = q.X[2 * node + 1];
    const int fx = x == 0.0 ? 1 : sx[quadrant], fy = y == 0.0 ? 1 : sy[quadrant];
    std::int32_t &id = image[4 * node + quadrantOf(fx, fy)];
    if (id < 0) {
      id = full.numNodes();
      full.X.push_back(fx < 0 ? -x : x);
      full.X.push_back(fy < 0 ? -y : y);
    }
    return id;
  };
  const int npc = q.nodesPerCell;
  for (int k = 0; k < 4; ++k) {
    for (int c = 0; c < q.numCells(); ++c) {
      std::int32_t n[6];
      for (int j = 0; j < npc; ++j) n[j] = imageOf(q.cells[npc * c + j], k);
      if (sx[k] * sy[k] < 0) flipCell(n, npc);  // one reflection reverses orientation
      full.cells.insert(full.cells.end(), n, n + npc);
    }
  }
  return full;
}

// Numbers the mirrored mesh and lists its boundary as one loop.
bool assembleLoop(RawMesh raw, const DiscMeshParams &p, TemplateMesh &out, std::string &error) {
  if (!AssembleTriangles(p.order, raw.X, std::move(raw.cells), p.radius, out, error)) return false;
  std::vector<std::int32_t> faces, faceFrom;
  if (!BoundaryFaces(out, faces, faceFrom, error)) return false;

  // Order the faces as one loop starting at the node of smallest polar angle in
  // [0, 2 pi), i.e. (R, 0): a reproducible, easily described start.
  const int nf = static_cast<int>(faces.size()) / out.nodesPerFace;
  if (nf == 0) {
    error = "the mesh has no boundary";
    return false;
  }
  auto angle = [&](std::int32_t v) {
    const double t = std::atan2(out.X[2 * v + 1], out.X[2 * v]);
    return t < 0 ? t + 2 * kPi : t;
  };
  int start = 0;
  for (int f = 1; f < nf; ++f) {
    if (angle(faces[f * out.nodesPerFace]) < angle(faces[start * out.nodesPerFace])) start = f;
  }
  out.faces.clear();
  out.faces.reserve(faces.size());
  int f = start;
  for (int k = 0; k < nf; ++k) {
    out.faces.insert(out.faces.end(), faces.begin() + f * out.nodesPerFace,
                     faces.begin() + (f + 1) * out.nodesPerFace);
    const std::int32_t endVertex = faces[f * out.nodesPerFace + 1];
    f = faceFrom[endVertex];
    if (f < 0 || (f == start) != (k == nf - 1)) {
      error = "the boundary edges do not form one closed loop";
      return false;
    }
  }
  return true;
}

}  // namespace

std::tuple<double, double, double, double, int, bool, bool> DiscMesher::key(const DiscMeshParams &p) {
  return {p.radius, p.h_surface, p.h_interior, gradingDistance(p), p.order, p.symmetric, p.diagonal};
}

std::string DiscMesher::invalid(const DiscMeshParams &p) {
  std::string why = GradedSizesProblem(p);
  // The octant is mirrored into the quarter, which the axis mirrors complete.
  if (why.empty() && p.diagonal && !p.symmetric) why = "diagonal symmetry needs symmetric = true";
  return why;
}

// Runs gmsh on the octant (p.symmetric and p.diagonal), the quarter disc (p.symmetric) or
// the whole disc and extracts the used nodes and the triangles.
bool DiscMesher::meshWithGmsh(const DiscMeshParams &p, RawMesh &raw, std::string &error) {
  // gmsh meshes the unit disc: its geometric tolerances are absolute (1e-8 by default)
  // and would break particles measured in metres. Coordinates are scaled back below.
  DiscMeshParams unit = p;
  unit.radius = 1.0;
  unit.h_surface = p.h_surface / p.radius;
  unit.h_interior = p.h_interior / p.radius;
  unit.grading_distance = gradingDistance(p) / p.radius;
  GmshSession session("compax_disc");
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
  gmsh::option::setNumber("Mesh.Smoothing", 1);
  gmsh::option::setNumber("Mesh.MeshSizeMax", unit.h_interior);
  const Geometry g = buildGeometry(1.0, domainOf(p));
  setSizeField(unit, g);
  gmsh::model::mesh::generate(2);
  if (p.order == 2) gmsh::model::mesh::setOrder(2);

  std::vector<int> tagToLocal;
  if (!session.extractCells(2, p.order, g.surface, p.radius, raw, tagToLocal, error)) return false;

  std::vector<char> flags(raw.numNodes(), 0);
  for (int arc : g.arcs) session.flagNodes(1, arc, tagToLocal, flags, kOnArc);
  // Tag -1 would select every curve: only the mirror lines of this domain are flagged.
  if (g.lineOnXAxis >= 0) session.flagNodes(1, g.lineOnXAxis, tagToLocal, flags, kOnXAxis);
  if (g.lineOnYAxis >= 0) session.flagNodes(1, g.lineOnYAxis, tagToLocal, flags, kOnYAxis);
  if (g.lineOnDiagonal >= 0) session.flagNodes(1, g.lineOnDiagonal, tagToLocal, flags, kOnDiagonal);
  // Nodes on the mirror lines must lie exactly on them for the mirrored copies to merge
  // bitwise. gmsh's line interpolation already gives exact zeros; snapping makes that a
  // guarantee, and a large offset would reveal a misclassified node.
  for (int i = 0; i < raw.numNodes(); ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      if (!(flags[i] & (axis == 0 ? kOnYAxis : kOnXAxis))) continue;
      double &c = raw.X[2 * i + axis];
      if (std::abs(c) > 1e-12 * p.radius) {
        error = "node on a mirror line is off the axis";
        return false;
      }
      c = 0.0;
    }
  }
  // Same for the diagonal: x == y exactly makes a node its own image under x <-> y. The
  // centre is on the x axis too, where y is already 0: it goes to exactly (0, 0).
  for (int i = 0; i < raw.numNodes(); ++i) {
    if (!(flags[i] & kOnDiagonal)) continue;
    double &x = raw.X[2 * i], &y = raw.X[2 * i + 1];
    if (std::abs(x - y) > 1e-12 * p.radius) {
      error = "node on the diagonal mirror line is off x = y";
      return false;
    }
    x = y = (flags[i] & kOnXAxis) ? 0.0 : 0.5 * (x + y);
  }
  // Straight edges get their edge node at the exact midpoint; only edges on the circle
  // keep gmsh's node on the arc.
  if (p.order == 2) {
    for (int c = 0; c < raw.numCells(); ++c) {
      const std::int32_t *n = &raw.cells[6 * c];
      for (int e = 0; e < 3; ++e) {
        const int a = n[e], b = n[(e + 1) % 3], m = n[3 + e];
        if (flags[m] & kOnArc) continue;
        for (int k = 0; k < 2; ++k) raw.X[2 * m + k] = 0.5 * (raw.X[2 * a + k] + raw.X[2 * b + k]);
      }
    }
  }
  return true;
}

bool DiscMesher::assemble(RawMesh raw, const DiscMeshParams &p, TemplateMesh &out, std::string &error) {
  if (p.symmetric && p.diagonal) raw = mirrorOctant(raw);
  if (p.symmetric) raw = mirrorQuarter(raw);
  return assembleLoop(std::move(raw), p, out, error);
}

}  // namespace compax
