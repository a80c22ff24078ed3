// Unit tests of DiscMesher: geometry, refinement, symmetry, orientation, topology,
// determinism and input validation of the disc template mesh.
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
#include <utility>
#include <vector>

#include "meshing/DiscMesher.hh"
#include "meshing_support.hh"

namespace compax {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Point = std::pair<double, double>;

TemplateMesh buildOrDie(const DiscMeshParams &p) {
  TemplateMesh m;
  std::string error;
  EXPECT_TRUE(DiscMesher::build(p, m, error)) << error;
  EXPECT_TRUE(error.empty()) << error;
  return m;
}

Point node(const TemplateMesh &m, int i) { return {m.X[2 * i], m.X[2 * i + 1]}; }
double radiusOf(const TemplateMesh &m, int i) { return std::hypot(m.X[2 * i], m.X[2 * i + 1]); }
double distance(const TemplateMesh &m, int a, int b) {
  return std::hypot(m.X[2 * a] - m.X[2 * b], m.X[2 * a + 1] - m.X[2 * b + 1]);
}

double chordAngle(const TemplateMesh &m, int f, double R) {
  const std::int32_t *n = &m.faces[m.nodesPerFace * f];
  return 2 * std::asin(distance(m, n[0], n[1]) / (2 * R));
}

double maxBoundaryEdge(const TemplateMesh &m) {
  double h = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const std::int32_t *n = &m.faces[m.nodesPerFace * f];
    h = std::max(h, distance(m, n[0], n[1]));
  }
  return h;
}

std::vector<DiscMeshParams> allVariants(double R, double hs, double hi) {
  std::vector<DiscMeshParams> v;
  for (bool sym : {true, false}) {
    for (int order : {1, 2}) v.push_back(DiscMeshParams{R, hs, hi, 0.0, order, sym});
  }
  return v;
}

std::string describe(const DiscMeshParams &p) {
  char buf[180];
  std::snprintf(buf, sizeof buf, "R=%g hs=%g hi=%g order=%d symmetric=%d diagonal=%d", p.radius,
                p.h_surface, p.h_interior, p.order, p.symmetric, p.diagonal);
  return buf;
}

// Requirement: order 1 is exactly the inscribed polygon (area error O(h_s^2)), order 2
// is far closer to pi R^2 (error O(h_s^4)).
TEST(DiscMesher, AreaConvergesWithOrder) {
  for (double R : {1.0, 0.25, 3.7e-4}) {
    const DiscMeshParams p1{R, 0.05 * R, 0.2 * R, 0.0, 1, true};
    const TemplateMesh m1 = buildOrDie(p1);
    // Exact polygon area = disc minus the circular segments cut off by the chords.
    double segments = 0;
    for (int f = 0; f < m1.numFaces(); ++f) {
      const double t = chordAngle(m1, f, R);
      segments += 0.5 * R * R * (t - std::sin(t));
    }
    const double disc = kPi * R * R;
    const double err1 = std::abs(meshArea(m1) - disc) / disc;
    // Rounding of ~1e3 cell areas: 1e-12 relative is a wide margin above 1e-16 * N.
    EXPECT_NEAR(meshArea(m1), disc - segments, 1e-12 * disc) << "R=" << R;
    // Each segment is ~l^3 / (12 R), summing to a relative error l^2 / (6 R^2).
    const double h = maxBoundaryEdge(m1);
    EXPECT_LE(err1, h * h / (6 * R * R)) << "R=" << R;

    DiscMeshParams p2 = p1;
    p2.order = 2;
    const TemplateMesh m2 = buildOrDie(p2);
    // With the edge node at the mid-angle of a chord of half angle a, the parabolic edge
    // misses R^2 (a - sin a cos a - 4/3 (1 - cos a) sin a) ~ R^2 a^5 / 30 per segment,
    // a relative total of (l / 2R)^4 / 30 = l^4 / (480 R^4).
    double missing = 0;
    for (int f = 0; f < m2.numFaces(); ++f) {
      const double a = 0.5 * chordAngle(m2, f, R);
      missing +=
          R * R * (a - std::sin(a) * std::cos(a) - 4.0 / 3.0 * (1 - std::cos(a)) * std::sin(a));
    }
    const double err2 = std::abs(meshArea(m2) - disc) / disc;
    EXPECT_NEAR(meshArea(m2), disc - missing, 1e-12 * disc) << "R=" << R;
    const double h2 = maxBoundaryEdge(m2);
    EXPECT_LE(err2, 1.01 * std::pow(h2 / R, 4) / 480 + 1e-13) << "R=" << R;
    EXPECT_LT(err2, 1e-3 * err1) << "R=" << R;
    std::printf("[ area     ] R=%-8g h_s/R=0.05  relative area error: order 1 %.3e, order 2 %.3e\n",
                R, err1, err2);
  }
}

// Requirement: every boundary corner and P2 boundary edge node lies on the circle;
// 1e-12 R allows for the rounding of cos/sin and the scaling by R (~1e-16 R).
TEST(DiscMesher, BoundaryNodesOnCircle) {
  for (double R : {1.0, 0.3, 3.7e-4}) {
    for (const DiscMeshParams &p : allVariants(R, 0.04 * R, 0.25 * R)) {
      SCOPED_TRACE(describe(p));
      const TemplateMesh m = buildOrDie(p);
      for (int n : m.faces) EXPECT_LT(std::abs(radiusOf(m, n) - R), 1e-12 * R);
    }
  }
}

// Requirement: the size is h_surface on the circle and grows to h_interior inside, so a
// graded mesh has far fewer cells than a uniform h_surface mesh.
TEST(DiscMesher, SurfaceRefinement) {
  const double R = 1.0, hs = 0.02, hi = 0.2;
  for (const DiscMeshParams &p : allVariants(R, hs, hi)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    double boundary = 0;
    for (int f = 0; f < m.numFaces(); ++f) {
      boundary += distance(m, m.faces[m.nodesPerFace * f], m.faces[m.nodesPerFace * f + 1]);
    }
    // The 1D mesher rounds the number of edges per arc: the mean is within a few percent.
    EXPECT_NEAR(boundary / m.numFaces(), hs, 0.2 * hs);
    // Beyond the grading distance (0.5 R by default) the field is h_interior; Delaunay
    // edges scatter around the target size, hence the +-30% band on the mean.
    double sum = 0;
    int count = 0;
    for (int c = 0; c < m.numCells(); ++c) {
      const std::int32_t *n = &m.cells[m.nodesPerCell * c];
      bool inner = true;
      for (int a = 0; a < 3; ++a) inner = inner && radiusOf(m, n[a]) < R - 0.5 * R - hi;
      if (!inner) continue;
      for (int a = 0; a < 3; ++a) sum += distance(m, n[a], n[(a + 1) % 3]);
      count += 3;
    }
    ASSERT_GT(count, 0);
    EXPECT_NEAR(sum / count, hi, 0.3 * hi);
    // A uniform mesh of equilateral triangles of side hs has pi R^2 / (sqrt(3)/4 hs^2) cells.
    const double uniform = kPi * R * R / (std::sqrt(3.0) / 4 * hs * hs);
    EXPECT_LT(m.numCells(), 0.2 * uniform);
    std::printf("[ grading  ] %s: %d cells (uniform h_s: ~%.0f), mean inner edge %.3f\n",
                describe(p).c_str(), m.numCells(), uniform, sum / count);
  }
}

// Requirement: an explicit grading distance is honoured: cells at the boundary are
// h_surface-sized, and a short grading reaches h_interior sooner (fewer cells).
TEST(DiscMesher, GradingDistance) {
  const TemplateMesh shortGrading = buildOrDie(DiscMeshParams{1.0, 0.02, 0.2, 0.1, 1, true});
  const TemplateMesh longGrading = buildOrDie(DiscMeshParams{1.0, 0.02, 0.2, 0.8, 1, true});
  EXPECT_LT(shortGrading.numCells(), longGrading.numCells());
}

bool bitwiseEqual(const TemplateMesh &a, const TemplateMesh &b) {
  return a.dim == b.dim && a.order == b.order && a.nodesPerCell == b.nodesPerCell &&
         a.nodesPerFace == b.nodesPerFace && a.numVertices == b.numVertices &&
         a.X.size() == b.X.size() && a.cells == b.cells && a.faces == b.faces &&
         std::memcmp(a.X.data(), b.X.data(), a.X.size() * sizeof(double)) == 0;
}

// Requirement: the mesh is a pure function of the parameters (bitwise), whatever was
// meshed before, and the cache meshes each parameter set once.
TEST(DiscMesher, DeterministicAndCached) {
  for (const DiscMeshParams &p : allVariants(0.5, 0.02, 0.1)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh first = buildOrDie(p);
    const TemplateMesh again = buildOrDie(p);
    buildOrDie(DiscMeshParams{2.0, 0.07, 0.3, 0.4, 3 - p.order, !p.symmetric});
    const TemplateMesh afterOther = buildOrDie(p);
    EXPECT_TRUE(bitwiseEqual(first, again));
    EXPECT_TRUE(bitwiseEqual(first, afterOther));

    std::string error;
    const TemplateMesh &cached = DiscMesher::get(p, error);
    EXPECT_TRUE(error.empty()) << error;
    EXPECT_TRUE(bitwiseEqual(first, cached));
    EXPECT_EQ(&cached, &DiscMesher::get(p));
    // The default grading distance is keyed by its value.
    DiscMeshParams explicitGrading = p;
    explicitGrading.grading_distance = DiscMesher::gradingDistance(p);
    EXPECT_EQ(&cached, &DiscMesher::get(explicitGrading));
    DiscMeshParams other = p;
    other.h_interior *= 1.5;
    EXPECT_NE(&cached, &DiscMesher::get(other));
  }
}

// Requirement: symmetric meshes are invariant, node by node and cell by cell, under
// x -> -x and y -> -y; comparisons are exact because mirrored nodes are exact negations.
TEST(DiscMesher, MirrorSymmetry) {
  for (const DiscMeshParams &p : allVariants(1.0, 0.03, 0.15)) {
    if (!p.symmetric) continue;
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    std::set<Point> nodes;
    for (int i = 0; i < m.numNodes(); ++i) {
      nodes.insert(node(m, i));
      // No negative zeros: mirrored copies of axis nodes are the same node, bitwise.
      for (int k = 0; k < 2; ++k) {
        EXPECT_FALSE(m.X[2 * i + k] == 0.0 && std::signbit(m.X[2 * i + k]));
      }
    }
    auto cellKey = [&](int c, double fx, double fy) {
      std::vector<Point> key;
      for (int a = 0; a < m.nodesPerCell; ++a) {
        const Point q = node(m, m.cells[m.nodesPerCell * c + a]);
        key.emplace_back(fx * q.first, fy * q.second);
      }
      std::sort(key.begin(), key.end());
      return key;
    };
    std::set<std::vector<Point>> cells;
    for (int c = 0; c < m.numCells(); ++c) cells.insert(cellKey(c, 1, 1));
    for (const auto &f : std::vector<std::pair<double, double>>{{-1, 1}, {1, -1}, {-1, -1}}) {
      for (int i = 0; i < m.numNodes(); ++i) {
        const Point q = node(m, i);
        EXPECT_EQ(nodes.count({f.first * q.first, f.second * q.second}), 1u);
      }
      for (int c = 0; c < m.numCells(); ++c)
        EXPECT_EQ(cells.count(cellKey(c, f.first, f.second)), 1u);
    }
  }
}

// Requirement: a disc cut by symmetry planes (cut = x, y or both) is exactly the part of the full
// mesh on their positive side: the same nodes and cells (as point sets, bitwise), a half or a
// quarter of the cells, and boundary faces only on the circle (none on a cut line), as many as
// the full mesh has there.
TEST(DiscMesher, CutIsThePartOfTheFullMesh) {
  for (int order : {1, 2}) {
    const DiscMeshParams full{1.0, 0.05, 0.2, 0.0, order, true};
    const TemplateMesh m = buildOrDie(full);
    for (int cut : {1, 2, 3}) {
      DiscMeshParams p = full;
      p.cut = cut;
      SCOPED_TRACE(describe(p) + " cut=" + std::to_string(cut));
      const TemplateMesh c = buildOrDie(p);
      auto kept = [&](const TemplateMesh &t, int i) {
        return !((cut & 1) && t.X[2 * i] < 0.0) && !((cut & 2) && t.X[2 * i + 1] < 0.0);
      };
      auto cellSet = [&](const TemplateMesh &t, bool onlyKept) {
        std::set<std::vector<Point>> cells;
        for (int e = 0; e < t.numCells(); ++e) {
          std::vector<Point> key;
          bool in = true;
          for (int a = 0; a < t.nodesPerCell; ++a) {
            const int n = t.cells[t.nodesPerCell * e + a];
            key.push_back(node(t, n));
            in = in && kept(t, n);
          }
          std::sort(key.begin(), key.end());
          if (in || !onlyKept) cells.insert(key);
        }
        return cells;
      };
      EXPECT_EQ(cellSet(c, false), cellSet(m, true));
      EXPECT_EQ(c.numCells() * (cut == 3 ? 4 : 2), m.numCells());
      int onCircle = 0;
      for (int f = 0; f < m.numFaces(); ++f) {
        const std::int32_t *n = &m.faces[m.nodesPerFace * f];
        onCircle += kept(m, n[0]) && kept(m, n[1]);
      }
      EXPECT_EQ(c.numFaces(), onCircle);
      for (int f = 0; f < c.numFaces(); ++f)
        for (int a = 0; a < c.nodesPerFace; ++a)
          EXPECT_NEAR(radiusOf(c, c.faces[c.nodesPerFace * f + a]), 1.0, 1e-12);
    }
  }
  DiscMeshParams bad{1.0, 0.05, 0.2, 0.0, 2, false};
  bad.cut = 1;
  EXPECT_EQ(DiscMesher::validate(bad), "disc mesh: a disc cut by a symmetry plane needs symmetric = true (-mesh_symmetric)");
}

// The diagonally symmetric variant (P1 and P2) of each parameter set.
std::vector<DiscMeshParams> diagonalVariants(double R, double hs, double hi) {
  std::vector<DiscMeshParams> v;
  for (int order : {1, 2}) v.push_back(DiscMeshParams{R, hs, hi, 0.0, order, true, true});
  return v;
}

// Requirement: diagonally symmetric meshes are invariant under x <-> y, x -> -x and
// y -> -y, node by node and cell by cell, bitwise (mirrored nodes are exact swaps and
// negations), with no negative zeros.
TEST(DiscMesher, DiagonalSymmetry) {
  for (const DiscMeshParams &p : diagonalVariants(0.25, 0.025, 0.08)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    std::set<Point> nodes;
    for (int i = 0; i < m.numNodes(); ++i) {
      nodes.insert(node(m, i));
      for (int k = 0; k < 2; ++k) {
        EXPECT_FALSE(m.X[2 * i + k] == 0.0 && std::signbit(m.X[2 * i + k]));
      }
    }
    ASSERT_EQ(static_cast<int>(nodes.size()), m.numNodes()) << "duplicate node";
    // The three generators of the 8-element group: swap, and the two axis mirrors.
    const std::vector<Point (*)(Point)> maps = {
        [](Point q) { return Point{q.second, q.first}; },
        [](Point q) { return Point{-q.first, q.second}; },
        [](Point q) { return Point{q.first, -q.second}; }};
    auto cellKey = [&](int c, Point (*f)(Point)) {
      std::vector<Point> key;
      for (int a = 0; a < m.nodesPerCell; ++a)
        key.push_back(f(node(m, m.cells[m.nodesPerCell * c + a])));
      std::sort(key.begin(), key.end());
      return key;
    };
    std::set<std::vector<Point>> cells;
    for (int c = 0; c < m.numCells(); ++c) cells.insert(cellKey(c, [](Point q) { return q; }));
    for (std::size_t k = 0; k < maps.size(); ++k) {
      SCOPED_TRACE("map " + std::to_string(k));
      int missingNodes = 0, missingCells = 0;
      for (int i = 0; i < m.numNodes(); ++i) {
        // Negating a zero gives -0.0, equal to the stored 0.0: the shared axis node is found.
        missingNodes += nodes.count(maps[k](node(m, i))) != 1;
      }
      for (int c = 0; c < m.numCells(); ++c) missingCells += cells.count(cellKey(c, maps[k])) != 1;
      EXPECT_EQ(missingNodes, 0);
      EXPECT_EQ(missingCells, 0);
    }
    // The diagonal x = y carries nodes shared by both halves of the octant's mirror, not
    // just the centre and the two ends on the circle.
    int onDiagonal = 0;
    for (int i = 0; i < m.numNodes(); ++i) onDiagonal += m.X[2 * i] == m.X[2 * i + 1];
    EXPECT_GT(onDiagonal, 2);
  }
}

// Requirement: the diagonal symmetry changes the mesh, not the geometry: the area equals
// that of the ordinary symmetric mesh within the geometric error of the order (both miss
// the same kind of boundary segments, so the difference is below the larger error bound).
TEST(DiscMesher, DiagonalSymmetryArea) {
  const double R = 0.25;
  for (const DiscMeshParams &p : diagonalVariants(R, 0.025, 0.08)) {
    SCOPED_TRACE(describe(p));
    DiscMeshParams ordinary = p;
    ordinary.diagonal = false;
    const TemplateMesh m = buildOrDie(p), o = buildOrDie(ordinary);
    const double disc = kPi * R * R;
    const double h = std::max(maxBoundaryEdge(m), maxBoundaryEdge(o));
    // Order 1: segments l^3 / (12 R) sum to l^2 / (6 R^2) relative (AreaConvergesWithOrder);
    // order 2: the parabolic edges miss (h / R)^4 / 480 relative, with 1% margin.
    const double bound = p.order == 1 ? h * h / (6 * R * R) : 1.01 * std::pow(h / R, 4) / 480 + 1e-13;
    EXPECT_LE(std::abs(meshArea(m) - meshArea(o)), bound * disc);
    EXPECT_LE(std::abs(meshArea(m) - disc), bound * disc);
    std::printf("[ diagonal ] %s: %d cells (ordinary symmetric: %d), area rel. diff %.2e\n",
                describe(p).c_str(), m.numCells(), o.numCells(),
                std::abs(meshArea(m) - meshArea(o)) / disc);
  }
}

// Positive Jacobian at corners, edge midpoints, centroid and quadrature points of every cell, and
// boundary faces whose outward normal (right of a -> b) points away from the centre.
void expectCounterClockwise(const TemplateMesh &m) {
  static const double samples[][2] = {{0, 0},         {1, 0},         {0, 1},         {0.5, 0},
                                      {0.5, 0.5},     {0, 0.5},       {1.0 / 3, 1.0 / 3},
                                      {1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6}, {1.0 / 6, 2.0 / 3}};
  for (int c = 0; c < m.numCells(); ++c) {
    for (const auto &s : samples) ASSERT_GT(jacobianDet(m, c, s[0], s[1]), 0.0) << "cell " << c;
  }
  for (int f = 0; f < m.numFaces(); ++f) {
    const std::int32_t *n = &m.faces[m.nodesPerFace * f];
    const Point a = node(m, n[0]), b = node(m, n[1]);
    const double nx = b.second - a.second, ny = -(b.first - a.first);
    EXPECT_GT(nx * (a.first + b.first) + ny * (a.second + b.second), 0.0) << "face " << f;
  }
}

// Requirement: diagonally symmetric meshes have counter-clockwise cells (positive Jacobian
// at corners, edge midpoints and quadrature points: the reflections flipped them back) and
// boundary faces, form one loop from (R, 0), and are a valid P1/P2 topology.
TEST(DiscMesher, DiagonalSymmetryOrientationAndTopology) {
  for (const DiscMeshParams &p : diagonalVariants(0.25, 0.025, 0.08)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    expectCounterClockwise(m);
    ASSERT_GT(m.numFaces(), 0);
    EXPECT_EQ(node(m, m.faces[0]), Point(p.radius, 0.0));
    for (int f = 0; f < m.numFaces(); ++f) {
      const std::int32_t *n = &m.faces[m.nodesPerFace * f];
      EXPECT_EQ(n[1], m.faces[m.nodesPerFace * ((f + 1) % m.numFaces())]) << "face " << f;
      for (int k = 0; k < m.nodesPerFace; ++k)
        EXPECT_LT(std::abs(radiusOf(m, n[k]) - p.radius), 1e-12 * p.radius);
    }
    // Interior edges: shared by two cells with the same edge node, at the exact midpoint.
    std::map<std::pair<int, int>, std::vector<int>> edgeNodes;
    for (int c = 0; c < m.numCells(); ++c) {
      const std::int32_t *n = &m.cells[m.nodesPerCell * c];
      for (int e = 0; e < 3; ++e) {
        const int a = n[e], b = n[(e + 1) % 3];
        edgeNodes[{std::min(a, b), std::max(a, b)}].push_back(m.nodesPerCell == 6 ? n[3 + e] : -1);
      }
    }
    int numBoundary = 0;
    for (const auto &[edge, mids] : edgeNodes) {
      ASSERT_LE(mids.size(), 2u);
      numBoundary += mids.size() == 1;
      if (m.nodesPerCell != 6 || mids.size() != 2) continue;
      EXPECT_EQ(mids[0], mids[1]) << "edge node not shared";
      for (int k = 0; k < 2; ++k)
        EXPECT_EQ(m.X[2 * mids[0] + k], 0.5 * (m.X[2 * edge.first + k] + m.X[2 * edge.second + k]));
    }
    EXPECT_EQ(numBoundary, m.numFaces());
    const int numEdges = static_cast<int>(edgeNodes.size());
    EXPECT_EQ(m.numVertices - numEdges + m.numCells(), 1) << "Euler characteristic of a disc";
    EXPECT_EQ(m.numNodes(), m.numVertices + (m.nodesPerCell == 6 ? numEdges : 0));
  }
}

// Requirement: diagonally symmetric meshes are bitwise identical on a second call (also
// after meshing other parameters), are cached under their own key, and switching the
// option off gives back the ordinary symmetric mesh.
TEST(DiscMesher, DiagonalSymmetryDeterministic) {
  for (const DiscMeshParams &p : diagonalVariants(0.25, 0.025, 0.08)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh first = buildOrDie(p);
    DiscMeshParams ordinary = p;
    ordinary.diagonal = false;
    const TemplateMesh plain = buildOrDie(ordinary);
    const TemplateMesh again = buildOrDie(p);
    EXPECT_TRUE(bitwiseEqual(first, again));
    EXPECT_FALSE(bitwiseEqual(first, plain));
    EXPECT_TRUE(bitwiseEqual(plain, buildOrDie(ordinary)));
    const TemplateMesh &cached = DiscMesher::get(p);
    EXPECT_TRUE(bitwiseEqual(first, cached));
    EXPECT_NE(&cached, &DiscMesher::get(ordinary));
    EXPECT_TRUE(bitwiseEqual(plain, DiscMesher::get(ordinary)));
  }
}

// Requirement: cells have positive Jacobian at corners, edge midpoints, centroid and
// quadrature points (0 is the only sensible threshold: any sign change is an error), and
// boundary faces run counter-clockwise: their outward normal points away from the centre.
TEST(DiscMesher, Orientation) {
  for (const DiscMeshParams &p : allVariants(1.0, 0.03, 0.3)) {
    SCOPED_TRACE(describe(p));
    expectCounterClockwise(buildOrDie(p));
  }
}

// Requirement: the triangles are well shaped for the solver: smallest corner angle above
// 20 degrees (Frontal-Delaunay typically stays above ~30; the bound leaves room for the
// graded band and the mirror lines, diagonal included, without admitting slivers).
TEST(DiscMesher, Quality) {
  for (const DiscMeshParams &p :
       {DiscMeshParams{1.0, 0.02, 0.2, 0.0, 1, true}, DiscMeshParams{1.0, 0.02, 0.2, 0.0, 1, false},
        DiscMeshParams{0.25, 0.001, 0.02, 0.0, 1, true},
        DiscMeshParams{1.0, 0.02, 0.2, 0.0, 1, true, true},
        DiscMeshParams{0.25, 0.001, 0.02, 0.0, 1, true, true}}) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    double minAngle = kPi;
    for (int c = 0; c < m.numCells(); ++c) {
      const std::int32_t *n = &m.cells[m.nodesPerCell * c];
      for (int a = 0; a < 3; ++a) {
        const double opposite = distance(m, n[(a + 1) % 3], n[(a + 2) % 3]);
        const double b = distance(m, n[a], n[(a + 1) % 3]), c2 = distance(m, n[a], n[(a + 2) % 3]);
        minAngle =
            std::min(minAngle, std::acos((b * b + c2 * c2 - opposite * opposite) / (2 * b * c2)));
      }
    }
    std::printf("[ quality  ] %s: smallest angle %.1f deg\n", describe(p).c_str(),
                minAngle * 180 / kPi);
    EXPECT_GT(minAngle * 180 / kPi, 20.0);
  }
}

// Requirement: the mesh is a valid P1/P2 disc: distinct nodes, all used, corners before
// edge nodes, one edge node per edge at the exact midpoint of straight (interior) edges,
// Euler characteristic 1, and boundary faces forming one closed loop from (R, 0).
TEST(DiscMesher, Topology) {
  for (const DiscMeshParams &p : allVariants(0.7, 0.035, 0.2)) {
    SCOPED_TRACE(describe(p));
    const TemplateMesh m = buildOrDie(p);
    ASSERT_EQ(m.dim, 2);
    ASSERT_EQ(m.order, p.order);
    ASSERT_EQ(m.nodesPerCell, p.order == 2 ? 6 : 3);
    ASSERT_EQ(m.nodesPerFace, p.order == 2 ? 3 : 2);
    std::vector<Point> pts;
    for (int i = 0; i < m.numNodes(); ++i) pts.push_back(node(m, i));
    std::sort(pts.begin(), pts.end());
    EXPECT_EQ(std::adjacent_find(pts.begin(), pts.end()), pts.end()) << "duplicate node";

    std::vector<int> used(m.numNodes(), 0);
    std::map<std::pair<int, int>, std::vector<int>> edgeNodes;  // edge -> its edge node per cell
    for (int c = 0; c < m.numCells(); ++c) {
      const std::int32_t *n = &m.cells[m.nodesPerCell * c];
      for (int a = 0; a < m.nodesPerCell; ++a) {
        ASSERT_GE(n[a], 0);
        ASSERT_LT(n[a], m.numNodes());
        EXPECT_EQ(n[a] < m.numVertices, a < 3) << "corner/edge node ranges";
        used[n[a]] = 1;
      }
      for (int e = 0; e < 3; ++e) {
        const int a = n[e], b = n[(e + 1) % 3];
        edgeNodes[{std::min(a, b), std::max(a, b)}].push_back(m.nodesPerCell == 6 ? n[3 + e] : -1);
      }
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "unused nodes";
    std::set<std::pair<int, int>> boundary;
    for (int f = 0; f < m.numFaces(); ++f) {
      const std::int32_t *n = &m.faces[m.nodesPerFace * f];
      boundary.insert({std::min(n[0], n[1]), std::max(n[0], n[1])});
    }
    int numEdges = 0, numBoundary = 0;
    for (const auto &[edge, mids] : edgeNodes) {
      ++numEdges;
      ASSERT_LE(mids.size(), 2u);
      EXPECT_EQ(mids.size() == 1, boundary.count(edge) == 1) << "boundary edge <-> face";
      numBoundary += mids.size() == 1;
      if (m.nodesPerCell != 6) continue;
      EXPECT_EQ(mids.front(), mids.back()) << "edge node not shared";
      if (mids.size() == 2) {
        for (int k = 0; k < 2; ++k) {
          EXPECT_EQ(m.X[2 * mids[0] + k],
                    0.5 * (m.X[2 * edge.first + k] + m.X[2 * edge.second + k]));
        }
      }
    }
    const int expectedNodes = m.numVertices + (m.nodesPerCell == 6 ? numEdges : 0);
    EXPECT_EQ(m.numNodes(), expectedNodes);
    EXPECT_EQ(numBoundary, m.numFaces());
    EXPECT_EQ(m.numVertices - numEdges + m.numCells(), 1) << "Euler characteristic of a disc";

    ASSERT_GT(m.numFaces(), 0);
    const Point start = node(m, m.faces[0]);
    EXPECT_EQ(start.first, p.radius);
    EXPECT_EQ(start.second, 0.0);
    for (int f = 0; f < m.numFaces(); ++f) {
      const int next = (f + 1) % m.numFaces();
      EXPECT_EQ(m.faces[m.nodesPerFace * f + 1], m.faces[m.nodesPerFace * next]) << "face " << f;
    }
    std::set<int> starts;
    for (int f = 0; f < m.numFaces(); ++f) starts.insert(m.faces[m.nodesPerFace * f]);
    EXPECT_EQ(static_cast<int>(starts.size()), m.numFaces()) << "loop visits a vertex twice";
  }
}

// Requirement: invalid parameters are refused with a message naming the parameter, from
// build and from the cache alike, without throwing.
TEST(DiscMesher, InvalidParameters) {
  const struct {
    DiscMeshParams p;
    const char *word;
  } cases[] = {
      {{0.0, 0.01, 0.1, 0, 1, true}, "radius"},
      {{-1.0, 0.01, 0.1, 0, 1, true}, "radius"},
      {{NAN, 0.01, 0.1, 0, 1, true}, "radius"},
      {{1.0, 0.0, 0.1, 0, 1, true}, "h_surface"},
      {{1.0, -0.1, 0.1, 0, 1, true}, "h_surface"},
      {{1.0, 0.2, 0.1, 0, 1, true}, "h_interior"},
      {{1.0, 0.01, INFINITY, 0, 1, true}, "h_interior"},
      {{1.0, 2.0, 3.0, 0, 1, true}, "h_surface"},
      {{1.0, 0.01, 0.1, NAN, 1, true}, "grading_distance"},
      {{1.0, 0.01, 0.1, 0, 3, true}, "order"},
      {{1.0, 0.01, 0.1, 0, 0, false}, "order"},
      {{1.0, 0.01, 0.1, 0, 1, false, true}, "diagonal"},
  };
  for (const auto &c : cases) {
    SCOPED_TRACE(describe(c.p));
    TemplateMesh m;
    std::string error;
    EXPECT_FALSE(DiscMesher::build(c.p, m, error));
    EXPECT_NE(error.find(c.word), std::string::npos) << error;
    EXPECT_EQ(m.numCells(), 0);
    EXPECT_EQ(DiscMesher::validate(c.p), error);
    std::string cacheError;
    EXPECT_EQ(DiscMesher::get(c.p, cacheError).numCells(), 0);
    EXPECT_EQ(cacheError, error);
  }
  EXPECT_EQ(DiscMesher::validate(DiscMeshParams{}), "");
}

// Requirement: a fine production-size particle meshes quickly; prints the timing. The
// bound is loose (a slow CI machine must pass); the point is the printed figure.
TEST(DiscMesher, FineMeshTiming) {
  for (bool sym : {true, false}) {
    const DiscMeshParams p{0.25, 0.001, 0.02, 0.0, 2, sym};
    TemplateMesh m;
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(DiscMesher::build(p, m, error)) << error;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ timing   ] %s: %d cells, %d nodes (%d vertices), %d boundary faces: %.3f s\n",
                describe(p).c_str(), m.numCells(), m.numNodes(), m.numVertices, m.numFaces(),
                seconds);
    const double disc = kPi * p.radius * p.radius;
    std::printf("[ timing   ]   relative area error %.2e\n", std::abs(meshArea(m) - disc) / disc);
    EXPECT_NEAR(m.numFaces(), 2 * kPi * p.radius / p.h_surface,
                0.1 * 2 * kPi * p.radius / p.h_surface);
    EXPECT_LT(seconds, 30.0);
  }
}

}  // namespace
}  // namespace compax

int main(int argc, char **argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
