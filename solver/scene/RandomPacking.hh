// A random bed (-particles_layout random): particles whose radii are drawn from a distribution,
// placed without overlap in a box by random sequential addition.
//
// - The radii are drawn first, from the seed: all -particles_count of them, or until their volume
//   reaches -particles_initial_density times the box's (the last draw is kept when that brings the
//   density closer to the target). So the sizes of a bed do not depend on where its particles land.
// - They are placed largest first (small particles then fill the gaps the large ones leave, which
//   lets a polydisperse bed reach a higher density), each at uniformly random centres inside the box
//   until one keeps -particles_clearance from every wall of the box and every particle placed.
//   A uniform grid of cells of the largest diameter finds the neighbours, so a bed of n particles
//   costs O(n) per attempt round.
// - -particles_fill deposition (2D) instead drops them in drawing order onto the floor of the box
//   and lets each roll to rest (Deposition.hh): a poured bed, the way a die is filled.
// - Random sequential addition of one size jams near a density of 0.547 in 2D and 0.38 in 3D. A
//   particle that finds no place in -particles_placement_attempts tries stops the run with its size
//   and the density reached.
// - The same seed gives the same bed bit for bit: the generator is splitmix64 (utils/SplitMix64.hh),
//   the draws are made in a fixed order, and the arithmetic does not depend on the platform's
//   library beyond std::log/std::cos/std::exp of the normal draws.
#pragma once

#include <petscsys.h>

#include <array>
#include <cstdint>
#include <vector>

#include "solver/scene/ParticleShapes.hh"
#include "solver/scene/RadiusDistribution.hh"
#include "solver/scene/Scene.hh"

namespace compax {

struct PackingRequest {
  enum class Fill { Sequential, Deposition };
  int dim = 2;
  Fill fill = Fill::Sequential;  // -particles_fill rsa (a loose fill) or deposition (poured, 2D)
  std::array<double, 3> lower{0.0, 0.0, 0.0}, upper{0.0, 0.0, 0.0};  // the box (-particles_region)
  int count = 0;         // target number of particles (0: use density)
  double density = 0.0;  // target solid fraction of the box (0: use count)
  double clearance = 0.0;
  std::uint64_t seed = 1;
  int attempts = 100000;  // tries per particle
  ShapeSettings shapes;   // ellipses: placed as themselves by rsa (deposition places discs only)

  // Reads -particles_fill, -particles_region, -particles_count, -particles_initial_density, -particles_seed,
  // -particles_clearance and -particles_placement_attempts, and checks them.
  PetscErrorCode setFromOptions(MPI_Comm comm, int dimension);
  double boxVolume() const;
};

// Draws and places the bed; particles get centres, radii, aspects and orientations (no material),
// in placement order. Ellipses: each try draws the orientation too (a fixed one, or uniform from
// the shapes' own seed), keeps the ellipse's reach plus the clearance from the box's sides, and
// tests the particles placed by ShapesCloserThan.
PetscErrorCode RandomPacking(MPI_Comm comm, const PackingRequest &req, const RadiusDistribution &radii,
                             std::vector<ParticleDesc> &particles);

}  // namespace compax
