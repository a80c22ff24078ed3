// Unit tests of SphereMesher: geometry, refinement, symmetry, orientation, topology,
// determinism and input validation of the sphere template mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "meshing/SphereMesher.hh"

namespace compax {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Point = std::array<double, 3>;

// Corner pairs of the Tetrahedron10 edge nodes 4..9 (gmsh order).
constexpr int kTetEdge[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}};

TemplateMesh buildOrDie(const SphereMeshParams &p) {
  TemplateMesh m;
  std::string error;
  EXPECT_TRUE(SphereMesher::build(p, m, error)) << error;
  return m;
}

Point node(const TemplateMesh &m, int i) { return {m.X[3 * i], m.X[3 * i + 1], m.X[3 * i + 2]}; }
double norm(const Point &a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double distance(const TemplateMesh &m, int a, int b) {
  const Point p = node(m, a), q = node(m, b);
  return norm({p[0] - q[0], p[1] - q[1], p[2] - q[2]});
}

// Jacobian determinant of the P1 or isoparametric P2 map of cell c at reference point r.
double jacobianDet(const TemplateMesh &m, int c, const Point &r) {
  const std::int32_t *n = &m.cells[m.nodesPerCell * c];
  const double l[4] = {1 - r[0] - r[1] - r[2], r[0], r[1], r[2]};
  const double dl[4][3] = {{-1, -1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double J[3][3] = {};  // J[i][k] = d x_i / d r_k
  auto add = [&](int nodeId, const double g[3]) {
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) J[i][k] += m.X[3 * nodeId + i] * g[k];
    }
  };
  for (int a = 0; a < 4; ++a) {
    double g[3];
    for (int k = 0; k < 3; ++k) g[k] = (m.nodesPerCell == 10 ? 4 * l[a] - 1 : 1.0) * dl[a][k];
    add(n[a], g);
  }
  for (int e = 0; e < 6 && m.nodesPerCell == 10; ++e) {
    const int a = kTetEdge[e][0], b = kTetEdge[e][1];
    double g[3];
    for (int k = 0; k < 3; ++k) g[k] = 4 * (l[a] * dl[b][k] + l[b] * dl[a][k]);
    add(n[4 + e], g);
  }
  return J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
         J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
         J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
}

// det J of a P2 tetrahedron has degree 3: this 5-point rule (exact for degree 3) gives
// the volume of the isoparametric cell exactly, up to rounding.
double meshVolume(const TemplateMesh &m) {
  const double a = 1.0 / 6, b = 0.5;
  const std::array<std::pair<Point, double>, 5> rule = {{{{0.25, 0.25, 0.25}, -2.0 / 15},
                                                         {{a, a, a}, 3.0 / 40},
                                                         {{b, a, a}, 3.0 / 40},
                                                         {{a, b, a}, 3.0 / 40},
                                                         {{a, a, b}, 3.0 / 40}}};
  double v = 0;
  for (int c = 0; c < m.numCells(); ++c) {
    for (const auto &[r, w] : rule) v += w * jacobianDet(m, c, r);
  }
  return v;
}

std::vector<SphereMeshParams> allVariants(double R, double hs, double hi) {
  std::vector<SphereMeshParams> v;
  for (bool sym : {true, false}) {
    for (int order : {1, 2}) v.push_back(SphereMeshParams{R, hs, hi, 0.0, order, sym});
  }
  return v;
}

std::string describe(const SphereMeshParams &p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "R=%g hs=%g hi=%g order=%d symmetric=%d", p.radius, p.h_surface,
                p.h_interior, p.order, p.symmetric);
  return buf;
}

// Requirement: the P1 volume error falls like h_s^2 and the P2 error much faster.
// Unstructured meshes give noisy ratios, so halving h_s must divide the P1 error by more
// than 3 (4 ideally) and the P2 error by more than 8 (16 ideally), and P2 must beat P1 by
// two orders of magnitude at the finer size.
TEST(SphereMesher, VolumeConvergesWithOrder) {
  const double R = 0.8, exact = 4.0 / 3.0 * kPi * R * R * R;
  double err[2][2];  // [order-1][level]
  for (int order : {1, 2}) {
    for (int level = 0; level < 2; ++level) {
      const double hs = 0.12 * R / (1 << level);
      const TemplateMesh m = buildOrDie(SphereMeshParams{R, hs, 3 * hs, 0.0, order, true});
      err[order - 1][level] = std::abs(meshVolume(m) - exact) / exact;
      std::printf("[ volume   ] order %d h_s/R=%.3f: relative volume error %.3e\n", order, hs / R,
                  err[order - 1][level]);
    }
  }
  EXPECT_GT(err[0][0] / err[0][1], 3.0);
  EXPECT_GT(err[1][0] / err[1][1], 8.0);
  EXPECT_LT(err[1][1], 1e-2 * err[0][1]);
}

// Requirement: every boundary node (corners and P2 edge nodes) lies on the sphere, to
// 1e-12 R (rounding of the surface parametrisation and of the scaling is ~1e-16 R).
TEST(SphereMesher, BoundaryNodesOnSphere) {
  for (double R : {1.0, 3.7e-4}) {
    for (const SphereMeshParams &p : allVariants(R, 0.15 * R, 0.4 * R)) {
      SCOPED_TRACE(describe(p));
      const TemplateMesh m = buildOrDie(p);
      for (int n : m.faces) EXPECT_LT(std::abs(norm(node(m, n)) - R), 1e-12 * R);
    }
  }
}

// Requirement: size h_surface on the sphere, about h_interior in the core, and far fewer
// cells than a uniform h_surface mesh. Surface edges come from the 2D mesher: +-20% as for
// the disc. gmsh's 3D Delaunay refines until edges fall below ~sqrt(2) h, so core edges
// average 1.1-1.4 h_interior: the band is [0.8, 1.5] h_interior.
TEST(SphereMesher, SurfaceRefinement) {
  const double R = 1.0, hs = 0.05, hi = 0.15, d = 0.3;
  for (const SphereMeshParams &p :
       {SphereMeshParams{R, hs, hi, d, 1, true}, SphereMeshParams{R, hs, hi, d, 1, false}}) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    double sum = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      for (int a = 0; a < 3; ++a)
        sum += distance(m, m.faces[3 * f + a], m.faces[3 * f + (a + 1) % 3]);
    }
    EXPECT_NEAR(sum / (3 * m.numFaces()), hs, 0.2 * hs);
    double inner = 0;
    int count = 0;
    for (int c = 0; c < m.numCells(); ++c) {
      const std::int32_t *n = &m.cells[4 * c];
      bool core = true;
      for (int a = 0; a < 4; ++a) core = core && norm(node(m, n[a])) < R - d - hi;
      for (int e = 0; e < 6 && core; ++e, ++count)
        inner += distance(m, n[kTetEdge[e][0]], n[kTetEdge[e][1]]);
    }
    ASSERT_GT(count, 0);
    EXPECT_GT(inner / count, 0.8 * hi);
    EXPECT_LT(inner / count, 1.5 * hi);
    // A uniform mesh has at least volume / (h^3 / (6 sqrt 2)) cells (regular tetrahedra).
    const double uniform = 4.0 / 3.0 * kPi * R * R * R / (hs * hs * hs / (6 * std::sqrt(2.0)));
    EXPECT_LT(m.numCells(), 0.3 * uniform);
    std::printf("[ grading  ] %s: %d cells (uniform h_s: ~%.0f), mean core edge %.3f\n",
                describe(p).c_str(), m.numCells(), uniform, inner / count);
  }
}

bool bitwiseEqual(const TemplateMesh &a, const TemplateMesh &b) {
  return a.dim == b.dim && a.order == b.order && a.numVertices == b.numVertices &&
         a.nodesPerCell == b.nodesPerCell && a.nodesPerFace == b.nodesPerFace &&
         a.X.size() == b.X.size() && a.cells == b.cells && a.faces == b.faces &&
         std::memcmp(a.X.data(), b.X.data(), a.X.size() * sizeof(double)) == 0;
}

// Requirement: bitwise reproducible, also after meshing something else; cached per key.
TEST(SphereMesher, DeterministicAndCached) {
  for (const SphereMeshParams &p : allVariants(0.5, 0.08, 0.2)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh first = buildOrDie(p);
    buildOrDie(SphereMeshParams{1.0, 0.2, 0.4, 0.3, 3 - p.order, !p.symmetric});
    EXPECT_TRUE(bitwiseEqual(first, buildOrDie(p)));
    const TemplateMesh &cached = SphereMesher::get(p);
    EXPECT_TRUE(bitwiseEqual(first, cached));
    EXPECT_EQ(&cached, &SphereMesher::get(p));
    SphereMeshParams explicitGrading = p;
    explicitGrading.grading_distance = SphereMesher::gradingDistance(p);
    EXPECT_EQ(&cached, &SphereMesher::get(explicitGrading));
  }
}

// Requirement: symmetric meshes are invariant, exactly, under each of the 7 non-trivial
// combinations of x -> -x, y -> -y, z -> -z (nodes and cells), with no negative zeros.
TEST(SphereMesher, MirrorSymmetry) {
  for (int order : {1, 2}) {
    const TemplateMesh m = buildOrDie(SphereMeshParams{1.0, 0.15, 0.4, 0.0, order, true});
    std::set<Point> nodes;
    for (int i = 0; i < m.numNodes(); ++i) {
      nodes.insert(node(m, i));
      for (int k = 0; k < 3; ++k)
        EXPECT_FALSE(m.X[3 * i + k] == 0.0 && std::signbit(m.X[3 * i + k]));
    }
    auto cellKey = [&](int c, const Point &s) {
      std::vector<Point> key;
      for (int a = 0; a < m.nodesPerCell; ++a) {
        const Point q = node(m, m.cells[m.nodesPerCell * c + a]);
        key.push_back({s[0] * q[0], s[1] * q[1], s[2] * q[2]});
      }
      std::sort(key.begin(), key.end());
      return key;
    };
    std::set<std::vector<Point>> cells;
    for (int c = 0; c < m.numCells(); ++c) cells.insert(cellKey(c, {1, 1, 1}));
    for (int o = 1; o < 8; ++o) {
      const Point s = {o & 1 ? -1.0 : 1.0, o & 2 ? -1.0 : 1.0, o & 4 ? -1.0 : 1.0};
      int missingNodes = 0, missingCells = 0;
      for (int i = 0; i < m.numNodes(); ++i) {
        const Point q = node(m, i);
        missingNodes += nodes.count({s[0] * q[0], s[1] * q[1], s[2] * q[2]}) != 1;
      }
      for (int c = 0; c < m.numCells(); ++c) missingCells += cells.count(cellKey(c, s)) != 1;
      EXPECT_EQ(missingNodes, 0) << "order " << order << " reflection " << o;
      EXPECT_EQ(missingCells, 0) << "order " << order << " reflection " << o;
    }
  }
}

// Requirement: a sphere cut by symmetry planes is exactly the part of the full mesh on their
// positive side (the same tetrahedra as point sets, bitwise; 1/2, 1/4 or 1/8 of them), and its
// boundary faces lie on the sphere only (none on a cut plane).
TEST(SphereMesher, CutIsThePartOfTheFullMesh) {
  for (int order : {1, 2}) {
    SphereMeshParams full;
    full.radius = 1.0, full.h_surface = 0.25, full.h_interior = 0.5, full.order = order;
    const TemplateMesh m = buildOrDie(full);
    for (int cut : {1, 4, 7}) {
      SphereMeshParams p = full;
      p.cut = cut;
      SCOPED_TRACE("order " + std::to_string(order) + " cut " + std::to_string(cut));
      const TemplateMesh c = buildOrDie(p);
      auto kept = [&](const TemplateMesh &t, int i) {
        for (int k = 0; k < 3; ++k)
          if ((cut >> k & 1) && t.X[3 * i + k] < 0.0) return false;
        return true;
      };
      auto cells = [&](const TemplateMesh &t, bool onlyKept) {
        std::set<std::vector<std::array<double, 3>>> out;
        for (int e = 0; e < t.numCells(); ++e) {
          std::vector<std::array<double, 3>> key;
          bool in = true;
          for (int a = 0; a < t.nodesPerCell; ++a) {
            const int n = t.cells[t.nodesPerCell * e + a];
            key.push_back({t.X[3 * n], t.X[3 * n + 1], t.X[3 * n + 2]});
            in = in && kept(t, n);
          }
          std::sort(key.begin(), key.end());
          if (in || !onlyKept) out.insert(key);
        }
        return out;
      };
      EXPECT_EQ(cells(c, false), cells(m, true));
      EXPECT_EQ(c.numCells() << __builtin_popcount(cut), m.numCells());
      for (int f = 0; f < c.numFaces(); ++f)
        for (int a = 0; a < c.nodesPerFace; ++a) {
          const double *x = &c.X[3 * c.faces[c.nodesPerFace * f + a]];
          EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 1.0, 1e-12);
        }
    }
  }
}

// Requirement: positive Jacobian at corners, edge midpoints, centroid and quadrature
// points of every cell, and outward boundary normals (right-hand rule).
TEST(SphereMesher, Orientation) {
  std::vector<Point> samples = {{0, 0, 0},
                                {1, 0, 0},
                                {0, 1, 0},
                                {0, 0, 1},
                                {0.25, 0.25, 0.25},
                                {1.0 / 6, 1.0 / 6, 1.0 / 6},
                                {0.5, 1.0 / 6, 1.0 / 6},
                                {1.0 / 6, 0.5, 1.0 / 6},
                                {1.0 / 6, 1.0 / 6, 0.5}};
  for (const auto &e : kTetEdge) {
    Point r = {0, 0, 0};
    for (int v : e) {
      if (v > 0) r[v - 1] += 0.5;
    }
    samples.push_back(r);
  }
  for (const SphereMeshParams &p : allVariants(1.0, 0.12, 0.35)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    int bad = 0;
    for (int c = 0; c < m.numCells(); ++c) {
      for (const Point &r : samples) bad += !(jacobianDet(m, c, r) > 0);
    }
    EXPECT_EQ(bad, 0);
    int inward = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const std::int32_t *n = &m.faces[m.nodesPerFace * f];
      const Point a = node(m, n[0]), b = node(m, n[1]), c = node(m, n[2]);
      const Point u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                  v = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const Point nrm = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
      inward += !(nrm[0] * (a[0] + b[0] + c[0]) + nrm[1] * (a[1] + b[1] + c[1]) +
                      nrm[2] * (a[2] + b[2] + c[2]) >
                  0);
    }
    EXPECT_EQ(inward, 0);
  }
}

// Requirement: valid P1/P2 ball: distinct nodes, all used, corners before edge nodes,
// one edge node per edge at the exact midpoint of interior edges, face edge nodes that
// match the cells', and a closed, consistently oriented boundary of Euler characteristic 2.
TEST(SphereMesher, Topology) {
  for (const SphereMeshParams &p : allVariants(0.6, 0.1, 0.25)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    ASSERT_EQ(m.dim, 3);
    ASSERT_EQ(m.nodesPerCell, p.order == 2 ? 10 : 4);
    ASSERT_EQ(m.nodesPerFace, p.order == 2 ? 6 : 3);
    std::vector<Point> pts;
    for (int i = 0; i < m.numNodes(); ++i) pts.push_back(node(m, i));
    std::sort(pts.begin(), pts.end());
    EXPECT_EQ(std::adjacent_find(pts.begin(), pts.end()), pts.end()) << "duplicate node";

    std::vector<int> used(m.numNodes(), 0);
    std::map<std::pair<int, int>, std::set<int>> edgeNode;
    int rangeErrors = 0;
    for (int c = 0; c < m.numCells(); ++c) {
      const std::int32_t *n = &m.cells[m.nodesPerCell * c];
      for (int a = 0; a < m.nodesPerCell; ++a) {
        used[n[a]] = 1;
        rangeErrors += (n[a] < m.numVertices) != (a < 4);
      }
      for (int e = 0; e < 6; ++e) {
        const int a = n[kTetEdge[e][0]], b = n[kTetEdge[e][1]];
        edgeNode[{std::min(a, b), std::max(a, b)}].insert(m.nodesPerCell == 10 ? n[4 + e] : -1);
      }
    }
    EXPECT_EQ(rangeErrors, 0);
    EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "unused nodes";
    const int expectedNodes =
        m.numVertices + (m.nodesPerCell == 10 ? static_cast<int>(edgeNode.size()) : 0);
    EXPECT_EQ(m.numNodes(), expectedNodes);

    // Boundary: every directed face edge appears once, and its reverse once.
    std::map<std::pair<int, int>, int> directed;
    std::set<int> surfaceVertices;
    int faceNodeErrors = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      const std::int32_t *n = &m.faces[m.nodesPerFace * f];
      for (int a = 0; a < 3; ++a) {
        const int u = n[a], v = n[(a + 1) % 3];
        ++directed[{u, v}];
        surfaceVertices.insert(u);
        const std::set<int> &mid = edgeNode[{std::min(u, v), std::max(u, v)}];
        if (m.nodesPerFace == 6) faceNodeErrors += mid.size() != 1 || *mid.begin() != n[3 + a];
      }
    }
    EXPECT_EQ(faceNodeErrors, 0);
    int unmatched = 0;
    for (const auto &[e, count] : directed)
      unmatched += count != 1 || directed.count({e.second, e.first}) != 1;
    EXPECT_EQ(unmatched, 0);
    const int V = static_cast<int>(surfaceVertices.size()),
              E = static_cast<int>(directed.size()) / 2;
    EXPECT_EQ(V - E + m.numFaces(), 2) << "Euler characteristic of a sphere";

    if (m.nodesPerCell != 10) continue;
    std::set<int> onSurface(m.faces.begin(), m.faces.end());
    int notMidpoint = 0;
    for (const auto &[e, mids] : edgeNode) {
      const int mid = *mids.begin();
      if (onSurface.count(mid)) continue;
      for (int k = 0; k < 3; ++k)
        notMidpoint += m.X[3 * mid + k] != 0.5 * (m.X[3 * e.first + k] + m.X[3 * e.second + k]);
    }
    EXPECT_EQ(notMidpoint, 0);
  }
}

// Requirement: invalid parameters are refused with a message naming the parameter.
TEST(SphereMesher, InvalidParameters) {
  const struct {
    SphereMeshParams p;
    const char *word;
  } cases[] = {
      {{0.0, 0.1, 0.2, 0, 1, true}, "radius"},
      {{1.0, 0.0, 0.2, 0, 1, true}, "h_surface"},
      {{1.0, 0.3, 0.2, 0, 1, true}, "h_interior"},
      {{1.0, 2.0, 3.0, 0, 1, true}, "h_surface"},
      {{1.0, 0.1, 0.2, NAN, 1, true}, "grading_distance"},
      {{1.0, 0.1, 0.2, 0, 3, true}, "order"},
  };
  for (const auto &c : cases) {
    SCOPED_TRACE(describe(c.p));
    TemplateMesh m;
    std::string error;
    EXPECT_FALSE(SphereMesher::build(c.p, m, error));
    EXPECT_NE(error.find(c.word), std::string::npos) << error;
    EXPECT_EQ(m.numCells(), 0);
    std::string cacheError;
    EXPECT_EQ(SphereMesher::get(c.p, cacheError).numCells(), 0);
    EXPECT_EQ(cacheError, error);
  }
}

// Requirement: a production-size particle meshes in reasonable time; prints the figure.
TEST(SphereMesher, FineMeshTiming) {
  for (int order : {1, 2}) {
    const SphereMeshParams p{0.25, 0.005, 0.05, 0.0, order, true};
    TemplateMesh m;
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(SphereMesher::build(p, m, error)) << error;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ timing   ] %s: %d cells, %d nodes (%d vertices), %d boundary faces: %.3f s\n",
                describe(p).c_str(), m.numCells(), m.numNodes(), m.numVertices, m.numFaces(),
                seconds);
    EXPECT_LT(seconds, 120.0);
  }
}

// Requirement: pole refinement puts faces of about h_pole within pole_radius of the poles
// (0, 0, ±R), leaves faces of about h_surface far from them, and keeps the mesh mirror-symmetric
// about z = 0 (both poles refined alike).
TEST(SphereMesher, PoleRefinement) {
  SphereMeshParams p{1.0, 0.2, 0.4, 0.0, 2, true};
  p.h_pole = 0.04;
  p.pole_radius = 0.2;
  const TemplateMesh m = buildOrDie(p);
  double nearSum[2] = {0, 0}, farSum = 0.0;
  int nearCount[2] = {0, 0}, farCount = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const std::int32_t *fn = &m.faces[(size_t)f * m.nodesPerFace];
    Point c = {0, 0, 0};
    double edge = 0.0;
    for (int a = 0; a < 3; ++a) {
      const Point x = node(m, fn[a]), y = node(m, fn[(a + 1) % 3]);
      for (int k = 0; k < 3; ++k) c[k] += x[k] / 3.0;
      edge += std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2])) / 3.0;
    }
    const double rxy = std::sqrt(c[0] * c[0] + c[1] * c[1]);
    if (rxy < p.pole_radius) {
      nearSum[c[2] > 0] += edge;
      nearCount[c[2] > 0]++;
    } else if (std::abs(c[2]) < 0.5) {
      farSum += edge;
      farCount++;
    }
  }
  const double nearTop = nearSum[1] / nearCount[1], nearBottom = nearSum[0] / nearCount[0], far = farSum / farCount;
  std::printf("  mean edge: %.4f at the top pole, %.4f at the bottom pole, %.4f at the equator\n", nearTop, nearBottom, far);
  // gmsh meets sizes to within about 30% on average (SurfaceRefinement above).
  EXPECT_NEAR(nearTop / p.h_pole, 1.0, 0.3);
  EXPECT_EQ(nearCount[0], nearCount[1]);
  EXPECT_NEAR(far / p.h_surface, 1.0, 0.3);
}

}  // namespace
}  // namespace compax

int main(int argc, char **argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
