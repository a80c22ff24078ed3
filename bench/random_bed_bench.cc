// Cost of making a random bed (-particles_layout random) against its particle count: lognormal
// radii (mean 0.25 mm, std 0.05) in a 2D box 0.35 sqrt(n) mm wide, filled to n particles
//
//   BM_Deposition:  -particles_fill deposition (each disc dropped and rolled to rest; every event
//                   scans the discs at rest, so the cost grows as n² times the events per disc);
//   BM_Sequential:  -particles_fill rsa at density 0.4 (hashed cells: O(1) neighbours per try);
//   BM_Shapes:      the same for ellipses (aspect 1.5) and rounded hexagons (corner radius
//                   0.04 mm), half each, random orientations: every near pair is tested with
//                   about 720 outline points of each (ShapesCloserThan).
//
//   build/bench/random_bed_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <petscsys.h>

#include <cmath>

#include "solver/scene/RandomPacking.hh"

namespace compax {
namespace {

PackingRequest Request(int n, PackingRequest::Fill fill)
{
  PackingRequest q;
  q.fill = fill;
  // Mean disc area 0.204 mm²: a width of 0.35 sqrt(n) mm holds n discs 0.4 dense in a square and
  // a poured bed about half as tall as wide.
  const double w = fill == PackingRequest::Fill::Deposition ? 0.7 * std::sqrt((double)n) : std::sqrt(n * 0.204 / 0.4);
  q.upper = {w, fill == PackingRequest::Fill::Deposition ? 10 * w : w, 0.0};
  q.count = n;
  return q;
}

void Run(benchmark::State &state, PackingRequest::Fill fill, bool shapes = false)
{
  RadiusDistribution dist;
  if (dist.set(PETSC_COMM_SELF, RadiusDistribution::Kind::Lognormal, 0.25, 0.05, NAN, NAN)) state.SkipWithError("set");
  PackingRequest q = Request((int)state.range(0), fill);
  if (shapes) {
    q.shapes.kinds = {ParticleShape::Ellipse, ParticleShape::Polygon};
    q.shapes.fractions = {0.5, 0.5};
    q.shapes.aspect = 1.5;
    q.shapes.sides = 6;
    q.shapes.corner = 0.04;
    q.shapes.randomOrientation = true;
  }
  std::vector<ParticleDesc> p;
  for (auto _ : state)
    if (RandomPacking(PETSC_COMM_SELF, q, dist, p)) state.SkipWithError("packing failed");
  state.counters["particles"] = (double)p.size();
}

void BM_Deposition(benchmark::State &state) { Run(state, PackingRequest::Fill::Deposition); }
void BM_Sequential(benchmark::State &state) { Run(state, PackingRequest::Fill::Sequential); }
void BM_Shapes(benchmark::State &state) { Run(state, PackingRequest::Fill::Sequential, true); }
BENCHMARK(BM_Deposition)->Arg(50)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sequential)->Arg(50)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Shapes)->Arg(50)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace compax

int main(int argc, char **argv)
{
  if (PetscInitializeNoArguments()) return 1;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return PetscFinalize() ? 1 : 0;
}
