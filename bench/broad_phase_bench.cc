// Cost of the particle contact broad phase against the number of boundary faces n, on a
// packing-like layout: a square packing of equal 32-gon discs (radius 1, gap 0.3 face sizes,
// centres jittered by ±0.1 face sizes), boxes inflated by the solver's pair margin h + t.
//
//   BM_BroadPhase:      build the face boxes, BroadPhase::build, query every face's box (what one
//                       contact search costs);
//   BM_CandidatePairs:  ParticleContact::candidatePairs (the same plus the same-particle filter
//                       and the pair list the tangent's sparsity is built from).
//
// Run through bench/broad_phase.py, which fits the exponent of time ∝ n^p and writes
// bench/results/broad_phase.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "contact/BroadPhase.hh"
#include "contact/ParticleContact.hh"
#include "contact/SurfaceMesh.hh"

namespace compax {
namespace {

constexpr int kFacesPerDisc = 32;
const double kH = 2 * M_PI / kFacesPerDisc;  // face size
const double kMargin = 1.1 * kH;             // h_surface + halo (0.1 h), as in Model::setup

struct Packing {
  SurfaceMesh S;
  std::vector<double> x;
};

Packing MakePacking(long faces)
{
  const int side = std::max(1, (int)std::lround(std::sqrt((double)faces / kFacesPerDisc)));
  const double pitch = 2.0 + 0.3 * kH;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Packing p;
  p.S.nfn = 2, p.S.nqp = 0;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const double cx = pitch * i + 0.1 * kH * U(rng), cy = pitch * j + 0.1 * kH * U(rng);
      const int first = (int)p.x.size() / 2;
      for (int k = 0; k < kFacesPerDisc; ++k) {
        const double a = 2 * M_PI * k / kFacesPerDisc;
        p.x.push_back(cx + std::cos(a)), p.x.push_back(cy + std::sin(a));
        p.S.faceNodes.push_back(first + k), p.S.faceNodes.push_back(first + (k + 1) % kFacesPerDisc);
        p.S.faceParticle.push_back(i * side + j);
        p.S.h.push_back(kH);
      }
    }
  return p;
}

void BM_BroadPhase(benchmark::State &state)
{
  const Packing p = MakePacking(state.range(0));
  const int nf = p.S.numFaces();
  std::vector<double> lo(2 * (size_t)nf), hi(2 * (size_t)nf);
  std::vector<int> cand;
  BroadPhase<2> bp;
  long found = 0;
  for (auto _ : state) {
    for (int f = 0; f < nf; ++f)
      for (int d = 0; d < 2; ++d) {
        const double a = p.x[2 * p.S.faceNodes[2 * f] + d], b = p.x[2 * p.S.faceNodes[2 * f + 1] + d];
        lo[2 * f + d] = std::min(a, b) - kMargin, hi[2 * f + d] = std::max(a, b) + kMargin;
      }
    bp.build(lo, hi);
    found = 0;
    for (int f = 0; f < nf; ++f) {
      bp.query(&lo[2 * f], &hi[2 * f], cand);
      found += (long)cand.size();
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["faces"] = nf;
  state.counters["overlaps_per_face"] = (double)found / nf;
  state.counters["ns_per_face"] =
      benchmark::Counter((double)nf, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_CandidatePairs(benchmark::State &state)
{
  Packing p = MakePacking(state.range(0));
  const int nf = p.S.numFaces(), np = p.S.faceParticle.back() + 1;
  ParticleContact<2> pc;
  ParticleContact<2>::Settings set;
  set.halo = 0.1 * kH;
  pc.setup(&p.S, set, std::vector<double>(np, 1.0), std::vector<int>(np, 0), {0.0}, 1);
  std::vector<std::pair<int, int>> pairs;
  for (auto _ : state) {
    pc.candidatePairs(p.x.data(), kMargin, pairs);
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["faces"] = nf;
  state.counters["pairs_per_face"] = (double)pairs.size() / nf;
  state.counters["ns_per_face"] =
      benchmark::Counter((double)nf, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// n = 1e3 ... 1e6 faces, three points per decade.
void Sizes(benchmark::internal::Benchmark *b)
{
  for (long n : {1000L, 2000L, 5000L, 10000L, 20000L, 50000L, 100000L, 200000L, 500000L, 1000000L}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_BroadPhase)->Apply(Sizes);
BENCHMARK(BM_CandidatePairs)->Apply(Sizes);

}  // namespace
}  // namespace compax

BENCHMARK_MAIN();
