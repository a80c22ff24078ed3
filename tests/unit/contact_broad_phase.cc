// Broad phase of the particle contact search (contact/BroadPhase.*, ParticleContact::candidatePairs).
//
// Design decision tested here: BroadPhase::query() is exact, not conservative. The grid only
// selects which boxes to look at; every one of them is then checked with the closed-interval
// overlap test (touching boxes overlap), so the result must equal the brute-force O(n²) overlap
// set exactly: no missed box (a missed contact), no duplicate (a doubled contact force), and no
// false positive either (the design has none to allow). Results are ascending.
//
// (i) Correctness on random box sets: several sizes, clustered and spread, degenerate (zero-width,
//     zero-size) boxes, all boxes in one cell, cell-size extremes (one huge box making the cell as
//     large as the domain; point boxes making it the smallest the build allows), far-from-origin
//     coordinates, boxes touching exactly on a lattice, and query boxes that are not in the set
//     (disjoint, or reaching far beyond the grid), in 2D and 3D.
// (ii) The same for ParticleContact::candidatePairs on polygonal particle surfaces (boxes inflated
//     by the margin, the self-contact rule for faces of one particle).
// (iii) Linear cost proxy: on a uniform packing the candidate pairs per face do not grow with the
//     number of faces (bench/broad_phase_bench.cc measures the time itself).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "contact/BroadPhase.hh"
#include "contact/ParticleContact.hh"
#include "contact/SurfaceMesh.hh"

using namespace compax;

namespace {

template <int dim>
struct Boxes {
  std::vector<double> lo, hi;
  int size() const { return (int)lo.size() / dim; }
  void add(const double *l, const double *h)
  {
    for (int d = 0; d < dim; ++d) lo.push_back(l[d]), hi.push_back(h[d]);
  }
};

// Closed boxes: touching counts as overlapping (the same convention as BroadPhase::overlaps).
template <int dim>
bool Overlap(const double *alo, const double *ahi, const double *blo, const double *bhi)
{
  for (int d = 0; d < dim; ++d)
    if (ahi[d] < blo[d] || alo[d] > bhi[d]) return false;
  return true;
}

template <int dim>
std::vector<int> BruteQuery(const Boxes<dim> &B, const double *qlo, const double *qhi)
{
  std::vector<int> r;
  for (int b = 0; b < B.size(); ++b)
    if (Overlap<dim>(&B.lo[b * dim], &B.hi[b * dim], qlo, qhi)) r.push_back(b);
  return r;
}

// Checks query() of every box of the set (the all-pairs use of the contact search) and of extra
// query boxes against brute force; returns the number of overlapping pairs i < j.
template <int dim>
long CheckSet(const Boxes<dim> &B, const Boxes<dim> &extra, const char *what)
{
  BroadPhase<dim> bp;
  bp.build(B.lo, B.hi);
  EXPECT_EQ(bp.size(), B.size()) << what;
  std::vector<int> got;
  long pairs = 0, mismatches = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const Boxes<dim> &Q = pass == 0 ? B : extra;
    for (int q = 0; q < Q.size(); ++q) {
      bp.query(&Q.lo[q * dim], &Q.hi[q * dim], got);
      const std::vector<int> want = BruteQuery(B, &Q.lo[q * dim], &Q.hi[q * dim]);
      // Exact equality of the sorted lists: a missed box, a duplicate or a false positive fails.
      if (got != want) {
        if (mismatches++ < 3) {
          std::set<int> g(got.begin(), got.end()), w(want.begin(), want.end());
          int missed = 0, spurious = 0;
          for (int b : want) missed += !g.count(b);
          for (int b : got) spurious += !w.count(b);
          ADD_FAILURE() << what << ": query " << (pass ? "extra " : "box ") << q << ": " << got.size()
                        << " returned, " << want.size() << " overlap; missed " << missed
                        << ", spurious " << spurious << ", duplicates " << (long)got.size() - (long)g.size();
        }
      }
      if (pass == 0)
        for (int b : want) pairs += b > q;
    }
  }
  EXPECT_EQ(mismatches, 0) << what;
  return pairs;
}

// n boxes with lower corners from `corner` and extents uniform in [smin, smax] per dimension.
template <int dim, class Corner>
Boxes<dim> RandomBoxes(int n, double smin, double smax, std::mt19937 &rng, Corner &&corner)
{
  std::uniform_real_distribution<double> S(smin, smax);
  Boxes<dim> B;
  for (int b = 0; b < n; ++b) {
    double l[dim], h[dim];
    corner(l);
    for (int d = 0; d < dim; ++d) h[d] = l[d] + S(rng);
    B.add(l, h);
  }
  return B;
}

// Query boxes that are not in the set: random ones inside and around the domain [0, L]^dim, the
// whole line/plane, and boxes reaching far beyond the grid on one side only.
template <int dim>
Boxes<dim> ExtraQueries(double L, std::mt19937 &rng)
{
  Boxes<dim> Q;
  std::uniform_real_distribution<double> U(-0.5 * L, 1.5 * L), S(0.0, 0.3 * L);
  for (int k = 0; k < 200; ++k) {
    double l[dim], h[dim];
    for (int d = 0; d < dim; ++d) l[d] = U(rng), h[d] = l[d] + S(rng);
    Q.add(l, h);
  }
  for (double far : {10.0, 1e6, 1e12, 1e100}) {
    double l[dim], h[dim];
    for (int d = 0; d < dim; ++d) l[d] = -far * L, h[d] = far * L;
    Q.add(l, h);  // everything
    for (int d = 0; d < dim; ++d) l[d] = 0.5 * L, h[d] = far * L;
    Q.add(l, h);  // from the middle to far beyond the grid's upper end
    for (int d = 0; d < dim; ++d) l[d] = -far * L, h[d] = 0.5 * L;
    Q.add(l, h);  // from far below the grid's lower end to the middle
    for (int d = 0; d < dim; ++d) l[d] = far * L, h[d] = 2 * far * L;
    Q.add(l, h);  // disjoint, beyond
  }
  return Q;
}

template <int dim>
void RandomScenarios(unsigned seed)
{
  std::mt19937 rng(seed);
  const double L = 1.0;
  std::uniform_real_distribution<double> U(0.0, L);
  auto spread = [&](double *l) {
    for (int d = 0; d < dim; ++d) l[d] = U(rng);
  };
  const Boxes<dim> extra = ExtraQueries<dim>(L, rng);
  for (int n : {0, 1, 2, 7, 300, 3000}) {
    char what[160];
    // Spread boxes of several sizes: tiny (most cells empty), of the order of the spacing, and
    // large (each box spans many cells).
    for (double s : {1e-4, 0.5 / std::pow(std::max(n, 1), 1.0 / dim), 0.3}) {
      std::snprintf(what, sizeof what, "%dD spread n=%d size<=%g", dim, n, s);
      CheckSet<dim>(RandomBoxes<dim>(n, 0.0, s, rng, spread), extra, what);
    }
    // Clustered: 5 tight Gaussian clusters (most of the grid empty, a few cells crowded).
    std::vector<std::array<double, dim>> centres(5);
    for (auto &c : centres)
      for (int d = 0; d < dim; ++d) c[d] = U(rng);
    std::normal_distribution<double> G(0.0, 0.01);
    std::uniform_int_distribution<int> pick(0, 4);
    auto clustered = [&](double *l) {
      const auto &c = centres[pick(rng)];
      for (int d = 0; d < dim; ++d) l[d] = c[d] + G(rng);
    };
    std::snprintf(what, sizeof what, "%dD clustered n=%d", dim, n);
    CheckSet<dim>(RandomBoxes<dim>(n, 0.0, 0.01, rng, clustered), extra, what);
    // Degenerate: zero extent in one dimension (segments/plates along the axes), and points.
    for (int flat = 0; flat < dim; ++flat) {
      Boxes<dim> B = RandomBoxes<dim>(n, 0.0, 0.05, rng, spread);
      for (int b = 0; b < B.size(); ++b) B.hi[b * dim + flat] = B.lo[b * dim + flat];
      std::snprintf(what, sizeof what, "%dD thin in dim %d n=%d", dim, flat, n);
      CheckSet<dim>(B, extra, what);
    }
    // Points: mean extent 0, the cell size falls back to extent/(8n)^(1/dim), its smallest.
    std::snprintf(what, sizeof what, "%dD points n=%d", dim, n);
    CheckSet<dim>(RandomBoxes<dim>(n, 0.0, 0.0, rng, spread), extra, what);
    // Points on a coarse lattice: many exactly coincident point boxes (coincident = touching).
    std::uniform_int_distribution<int> I(0, 3);
    auto lattice = [&](double *l) {
      for (int d = 0; d < dim; ++d) l[d] = I(rng) / 3.0;
    };
    std::snprintf(what, sizeof what, "%dD coincident points n=%d", dim, n);
    CheckSet<dim>(RandomBoxes<dim>(n, 0.0, 0.0, rng, lattice), extra, what);
    // All in one cell: every box identical, and all boxes inside a region smaller than a cell.
    std::snprintf(what, sizeof what, "%dD identical n=%d", dim, n);
    CheckSet<dim>(RandomBoxes<dim>(n, 0.1, 0.1, rng, [&](double *l) {
                    for (int d = 0; d < dim; ++d) l[d] = 0.25;
                  }),
                  extra, what);
    std::snprintf(what, sizeof what, "%dD one cell n=%d", dim, n);
    CheckSet<dim>(RandomBoxes<dim>(n, 0.2, 0.3, rng, [&](double *l) {
                    for (int d = 0; d < dim; ++d) l[d] = 0.4 + 0.01 * U(rng);
                  }),
                  extra, what);
    // Cell-size extreme (large): one box as large as the domain times 10^4 makes the mean extent,
    // hence the cell, as large as the whole grid.
    {
      Boxes<dim> B = RandomBoxes<dim>(n, 0.0, 0.01, rng, spread);
      double l[dim], h[dim];
      for (int d = 0; d < dim; ++d) l[d] = -1e4 * L, h[d] = 1e4 * L;
      B.add(l, h);
      std::snprintf(what, sizeof what, "%dD one huge box + n=%d", dim, n);
      CheckSet<dim>(B, extra, what);
    }
    // Far from the origin (coordinates ~1e6, boxes ~1e-3): the cell index arithmetic loses digits.
    std::snprintf(what, sizeof what, "%dD offset 1e6 n=%d", dim, n);
    CheckSet<dim>(RandomBoxes<dim>(n, 0.0, 1e-3, rng, [&](double *l) {
                    for (int d = 0; d < dim; ++d) l[d] = 1e6 + 0.1 * U(rng);
                  }),
                  ExtraQueries<dim>(1e6, rng), what);
    // Exactly touching boxes: unit cells [i, i+1] of an integer lattice (shared faces lie on cell
    // boundaries and at the grid's upper end).
    {
      Boxes<dim> B;
      std::uniform_int_distribution<int> J(0, 9);
      for (int b = 0; b < n; ++b) {
        double l[dim], h[dim];
        for (int d = 0; d < dim; ++d) l[d] = J(rng), h[d] = l[d] + 1.0;
        B.add(l, h);
      }
      std::snprintf(what, sizeof what, "%dD touching lattice n=%d", dim, n);
      CheckSet<dim>(B, ExtraQueries<dim>(10.0, rng), what);
    }
  }
}

// Requirement: BroadPhase<2>::query returns exactly the boxes overlapping the query box (the
// brute-force set: none missed, none twice, none spurious), ascending, on every kind of box set.
TEST(BroadPhase, EqualsBruteForce2D) { RandomScenarios<2>(2024); }

// Requirement: the same exactness holds in 3D (the grid code is dimension-generic).
TEST(BroadPhase, EqualsBruteForce3D) { RandomScenarios<3>(77); }

// Requirement: results of the same queries do not depend on how many queries came before (the
// duplicate filter's epoch counter wraps around without leaking marks between queries).
TEST(BroadPhase, RepeatedQueriesAreIndependent)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Boxes<2> B = RandomBoxes<2>(50, 0.0, 0.3, rng, [&](double *l) { l[0] = U(rng), l[1] = U(rng); });
  BroadPhase<2> bp;
  bp.build(B.lo, B.hi);
  std::vector<int> got;
  const double qlo[2] = {0.2, 0.2}, qhi[2] = {0.6, 0.7};
  const std::vector<int> want = BruteQuery(B, qlo, qhi);
  ASSERT_GT(want.size(), 3u);
  for (int k = 0; k < 100000; ++k) {
    bp.query(qlo, qhi, got);
    if (k % 9973 == 0) ASSERT_EQ(got, want) << "query " << k;
  }
  // Rebuilding with other boxes resets everything.
  B = RandomBoxes<2>(80, 0.0, 0.1, rng, [&](double *l) { l[0] = U(rng), l[1] = U(rng); });
  bp.build(B.lo, B.hi);
  bp.query(qlo, qhi, got);
  EXPECT_EQ(got, BruteQuery(B, qlo, qhi));
}

// ---------------------------------------------------------------------------------------------
// Particle surfaces: polygonal particles (CCW loops, body on the left), one face per edge.

struct Surface {
  SurfaceMesh S;
  std::vector<double> x;  // node coordinates, 2 per node
};

// Adds a closed polygon with m nodes on the circle (cx, cy, r), optionally with radial noise.
void AddPolygon(Surface &s, int particle, double cx, double cy, double r, int m, double noise,
                std::mt19937 &rng)
{
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int first = (int)s.x.size() / 2;
  for (int k = 0; k < m; ++k) {
    const double a = 2 * M_PI * k / m, rr = r * (1 + noise * U(rng));
    s.x.push_back(cx + rr * std::cos(a));
    s.x.push_back(cy + rr * std::sin(a));
  }
  for (int k = 0; k < m; ++k) {
    s.S.faceNodes.push_back(first + k);
    s.S.faceNodes.push_back(first + (k + 1) % m);
    s.S.faceParticle.push_back(particle);
    s.S.h.push_back(2 * M_PI * r / m);
  }
}

// Brute-force candidate pairs: face boxes (node bounds ± margin) overlapping, and allowed: other
// particle, or (self-contact) same particle but not the same face and no shared node.
std::vector<std::pair<int, int>> BrutePairs(const Surface &s, double margin, bool self)
{
  const SurfaceMesh &S = s.S;
  const int nf = S.numFaces();
  std::vector<double> lo(2 * nf), hi(2 * nf);
  for (int f = 0; f < nf; ++f)
    for (int d = 0; d < 2; ++d) {
      const double a = s.x[2 * S.faceNodes[2 * f] + d], b = s.x[2 * S.faceNodes[2 * f + 1] + d];
      lo[2 * f + d] = std::min(a - margin, b - margin), hi[2 * f + d] = std::max(a + margin, b + margin);
    }
  std::vector<std::pair<int, int>> p;
  for (int f = 0; f < nf; ++f)
    for (int g = 0; g < nf; ++g) {
      if (!Overlap<2>(&lo[2 * f], &hi[2 * f], &lo[2 * g], &hi[2 * g])) continue;
      bool ok = S.faceParticle[f] != S.faceParticle[g];
      if (!ok && self && f != g) {
        ok = true;
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) ok = ok && S.faceNodes[2 * f + a] != S.faceNodes[2 * g + b];
      }
      if (ok) p.emplace_back(f, g);
    }
  return p;
}

std::vector<std::pair<int, int>> CandidatePairs(Surface &s, double margin, bool self)
{
  ParticleContact<2> pc;
  ParticleContact<2>::Settings set;
  set.halo = 0.1 * s.S.h[0];
  set.selfContact = self;
  int np = 0;
  for (int p : s.S.faceParticle) np = std::max(np, p + 1);
  pc.setup(&s.S, set, std::vector<double>(np, 1.0), std::vector<int>(np, 0), {0.0}, 1);
  std::vector<std::pair<int, int>> pairs;
  pc.candidatePairs(s.x.data(), margin, pairs);
  return pairs;
}

// Requirement: ParticleContact::candidatePairs returns exactly the brute-force set of face pairs
// whose margin-inflated boxes overlap and that may touch (other particle; with self-contact also
// non-adjacent faces of one particle), each ordered pair once.
TEST(BroadPhase, CandidatePairsEqualBruteForceOnParticleSurfaces)
{
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (bool self : {false, true})
    for (int layout = 0; layout < 3; ++layout) {
      Surface s;
      s.S.nfn = 2, s.S.nqp = 0;
      // 0: a jittered square packing of equal discs; 1: random radii and positions (overlaps
      // allowed: the search must not care); 2: two discs far apart plus a cluster of small ones.
      if (layout == 0) {
        for (int i = 0; i < 8; ++i)
          for (int j = 0; j < 8; ++j)
            AddPolygon(s, 8 * i + j, 2.05 * i + 0.02 * U(rng), 2.05 * j + 0.02 * U(rng), 1.0, 24, 0.01, rng);
      } else if (layout == 1) {
        for (int p = 0; p < 40; ++p)
          AddPolygon(s, p, 10 * U(rng), 10 * U(rng), 0.2 + U(rng), 8 + (int)(30 * U(rng)), 0.05, rng);
      } else {
        AddPolygon(s, 0, 0, 0, 1, 40, 0.0, rng);
        AddPolygon(s, 1, 100, 0, 1, 40, 0.0, rng);
        for (int p = 2; p < 30; ++p) AddPolygon(s, p, 50 + 0.3 * U(rng), 0.3 * U(rng), 0.05, 6, 0.0, rng);
      }
      for (double margin : {0.0, 0.01, 0.3}) {
        std::vector<std::pair<int, int>> got = CandidatePairs(s, margin, self), want = BrutePairs(s, margin, self);
        std::vector<std::pair<int, int>> sorted = got;
        std::sort(sorted.begin(), sorted.end());
        EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
            << "duplicate pairs, layout " << layout << " margin " << margin << " self " << self;
        EXPECT_EQ(sorted, want) << "layout " << layout << " margin " << margin << " self " << self;
        if (margin == 0.3) EXPECT_FALSE(want.empty());  // every layout has neighbours within 0.3
      }
    }
}

// ---------------------------------------------------------------------------------------------
// Linear-cost proxy. Square packing (side x side) of equal 32-gon discs of radius 1 with a gap of
// 0.3 face sizes between neighbours, boxes inflated by the solver's pair margin (h_surface + halo,
// Model::setup). Only faces of neighbouring discs are candidates (faces of one disc are excluded
// without self-contact), and every neighbour link (two adjacent discs) looks the same, so the
// pairs per link are set by the geometry, not by n; the mean per face is that times the links per
// face, 2·side(side−1)·2 / (32·side²) = (1 − 1/side)/8: it approaches its interior value from below
// as the boundary discs (fewer neighbours) become a smaller fraction. A cost growing faster than n
// with the same output (e.g. a cell size growing with n) is what the benchmark measures; this pins
// the output size, which any search must pay.
Surface Packing(int faces, double jitter, unsigned seed, int &side)
{
  const int m = 32;
  const double h = 2 * M_PI / m, pitch = 2.0 + 0.3 * h;
  side = std::max(1, (int)std::lround(std::sqrt((double)faces / m)));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Surface s;
  s.S.nfn = 2, s.S.nqp = 0;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      AddPolygon(s, i * side + j, pitch * i + jitter * h * U(rng), pitch * j + jitter * h * U(rng), 1.0, m,
                 0.0, rng);
  return s;
}

// Requirement: on a uniform packing the number of candidate face pairs per face is bounded
// independently of the number of faces n (1e3 to 1e5): per neighbour link it is constant, the
// largest per face does not grow, and the mean per face stays below its interior value.
TEST(BroadPhase, CandidatesPerFaceBoundedOnUniformPacking)
{
  const double h = 2 * M_PI / 32, margin = 1.1 * h;  // h_surface + halo (0.1 h)
  for (double jitter : {0.0, 0.1}) {
    std::vector<double> perLink, perFace;
    std::vector<int> maxPer;
    for (int n : {1000, 10000, 100000}) {
      int side = 0;
      Surface s = Packing(n, jitter, 3, side);
      const std::vector<std::pair<int, int>> pairs = CandidatePairs(s, margin, false);
      std::vector<int> per(s.S.numFaces(), 0);
      for (const auto &p : pairs) per[p.first]++;
      const double links = 2.0 * side * (side - 1);  // horizontal + vertical neighbour pairs
      perLink.push_back((double)pairs.size() / links);
      perFace.push_back((double)pairs.size() / s.S.numFaces());
      maxPer.push_back(*std::max_element(per.begin(), per.end()));
      std::printf("jitter %.1f h: %7d faces: %.3f candidate pairs per face, %.3f per neighbour link, "
                  "max %d per face\n",
                  jitter, s.S.numFaces(), perFace.back(), perLink.back(), maxPer.back());
    }
    const double interior = perLink[2] * 4 / 32;  // 4 links per interior disc, 32 faces
    for (size_t k = 0; k < perLink.size(); ++k) {
      if (jitter == 0.0) {
        // Exact lattice: each link is a translate of every other (the gap 0.3 h keeps box
        // overlaps far from ties), so the count per link is identical; 1e-12: double round-off
        // of the ratio only.
        EXPECT_NEAR(perLink[k], perLink[0], 1e-12 * perLink[0]);
        EXPECT_EQ(maxPer[k], maxPer[0]);
      } else {
        // Jitter ±0.1 h moves a few face boxes in or out of their neighbours' boxes at random:
        // the mean per link varies by a few per cent (measured 3 % below the exact lattice's,
        // and within 0.3 % across n), bounded here by 5 %; the maximum per face may gain a box
        // or two at an extreme jitter (measured: 7 at every n, as without jitter; +2 allowed).
        EXPECT_NEAR(perLink[k], perLink[0], 0.05 * perLink[0]);
        EXPECT_LE(maxPer[k], maxPer[0] + 2);
      }
      EXPECT_LE(perFace[k], interior * 1.05);
    }
    EXPECT_GT(perFace[2], 1.0);  // the packing's neighbours really are candidates
  }
}

}  // namespace

int main(int argc, char **argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
