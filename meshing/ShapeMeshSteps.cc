#include "meshing/ShapeMeshSteps.hh"

#include <gmsh.h>

#include <algorithm>

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "meshing/TriangleAssembly.hh"

namespace compax {

std::string InvalidSizes(double hs, double hi, double grading, int order, const char *gradingDefault)
{
  std::ostringstream msg;
  if (!(std::isfinite(hi) && hi >= hs))
    msg << "h_interior must be finite and >= h_surface (got h_interior = " << hi << ", h_surface = " << hs << ")";
  else if (!std::isfinite(grading))
    msg << "grading_distance must be finite (<= 0 selects " << gradingDefault << ")";
  else if (order != 1 && order != 2)
    msg << "order must be 1 or 2 (got " << order << ")";
  return msg.str();
}

void SetBoundarySizeField(const std::vector<int> &curves, double curveLength, double hs, double hi, double grading)
{
  namespace field = gmsh::model::mesh::field;
  const double samples = std::min(1e6, std::ceil(curveLength / (0.25 * hs)) + 1);
  const int dist = field::add("Distance");
  field::setNumbers(dist, "CurvesList", std::vector<double>(curves.begin(), curves.end()));
  field::setNumber(dist, "NumPointsPerCurve", samples);
  const int thr = field::add("Threshold");
  field::setNumber(thr, "InField", dist);
  field::setNumber(thr, "SizeMin", hs);
  field::setNumber(thr, "SizeMax", hi);
  field::setNumber(thr, "DistMin", 0);
  field::setNumber(thr, "DistMax", grading);
  field::setNumber(thr, "Sigmoid", 0);
  field::setNumber(thr, "StopAtDistMax", 0);
  field::setAsBackgroundMesh(thr);
}

bool SnapToAxes(RawMesh &raw, const std::vector<char> &flags, char onXAxis, char onYAxis, double scale,
                std::string &error)
{
  for (int i = 0; i < raw.numNodes(); ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      if (!(flags[i] & (axis == 0 ? onYAxis : onXAxis))) continue;
      double &c = raw.X[2 * i + axis];
      if (std::abs(c) > 1e-12 * scale) {
        error = "node on a mirror line is off the axis";
        return false;
      }
      c = 0.0;
    }
  }
  return true;
}

void StraightenEdges(RawMesh &raw, const std::vector<char> &flags, char onCurve)
{
  for (int c = 0; c < raw.numCells(); ++c) {
    const std::int32_t *n = &raw.cells[6 * c];
    for (int e = 0; e < 3; ++e) {
      const int a = n[e], b = n[(e + 1) % 3], m = n[3 + e];
      if (flags[m] & onCurve) continue;
      for (int k = 0; k < 2; ++k) raw.X[2 * m + k] = 0.5 * (raw.X[2 * a + k] + raw.X[2 * b + k]);
    }
  }
}

void FlipTriangle(std::int32_t *n, int nodesPerCell) {
  std::swap(n[1], n[2]);
  if (nodesPerCell == 6) std::swap(n[3], n[5]);  // n01 <-> n20, n12 stays
}

RawMesh MirrorQuarter(const RawMesh &q, int cut) {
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
    if (((cut & 1) && sx[k] < 0) || ((cut & 2) && sy[k] < 0)) continue;
    for (int c = 0; c < q.numCells(); ++c) {
      std::int32_t n[6];
      for (int j = 0; j < npc; ++j) n[j] = imageOf(q.cells[npc * c + j], k);
      if (sx[k] * sy[k] < 0) FlipTriangle(n, npc);  // one reflection reverses orientation
      full.cells.insert(full.cells.end(), n, n + npc);
    }
  }
  return full;
}

void DropFacesOnCuts(TemplateMesh &mesh, int cut)
{
  if (!cut) return;
  const int nfn = mesh.nodesPerFace, dim = mesh.dim;
  std::vector<std::int32_t> kept;
  kept.reserve(mesh.faces.size());
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const std::int32_t *n = &mesh.faces[(size_t)f * nfn];
    bool onCut = false;
    for (int k = 0; k < dim && !onCut; ++k) {
      if (!(cut >> k & 1)) continue;
      onCut = std::all_of(n, n + nfn, [&](std::int32_t v) { return mesh.X[(size_t)v * dim + k] == 0.0; });
    }
    if (!onCut) kept.insert(kept.end(), n, n + nfn);
  }
  mesh.faces = std::move(kept);
}

bool AssembleLoop(int order, RawMesh raw, double lengthScale, TemplateMesh &out, std::string &error) {
  if (!AssembleTriangles(order, raw.X, std::move(raw.cells), lengthScale, out, error)) return false;
  std::vector<std::int32_t> faces, faceFrom;
  if (!BoundaryFaces(out, faces, faceFrom, error)) return false;

  // A reproducible, easily described start.
  const int nf = static_cast<int>(faces.size()) / out.nodesPerFace;
  if (nf == 0) {
    error = "the mesh has no boundary";
    return false;
  }
  auto angle = [&](std::int32_t v) {
    const double t = std::atan2(out.X[2 * v + 1], out.X[2 * v]);
    return t < 0 ? t + 2 * 3.14159265358979323846 : t;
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

}  // namespace compax
